#pragma once
// Glint's version, for code that must build against several releases.
#define GLINT_VERSION_MAJOR 0
#define GLINT_VERSION_MINOR 1
#define GLINT_VERSION_PATCH 0
#define GLINT_VERSION_STRING "0.1.0"
