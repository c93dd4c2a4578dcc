glint_add_test(lighting_tests
  SOURCES
    equirect_test.cpp
    conventions_test.cpp
    sh9_test.cpp
    diffuse_map_test.cpp
    specular_chain_test.cpp
    environment_image_test.cpp
    studio_environment_test.cpp
    environment_baker_test.cpp
    image_fuzz_regressions_test.cpp
    radiance_decode_test.cpp
    simd_paths_test.cpp
    lane_fft_test.cpp
    sun_in_probe_test.cpp
  LIBS glint_lighting glint_io ${OpenCV_LIBS}
  LABELS lighting)
target_include_directories(lighting_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Every test again on the baseline copies of the wide loops (runtime/environment/lighting/include/lighting/simd.h), so that both paths meet
# the accuracy bounds; a no-op difference on machines without AVX2.
gtest_discover_tests(lighting_tests TEST_SUFFIX .BaselineSimd DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS lighting ENVIRONMENT GLINT_SIMD=default)
