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
        case PropertyType::Names:
        case PropertyType::Duration:
        case PropertyType::Easing: return false;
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
        case PropertyType::Duration: return "a duration, which cannot be bound";
        case PropertyType::Easing: return "an easing curve, which cannot be bound";
    }
    return "a property that cannot be bound";
}

bool isTwoWay(const Widget& widget, const PropertyDescriptor& property) {
    if (widget.customType) {
        return property.owner == widget.customType.get() && widget.customType->dragSlot == property.slot;
    }
    return (widget.kind == WidgetKind::Slider && property.name == "value") ||
           (widget.kind == WidgetKind::Toggle && property.name == "checked") ||
           (widget.kind == WidgetKind::TextField && property.name == "text") ||
           (widget.kind == WidgetKind::ScrollView && (property.name == "scroll-x" || property.name == "scroll-y")) ||
           (widget.kind == WidgetKind::ListView && (property.name == "scroll-y" || property.name == "selected-index"));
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

namespace {

// The expression's value over the model; none while an input is missing or of another type (a reload may
// declare a path again with another type before this binding lets go of it).
std::optional<DataValue> evaluateOver(const DataModel& model, const Expression& expression) {
    std::vector<const DataValue*> inputs;
    inputs.reserve(expression.inputs.size());
    for (std::size_t i = 0; i < expression.inputs.size(); ++i) {
        const DataValue* input = model.find(expression.inputs[i]);
        if (!input || typeOf(*input) != expression.inputTypes[i]) return std::nullopt;
        inputs.push_back(input);
    }
    return evaluate(expression, inputs);
}

// One bound property following its inputs, shared by the observers of each input.
class FollowedValue {
public:
    FollowedValue(const Binding& binding, const DataModel& model, StateContext states, const WidgetIndex& widgets)
        : binding_(binding), model_(model), states_(states), widgets_(widgets) {}

    void show(bool animate) {
        std::optional<DataValue> computed = evaluateOver(model_, *binding_.value);
        if (!computed) return;
        ++*binding_.evaluations;
        DataValue value = std::move(*computed);
        if (shown_ && *shown_ == value) return;
        Widget* widget = widgets_.find(binding_.widget);
        std::optional<PropertyValue> property = toPropertyValue(*binding_.property, value);
        shown_ = std::move(value);
        if (widget && property) setBaseProperty(states_, *widget, *binding_.property, *property, animate);
    }

private:
    Binding binding_;  // a copy: the tree's bindings may move while this follows
    const DataModel& model_;
    StateContext states_;
    const WidgetIndex& widgets_;
    std::optional<DataValue> shown_;
};

}  // namespace

std::vector<DataModel::ObserverId> followBindings(BindingContext context) {
    std::vector<DataModel::ObserverId> observers;
    for (const Binding& binding : context.bindings) {
        auto followed = std::make_shared<FollowedValue>(binding, context.model, context.states, context.widgets);
        followed->show(false);
        for (const std::string& input : binding.value->inputs) {
            observers.push_back(context.model.observe(input, [followed](const DataValue&) { followed->show(true); }));
        }
    }
    return observers;
}

namespace {

void followAnimationSwitchesOf(BindingContext context, WidgetKey key, const WidgetBehaviour& behaviour,
                               std::vector<DataModel::ObserverId>& observers) {
    for (std::size_t i = 0; i < behaviour.animations.size(); ++i) {
        std::shared_ptr<const Expression> when = behaviour.animations[i].runningWhen;
        if (!when) continue;
        // By key and index, looked up at each change: the map of behaviours may move its entries.
        auto follow = [&model = context.model, &behaviours = context.states.behaviours, &widgets = context.widgets,
                       key, i, when] {
            const std::optional<DataValue> on = evaluateOver(model, *when);
            const auto found = behaviours.find(key);
            Widget* widget = widgets.find(key);
            if (!on || found == behaviours.end() || !widget || i >= found->second.animations.size()) return;
            setAnimationRunning(found->second.animations[i], *widget, std::get<bool>(*on));
        };
        follow();
        for (const std::string& input : when->inputs) {
            observers.push_back(context.model.observe(input, [follow](const DataValue&) { follow(); }));
        }
    }
}

}  // namespace

std::vector<DataModel::ObserverId> followAnimationSwitches(BindingContext context) {
    std::vector<DataModel::ObserverId> observers;
    for (const auto& entry : context.states.behaviours) followAnimationSwitchesOf(context, entry.first, entry.second, observers);
    return observers;
}

std::vector<DataModel::ObserverId> followAnimationSwitches(BindingContext context, WidgetKey first, WidgetKey end) {
    std::vector<DataModel::ObserverId> observers;
    for (WidgetKey key = first; key < end; ++key) {
        const auto found = context.states.behaviours.find(key);
        if (found != context.states.behaviours.end()) followAnimationSwitchesOf(context, key, found->second, observers);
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
        if (const std::string* text = std::get_if<std::string>(&entered)) context.model.set(binding.path, *text);
    }
    dispatch(context.events, widget, "change");
    return true;
}

}  // namespace glint
