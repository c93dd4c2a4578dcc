# The CPU lighting pipeline: no GL, no window system. Stages are functions over image views.
glint_add_module(glint_lighting
  src/equirect.cpp
  src/sh9.cpp
  src/diffuse_map.cpp
  src/lane_fft.cpp
  src/equirect_spectrum.cpp
  src/zonal_filter.cpp
  src/point_lights.cpp
  src/specular_chain.cpp
  src/studio_environment.cpp
  src/environment_image.cpp
  src/environment_baker.cpp
  src/orientation.cpp
  src/simd.cpp
  src/map_preview.cpp)
target_link_libraries(glint_lighting PUBLIC glm::glm PRIVATE glint_io ${OpenCV_LIBS} glint_warnings)
target_include_directories(glint_lighting SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The filters' inner loops (the zonal filter's band accumulation, the FFT butterflies over lanes) are contiguous
# multiply-adds written for the vectoriser. GCC 12 at -O2 (the RelWithDebInfo default) uses the "very cheap" cost
# model, which leaves them scalar. The -O3 cost model fixes that without -O3's other changes.
target_compile_options(glint_lighting PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>)
# The wide copies (simd.h) pass 8-lane vectors through always-inline templates that GCC instantiates for the
# baseline first and warns that a baseline call would pass them differently; no such call is made.
target_compile_options(glint_lighting PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
