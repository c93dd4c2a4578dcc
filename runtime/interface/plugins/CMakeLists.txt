# Plugins: loading a shared library's widget types, materials and preview extras (include/glint/Plugin.h), and
# finding the library an <import plugin> names.
glint_add_module(glint_plugins src/plugin.cpp src/plugin_library.cpp src/plugin_search.cpp)
include(GNUInstallDirs)
file(RELATIVE_PATH plugin_dir_from_libdir "${CMAKE_INSTALL_FULL_LIBDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}/glint/plugins")
file(RELATIVE_PATH plugin_dir_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}/glint/plugins")
target_compile_definitions(glint_plugins PRIVATE
  GLINT_PLUGIN_DIR_FROM_LIBDIR="${plugin_dir_from_libdir}"
  GLINT_PLUGIN_DIR_FROM_BINDIR="${plugin_dir_from_bindir}"
  GLINT_INSTALLED_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/glint/plugins")
target_link_libraries(glint_plugins PUBLIC glint_widgets PRIVATE glint_install ${CMAKE_DL_LIBS} glint_warnings)
