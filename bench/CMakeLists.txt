# Google Benchmark programs; each measures Glint beside a baseline in the same run and reports the ratio.
add_executable(lighting_bench lighting_bench.cpp)
# The brute-force baselines are the tests' references (tests/lighting/lighting_reference.h).
target_include_directories(lighting_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(lighting_bench PRIVATE glint_lighting benchmark::benchmark glint_warnings)
add_executable(camera_bench camera_bench.cpp)
target_link_libraries(camera_bench PRIVATE glint_capture glint_camera benchmark::benchmark glint_warnings ${OpenCV_LIBS})
target_include_directories(camera_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(camera_bench PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE glint_render glint_backends glint_markup benchmark::benchmark glint_warnings)
target_compile_definitions(render_bench PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
