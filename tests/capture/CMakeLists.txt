glint_add_test(capture_tests
  SOURCES
    virtual_rig_test.cpp
    bracket_slots_test.cpp
    live_environment_test.cpp
    frame_set_test.cpp
    device_sources_test.cpp
    manifest_fuzz_regressions_test.cpp
  LIBS glint_capture glint_scene ${OpenCV_LIBS}
  LABELS capture)
target_include_directories(capture_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Every test again on the baseline copies of the wide loops (runtime/environment/lighting/include/lighting/simd.h): the virtual rig's
# pipeline runs the stitch, the spectrum and the zonal filters.
gtest_discover_tests(capture_tests TEST_SUFFIX .BaselineSimd DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS capture ENVIRONMENT GLINT_SIMD=default)
