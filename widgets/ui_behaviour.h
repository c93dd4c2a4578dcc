#pragma once
// What a loaded UI does beyond its layout: its materials, data, bindings, handlers, and the states and
// transitions of its widgets. The data model and the handlers are shared, so a reload hands them on whole.
#include "bindings.h"
#include "data_model.h"
#include "events.h"
#include "material.h"
#include "widget_states.h"

#include <glint/WidgetType.h>

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace glint {

struct DataDeclaration {
    std::string path;
    DataValue initial;
};

struct UiBehaviour {
    std::shared_ptr<DataModel> model = std::make_shared<DataModel>();
    std::shared_ptr<HandlerRegistry> handlers = std::make_shared<HandlerRegistry>();
    std::map<std::string, Material, std::less<>> materials;  // the markup's <material> definitions
    WidgetRegistry widgetTypes;                              // the custom elements registered from C++
    std::vector<DataDeclaration> data;                       // the markup's <data>, in source order
    std::vector<Binding> bindings;
    std::unordered_map<Widget*, WidgetBehaviour> widgets;
    std::vector<DataModel::ObserverId> observers;            // the bindings' subscriptions to `model`

    UiBehaviour() = default;
    UiBehaviour(const UiBehaviour&) = delete;
    UiBehaviour& operator=(const UiBehaviour&) = delete;
    ~UiBehaviour() {
        for (DataModel::ObserverId id : observers) model->unobserve(id);
    }

    // A material by name: the markup's own first, then the built-ins.
    std::optional<Material> material(std::string_view name) const {
        const auto found = materials.find(name);
        if (found != materials.end()) return found->second;
        return builtinMaterial(name);
    }
    // Every name material() knows, for "did you mean".
    std::vector<std::string_view> materialNames() const {
        std::vector<std::string_view> names = builtinMaterialNames();
        for (const auto& entry : materials) names.push_back(entry.first);
        return names;
    }
};

}  // namespace glint
