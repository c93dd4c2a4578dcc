# Environment capture (docs/capture.md): camera rigs behind one interface, selected by a source string; the
# camera pipeline (runtime/environment/camera/) turns a rig's frames into an environment.
glint_add_module(glint_capture
  src/virtual_rig.cpp
  src/frame_manifest.cpp
  src/frame_set.cpp
  src/opencv_capture.cpp
  src/libcamera_rig.cpp
  src/bracket_slots.cpp
  src/fault_injection.cpp
  src/camera_environment.cpp)
target_link_libraries(glint_capture PUBLIC glint_source glint_camera glint_lighting PRIVATE glint_io ${OpenCV_LIBS} glint_warnings)
target_include_directories(glint_capture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
if(GLINT_WITH_LIBCAMERA)
  target_compile_definitions(glint_capture PRIVATE GLINT_WITH_LIBCAMERA=1)
  target_link_libraries(glint_capture PRIVATE PkgConfig::LIBCAMERA)
endif()
