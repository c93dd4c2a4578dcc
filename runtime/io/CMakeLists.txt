# Files: 8-bit images (PNG output, snapshot goldens, UI images), OBJ models, and the checks every image
# reader (the environment loader included) and every cv::FileStorage text goes through.
add_library(glint_io STATIC png_image.cpp image_decode.cpp exr_header_check.cpp storage_text.cpp obj_mesh.cpp)
target_include_directories(glint_io PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_include_directories(glint_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(glint_io PUBLIC glm::glm PRIVATE ${OpenCV_LIBS} PkgConfig::TINYXML2 glint_warnings)
