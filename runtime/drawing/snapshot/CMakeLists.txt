# Headless one-frame rendering of a UI file, shared by `glint snap` and the snapshot tests.
glint_add_module(glint_snapshot src/snapshot.cpp)
target_link_libraries(glint_snapshot PUBLIC glint_render glint_backends glint_markup glint_scene PRIVATE glint_warnings)
