# Headless one-frame rendering of a UI file, shared by `glint snap` and the snapshot tests, and the snapshot tests
# themselves: a cases file read, each case compared with its golden (`glint test` and Glint's own suite).
glint_add_module(glint_snapshot src/snapshot.cpp src/snapshot_cases.cpp src/snapshot_check.cpp src/contrast_check.cpp)
target_link_libraries(glint_snapshot PUBLIC glint_render glint_backends glint_markup glint_scene glint_io
  PRIVATE glint_warnings)
