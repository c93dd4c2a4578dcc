#include <glint/Ui.h>

#include "data_model.h"
#include "events.h"
#include "input.h"
#include "layout.h"
#include "properties.h"
#include "transitions.h"
#include "widget_states.h"
#include "ui_tree.h"

#include <type_traits>

namespace glint {

Ui::Ui(std::unique_ptr<UiTree> tree) : tree_(std::move(tree)) {}
Ui::~Ui() = default;

PixelSize Ui::declaredSize() const { return tree_->declaredSize; }
const LightingDeclaration& Ui::lighting() const { return tree_->lighting; }
const DisplayDeclaration& Ui::display() const { return tree_->display; }
const std::vector<std::string>& Ui::sourceFiles() const { return tree_->sourceFiles; }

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
    const PropertyDescriptor* descriptor = findProperty(classOf(*widget), name);
    if (!descriptor) {
        return Error{"<" + std::string(elementName(classOf(*widget))) + " id=\"" + id + "\"> has no property '" + name + "'"};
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
    const PropertyDescriptor* descriptor = findProperty(classOf(*widget), name);
    if (!descriptor) {
        return Error{"<" + std::string(elementName(classOf(*widget))) + " id=\"" + id + "\"> has no property '" + name + "'"};
    }
    return formatPropertyValue(*descriptor, descriptor->get(*widget));
}

namespace {

static_assert(std::is_same_v<UiDataValue, DataValue>, "the public data value is the model's value");

std::string typeMismatch(const std::string& path, const DataValue& held, const DataValue& given) {
    return "data '" + path + "' has type " + std::string(dataTypeName(typeOf(held))) + "; the value given is " +
           std::string(dataTypeName(typeOf(given)));
}

std::string undeclared(const std::string& path) {
    return "no data '" + path + "' is declared (a <data path=\"" + path + "\"> element declares it)";
}

}  // namespace

Result<bool> Ui::setData(const std::string& path, UiDataValue value) {
    DataModel& model = *tree_->behaviour.model;
    const DataValue* held = model.find(path);
    if (!held) return Error{undeclared(path)};
    if (held->index() != value.index()) return Error{typeMismatch(path, *held, value)};
    model.set(path, std::move(value));
    return true;
}

Result<UiDataValue> Ui::data(const std::string& path) const {
    const DataValue* held = tree_->behaviour.model->find(path);
    if (!held) return Error{undeclared(path)};
    return *held;
}

Ui::ObserverId Ui::observeData(const std::string& path, std::function<void(const UiDataValue&)> observer) {
    if (!observer) return 0;
    return tree_->behaviour.model->observe(path, std::move(observer));
}

void Ui::unobserveData(ObserverId id) { tree_->behaviour.model->unobserve(id); }

void Ui::registerHandler(const std::string& name, std::function<void(const UiEvent&)> handler) {
    if (!handler) {
        unregisterHandler(name);
        return;
    }
    tree_->behaviour.handlers->registerHandler(name, [handler = std::move(handler)](const Event& event) {
        handler(UiEvent{std::string(event.name), event.widget.id});
    });
}

bool Ui::unregisterHandler(const std::string& name) { return tree_->behaviour.handlers->unregisterHandler(name); }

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
