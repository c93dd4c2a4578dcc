#include "custom_widget_draw.h"

#include "widgets/custom_widget_type.h"

#include <glint/Color.h>

#include <algorithm>

namespace glint {
namespace {

Rect toRect(const UiRect& r) { return {r.x, r.y, r.width, r.height}; }

class InstanceView final : public WidgetInstance {
public:
    InstanceView(const UiTree& tree, const Widget& widget) : tree_(tree), widget_(widget) {}

    UiRect frame() const override { return {widget_.frame.x, widget_.frame.y, widget_.frame.width, widget_.frame.height}; }
    bool hovered() const override { return tree_.input.hovered == &widget_; }
    bool pressed() const override { return tree_.input.pressed == &widget_ && tree_.input.hovered == &widget_; }
    bool focused() const override { return tree_.input.focused == &widget_; }
    bool enabled() const override { return widget_.enabled; }
    double number(std::string_view property) const override {
        const float* value = find<float>(property, PropertyType::Number);
        return value ? *value : 0.0;
    }
    bool boolean(std::string_view property) const override {
        const bool* value = find<bool>(property, PropertyType::Boolean);
        return value && *value;
    }
    glm::vec4 color(std::string_view property) const override {
        const glm::vec4* value = find<glm::vec4>(property, PropertyType::Color);
        return value ? *value : glm::vec4(0.0f);
    }
    std::string text(std::string_view property) const override {
        const std::string* value = find<std::string>(property, PropertyType::Text);
        return value ? *value : std::string();
    }

private:
    template <typename T>
    const T* find(std::string_view name, PropertyType type) const {
        const PropertyDescriptor* property = widget_.customType->findProperty(name);
        if (!property || property->type != type) return nullptr;
        return std::get_if<T>(&widget_.customValues[property->slot]);
    }

    const UiTree& tree_;
    const Widget& widget_;
};

class DrawListCanvas final : public WidgetCanvas {
public:
    DrawListCanvas(const UiTree& tree, const Widget& widget, float opacity, std::vector<DrawCommand>& out)
        : tree_(tree), widget_(widget), opacity_(opacity), out_(out) {}

    void surface(const SurfaceDraw& s) override {
        Material material = widget_.surfaceMaterial();
        if (!s.material.empty()) {
            if (std::optional<Material> named = tree_.behaviour.materials.find(s.material)) material = *named;
        }
        if (s.tint) {
            const Material base = s.material.empty() ? overridden(widget_.material, widget_.materialOverrides) : material;
            material = tinted(base, srgbToLinear(glm::vec3(*s.tint)));
        }
        const Shape shape{s.cornerRadius, static_cast<BevelProfile>(s.bevel), s.bevelWidth, s.curvature};
        out_.push_back(LitSurface{toRect(s.rect), shape, material, opacity_, s.emission});
    }
    void text(const TextDraw& t) override {
        out_.push_back(TextRun{toRect(t.box), t.text, t.fontSize, t.color, static_cast<Alignment>(t.alignment), opacity_});
    }
    void image(const UiRect& rect, const std::string& source) override {
        out_.push_back(ImageQuad{toRect(rect), source, opacity_, {}});  // named in C++, not in the markup
    }

private:
    const UiTree& tree_;
    const Widget& widget_;
    float opacity_;
    std::vector<DrawCommand>& out_;
};

static_assert(static_cast<int>(SurfaceBevel::Chamfer) == static_cast<int>(BevelProfile::Chamfer));
static_assert(static_cast<int>(TextAlignment::End) == static_cast<int>(Alignment::End));

}  // namespace

void addCustomWidget(const UiTree& tree, const Widget& widget, float opacity, std::vector<DrawCommand>& out) {
    const InstanceView instance(tree, widget);
    DrawListCanvas canvas(tree, widget, opacity, out);
    widget.customType->draw(instance, canvas);
}

std::optional<FocusRing> customFocusRing(const UiTree& tree, const Widget& widget, float opacity) {
    if (!widget.customType || !widget.customType->focusOutline) return std::nullopt;
    const FocusOutline outline = widget.customType->focusOutline(InstanceView(tree, widget));
    return FocusRing{toRect(outline.rect), std::max(outline.cornerRadius, 0.0f), opacity};
}

}  // namespace glint
