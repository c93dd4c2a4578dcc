# The GLSL sources, embedded into glint_shaders as strings (see cmake/GlintEmbedShaders.cmake).
add_library(glint_shaders STATIC)
target_include_directories(glint_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
glint_embed_shaders(glint_shaders
  ${CMAKE_CURRENT_SOURCE_DIR}/environment_lookup.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shape.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/rect_quad.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shading.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/height_field.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/legibility.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/glass_lens.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/glass_group.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/glass_veil.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/legibility.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/legibility.vert.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shadow.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/focus_ring.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/flat_fill.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/text.vert.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/text.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/image.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh.vert.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/blur.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/box_downsample.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/bloom_prefilter.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/bloom_downsample.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/bloom_upsample.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/quad.vert.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/surface.vert.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/widget.frag.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/fullscreen.vert.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/tonemap.frag.glsl)
