# Google Benchmark programs; each measures Glint beside a baseline in the same run and reports the ratio.
add_executable(lighting_bench lighting_bench.cpp)
# The brute-force baselines are the tests' references (tests/lighting/lighting_reference.h).
target_include_directories(lighting_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(lighting_bench PRIVATE glint_lighting benchmark::benchmark glint_warnings)
