# glint_add_plugin(NAME SOURCES ...): the plugin library NAME.so (include/glint/Plugin.h), which
# <import plugin="NAME"/> loads and glint's commands take with --plugin. It compiles against Glint's public headers
# and links no Glint library: Glint's functions come from the program that loads it (glint, an application linked
# with libglint.so, or one linked with the static modules and ENABLE_EXPORTS), so one library serves them all.
# GLINT_PLUGIN_INSTALL_DIR is where the install's own search looks (lib/glint/plugins under the prefix).
function(glint_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES")
  if(NOT arg_SOURCES OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "glint_add_plugin(NAME SOURCES ...) takes a name and its sources (given: ${ARGV})")
  endif()
  add_library(${name} MODULE ${arg_SOURCES})
  # The entry point (GLINT_PLUGIN) is the one symbol it exports.
  set_target_properties(${name} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_link_libraries(${name} PRIVATE Glint::headers)
endfunction()
