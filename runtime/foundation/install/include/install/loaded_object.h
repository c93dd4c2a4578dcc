#pragma once
// Where the running copy of Glint lies. An install keeps its layout wherever its prefix was put, so what it ships
// (share/glint, lib/glint/plugins) lies at the same relative path from this file's folder in every prefix.
#include <filesystem>

namespace glint {

// The shared library (libglint.so) or program Glint's code was linked into, resolved through symbolic links;
// empty when it cannot be told.
std::filesystem::path loadedObject();

}  // namespace glint
