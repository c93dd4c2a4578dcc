#pragma once
// The one place that includes the GL API headers: OpenGL ES 3.0, the dialect of every backend.
#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>
