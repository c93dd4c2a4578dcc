# Shaders stay as .glsl files in shaders/ and are compiled into the library as string constants,
# so that a binary needs no shader directory at run time. The generated source is rebuilt when a file changes.
function(glint_embed_shaders target)
  set(generated "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
  set(inputs ${ARGN})
  add_custom_command(
    OUTPUT "${generated}"
    COMMAND "${CMAKE_COMMAND}" -DOUTPUT=${generated} "-DINPUTS=${inputs}"
            -P "${PROJECT_SOURCE_DIR}/cmake/GlintEmbedShadersScript.cmake"
    DEPENDS ${inputs} "${PROJECT_SOURCE_DIR}/cmake/GlintEmbedShadersScript.cmake"
    COMMENT "Embedding shaders"
    VERBATIM)
  target_sources(${target} PRIVATE "${generated}")
endfunction()
