# The version the library was built as, for applications that load a shared Glint of another release.
glint_add_module(glint_version src/library_version.cpp)
target_link_libraries(glint_version PRIVATE glint_warnings)
