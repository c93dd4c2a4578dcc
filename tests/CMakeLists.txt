include(GoogleTest)

# glint_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, each of its tests registered with CTest.
function(glint_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main glint_warnings)
  target_compile_definitions(${name} PRIVATE
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLINT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(lighting)
