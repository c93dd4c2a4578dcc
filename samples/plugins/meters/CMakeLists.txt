# The meters plugin (meters.so), built in Glint's tree or against the installed package alone:
#   cmake -S samples/plugins/meters -B build-meters -DCMAKE_PREFIX_PATH=<Glint's install prefix>
cmake_minimum_required(VERSION 3.25)
project(GlintMetersPlugin LANGUAGES CXX)
if(NOT COMMAND glint_add_plugin)
  find_package(Glint CONFIG REQUIRED)
endif()
glint_add_plugin(meters SOURCES meters.cpp)
# Installed into Glint's prefix (cmake --install build-meters --prefix <Glint's prefix>), <import plugin="meters"/>
# finds it in lib/glint/plugins there. Glint's own build builds it for its tests and installs nothing of it.
if(PROJECT_IS_TOP_LEVEL)
  include(GNUInstallDirs)
  install(TARGETS meters LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/glint/plugins)
endif()
