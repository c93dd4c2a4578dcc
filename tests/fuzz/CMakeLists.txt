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
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    foreach(module glint_install glint_io glint_text glint_source glint_lighting glint_camera glint_capture glint_widgets glint_markup)
      target_include_directories(${name} PRIVATE $<TARGET_PROPERTY:${module},INTERFACE_INCLUDE_DIRECTORIES>)
    endforeach()
    target_include_directories(${name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} glint_warnings)
    add_dependencies(fuzzers ${name})
  endfunction()

  set(markup_sources)
  foreach(library glint_markup glint_widgets glint_plugins)
    get_target_property(sources ${library} SOURCES)
    get_target_property(folder ${library} SOURCE_DIR)
    list(TRANSFORM sources PREPEND ${folder}/)
    list(APPEND markup_sources ${sources})
  endforeach()
  get_target_property(widget_links glint_widgets LINK_LIBRARIES)
  glint_add_fuzzer(markup_fuzz SOURCES markup_fuzz.cpp ${markup_sources}
    LIBS ${widget_links} PkgConfig::TINYXML2 ${CMAKE_DL_LIBS})
  # Where plugin_search.cpp looks for installed plugins; the fuzzer itself imports only in-memory plugins.
  get_target_property(plugin_definitions glint_plugins COMPILE_DEFINITIONS)
  target_compile_definitions(markup_fuzz PRIVATE ${plugin_definitions})

  set(io ${PROJECT_SOURCE_DIR}/runtime/foundation/io/src)
  set(environment ${PROJECT_SOURCE_DIR}/runtime/environment)
  glint_add_fuzzer(image_fuzz
    SOURCES image_fuzz.cpp ${environment}/lighting/src/environment_image.cpp ${io}/png_image.cpp
            ${io}/image_decode.cpp ${io}/exr_header_check.cpp ${io}/radiance_decode.cpp
    LIBS glm::glm ${OpenCV_LIBS})
  glint_add_fuzzer(profile_fuzz
    SOURCES profile_fuzz.cpp ${environment}/camera/src/response.cpp ${io}/yaml_document.cpp
    LIBS glm::glm ${OpenCV_LIBS} PkgConfig::YAMLCPP)
  glint_add_fuzzer(manifest_fuzz
    SOURCES manifest_fuzz.cpp ${environment}/capture/src/frame_manifest.cpp ${environment}/camera/src/camera_model.cpp
            ${io}/yaml_document.cpp
    LIBS glm::glm ${OpenCV_LIBS} PkgConfig::YAMLCPP)
endif()
