# Platform backends: the only code that includes EGL or GLFW headers, and the backend over an app-owned context.
add_library(glint_backends STATIC headless_egl_backend.cpp glfw_window_backend.cpp external_context_backend.cpp)
target_include_directories(glint_backends PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(glint_backends
  PUBLIC glint_gl
  PRIVATE PkgConfig::EGL PkgConfig::GLFW glint_warnings)
