# The scene resource: the shared lighting state and the environment sources that feed it.
add_library(glint_scene STATIC lighting.cpp environment_source.cpp live_environment.cpp
  orientation_source.cpp orientation_script.cpp iio_orientation.cpp complementary_filter.cpp)
target_include_directories(glint_scene PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(glint_scene PUBLIC glint_source glint_lighting PRIVATE glint_capture glint_camera glint_warnings)
find_package(Threads REQUIRED)
target_link_libraries(glint_scene PUBLIC Threads::Threads)
