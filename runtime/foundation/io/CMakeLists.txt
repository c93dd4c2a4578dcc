# Files: 8-bit images (PNG output, snapshot goldens and their comparison, UI images), OBJ models, the one image
# decoder every image reader goes through (the environment loader included), and the YAML reader of camera profiles
# and frame manifests.
glint_add_module(glint_io src/png_image.cpp src/image_comparison.cpp src/image_decode.cpp src/radiance_decode.cpp src/exr_header_check.cpp src/yaml_document.cpp src/obj_mesh.cpp)
target_include_directories(glint_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(glint_io PUBLIC glm::glm PkgConfig::YAMLCPP PRIVATE ${OpenCV_LIBS} glint_warnings)
