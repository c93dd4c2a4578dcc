# libFuzzer targets, built only by clang (-fsanitize=fuzzer); docs/testing.md says how to build and run them:
#   CXX=clang++ CC=clang cmake -S . -B build-fuzz -DGLINT_BUILD_TESTS=ON -DGLINT_BUILD_BENCH=OFF
#   cmake --build build-fuzz -j2 --target fuzzers && tests/fuzz/run-fuzzers 300
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  add_custom_target(fuzzers)

  # glint_add_fuzzer(NAME SOURCES... LIBS...): SOURCES are the entry point and the library sources under test,
  # compiled into the fuzzer itself so that they are instrumented for coverage and the sanitizers while the
  # libraries everything else links stay as they are. LIBS supply the rest, uninstrumented.
  function(glint_add_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}
      ${PROJECT_SOURCE_DIR}/runtime ${PROJECT_SOURCE_DIR}/markup)
    target_include_directories(${name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} glint_warnings)
    add_dependencies(fuzzers ${name})
  endfunction()

  set(markup_sources)
  foreach(library glint_markup glint_widgets)
    get_target_property(sources ${library} SOURCES)
    get_target_property(folder ${library} SOURCE_DIR)
    list(TRANSFORM sources PREPEND ${folder}/)
    list(APPEND markup_sources ${sources})
  endforeach()
  get_target_property(widget_links glint_widgets LINK_LIBRARIES)
  glint_add_fuzzer(markup_fuzz SOURCES markup_fuzz.cpp ${markup_sources} LIBS ${widget_links} PkgConfig::TINYXML2)

  set(runtime ${PROJECT_SOURCE_DIR}/runtime)
  glint_add_fuzzer(image_fuzz
    SOURCES image_fuzz.cpp ${runtime}/lighting/environment_image.cpp ${runtime}/io/png_image.cpp
            ${runtime}/io/image_decode.cpp ${runtime}/io/exr_header_check.cpp ${runtime}/io/radiance_decode.cpp
    LIBS glm::glm ${OpenCV_LIBS})
  glint_add_fuzzer(profile_fuzz
    SOURCES profile_fuzz.cpp ${runtime}/camera/response.cpp ${runtime}/io/yaml_document.cpp
    LIBS glm::glm ${OpenCV_LIBS} PkgConfig::YAMLCPP)
  glint_add_fuzzer(manifest_fuzz
    SOURCES manifest_fuzz.cpp ${runtime}/capture/frame_manifest.cpp ${runtime}/camera/camera_model.cpp
            ${runtime}/io/yaml_document.cpp
    LIBS glm::glm ${OpenCV_LIBS} PkgConfig::YAMLCPP)
endif()
