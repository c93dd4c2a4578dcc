glint_add_test(camera_tests
  SOURCES
    hdr_merge_test.cpp
    stitch_test.cpp
    frame_decode_test.cpp
    response_test.cpp
    profile_fuzz_regressions_test.cpp
    camera_map_bake_test.cpp
  LIBS glint_camera ${OpenCV_LIBS}
  LABELS camera)
target_include_directories(camera_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Every test again on the baseline copies of the wide loops (runtime/environment/lighting/include/lighting/simd.h).
gtest_discover_tests(camera_tests TEST_SUFFIX .BaselineSimd DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS camera ENVIRONMENT GLINT_SIMD=default)
