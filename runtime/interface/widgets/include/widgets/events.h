#pragma once
// Events: markup names a handler (on-click="play"), the application registers a function under that name, and
// dispatch calls it. Names, not pointers, so that the markup can be edited and reloaded while the program runs.
#include "widgets/widget.h"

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

// What dispatch reaches: the handlers. A tree gives its own (ui_tree.cpp).
struct EventContext {
    const HandlerRegistry& handlers;

    EventContext(const HandlerRegistry& registry) : handlers(registry) {}
    EventContext(UiTree& tree);
};

// Calls the handler the widget names for `eventName` ("click" calls on-click, "change" calls on-change).
// False, calling nothing, when the widget is disabled or hidden, names no handler for the event, or its handler
// is not registered.
bool dispatch(EventContext context, Widget& widget, std::string_view eventName);

}  // namespace glint
