# An application that owns its window and GL context and embeds a Glint UI, built against the installed package
# only: cmake -S samples/embed -B build-sample -DCMAKE_PREFIX_PATH=<Glint's install prefix> [-DGLINT_EMBED_SHARED=ON]
cmake_minimum_required(VERSION 3.25)
project(GlintEmbedSample LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

option(GLINT_EMBED_SHARED "Link libglint.so (Glint::glint_shared) instead of the static modules (Glint::glint)" OFF)
find_package(Glint CONFIG REQUIRED)
# The sample's own need: its window (GLFW).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SAMPLE_GLFW REQUIRED IMPORTED_TARGET glfw3)

add_executable(glint_embed main.cpp)
if(GLINT_EMBED_SHARED)
  target_link_libraries(glint_embed PRIVATE Glint::glint_shared)
else()
  target_link_libraries(glint_embed PRIVATE Glint::glint)
  # The plugins player.xml imports (samples/plugins/meters) call Glint's functions in the program that loads them.
  set_target_properties(glint_embed PROPERTIES ENABLE_EXPORTS ON)
endif()
target_link_libraries(glint_embed PRIVATE PkgConfig::SAMPLE_GLFW)
target_compile_options(glint_embed PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Installed into Glint's own prefix (cmake --install build-sample --prefix <Glint's prefix>), the shared build finds
# libglint.so through an RPATH relative to itself, so the prefix can move and no LD_LIBRARY_PATH is needed.
include(GNUInstallDirs)
if(GLINT_EMBED_SHARED)
  file(RELATIVE_PATH libdir_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
  set_target_properties(glint_embed PROPERTIES INSTALL_RPATH "$ORIGIN/${libdir_from_bindir}")
endif()
install(TARGETS glint_embed)
