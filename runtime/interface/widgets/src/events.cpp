#include "widgets/events.h"

#include <algorithm>
#include <array>

namespace glint {
namespace {

constexpr std::array<std::string_view, 5> kEventNames = {"click", "change", "scroll", "select", "submit"};

}  // namespace

void HandlerRegistry::registerHandler(std::string name, EventHandler handler) {
    handlers_.insert_or_assign(std::move(name), std::move(handler));
}

bool HandlerRegistry::unregisterHandler(std::string_view name) {
    const auto found = handlers_.find(name);
    if (found == handlers_.end()) return false;
    handlers_.erase(found);
    return true;
}

const EventHandler* HandlerRegistry::find(std::string_view name) const {
    const auto found = handlers_.find(name);
    return found == handlers_.end() ? nullptr : &found->second;
}

std::vector<std::string> HandlerRegistry::names() const {
    std::vector<std::string> out;
    for (const auto& entry : handlers_) out.push_back(entry.first);
    return out;
}

std::span<const std::string_view> eventNames() { return kEventNames; }

bool dispatch(EventContext context, Widget& widget, std::string_view eventName) {
    if (!widget.enabled || !widget.visible) return false;
    if (context.actions && context.model) {
        for (const SetAction& action : *context.actions) {
            if (action.widget != widget.key || action.event != eventName) continue;
            const Expression& value = *action.value;
            std::vector<const DataValue*> inputs;
            for (const std::string& input : value.inputs) inputs.push_back(context.model->find(input));
            // Compiled against the declarations, which the model holds for as long as this tree runs.
            if (std::find(inputs.begin(), inputs.end(), nullptr) != inputs.end()) return false;
            context.model->set(action.path, evaluate(value, inputs));
            return true;
        }
    }
    const std::string* handlerName = eventName == "click"    ? &widget.clickHandler
                                     : eventName == "change" ? &widget.changeHandler
                                     : eventName == "scroll" ? &widget.scrollHandler
                                     : eventName == "select" ? &widget.selectHandler
                                     : eventName == "submit" ? &widget.submitHandler
                                                             : nullptr;
    if (!handlerName || handlerName->empty()) return false;
    const EventHandler* handler = context.handlers.find(*handlerName);
    if (!handler) return false;
    // A copy: the handler may register or unregister handlers, or reload the UI's data, while it runs.
    const EventHandler call = *handler;
    call(Event{eventName, widget});
    return true;
}

}  // namespace glint
