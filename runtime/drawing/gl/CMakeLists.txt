# The GL API (gl/gl.h) for every module that issues GL calls: the renderer and the backends.
add_library(glint_gl INTERFACE)
target_link_libraries(glint_gl INTERFACE PkgConfig::GLESV2)
target_include_directories(glint_gl INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
