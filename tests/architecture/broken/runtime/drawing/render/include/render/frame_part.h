#pragma once
// A fixture for check_layers.cmake: a public header that includes a private one.
#include "private_part.h"
