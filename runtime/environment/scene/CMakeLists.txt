# The scene resource: the shared lighting state and the environment sources that feed it.
glint_add_module(glint_scene src/lighting.cpp src/environment_source.cpp src/live_environment.cpp
  src/orientation_source.cpp src/orientation_script.cpp src/iio_orientation.cpp src/complementary_filter.cpp)
target_link_libraries(glint_scene PUBLIC glint_source glint_lighting PRIVATE glint_capture glint_camera glint_warnings)
find_package(Threads REQUIRED)
target_link_libraries(glint_scene PUBLIC Threads::Threads)
