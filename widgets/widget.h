#pragma once
// The widget tree that markup builds and the renderer draws. Positions are in UI pixels, y down.
#include "material.h"

#include <memory>
#include <string>
#include <vector>

namespace glint {

struct Length {
    enum class Unit { Auto, Pixels, Percent, Fill };
    Unit unit = Unit::Auto;
    float value = 0.0f;
};

struct Rect {
    float x = 0.0f;
    float y = 0.0f;
    float width = 0.0f;
    float height = 0.0f;
    bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};

enum class BevelProfile { Flat, Round, Chamfer };
enum class Alignment { Start, Center, End };

// The lit shape of a widget: a rounded rectangle whose normals come from its bevel profile.
struct Shape {
    float cornerRadius = 12.0f;
    BevelProfile bevel = BevelProfile::Round;
    float bevelWidth = 8.0f;
    // Slope of the gently domed face at its edges (0 = flat). A flat mirror facing an orthographic viewer
    // reflects a single direction; the dome lets the face sweep across the environment as real buttons do.
    float curvature = 0.25f;
};

enum class WidgetKind { Column, Row, Stack, Button, Spacer };

struct Widget {
    WidgetKind kind = WidgetKind::Stack;
    std::string id;
    Length width;
    Length height;
    float padding = 0.0f;
    float spacing = 0.0f;
    Alignment alignment = Alignment::Start;  // cross-axis alignment of a container's children
    bool visible = true;
    bool enabled = true;
    float opacity = 1.0f;
    Material material;
    Shape shape;
    bool drawsSurface = false;  // buttons always; a container when it names a material (a lit backplate)
    std::vector<std::unique_ptr<Widget>> children;

    Rect frame;  // set by layout

    bool isContainer() const {
        return kind == WidgetKind::Column || kind == WidgetKind::Row || kind == WidgetKind::Stack;
    }
};

}  // namespace glint
