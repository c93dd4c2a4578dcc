# The `glint` command-line program.
add_executable(glint glint/main.cpp glint/command_line.cpp glint/snap_command.cpp glint/test_command.cpp glint/lint_command.cpp glint/fmt_command.cpp glint/schema_command.cpp glint/view_command.cpp glint/plugin_options.cpp glint/viewer.cpp glint/file_watch.cpp
  glint/record_command.cpp glint/calibrate_command.cpp glint/bake_command.cpp glint/bench_command.cpp)
target_include_directories(glint PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/glint)
target_link_libraries(glint PRIVATE glint_snapshot glint_io glint_markup glint_warnings)
target_link_libraries(glint PRIVATE glint_capture)
# Plugins (include/glint/Plugin.h) resolve Glint's functions from the program that loads them.
set_target_properties(glint PROPERTIES ENABLE_EXPORTS ON)
