// A fixture for check_layers.cmake: a foundation module that includes a module above it and one's private header.
#include "render/frame_part.h"
#include "render/src/private_part.h"
