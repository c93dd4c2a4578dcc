#pragma once
// What a loaded UI does beyond its layout: its materials, data, bindings, handlers, and the states and
// transitions of its widgets. The data model and the handlers are shared, so a reload hands them on whole.
#include "widgets/bindings.h"
#include "widgets/data_list.h"
#include "widgets/data_model.h"
#include "widgets/events.h"
#include "widgets/material.h"
#include "widgets/widget_states.h"

#include <glint/WidgetType.h>

#include <memory>
#include <string>
#include <vector>

namespace glint {

struct DataDeclaration {
    std::string path;
    DataValue initial;
};

// A <list>: its fields, and its default rows (<item>s), each its fields' values in field order.
struct ListDeclaration {
    std::string path;
    std::vector<ListField> fields;
    std::vector<DataValue> cells;
};

struct UiBehaviour {
    std::shared_ptr<DataModel> model = std::make_shared<DataModel>();
    std::shared_ptr<HandlerRegistry> handlers = std::make_shared<HandlerRegistry>();
    UiMaterials materials;                         // the markup's <material> definitions, then the built-ins
    WidgetRegistry widgetTypes;                    // the custom elements registered from C++
    std::vector<DataDeclaration> data;             // the markup's <data> values, in source order
    std::vector<ListDeclaration> lists;            // and its lists
    std::vector<Binding> bindings;
    std::vector<SetAction> setActions;             // on-click="set(PATH, VALUE)" and the like
    WidgetBehaviours widgets;                      // the states and transitions of the widgets that have them
    std::vector<DataModel::ObserverId> observers;  // the bindings' subscriptions to `model`

    UiBehaviour() = default;
    UiBehaviour(const UiBehaviour&) = delete;
    UiBehaviour& operator=(const UiBehaviour&) = delete;
    ~UiBehaviour() {
        for (DataModel::ObserverId id : observers) model->unobserve(id);
    }
};

}  // namespace glint
