#include "widgets/widget.h"

#include "widgets/custom_widget_type.h"

namespace glint {

WidgetChildren::WidgetChildren(const WidgetChildren& other) : std::vector<std::unique_ptr<Widget>>() {
    reserve(other.size());
    for (const std::unique_ptr<Widget>& child : other) push_back(std::make_unique<Widget>(*child));
}

WidgetChildren& WidgetChildren::operator=(const WidgetChildren& other) {
    if (this != &other) *this = WidgetChildren(other);
    return *this;
}

bool Widget::isContainer() const {
    if (kind == WidgetKind::Custom) return customType && customType->container;
    return kind == WidgetKind::Column || kind == WidgetKind::Row || kind == WidgetKind::Stack ||
           kind == WidgetKind::Grid || kind == WidgetKind::GlassPanel || kind == WidgetKind::ScrollView ||
           kind == WidgetKind::Pages || kind == WidgetKind::Page || kind == WidgetKind::ListView ||
           kind == WidgetKind::GlassGroup;
}

Material Widget::surfaceMaterial() const {
    Material own = overridden(material, materialOverrides);
    if (own.transmission > 0.0f) {
        if (glassVariant == GlassVariant::Clear) own.frost *= kClearGlassFrost;
        if (glassVariant == GlassVariant::Tinted) return own;  // its tint is a layer of its own (GlassAdaptation)
    }
    return tint ? tinted(own, *tint) : own;
}

bool Widget::shadesSurface() const {
    if (kind == WidgetKind::Custom) return true;
    return drawsSurface && kind != WidgetKind::Label && kind != WidgetKind::Spacer;
}

}  // namespace glint
