# Image files that are not environments: 8-bit PNG output and snapshot goldens.
add_library(glint_io STATIC png_image.cpp obj_mesh.cpp)
target_include_directories(glint_io PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_include_directories(glint_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(glint_io PUBLIC glm::glm PRIVATE ${OpenCV_LIBS} glint_warnings)
