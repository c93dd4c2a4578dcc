# libFuzzer target for the markup compiler, built only by clang (-fsanitize=fuzzer):
#   CXX=clang++ cmake -S . -B build-fuzz -DGLINT_BUILD_TESTS=ON -DGLINT_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target markup_fuzz && tests/fuzz/run-fuzzers 300
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  # The markup and widget sources are compiled into the fuzzer itself, instrumented for coverage and the
  # sanitizers, so the libraries everything else links stay as they are.
  set(fuzzed_sources)
  foreach(library glint_markup glint_widgets)
    get_target_property(sources ${library} SOURCES)
    get_target_property(folder ${library} SOURCE_DIR)
    list(TRANSFORM sources PREPEND ${folder}/)
    list(APPEND fuzzed_sources ${sources})
  endforeach()
  add_executable(markup_fuzz markup_fuzz.cpp ${fuzzed_sources})
  target_include_directories(markup_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/markup)
  target_compile_options(markup_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(markup_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  get_target_property(widget_links glint_widgets LINK_LIBRARIES)
  target_link_libraries(markup_fuzz PRIVATE ${widget_links} PkgConfig::TINYXML2 glint_warnings)
endif()
