# Text: HarfBuzz shaping and FreeType rasterisation with the bundled DejaVu Sans.
add_library(glint_text STATIC font_library.cpp)
target_include_directories(glint_text PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_compile_definitions(glint_text PRIVATE
  GLINT_DEFAULT_FONT_PATH="${PROJECT_SOURCE_DIR}/assets/fonts/DejaVuSans-Bold.ttf")
target_link_libraries(glint_text PUBLIC glm::glm PRIVATE PkgConfig::FREETYPE PkgConfig::HARFBUZZ glint_warnings)
