# The camera pipeline (docs/capture.md): decode, linearise, HDR merge, stitch into the dual-hemisphere and equirect
# layouts, and the response calibration. Stages are functions over image views with tables built per configuration.
glint_add_module(glint_camera
  src/frame_decode.cpp
  src/frame_preview.cpp
  src/response.cpp
  src/hdr_merge.cpp
  src/camera_model.cpp
  src/dual_hemisphere.cpp
  src/stitch.cpp
  src/response_calibration.cpp
  src/camera_pipeline.cpp)
target_link_libraries(glint_camera PUBLIC glint_lighting glm::glm PRIVATE glint_io ${OpenCV_LIBS} glint_warnings)
target_include_directories(glint_camera SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(glint_camera PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>)
