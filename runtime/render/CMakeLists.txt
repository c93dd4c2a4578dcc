# The OpenGL ES 3 renderer, over glint_markup, which defines the Ui it draws. glint_gl carries the GL API for every
# module that issues GL calls.
add_library(glint_gl INTERFACE)
target_link_libraries(glint_gl INTERFACE PkgConfig::GLESV2)
target_include_directories(glint_gl INTERFACE ${PROJECT_SOURCE_DIR}/runtime)

add_library(glint_render STATIC
  renderer.cpp scene_draws.cpp text_draws.cpp frame_key.cpp surface_batch.cpp model_view.cpp command_bounds.cpp bloom.cpp blur.cpp post_pass.cpp program_variants.cpp gl_context.cpp gl_program.cpp gl_target.cpp environment_textures.cpp text_renderer.cpp
  image_cache.cpp
  mesh_cache.cpp shading_reference.cpp height_field_reference.cpp)
target_include_directories(glint_render PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime
  ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_render PUBLIC glint_gl glint_markup glint_scene glint_text PRIVATE glint_shaders glint_io
  glint_warnings)
