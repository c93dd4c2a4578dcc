#pragma once
// Bindings connect widget properties to the data model: value="{player.volume}" makes the slider follow the
// model, and, because a slider's value, a toggle's checked, a custom type's dragged number and a scroll view's
// scroll-x and scroll-y are what the user edits, the user's edits flow back into the model (two-way). Everything
// else follows the model one way, and may be an expression over it (widgets/expression.h):
// visible="{player.playing}", text="{t:mm:ss} left".
#include "widgets/data_model.h"
#include "widgets/events.h"
#include "widgets/expression.h"
#include "widgets/properties.h"
#include "widgets/widget_index.h"
#include "widgets/widget_states.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct UiTree;

struct Binding {
    WidgetKey widget = 0;
    const PropertyDescriptor* property = nullptr;
    std::string path;  // the data path of a plain {path}; for an expression, the value as written
    std::shared_ptr<const Expression> value;
    bool twoWay = false;  // only for a plain path, which the user's edits are written back to
    // How often the value was computed: once when it is first shown, then once per change of one of its inputs.
    std::shared_ptr<std::uint64_t> evaluations = std::make_shared<std::uint64_t>(0);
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

// What bindings reach: the data model, the bindings, the widgets they bind (by key), the states a bound value is
// written beneath, and the handlers a user's edit calls. A tree gives its own (ui_tree.cpp).
struct BindingContext {
    DataModel& model;
    const std::vector<Binding>& bindings;
    const WidgetIndex& widgets;
    StateContext states;
    EventContext events;

    BindingContext(DataModel& data, const std::vector<Binding>& all, const WidgetIndex& index, StateContext state,
                   EventContext event)
        : model(data), bindings(all), widgets(index), states(state), events(event) {}
    BindingContext(UiTree& tree);
};

// Shows every bound value and keeps the bound properties following the model: a value is computed again only
// when one of its inputs changes, and a property is set (through its transition) only when the value differs
// from the one shown. The subscriptions it returns are the caller's to end (DataModel::unobserve) before the
// widgets or the context's parts go.
std::vector<DataModel::ObserverId> followBindings(BindingContext context);

// Starts and stops each animation whose `running` is bound (running="{player.playing}") as its value turns true
// and false, from the value it has now. The subscriptions are the caller's to end, as followBindings' are.
std::vector<DataModel::ObserverId> followAnimationSwitches(BindingContext context);
// The same for the widgets whose keys are in [first, end) only: a row of a <repeat> or a <list-view>.
std::vector<DataModel::ObserverId> followAnimationSwitches(BindingContext context, WidgetKey first, WidgetKey end);

// The user changed a widget's value (moved a slider, flipped a toggle): sets the property, writes it back to the
// model through a two-way binding and dispatches "change". False for a property the widget does not have.
bool applyUserInput(BindingContext context, Widget& widget, std::string_view property, const PropertyValue& value);

}  // namespace glint
