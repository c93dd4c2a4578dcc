# The source contract below capture and scene: the environment source interface and the one parser of source strings
# (docs/capture.md), which markup, capture, scene and the command line all read a source string through.
add_library(glint_source STATIC source_spec.cpp)
target_include_directories(glint_source PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(glint_source PUBLIC glm::glm PRIVATE glint_warnings)
