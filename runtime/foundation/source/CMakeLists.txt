# The source contract below capture and scene: the environment source interface and the one parser of source strings
# (docs/capture.md), which markup, capture, scene and the command line all read a source string through.
glint_add_module(glint_source src/source_spec.cpp)
target_link_libraries(glint_source PUBLIC glm::glm PRIVATE glint_warnings)
