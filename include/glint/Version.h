#pragma once
// Glint's version, for code that must build against several releases.
#define GLINT_VERSION_MAJOR 0
#define GLINT_VERSION_MINOR 1
#define GLINT_VERSION_PATCH 0
#define GLINT_VERSION_STRING "0.1.0"
// MAJOR * 10000 + MINOR * 100 + PATCH, for comparisons: #if GLINT_VERSION_NUMBER >= 100 (0.1.0 or later).
#define GLINT_VERSION_NUMBER (GLINT_VERSION_MAJOR * 10000 + GLINT_VERSION_MINOR * 100 + GLINT_VERSION_PATCH)
// The binary interface a plugin is built against (include/glint/Plugin.h): releases 0.x change it at each minor
// version, as the shared library's SONAME says, so it is MAJOR * 100 + MINOR, spelled MAJOR.MINOR.
#define GLINT_ABI_VERSION (GLINT_VERSION_MAJOR * 100 + GLINT_VERSION_MINOR)

#include <glint/Export.h>

namespace glint {

// The version of the Glint library the program runs with, as GLINT_VERSION_STRING spells it. With the shared
// library it can differ from the headers the program was compiled against: releases 0.x change the ABI at each
// minor version (the shared library's SONAME carries MAJOR.MINOR), so compare both before going on.
GLINT_API const char* libraryVersion();

}  // namespace glint
