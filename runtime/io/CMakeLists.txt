# Files: 8-bit images (PNG output, snapshot goldens and their comparison, UI images), OBJ models, the one image
# decoder every image reader goes through (the environment loader included), and the YAML reader of camera profiles
# and frame manifests.
add_library(glint_io STATIC png_image.cpp image_comparison.cpp image_decode.cpp radiance_decode.cpp exr_header_check.cpp yaml_document.cpp obj_mesh.cpp)
target_include_directories(glint_io PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_include_directories(glint_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(glint_io PUBLIC glm::glm PkgConfig::YAMLCPP PRIVATE ${OpenCV_LIBS} glint_warnings)
