# `cmake --install`: the public headers, every module's static library, the shared library libglint.so, the
# `glint` program, the default assets, a CMake package (find_package(Glint CONFIG) gives Glint::glint, static, and
# Glint::glint_shared) and glint.pc / glint-shared.pc. Included after all modules exist.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# In dependency order, most dependent first, as a static link line needs them (glint.pc).
set(GLINT_MODULE_LIBRARIES
  glint_snapshot glint_render glint_backends glint_markup glint_plugins glint_widgets glint_scene glint_capture glint_source glint_camera
  glint_lighting glint_io glint_text glint_shaders glint_install glint_version)
set(GLINT_INTERFACE_LIBRARIES glint_gl glint_warnings)

# The modules name their include folders in the source tree; consumers of the installed package get only
# include/ (the public headers), so each folder is wrapped for the build tree and include/ added for the install.
foreach(target IN LISTS GLINT_MODULE_LIBRARIES GLINT_INTERFACE_LIBRARIES)
  get_target_property(directories ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT directories)
    continue()
  endif()
  set(wrapped "")
  foreach(directory IN LISTS directories)
    list(APPEND wrapped "$<BUILD_INTERFACE:${directory}>")
  endforeach()
  list(APPEND wrapped "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${wrapped}")
endforeach()

# The umbrella an application links: every module. Named glint_package here because `glint` is the program.
add_library(glint_package INTERFACE)
set_target_properties(glint_package PROPERTIES EXPORT_NAME glint)
target_link_libraries(glint_package INTERFACE ${GLINT_MODULE_LIBRARIES})
target_include_directories(glint_package INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Glint::glint ALIAS glint_package)

# libglint.so: every module in one shared library. Its own source is the version function, which the static
# modules carry in glint_version; the other modules go in whole. Only GLM (header-only) reaches its users: the
# public headers name no other third-party type, so OpenCV, EGL, FreeType and the rest stay private to it.
set(GLINT_SHARED_MODULES ${GLINT_MODULE_LIBRARIES})
list(REMOVE_ITEM GLINT_SHARED_MODULES glint_version)
add_library(glint_shared SHARED ${PROJECT_SOURCE_DIR}/runtime/foundation/version/src/library_version.cpp)
set_target_properties(glint_shared PROPERTIES OUTPUT_NAME glint EXPORT_NAME glint_shared
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The archives go in whole first; listed again as targets, they bring their own dependencies (and build order).
# (CMake's $<LINK_LIBRARY:WHOLE_ARCHIVE> refuses modules that also reach the link line through each other.)
set(GLINT_SHARED_ARCHIVES "")
foreach(module IN LISTS GLINT_SHARED_MODULES)
  list(APPEND GLINT_SHARED_ARCHIVES "$<TARGET_FILE:${module}>")
endforeach()
target_link_libraries(glint_shared PRIVATE -Wl,--whole-archive ${GLINT_SHARED_ARCHIVES} -Wl,--no-whole-archive
  ${GLINT_SHARED_MODULES} glint_warnings PUBLIC glm::glm)
target_link_options(glint_shared PRIVATE -Wl,--no-undefined)
target_include_directories(glint_shared INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Glint::glint_shared ALIAS glint_shared)

# Glint's public headers alone, for plugins (glint_add_plugin, cmake/GlintPlugin.cmake), which link no Glint library.
add_library(glint_headers INTERFACE)
target_include_directories(glint_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(glint_headers INTERFACE glm::glm)
set_target_properties(glint_headers PROPERTIES EXPORT_NAME headers)
add_library(Glint::headers ALIAS glint_headers)

install(TARGETS ${GLINT_MODULE_LIBRARIES} ${GLINT_INTERFACE_LIBRARIES} glint_package glint_shared glint_headers
  EXPORT GlintTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/fonts ${PROJECT_SOURCE_DIR}/assets/probes
  ${PROJECT_SOURCE_DIR}/assets/models ${PROJECT_SOURCE_DIR}/assets/textures DESTINATION ${CMAKE_INSTALL_DATADIR}/glint)

set(GLINT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Glint)
install(EXPORT GlintTargets NAMESPACE Glint:: DESTINATION ${GLINT_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/GlintConfig.cmake.in
  ${PROJECT_BINARY_DIR}/GlintConfig.cmake INSTALL_DESTINATION ${GLINT_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/GlintConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/GlintConfig.cmake ${PROJECT_BINARY_DIR}/GlintConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/GlintSnapshotTests.cmake ${PROJECT_SOURCE_DIR}/cmake/GlintPlugin.cmake
  DESTINATION ${GLINT_CMAKE_DIR})

# glint.pc: the same libraries for builds that use pkg-config. Static libraries, so the dependencies are public.
# glint-shared.pc requires GLM only (see libglint.so above).
set(GLINT_PC_LIBS "")
foreach(target IN LISTS GLINT_MODULE_LIBRARIES)
  string(APPEND GLINT_PC_LIBS " -l${target}")
endforeach()
set(GLINT_PC_REQUIRES "glm glesv2 egl glfw3 freetype2 harfbuzz icu-uc tinyxml2 yaml-cpp opencv4")
if(GLINT_WITH_LIBCAMERA)
  string(APPEND GLINT_PC_REQUIRES " libcamera")
endif()
file(RELATIVE_PATH GLINT_PC_PREFIX_FROM_PCDIR "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" GLINT_PC_PREFIX_FROM_PCDIR "${GLINT_PC_PREFIX_FROM_PCDIR}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/glint.pc.in ${PROJECT_BINARY_DIR}/glint.pc @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/glint-shared.pc.in ${PROJECT_BINARY_DIR}/glint-shared.pc @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/glint-plugin.pc.in ${PROJECT_BINARY_DIR}/glint-plugin.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/glint.pc ${PROJECT_BINARY_DIR}/glint-shared.pc ${PROJECT_BINARY_DIR}/glint-plugin.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
