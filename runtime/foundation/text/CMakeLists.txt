# Text: HarfBuzz shaping and FreeType rasterisation with the bundled DejaVu Sans; ICU's text segmentation.
glint_add_module(glint_text src/font_library.cpp src/asset_directory.cpp src/text_boundaries.cpp src/paragraph.cpp)
# The assets are found at run time (asset_directory.h): share/glint relative to the library or program in any
# prefix, the configured prefix's share/glint, or, for the build's own copies only, the source tree.
include(GNUInstallDirs)
file(RELATIVE_PATH asset_dir_from_libdir "${CMAKE_INSTALL_FULL_LIBDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/glint")
file(RELATIVE_PATH asset_dir_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/glint")
target_compile_definitions(glint_text PRIVATE
  GLINT_ASSET_DIR_FROM_LIBDIR="${asset_dir_from_libdir}"
  GLINT_ASSET_DIR_FROM_BINDIR="${asset_dir_from_bindir}"
  GLINT_INSTALLED_ASSET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/glint"
  GLINT_BUILD_DIR="${PROJECT_BINARY_DIR}"
  GLINT_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(glint_text PUBLIC glm::glm
  PRIVATE PkgConfig::FREETYPE PkgConfig::HARFBUZZ PkgConfig::ICU glint_install glint_warnings)
