#pragma once
// A fixture for check_layers.cmake: a private header.
