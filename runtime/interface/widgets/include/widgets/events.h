#pragma once
// Events: markup names a handler (on-click="play"), the application registers a function under that name, and
// dispatch calls it. Names, not pointers, so that the markup can be edited and reloaded while the program runs.
// Or the markup sets data itself, with no C++: on-click="set(nav.page, 'settings')" (a SetAction).
#include "widgets/data_model.h"
#include "widgets/expression.h"
#include "widgets/widget.h"

#include <memory>

#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct UiTree;

struct Event {
    std::string_view name;  // "click" or "change"
    Widget& widget;         // the widget whose on-click or on-change named the handler
};

using EventHandler = std::function<void(const Event&)>;

class HandlerRegistry {
public:
    // Registers `handler` under `name`, replacing one registered before.
    void registerHandler(std::string name, EventHandler handler);
    bool unregisterHandler(std::string_view name);
    const EventHandler* find(std::string_view name) const;
    std::vector<std::string> names() const;

private:
    std::map<std::string, EventHandler, std::less<>> handlers_;
};

// The events widgets have, in the order their handler attributes appear in docs/markup.md.
std::span<const std::string_view> eventNames();

// An event that sets data: on-click="set(PATH, VALUE)" writes VALUE, an expression over data of PATH's type
// computed when the event happens, to the declared PATH.
struct SetAction {
    WidgetKey widget = 0;
    std::string_view event;  // one of eventNames()
    std::string path;
    std::shared_ptr<const Expression> value;
};

// What dispatch reaches: the handlers, and the data the markup's set actions write. A tree gives its own
// (ui_tree.cpp).
struct EventContext {
    const HandlerRegistry& handlers;
    DataModel* model = nullptr;
    const std::vector<SetAction>* actions = nullptr;

    EventContext(const HandlerRegistry& registry) : handlers(registry) {}
    EventContext(const HandlerRegistry& registry, DataModel& data, const std::vector<SetAction>& setActions)
        : handlers(registry), model(&data), actions(&setActions) {}
    EventContext(UiTree& tree);
};

// Runs what the widget's handler attribute for `eventName` says ("click": on-click, "change": on-change): its
// set action, or the registered handler it names. False, doing nothing, when the widget is disabled or hidden,
// names nothing for the event, or its handler is not registered.
bool dispatch(EventContext context, Widget& widget, std::string_view eventName);

}  // namespace glint
