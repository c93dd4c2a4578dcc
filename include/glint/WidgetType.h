#pragma once
// Widget types defined in C++ that markup uses by element name, beside the built-in ones.
//
//     glint::WidgetRegistry widgets;
//     widgets.add(glint::WidgetType::Builder("gauge")
//                     .number("value", 0.5, 0.0, 1.0)
//                     .color("accent", {1.0f, 0.6f, 0.1f, 1.0f})
//                     .size(120, 120)
//                     .draw([](const glint::WidgetInstance& gauge, glint::WidgetCanvas& canvas) { ... })
//                     .build()
//                     .value());
//     auto loaded = glint::Ui::loadFile("panel.xml", widgets);  // <gauge id="speed" value="{car.speed}"/>
//
// A registered element takes every attribute common to widgets (id, class, width, height, visible, enabled,
// opacity, material, tint, the shape attributes, emission, lift, on-click, on-change, and padding and align for
// the children of a type that holds them) and the properties its type declares, which styles, states,
// transitions, bindings and Ui::setProperty reach like any other. A type with a drag is a control whose number
// property the user sets, as a slider's value:
//
//     glint::WidgetType::Builder("knob").number("level", 0.5, 0.0, 1.0).drag("level", glint::DragAxis::Rotary)...
//
// Colours: colour properties, tints and text colours are sRGB with alpha, as markup writes them; emission is
// linear radiance. Turn a colour property into emission with WidgetInstance::linearColor (glint/Color.h's
// srgbToLinear does the same for any colour): an sRGB orange used as linear light comes out paler and blooms.
#include <glint/Color.h>
#include <glint/Export.h>
#include <glint/Result.h>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

// A rectangle in UI pixels, y down.
struct UiRect {
    float x = 0.0f;
    float y = 0.0f;
    float width = 0.0f;
    float height = 0.0f;
    bool operator==(const UiRect&) const = default;
};

enum class SurfaceBevel { Flat, Round, Chamfer };

// How the pointer sets a dragged property over its range, minimum to maximum: along the widget's frame from left
// to right (Horizontal) or from bottom to top (Vertical), or as a knob turned through 270 degrees about the
// frame's centre, from lower left through the top to lower right (Rotary; the 90 degrees below the centre hold
// the nearer end). The value follows the pointer from the press on, where it is.
enum class DragAxis { Horizontal, Vertical, Rotary };
enum class TextAlignment { Start, Center, End };

// A lit shape: a rounded rectangle whose normals come from its bevel, shaded with a material of the UI.
struct SurfaceDraw {
    UiRect rect;
    float cornerRadius = 12.0f;
    SurfaceBevel bevel = SurfaceBevel::Round;
    float bevelWidth = 8.0f;
    float curvature = 0.25f;  // slope of the gently domed face at its edges
    // A material by name (built in or from the UI's <materials>); empty takes the widget's own material, tint
    // included. An unknown name draws the widget's own material.
    std::string material;
    std::optional<glm::vec4> tint;  // sRGB; multiplies the material's colour, replacing the widget's tint
    glm::vec3 emission{0.0f};  // linear radiance added to the shaded colour; above 1 it blooms
};

// What a keyboard focus ring follows: a rounded rectangle, a circle when it is square with half its side as radius.
struct FocusOutline {
    UiRect rect;
    float cornerRadius = 0.0f;
};

// A line of text, centred vertically in `box`.
struct TextDraw {
    UiRect box;
    std::string text;  // UTF-8
    float fontSize = 16.0f;
    glm::vec4 color{1.0f};  // sRGB with alpha
    TextAlignment alignment = TextAlignment::Start;
};

// What a custom widget draws into, back to front, in UI pixels. The widget's opacity applies to everything.
class GLINT_API WidgetCanvas {
public:
    virtual ~WidgetCanvas() = default;
    virtual void surface(const SurfaceDraw& surface) = 0;
    virtual void text(const TextDraw& text) = 0;
    // An image file, resolved against the UI file like <image src>.
    virtual void image(const UiRect& rect, const std::string& source) = 0;
};

// One widget of a custom type, as its draw function sees it: where layout put it, its interaction state and its
// properties. A getter asked for a property the type does not declare with that type returns the zero value
// (0, false, transparent, empty).
class GLINT_API WidgetInstance {
public:
    virtual ~WidgetInstance() = default;
    virtual UiRect frame() const = 0;
    virtual bool hovered() const = 0;
    virtual bool pressed() const = 0;
    virtual bool focused() const = 0;
    virtual bool enabled() const = 0;
    virtual double number(std::string_view property) const = 0;
    virtual bool boolean(std::string_view property) const = 0;
    virtual glm::vec4 color(std::string_view property) const = 0;  // sRGB with alpha
    virtual std::string text(std::string_view property) const = 0;
    // A colour property in linear light, its alpha left out: what SurfaceDraw::emission takes.
    glm::vec3 linearColor(std::string_view property) const { return srgbToLinear(glm::vec3(color(property))); }
};

class GLINT_API WidgetType {
public:
    using DrawFunction = std::function<void(const WidgetInstance&, WidgetCanvas&)>;

    class Builder {
    public:
        // `element` is the markup name: lower case letters, digits and '-', starting with a letter.
        explicit Builder(std::string element);
        // Declared properties; their markup values parse as the built-in ones of the same type do.
        Builder& number(std::string name, double initial, double minimum, double maximum);
        Builder& boolean(std::string name, bool initial);
        Builder& color(std::string name, glm::vec4 initial);  // sRGB with alpha
        Builder& text(std::string name, std::string initial);
        // A focusable control: hit-tested, hovered and pressed states, keyboard focus, and on-click on activation.
        Builder& interactive(bool interactive = true);
        // Makes the type interactive and its declared number property `property` the value the user sets: the
        // pointer drags it along `axis`, the Increase and Decrease keys step it by a twentieth of its range while
        // the widget has the focus. Each change goes to two-way bindings and calls on-change.
        Builder& drag(std::string property, DragAxis axis);
        // Holds child widgets, as <stack> does: each is placed inside the frame less `padding`, aligned by
        // `align`, drawn over what the draw function draws and hit-tested before the widget itself. Auto width
        // and height fit the children, and at least the size below.
        Builder& children(bool holdsChildren = true);
        // The size layout gives it when width or height is auto. Default 100 x 100.
        Builder& size(float width, float height);
        Builder& draw(DrawFunction draw);
        // The outline the keyboard's focus ring follows, for a type that does not fill its frame (a round dial:
        // its circle). Without one the ring follows the frame and the widget's corner-radius.
        Builder& focusOutline(std::function<FocusOutline(const WidgetInstance&)> outline);
        // Fails, naming the problem, for an invalid element or property name, a property declared twice or named
        // like a common attribute, an initial value outside its range, a drag of anything but a declared number,
        // or no draw function.
        Result<WidgetType> build();

    private:
        enum class Kind { Number, Boolean, Color, Text };
        struct Declaration {
            std::string name;
            Kind kind = Kind::Number;
            double number = 0.0, minimum = 0.0, maximum = 0.0;
            bool boolean = false;
            glm::vec4 color{0.0f};
            std::string text;
        };
        Builder& declare(Declaration declaration);
        std::string element_;
        std::vector<Declaration> declarations_;
        bool interactive_ = false;
        bool container_ = false;
        std::string dragProperty_;
        DragAxis dragAxis_ = DragAxis::Horizontal;
        float width_ = 100.0f, height_ = 100.0f;
        DrawFunction draw_;
        std::function<FocusOutline(const WidgetInstance&)> focusOutline_;
    };

    const std::string& element() const;

    struct Definition;  // defined in runtime/interface/widgets/; what the markup compiler and the renderer use
    const std::shared_ptr<const Definition>& definition() const { return definition_; }

private:
    explicit WidgetType(std::shared_ptr<const Definition> definition) : definition_(std::move(definition)) {}
    std::shared_ptr<const Definition> definition_;
};

// The custom widget types a UI may use. Copies share the types; a loaded Ui keeps its own copy for reload().
class GLINT_API WidgetRegistry {
public:
    // Fails for an element name already registered or taken by a built-in element.
    Result<bool> add(WidgetType type);
    const WidgetType* find(std::string_view element) const;
    const std::vector<WidgetType>& types() const { return types_; }

private:
    std::vector<WidgetType> types_;
};

}  // namespace glint
