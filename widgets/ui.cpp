#include <glint/Ui.h>

#include "input.h"
#include "layout.h"
#include "properties.h"
#include "transitions.h"
#include "widget_states.h"
#include "ui_tree.h"

namespace glint {

Ui::Ui(std::unique_ptr<UiTree> tree) : tree_(std::move(tree)) {}
Ui::~Ui() = default;

PixelSize Ui::declaredSize() const { return tree_->declaredSize; }
const LightingDeclaration& Ui::lighting() const { return tree_->lighting; }
const DisplayDeclaration& Ui::display() const { return tree_->display; }

namespace {

Widget* findById(Widget& widget, std::string_view id) {
    if (widget.id == id) return &widget;
    for (auto& child : widget.children) {
        if (Widget* found = findById(*child, id)) return found;
    }
    return nullptr;
}

}  // namespace

void Ui::update(double seconds) { advanceTime(*tree_, seconds); }

Result<bool> Ui::setProperty(const std::string& id, const std::string& name, const std::string& value) {
    Widget* widget = findById(tree_->root, id);
    if (!widget) return Error{"no widget with id '" + id + "'"};
    const PropertyDescriptor* descriptor = findProperty(widget->kind, name);
    if (!descriptor) {
        return Error{"<" + std::string(elementName(widget->kind)) + " id=\"" + id + "\"> has no property '" + name + "'"};
    }
    std::string expected;
    const std::optional<PropertyValue> parsed = parsePropertyValue(*descriptor, value, expected);
    if (!parsed) return Error{"invalid value '" + value + "' for '" + name + "' of '" + id + "': " + expected};
    if (descriptor->name == "material" && !tree_->behaviour.materials.count(value) && !builtinMaterial(value)) {
        return Error{"unknown material '" + value + "'"};
    }
    setBaseProperty(*tree_, *widget, *descriptor, *parsed);
    return true;
}

Result<std::string> Ui::property(const std::string& id, const std::string& name) const {
    Widget* widget = findById(tree_->root, id);
    if (!widget) return Error{"no widget with id '" + id + "'"};
    const PropertyDescriptor* descriptor = findProperty(widget->kind, name);
    if (!descriptor) {
        return Error{"<" + std::string(elementName(widget->kind)) + " id=\"" + id + "\"> has no property '" + name + "'"};
    }
    return formatPropertyValue(*descriptor, descriptor->get(*widget));
}

void Ui::layout(PixelSize size) {
    glint::layout(tree_->root, {0.0f, 0.0f, static_cast<float>(size.width), static_cast<float>(size.height)});
}

bool Ui::handlePointer(const PointerEvent& event) { return glint::handlePointer(*tree_, event); }
bool Ui::handleKey(NavigationKey key) { return glint::handleKey(*tree_, key); }

std::string Ui::hitTest(float x, float y) const {
    const Widget* hit = glint::hitTest(tree_->root, x, y);
    return hit ? hit->id : std::string();
}

std::string Ui::focusedId() const { return tree_->input.focused ? tree_->input.focused->id : std::string(); }

}  // namespace glint
