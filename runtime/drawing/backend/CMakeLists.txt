# Platform backends: the only code that includes EGL or GLFW headers, and the backend over an app-owned context.
glint_add_module(glint_backends src/headless_egl_backend.cpp src/glfw_window_backend.cpp src/external_context_backend.cpp)
target_link_libraries(glint_backends
  PUBLIC glint_gl
  PRIVATE PkgConfig::EGL PkgConfig::GLFW glint_warnings)
