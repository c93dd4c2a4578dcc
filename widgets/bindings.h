#pragma once
// Bindings connect widget properties to the data model: value="{player.volume}" makes the slider follow the
// model, and, because a slider's value, a toggle's checked and a custom type's dragged number are what the user
// edits, the user's edits flow back into the model (two-way). Everything else follows the model one way.
#include "data_model.h"
#include "properties.h"

#include <optional>
#include <string>

namespace glint {

struct UiTree;

struct Binding {
    Widget* widget = nullptr;
    const PropertyDescriptor* property = nullptr;
    std::string path;
    bool twoWay = false;
};

// Whether a property can show data of `type`: numbers feed numbers, lengths (pixels) and angles (degrees),
// booleans feed booleans, text feeds text (a material name too), colours feed colours. Enums, names and ids
// cannot be bound.
bool canBind(const PropertyDescriptor& property, DataType type);
// The property types a data type can feed, for messages ("a number property").
std::string bindableDescription(const PropertyDescriptor& property);
bool isTwoWay(const Widget& widget, const PropertyDescriptor& property);

// A data value as the property's value, clamped to the property's range.
std::optional<PropertyValue> toPropertyValue(const PropertyDescriptor& property, const DataValue& value);

// Declares the tree's <data> in its model (values already there are kept), shows every bound value and keeps
// the bound properties following the model until the tree is destroyed.
void connectBindings(UiTree& tree);

// The user changed a widget's value (moved a slider, flipped a toggle): sets the property, writes it back to the
// model through a two-way binding and dispatches "change". False for a property the widget does not have.
bool applyUserInput(UiTree& tree, Widget& widget, std::string_view property, const PropertyValue& value);

}  // namespace glint
