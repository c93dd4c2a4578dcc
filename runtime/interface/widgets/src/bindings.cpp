#include "widgets/bindings.h"

#include "widgets/custom_widget_type.h"

#include <algorithm>

namespace glint {

bool canBind(const PropertyDescriptor& property, DataType type) {
    if (property.name == "id") return false;
    switch (property.type) {
        case PropertyType::Number:
        case PropertyType::Length:
        case PropertyType::Angle: return type == DataType::Number;
        case PropertyType::Boolean: return type == DataType::Boolean;
        case PropertyType::Text: return type == DataType::Text;
        case PropertyType::Color: return type == DataType::Color;
        case PropertyType::Enum:
        case PropertyType::Name:
        case PropertyType::Names: return false;
    }
    return false;
}

std::string bindableDescription(const PropertyDescriptor& property) {
    if (property.name == "id") return "an id, which cannot be bound";
    switch (property.type) {
        case PropertyType::Number: return "a number";
        case PropertyType::Length: return "a length, bound to a number of pixels";
        case PropertyType::Angle: return "an angle, bound to a number of degrees";
        case PropertyType::Boolean: return "a boolean";
        case PropertyType::Text: return "text";
        case PropertyType::Color: return "a colour";
        case PropertyType::Enum: return "one of a fixed set of names, which cannot be bound";
        case PropertyType::Name:
        case PropertyType::Names: return "a name, which cannot be bound";
    }
    return "a property that cannot be bound";
}

bool isTwoWay(const Widget& widget, const PropertyDescriptor& property) {
    if (widget.customType) {
        return property.owner == widget.customType.get() && widget.customType->dragSlot == property.slot;
    }
    return (widget.kind == WidgetKind::Slider && property.name == "value") ||
           (widget.kind == WidgetKind::Toggle && property.name == "checked");
}

std::optional<PropertyValue> toPropertyValue(const PropertyDescriptor& property, const DataValue& value) {
    if (!canBind(property, typeOf(value))) return std::nullopt;
    switch (property.type) {
        case PropertyType::Number:
            return std::clamp(static_cast<float>(std::get<double>(value)), property.minimum, property.maximum);
        case PropertyType::Length:
            return Length{Length::Unit::Pixels, std::max(static_cast<float>(std::get<double>(value)), 0.0f)};
        case PropertyType::Angle: return static_cast<float>(std::get<double>(value) * 3.14159265358979323846 / 180.0);
        case PropertyType::Boolean: return std::get<bool>(value);
        case PropertyType::Text: return std::get<std::string>(value);
        case PropertyType::Color: return std::get<glm::vec4>(value);
        default: return std::nullopt;
    }
}

std::vector<DataModel::ObserverId> followBindings(BindingContext context) {
    std::vector<DataModel::ObserverId> observers;
    for (const Binding& binding : context.bindings) {
        const PropertyDescriptor& property = *binding.property;
        auto follow = [states = context.states, &widgets = context.widgets, key = binding.widget, &property](
                          const DataValue& value, bool animate) {
            Widget* widget = widgets.find(key);
            std::optional<PropertyValue> shown = toPropertyValue(property, value);
            if (widget && shown) setBaseProperty(states, *widget, property, *shown, animate);
        };
        if (const DataValue* current = context.model.find(binding.path)) follow(*current, false);
        observers.push_back(
            context.model.observe(binding.path, [follow](const DataValue& value) { follow(value, true); }));
    }
    return observers;
}

bool applyUserInput(BindingContext context, Widget& widget, std::string_view propertyName, const PropertyValue& value) {
    const PropertyDescriptor* property = findProperty(classOf(widget), propertyName);
    if (!property || !widget.enabled || value.index() != property->get(widget).index()) return false;
    PropertyValue entered = value;
    // A slider's value stays within its own range, and a custom type's number within the range it declares,
    // whatever the pointer did.
    if (float* number = std::get_if<float>(&entered); number && widget.kind == WidgetKind::Slider) {
        *number = std::clamp(*number, std::min(widget.minimum, widget.maximum), std::max(widget.minimum, widget.maximum));
    } else if (number && property->owner) {
        *number = std::clamp(*number, property->minimum, property->maximum);
    }
    setBaseProperty(context.states, widget, *property, entered);
    for (const Binding& binding : context.bindings) {
        if (binding.widget != widget.key || binding.property != property || !binding.twoWay) continue;
        if (const bool* on = std::get_if<bool>(&entered)) context.model.set(binding.path, *on);
        if (const float* number = std::get_if<float>(&entered)) context.model.set(binding.path, static_cast<double>(*number));
    }
    dispatch(context.events, widget, "change");
    return true;
}

}  // namespace glint
