# Text: HarfBuzz shaping and FreeType rasterisation with the bundled DejaVu Sans.
add_library(glint_text STATIC font_library.cpp)
target_include_directories(glint_text PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
# The font is found at run time under $GLINT_ASSET_DIR, the install prefix's share/glint, or the source tree.
include(GNUInstallDirs)
target_compile_definitions(glint_text PRIVATE
  GLINT_DEFAULT_FONT_FILE="fonts/DejaVuSans-Bold.ttf"
  GLINT_INSTALLED_ASSET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/glint"
  GLINT_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(glint_text PUBLIC glm::glm PRIVATE PkgConfig::FREETYPE PkgConfig::HARFBUZZ glint_warnings)
