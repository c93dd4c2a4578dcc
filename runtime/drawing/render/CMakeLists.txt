# The OpenGL ES 3 renderer, over glint_markup, which defines the Ui it draws.
glint_add_module(glint_render
  src/renderer.cpp src/scene_draws.cpp src/text_draws.cpp src/frame_key.cpp src/surface_batch.cpp src/model_view.cpp src/command_bounds.cpp src/bloom.cpp src/blur.cpp src/post_pass.cpp src/program_variants.cpp src/gl_context.cpp src/gl_program.cpp src/gl_target.cpp src/environment_textures.cpp src/text_renderer.cpp
  src/image_cache.cpp
  src/mesh_cache.cpp src/shading_reference.cpp src/height_field_reference.cpp src/glass_lens.cpp
  src/glass_captures.cpp src/glass_group_field.cpp src/glass_group_draws.cpp src/glass_veil.cpp)
target_link_libraries(glint_render PUBLIC glint_gl glint_markup glint_scene glint_text PRIVATE glint_shaders glint_io
  glint_warnings)
