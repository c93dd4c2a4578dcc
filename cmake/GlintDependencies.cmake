# Every dependency is a Debian package; a missing one stops the configure step with the package to install.
find_package(PkgConfig)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "pkg-config not found: install the Debian package 'pkg-config'")
endif()

function(glint_require_pkg prefix module debian_package)
  pkg_check_modules(${prefix} IMPORTED_TARGET GLOBAL ${module})
  if(NOT ${prefix}_FOUND)
    message(FATAL_ERROR "${module} not found: install the Debian package '${debian_package}'")
  endif()
endfunction()

macro(glint_require_config package debian_package)
  find_package(${package} CONFIG QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "${package} not found: install the Debian package '${debian_package}'")
  endif()
endmacro()

glint_require_pkg(TINYXML2 tinyxml2 libtinyxml2-dev)
glint_require_pkg(YAMLCPP yaml-cpp libyaml-cpp-dev)
glint_require_pkg(EGL egl libegl-dev)
glint_require_pkg(GLESV2 glesv2 libgles-dev)
glint_require_pkg(GLFW glfw3 libglfw3-dev)
glint_require_pkg(FREETYPE freetype2 libfreetype-dev)
glint_require_pkg(HARFBUZZ harfbuzz libharfbuzz-dev)

glint_require_config(glm libglm-dev)
glint_require_config(OpenCV libopencv-dev)

# libcamera drives real cameras; without it Glint still runs on recorded frames, images and the simulated rig.
pkg_check_modules(LIBCAMERA IMPORTED_TARGET GLOBAL libcamera)
option(GLINT_WITH_LIBCAMERA "Capture from real cameras through libcamera" ${LIBCAMERA_FOUND})
if(GLINT_WITH_LIBCAMERA AND NOT LIBCAMERA_FOUND)
  message(FATAL_ERROR "libcamera not found: install the Debian package 'libcamera-dev' or set GLINT_WITH_LIBCAMERA=OFF")
endif()

if(GLINT_BUILD_TESTS)
  glint_require_config(GTest libgtest-dev)
endif()
if(GLINT_BUILD_BENCH)
  glint_require_config(benchmark libbenchmark-dev)
endif()
