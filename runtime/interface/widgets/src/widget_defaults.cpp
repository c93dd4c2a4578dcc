#include "widgets/widget_defaults.h"

#include "widgets/custom_widget_type.h"

namespace glint {

std::unique_ptr<Widget> makeWidget(WidgetKind kind) {
    auto widget = std::make_unique<Widget>();
    widget->kind = kind;
    switch (kind) {
        case WidgetKind::Button:
            widget->materialName = "chrome";
            widget->drawsSurface = true;
            widget->textAlignment = Alignment::Center;
            break;
        case WidgetKind::Toggle:
            widget->materialName = "chrome";
            widget->drawsSurface = true;
            break;
        case WidgetKind::Slider:
            widget->materialName = "brushed-metal";
            widget->drawsSurface = true;
            widget->shape.curvature = 0.0f;
            break;
        case WidgetKind::GlassPanel:
            widget->materialName = "frosted-glass";
            widget->drawsSurface = true;
            widget->shape.curvature = 0.0f;
            widget->shape.cornerRadius = 20.0f;
            widget->padding = 16.0f;
            break;
        case WidgetKind::Model:
            widget->materialName = "chrome";
            widget->drawsSurface = true;
            break;
        case WidgetKind::Column:
        case WidgetKind::Row:
        case WidgetKind::Stack:
        case WidgetKind::Grid:
        case WidgetKind::ScrollView:
        case WidgetKind::ListView:
        case WidgetKind::Pages:
        case WidgetKind::Page:
        case WidgetKind::GlassGroup:
        case WidgetKind::Image:
            widget->shape.curvature = 0.0f;  // backplates are flat unless asked otherwise
            break;
        case WidgetKind::TextField:
            // A recessed pale face with dark text, as paper-white fields are on every desktop.
            widget->materialName = "ceramic";
            widget->drawsSurface = true;
            widget->shape.curvature = 0.0f;
            widget->shape.cornerRadius = 8.0f;
            widget->shape.bevel = BevelProfile::Chamfer;
            widget->shape.bevelWidth = 3.0f;
            widget->textColor = {0.11f, 0.11f, 0.12f, 1.0f};
            widget->padding = 10.0f;
            break;
        case WidgetKind::Label:
        case WidgetKind::Spacer:
        case WidgetKind::Custom:
            break;
    }
    if (widget->drawsSurface) widget->material = *builtinMaterial(widget->materialName);
    return widget;
}

std::unique_ptr<Widget> makeCustomWidget(std::shared_ptr<const WidgetType::Definition> type) {
    auto widget = std::make_unique<Widget>();
    widget->kind = WidgetKind::Custom;
    // What the type draws with an empty SurfaceDraw::material: chrome, as a button's face, until markup says.
    widget->materialName = "chrome";
    widget->material = *builtinMaterial(widget->materialName);
    widget->customValues = type->initialValues;
    widget->customType = std::move(type);
    return widget;
}

}  // namespace glint
