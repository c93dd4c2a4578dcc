# The version the library was built as, for applications that load a shared Glint of another release.
add_library(glint_version STATIC library_version.cpp)
target_include_directories(glint_version PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(glint_version PRIVATE glint_warnings)
