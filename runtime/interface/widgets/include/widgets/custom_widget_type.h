#pragma once
// What a WidgetType registered from C++ is inside: its element name, the property descriptors it adds to the
// property table (runtime/interface/widgets/include/widgets/properties.h) and how it lays out, reacts and draws.
#include "widgets/properties.h"

#include <glint/WidgetType.h>

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct WidgetType::Definition {
    std::string element;
    std::deque<std::string> names;               // the storage that the descriptors' names view
    std::vector<PropertyDescriptor> properties;  // properties[i] lives in Widget::customValues[i]
    std::vector<PropertyValue> initialValues;
    bool interactive = false;
    bool container = false;  // holds children, laid out as a stack (WidgetType::Builder::children)
    std::optional<std::size_t> dragSlot;  // the number property the user drags (WidgetType::Builder::drag)
    DragAxis dragAxis = DragAxis::Horizontal;
    float width = 100.0f;
    float height = 100.0f;
    DrawFunction draw;
    std::function<FocusOutline(const WidgetInstance&)> focusOutline;  // empty: the frame and corner-radius

    const PropertyDescriptor* findProperty(std::string_view name) const;
};

}  // namespace glint
