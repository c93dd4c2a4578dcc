#include "surfaces.h"

namespace glint {
namespace {

void collect(const Widget& widget, float inheritedOpacity, std::vector<Surface>& out) {
    if (!widget.visible) return;
    const float opacity = inheritedOpacity * widget.opacity;
    if (widget.drawsSurface && opacity > 0.0f) {
        out.push_back({widget.frame, widget.shape, widget.tint ? tinted(widget.material, *widget.tint) : widget.material,
                       opacity});
    }
    for (const auto& child : widget.children) collect(*child, opacity, out);
}

}  // namespace

std::vector<Surface> collectSurfaces(const Widget& root) {
    std::vector<Surface> surfaces;
    collect(root, 1.0f, surfaces);
    return surfaces;
}

}  // namespace glint
