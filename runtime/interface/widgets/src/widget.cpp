#include "widgets/widget.h"

#include "widgets/custom_widget_type.h"

namespace glint {

bool Widget::isContainer() const {
    if (kind == WidgetKind::Custom) return customType && customType->container;
    return kind == WidgetKind::Column || kind == WidgetKind::Row || kind == WidgetKind::Stack ||
           kind == WidgetKind::Grid || kind == WidgetKind::GlassPanel || kind == WidgetKind::ScrollView;
}

}  // namespace glint
