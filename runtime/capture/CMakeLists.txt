# Environment capture (docs/capture.md): camera rigs behind one interface, selected by a source string; the
# camera pipeline (runtime/camera/) turns a rig's frames into an environment.
add_library(glint_capture STATIC
  virtual_rig.cpp
  frame_manifest.cpp
  frame_set.cpp
  opencv_capture.cpp
  libcamera_rig.cpp
  bracket_slots.cpp
  fault_injection.cpp
  camera_environment.cpp)
target_include_directories(glint_capture PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(glint_capture PUBLIC glint_source glint_camera glint_lighting PRIVATE glint_io ${OpenCV_LIBS} glint_warnings)
target_include_directories(glint_capture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
if(GLINT_WITH_LIBCAMERA)
  target_compile_definitions(glint_capture PRIVATE GLINT_WITH_LIBCAMERA=1)
  target_link_libraries(glint_capture PRIVATE PkgConfig::LIBCAMERA)
endif()
