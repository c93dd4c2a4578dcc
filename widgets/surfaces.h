#pragma once
// The renderer's input: every visible lit surface of a laid-out widget tree, back to front.
#include "widget.h"

#include <vector>

namespace glint {

struct Surface {
    Rect rect;
    Shape shape;
    Material material;
    float opacity = 1.0f;
};

std::vector<Surface> collectSurfaces(const Widget& root);

}  // namespace glint
