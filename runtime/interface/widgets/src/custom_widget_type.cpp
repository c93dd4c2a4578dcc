#include "widgets/custom_widget_type.h"

#include "widgets/property_values.h"

#include <algorithm>
#include <cctype>

namespace glint {
namespace {

// Element names follow the built-in ones: "gauge", "color-wheel".
bool isElementName(std::string_view name) {
    if (name.empty() || !std::islower(static_cast<unsigned char>(name.front()))) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-';
    });
}

}  // namespace

const PropertyDescriptor* WidgetType::Definition::findProperty(std::string_view name) const {
    for (const PropertyDescriptor& property : properties) {
        if (property.name == name) return &property;
    }
    return nullptr;
}

const std::string& WidgetType::element() const { return definition_->element; }

WidgetType::Builder::Builder(std::string element) : element_(std::move(element)) {}

WidgetType::Builder& WidgetType::Builder::declare(Declaration declaration) {
    declarations_.push_back(std::move(declaration));
    return *this;
}

WidgetType::Builder& WidgetType::Builder::number(std::string name, double initial, double minimum, double maximum) {
    return declare({std::move(name), Kind::Number, initial, minimum, maximum, false, {}, {}});
}

WidgetType::Builder& WidgetType::Builder::boolean(std::string name, bool initial) {
    return declare({std::move(name), Kind::Boolean, 0.0, 0.0, 0.0, initial, {}, {}});
}

WidgetType::Builder& WidgetType::Builder::color(std::string name, glm::vec4 initial) {
    return declare({std::move(name), Kind::Color, 0.0, 0.0, 0.0, false, initial, {}});
}

WidgetType::Builder& WidgetType::Builder::text(std::string name, std::string initial) {
    return declare({std::move(name), Kind::Text, 0.0, 0.0, 0.0, false, {}, std::move(initial)});
}

WidgetType::Builder& WidgetType::Builder::interactive(bool interactive) {
    interactive_ = interactive;
    return *this;
}

WidgetType::Builder& WidgetType::Builder::children(bool holdsChildren) {
    container_ = holdsChildren;
    return *this;
}

WidgetType::Builder& WidgetType::Builder::drag(std::string property, DragAxis axis) {
    dragProperty_ = std::move(property);
    dragAxis_ = axis;
    interactive_ = true;
    return *this;
}

WidgetType::Builder& WidgetType::Builder::size(float width, float height) {
    width_ = width;
    height_ = height;
    return *this;
}

WidgetType::Builder& WidgetType::Builder::draw(DrawFunction draw) {
    draw_ = std::move(draw);
    return *this;
}

WidgetType::Builder& WidgetType::Builder::focusOutline(std::function<FocusOutline(const WidgetInstance&)> outline) {
    focusOutline_ = std::move(outline);
    return *this;
}

Result<WidgetType> WidgetType::Builder::build() {
    const std::string where = "widget type '" + element_ + "'";
    if (!isElementName(element_)) {
        return Error{where + ": an element name is lower case letters, digits and '-', starting with a letter"};
    }
    // The markup's elements that are not widgets (<repeat>, <animation>) are refused, in the same words, where a
    // type enters a UI: the markup's element table is above this module.
    if (widgetKindFromElement(element_)) return Error{where + ": <" + element_ + "> is a built-in element"};
    if (!draw_) return Error{where + ": no draw function"};
    if (!(width_ > 0.0f && height_ > 0.0f && width_ <= 16384.0f && height_ <= 16384.0f)) {
        return Error{where + ": size must be from 1 to 16384 pixels"};
    }

    auto definition = std::make_shared<Definition>();
    definition->element = element_;
    definition->interactive = interactive_;
    definition->container = container_;
    definition->width = width_;
    definition->height = height_;
    definition->draw = draw_;
    definition->focusOutline = focusOutline_;
    for (const Declaration& d : declarations_) {
        const std::string property = where + ": property '" + d.name + "'";
        if (!isName(d.name)) return Error{property + " is not a name (a letter or '_', then letters, digits, '_', '-' or '.')"};
        if (isCommonProperty(d.name)) return Error{property + " is an attribute every widget has"};
        if (definition->findProperty(d.name)) return Error{property + " is declared twice"};
        PropertyDescriptor descriptor{definition->names.emplace_back(d.name), PropertyType::Number, 0u};
        descriptor.owner = definition.get();
        descriptor.slot = definition->properties.size();
        switch (d.kind) {
            case Kind::Number:
                if (!(d.minimum <= d.maximum) || !(d.number >= d.minimum && d.number <= d.maximum)) {
                    return Error{property + ": the initial value must lie within minimum <= maximum"};
                }
                descriptor.minimum = static_cast<float>(d.minimum);
                descriptor.maximum = static_cast<float>(d.maximum);
                definition->initialValues.emplace_back(static_cast<float>(d.number));
                break;
            case Kind::Boolean:
                descriptor.type = PropertyType::Boolean;
                definition->initialValues.emplace_back(d.boolean);
                break;
            case Kind::Color:
                descriptor.type = PropertyType::Color;
                definition->initialValues.emplace_back(d.color);
                break;
            case Kind::Text:
                descriptor.type = PropertyType::Text;
                definition->initialValues.emplace_back(d.text);
                break;
        }
        definition->properties.push_back(descriptor);
    }
    if (!dragProperty_.empty()) {
        const PropertyDescriptor* dragged = definition->findProperty(dragProperty_);
        if (!dragged || dragged->type != PropertyType::Number) {
            return Error{where + ": drag of '" + dragProperty_ + "', which is not a number property the type declares"};
        }
        definition->dragSlot = dragged->slot;
        definition->dragAxis = dragAxis_;
    }
    return WidgetType(std::move(definition));
}

Result<bool> WidgetRegistry::add(WidgetType type) {
    if (find(type.element())) return Error{"widget type <" + type.element() + "> is already registered"};
    types_.push_back(std::move(type));
    return true;
}

const WidgetType* WidgetRegistry::find(std::string_view element) const {
    for (const WidgetType& type : types_) {
        if (type.element() == element) return &type;
    }
    return nullptr;
}

}  // namespace glint
