# Headless one-frame rendering of a UI file, shared by `glint snap` and the snapshot tests.
add_library(glint_snapshot STATIC snapshot.cpp)
target_include_directories(glint_snapshot PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(glint_snapshot PUBLIC glint_render glint_backends glint_markup glint_scene PRIVATE glint_warnings)
