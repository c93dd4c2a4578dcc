# The camera pipeline (docs/capture.md): decode, linearise, HDR merge, stitch into the dual-hemisphere and equirect
# layouts, and the response calibration. Stages are functions over image views with tables built per configuration.
add_library(glint_camera STATIC
  frame_decode.cpp
  frame_preview.cpp
  response.cpp
  hdr_merge.cpp
  camera_model.cpp
  dual_hemisphere.cpp
  stitch.cpp
  response_calibration.cpp
  camera_pipeline.cpp)
target_include_directories(glint_camera PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(glint_camera PUBLIC glint_lighting glm::glm PRIVATE glint_io ${OpenCV_LIBS} glint_warnings)
target_include_directories(glint_camera SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(glint_camera PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>)
