#pragma once
// GLINT_API marks the declarations libglint.so exports: the classes and functions of these public headers.
// Everything else is compiled with hidden visibility (CMakeLists.txt), so an application cannot come to depend
// on the library's internals or on the third-party code it instantiates (OpenCV, yaml-cpp, GLM templates), and
// the dynamic linker has a few hundred names to bind instead of every symbol of every module.
#if defined(__GNUC__) || defined(__clang__)
#define GLINT_API __attribute__((visibility("default")))
#else
#define GLINT_API
#endif
