# Plugins: the loader's failures on fixture libraries, each built as glint_add_plugin builds one, and the meters
# plugin of samples/plugins/meters. The test program exports Glint's functions, as the glint program does.
foreach(fixture abi_mismatch_plugin no_entry_plugin builtin_clash_plugin reserved_name_plugin gauges_plugin meters_v2_plugin)
  glint_add_plugin(${fixture} SOURCES ${fixture}.cpp)
endforeach()
glint_add_test(plugin_tests SOURCES plugin_test.cpp LIBS glint_markup LABELS plugins)
set_target_properties(plugin_tests PROPERTIES ENABLE_EXPORTS ON)
include(GNUInstallDirs)
target_compile_definitions(plugin_tests PRIVATE
  GLINT_METERS_PLUGIN="$<TARGET_FILE:meters>"
  GLINT_ABI_MISMATCH_PLUGIN="$<TARGET_FILE:abi_mismatch_plugin>"
  GLINT_NO_ENTRY_PLUGIN="$<TARGET_FILE:no_entry_plugin>"
  GLINT_BUILTIN_CLASH_PLUGIN="$<TARGET_FILE:builtin_clash_plugin>"
  GLINT_GAUGES_PLUGIN="$<TARGET_FILE:gauges_plugin>"
  GLINT_METERS_V2_PLUGIN="$<TARGET_FILE:meters_v2_plugin>"
  GLINT_INSTALLED_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/glint/plugins")
add_dependencies(plugin_tests meters abi_mismatch_plugin no_entry_plugin builtin_clash_plugin gauges_plugin meters_v2_plugin)
