#pragma once
// The widget tree that markup builds and the renderer draws. Positions are in UI pixels, y down.
#include "widgets/material.h"
#include "widgets/scroll_motion.h"
#include "widgets/text_editing.h"
#include "text/font_weight.h"

#include <glint/WidgetType.h>

#include <glm/vec4.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace glint {

struct Length {
    enum class Unit { Auto, Pixels, Percent, Fill };
    Unit unit = Unit::Auto;
    float value = 0.0f;
    bool operator==(const Length&) const = default;
};

struct Rect {
    float x = 0.0f;
    float y = 0.0f;
    float width = 0.0f;
    float height = 0.0f;
    bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
    bool operator==(const Rect&) const = default;
};

enum class BevelProfile { Flat, Round, Chamfer };
enum class Alignment { Start, Center, End };
// Where a row's or a column's children sit along its main axis when they leave space over.
enum class Justification { Start, Center, End, SpaceBetween };
// Text cut into the lit surface beneath it, or raised out of it; None draws it flat in its colour.
enum class TextRelief { None, Engraved, Embossed };
// How glass looks over what is behind it (docs/widgets.md, Glass variants). None is the material as it is; regular
// veils it, just enough, for the text it carries; clear keeps a quarter of the frost and no veil, for rich
// backdrops; tinted lays its tint over what passes through and then veils like regular.
enum class GlassVariant { None, Regular, Clear, Tinted };

// The lit shape of a widget: a rounded rectangle whose normals come from its bevel profile.
struct Shape {
    float cornerRadius = 12.0f;
    BevelProfile bevel = BevelProfile::Round;
    float bevelWidth = 8.0f;
    // Slope of the gently domed face at its edges (0 = flat). A flat mirror facing an orthographic viewer
    // reflects a single direction; the dome lets the face sweep across the environment as real buttons do.
    float curvature = 0.25f;
    bool operator==(const Shape&) const = default;
};

// How a <pages> moves from one page to the next (pages.h).
enum class PageTransition { None, Slide, Fade, Zoom };

// A <pages>' change of page: how it moves and, while it does, the page leaving.
struct PageChange {
    PageTransition transition = PageTransition::None;
    float durationSeconds = 0.35f;
    std::string easing = "ease";  // as parseEasing reads it
    std::string leaving;          // the page shown before; empty when no transition runs
    double elapsedSeconds = 0.0;
    bool forward = true;          // the new page comes after the leaving one among the <pages>' children
    // The change runs back along the one before it: going back to the page leaving mid-transition retraces that
    // transition from where it was (`forward` stays that change's direction, elapsedSeconds counts back along it).
    bool reversed = false;
    bool focusPending = false;    // the focus is to move into the new page
    std::vector<std::string> reportedNames;  // values of `current` naming no page, each reported once
};

// Custom: a type registered from C++ (include/glint/WidgetType.h); Widget::customType says which.
enum class WidgetKind {
    Column, Row, Stack, Grid, Button, Toggle, Slider, GlassPanel, Label, Image, Model, Spacer, ScrollView, Pages, Page,
    ListView, TextField, GlassGroup, Custom
};

// A property's value (runtime/interface/widgets/include/widgets/properties.h): Color is sRGB with alpha; Enum holds the index into the names.
using PropertyValue = std::variant<bool, float, Length, glm::vec4, std::size_t, std::string>;

// A widget's number in its tree, given in the order the markup builds the widgets, so that a rebuild of the same
// markup gives the same numbers: what behaviours and bindings hold instead of a pointer, which a rebuild would leave
// dangling. The root is 0; WidgetIndex (widget_index.h) finds a widget by it.
using WidgetKey = std::uint32_t;

struct Widget;

// A widget's children, which it owns. Copying a widget copies its whole subtree: what a <repeat> does for each row
// of its list (widgets/repeat.h).
class WidgetChildren : public std::vector<std::unique_ptr<Widget>> {
public:
    WidgetChildren() = default;
    WidgetChildren(WidgetChildren&&) = default;
    WidgetChildren& operator=(WidgetChildren&&) = default;
    WidgetChildren(const WidgetChildren& other);
    WidgetChildren& operator=(const WidgetChildren& other);
    ~WidgetChildren() = default;
};

// Clear glass keeps this much of its material's frost.
inline constexpr float kClearGlassFrost = 0.25f;

struct Widget {
    WidgetKind kind = WidgetKind::Stack;
    WidgetKey key = 0;
    std::string id;
    std::string styleClasses;  // the markup's class="a b": names that style rules select by

    // What the widget's events call: names of handlers registered from C++ (runtime/interface/widgets/include/widgets/events.h).
    std::string clickHandler;
    std::string changeHandler;
    std::string scrollHandler;
    std::string selectHandler;
    std::string submitHandler;

    // Layout.
    Length width;
    Length height;
    float padding = 0.0f;
    float spacing = 0.0f;
    Alignment alignment = Alignment::Start;  // cross-axis alignment of a container's children
    Justification justification = Justification::Start;  // main-axis placement in a row or column
    // A row's children flow onto further lines instead of running past its width; a label's text breaks onto
    // further lines at word boundaries instead of ending in an ellipsis.
    bool wrap = false;
    // Bounds on the size the width and height resolve to (a fill share, a percentage, the content), in pixels.
    static constexpr float kUnbounded = 16384.0f;
    float minWidth = 0.0f, maxWidth = kUnbounded, minHeight = 0.0f, maxHeight = kUnbounded;
    int columns = 2;                         // a grid's column count

    // State every widget has.
    bool visible = true;
    bool enabled = true;
    float opacity = 1.0f;

    // The lit surface: buttons always draw one; a container draws one when it names a material (a backplate).
    bool drawsSurface = false;
    std::string materialName;  // resolved into `material` by the UI that owns the widget
    Material material;
    MaterialOverrides materialOverrides;  // the widget's own roughness, frost, ...: over `material`
    std::optional<glm::vec3> tint;  // linear; applied last, when the surface is drawn
    GlassVariant glassVariant = GlassVariant::None;  // of a glass surface
    glm::vec4 background{0.0f};     // a container's flat fill behind its children (sRGB; alpha 0: none)
    Shape shape;

    // Content.
    std::string text;                    // a label's text, a button's caption, a text field's content
    float fontSize = 16.0f;              // pixels
    FontWeight fontWeight = FontWeight::Bold;  // the bundled face the text is set in
    // Where each line sits across the widget: start and end follow the text's direction (start is the right
    // edge in a right-to-left paragraph); a button's caption is centred unless it says otherwise.
    Alignment textAlignment = Alignment::Start;
    float maxLines = 0.0f;               // the most lines of a wrapping label; 0 for as many as its text needs
    float lineHeight = 1.0f;             // a label's baseline to baseline, in the font's own line heights
    glm::vec4 textColor{1.0f};           // sRGB with alpha
    TextRelief relief = TextRelief::None;
    bool legibilityGuard = true;         // false: the text is never toned or backed for contrast
    float reliefDepth = 2.0f;            // pixels the letters go into (or stand out of) the surface
    bool checked = false;                // a toggle's state
    float value = 0.0f;                  // a slider's value, kept within [minimum, maximum]
    float minimum = 0.0f;
    float maximum = 1.0f;
    std::string source;                  // an image or model file, resolved against the UI file
    std::string sourcePlace;             // where the markup names an image's picture ("FILE:LINE:COL"), for messages
    // Lighting as a UI cue (the seed's future work): a state can make a widget glow or lift it off the surface.
    glm::vec4 emission{1.0f};            // sRGB colour of the light the surface gives off
    float emissionStrength = 0.0f;       // radiance of that light; above 1 it blooms
    float lift = 0.0f;                   // pixels above the surface: a soft shadow beneath grows with it
    float yawDegrees = 30.0f;            // a model's turn about the vertical axis
    float pitchDegrees = 20.0f;          // and toward the viewer
    float rotationRadians = 0.0f;        // an image's or model's turn about the axis out of the screen, clockwise

    ScrollState scroll;                  // a scroll view's: its direction, position and motion
    // A text field's (text_field.h): what it shows while empty, the most grapheme clusters it takes (0: no limit),
    // whether it masks what it holds or takes no edits, and its caret, selection and scroll.
    std::string placeholder;
    float maxLength = 0.0f;
    bool password = false;
    bool readOnly = false;
    TextFieldState textField;
    // <pages> shows the one <page> whose pageName its `current` names (pages.h); while `current` names none it
    // keeps the page it showed last (shownPage), and before any, its first.
    std::string currentPage;
    std::string shownPage;
    std::string pageName;
    PageChange pageChange;
    // <list-view> (list_view.h): the list it shows, its rows' height (0: each row's own, measured as it is laid
    // out) and the row selected (-1: none).
    std::string listPath;
    float rowHeight = 0.0f;
    float selectedIndex = -1.0f;

    // A custom widget's type and the values of the properties it declares, in declaration order.
    std::shared_ptr<const WidgetType::Definition> customType;
    std::vector<PropertyValue> customValues;

    WidgetChildren children;

    Rect frame;  // set by layout

    // Lays out children: the built-in containers, and a custom type that holds them.
    bool isContainer() const;
    // What the surface is drawn with: the named material, the widget's own values over it, then its tint.
    Material surfaceMaterial() const;
    // Whether it draws a lit surface that its material and material attributes shade: what always does (a button,
    // toggle, slider, text field, model or glass panel), a container or image that names a material, and a custom
    // type. A label or spacer never does: relief letters are the surface beneath them.
    bool shadesSurface() const;
};

}  // namespace glint
