cmake_minimum_required(VERSION 3.25)
project(Glint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every module also goes into the shared library (cmake/GlintInstall.cmake), which exports only what the public
# headers mark GLINT_API (include/glint/Export.h).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GLINT_SANITIZE_ADDRESS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLINT_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(GLINT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GLINT_BUILD_BENCH "Build the Google Benchmark programs" ON)

include(cmake/GlintWarnings.cmake)
include(cmake/GlintSanitizers.cmake)
include(cmake/GlintDependencies.cmake)
include(cmake/GlintEmbedShaders.cmake)
include(cmake/GlintModules.cmake)

add_subdirectory(shaders)
add_subdirectory(runtime)
add_subdirectory(tools)
include(cmake/GlintInstall.cmake)

if(GLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLINT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
