// Ui's members but loading (ui_loader.cpp): the running UI over its widget tree, and the frame it describes to
// the renderer (ui_internals.h).
#include <glint/Ui.h>

#include "markup/ui_internals.h"
#include "widgets/frame_budget.h"
#include "widgets/data_model.h"
#include "widgets/events.h"
#include "widgets/input.h"
#include "widgets/layout.h"
#include "widgets/list_view.h"
#include "widgets/pages.h"
#include "widgets/properties.h"
#include "widgets/property_values.h"
#include "widgets/scrolling.h"
#include "widgets/text_field.h"
#include "widgets/transitions.h"
#include "widgets/ui_scale.h"
#include "widgets/ui_tree.h"
#include "widgets/widget_states.h"

#include <cstdio>
#include <type_traits>

namespace glint {

Ui::Ui(std::unique_ptr<UiTree> tree) : tree_(std::move(tree)) {}
Ui::~Ui() = default;

PixelSize Ui::declaredSize() const { return tree_->declaredSize; }
ScalePolicy Ui::scalePolicy() const { return tree_->scalePolicy; }
const LightingDeclaration& Ui::lighting() const { return tree_->lighting; }
const DisplayDeclaration& Ui::display() const { return tree_->display; }
void Ui::setReduceTransparency(bool reduce) { tree_->display.reduceTransparency = reduce; }
void Ui::setFrameBudget(double seconds) {
    tree_->display.frameBudgetSeconds = seconds;
    if (seconds <= 0.0) tree_->frameBudget = {};
}
void Ui::recordFrameTime(double seconds) { tree_->frameBudget.record(seconds, tree_->display.frameBudgetSeconds); }
GlassStep Ui::glassStep() const { return tree_->frameBudget.step(); }
const std::vector<std::string>& Ui::sourceFiles() const { return tree_->sourceFiles; }

const std::vector<Plugin>& Ui::plugins() const { return tree_->plugins; }

namespace {

Widget* findById(Widget& widget, std::string_view id) {
    if (widget.id == id) return &widget;
    for (auto& child : widget.children) {
        if (Widget* found = findById(*child, id)) return found;
    }
    return nullptr;
}

void collectIds(const Widget& widget, std::vector<std::string_view>& ids) {
    if (!widget.id.empty()) ids.push_back(widget.id);
    for (const auto& child : widget.children) collectIds(*child, ids);
}

// The error for an id no widget has, with the nearest id the UI does have.
std::string unknownId(const Widget& root, const std::string& id) {
    std::vector<std::string_view> ids;
    collectIds(root, ids);
    return "no widget with id '" + id + "'" + didYouMean(id, ids);
}

std::string unknownProperty(const Widget& widget, const std::string& id, const std::string& name) {
    const WidgetClass widgetClass = classOf(widget);
    const std::vector<std::string_view> names = propertyNames(widgetClass);
    return "<" + std::string(elementName(widgetClass)) + " id=\"" + id + "\"> has no property '" + name + "'" +
           didYouMean(name, names);
}

}  // namespace

void Ui::update(double seconds) {
    advanceTime(*tree_, seconds);
    advanceScrolling(*tree_, seconds);
    advancePages(*tree_, seconds);
}

Result<bool> Ui::setProperty(const std::string& id, const std::string& name, const std::string& value) {
    Widget* widget = findById(tree_->root, id);
    if (!widget) return Error{unknownId(tree_->root, id)};
    const PropertyDescriptor* descriptor = findProperty(classOf(*widget), name);
    if (!descriptor) return Error{unknownProperty(*widget, id, name)};
    std::string expected;
    const std::optional<PropertyValue> parsed = parsePropertyValue(*descriptor, value, expected);
    if (!parsed) return Error{"invalid value '" + value + "' for '" + name + "' of '" + id + "': " + expected};
    if (descriptor->name == "material" && !tree_->behaviour.materials.find(value)) {
        return Error{"unknown material '" + value + "'" + didYouMean(value, tree_->behaviour.materials.names())};
    }
    setBaseProperty(*tree_, *widget, *descriptor, *parsed);
    return true;
}

Result<std::string> Ui::property(const std::string& id, const std::string& name) const {
    Widget* widget = findById(tree_->root, id);
    if (!widget) return Error{unknownId(tree_->root, id)};
    const PropertyDescriptor* descriptor = findProperty(classOf(*widget), name);
    if (!descriptor) return Error{unknownProperty(*widget, id, name)};
    return formatPropertyValue(*descriptor, descriptor->get(*widget));
}

namespace {

static_assert(std::is_same_v<UiDataValue, DataValue>, "the public data value is the model's value");

std::string typeMismatch(const std::string& path, const DataValue& held, const DataValue& given) {
    return "data '" + path + "' has type " + std::string(dataTypeName(typeOf(held))) + "; the value given is " +
           std::string(dataTypeName(typeOf(given)));
}

std::string undeclared(const DataModel& model, const std::string& path) {
    if (model.findList(path)) return "data '" + path + "' is a list, not a value; edit it through Ui::list";
    const std::vector<std::string> paths = model.paths();
    const std::vector<std::string_view> candidates(paths.begin(), paths.end());
    const std::string hint = didYouMean(path, candidates);
    return "no data '" + path + "' is declared" +
           (hint.empty() ? "; markup declares it in <data> with <value name=\"" + path + "\" type=\"...\"/>" : hint);
}

}  // namespace

Result<bool> Ui::setData(const std::string& path, UiDataValue value) {
    DataModel& model = *tree_->behaviour.model;
    const DataValue* held = model.find(path);
    if (!held) return Error{undeclared(model, path)};
    if (held->index() != value.index()) return Error{typeMismatch(path, *held, value)};
    model.set(path, std::move(value));
    return true;
}

Result<UiDataValue> Ui::data(const std::string& path) const {
    const DataValue* held = tree_->behaviour.model->find(path);
    if (!held) return Error{undeclared(*tree_->behaviour.model, path)};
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

namespace {

void layOut(UiTree& tree, PixelSize size, float devicePixelRatio) {
    const ScaledArea scaled = scaledArea(tree.scalePolicy, tree.declaredSize, size, devicePixelRatio);
    glint::layout(tree.root, scaled.area, *tree.text);
    layOutListViews(tree);  // now that each list view has its frame
    tree.laidOut = UiTree::LaidOut{size, devicePixelRatio, scaled.transform};
}

// Input before the first layout finds the widgets where a frame at the declared size would draw them, not nowhere.
// Const callers (hitTest, frameOf) do this too: it sets only what any layout at that size would.
void layOutIfNever(UiTree& tree) {
    if (!tree.laidOut) layOut(tree, tree.declaredSize, 1.0f);
}

// Input in UI units, as hover, press and drag aim it.
bool pointAt(UiTree& tree, const PointerEvent& event) { return glint::handlePointer(tree, event); }

std::string formatPoint(float x, float y) {
    char text[64];
    std::snprintf(text, sizeof text, "(%g, %g)", static_cast<double>(x), static_cast<double>(y));
    return text;
}

// How a widget is named in an error: by its id, or by its element when it has none.
std::string nameOf(const Widget& widget) {
    return widget.id.empty() ? "<" + std::string(elementName(classOf(widget))) + ">" : "'" + widget.id + "'";
}

struct PointerTarget {
    float x = 0.0f;
    float y = 0.0f;
};

PointerTarget pointIn(const Rect& frame, FramePoint at) {
    return {frame.x + at.x * frame.width, frame.y + at.y * frame.height};
}

// Whether `widget` is `within` or lies under it; if so, `changing` tells whether a <pages> on the way is changing
// page (such pages take no pointer until the transition ends).
bool reaches(const Widget& within, const Widget& widget, bool& changing) {
    if (&within == &widget) return true;
    for (const auto& child : within.children) {
        if (!reaches(*child, widget, changing)) continue;
        changing = changing || leavingPage(within) != nullptr;
        return true;
    }
    return false;
}

// The point `at` of widget `id`'s frame, where a pointer reaches that widget; or why it would not.
Result<PointerTarget> pointerTarget(UiTree& tree, const std::string& id, FramePoint at) {
    layOutIfNever(tree);
    Widget* widget = id.empty() ? nullptr : findById(tree.root, id);
    if (!widget) return Error{unknownId(tree.root, id)};
    const PointerTarget point = pointIn(widget->frame, at);
    const Widget* hit = glint::hitTest(tree.root, point.x, point.y);
    if (hit == widget) return point;
    const std::string where = "a pointer at " + formatPoint(point.x, point.y) + " in widget '" + id + "'";
    bool changing = false;
    if (reaches(tree.root, *widget, changing) && changing) {
        return Error{where + " reaches no widget: '" + id + "' is on pages changing page, which take no pointer until "
                                                            "the transition ends"};
    }
    if (!hit) return Error{where + " reaches no widget: '" + id + "' is hidden, disabled or takes no input"};
    return Error{where + " reaches " + nameOf(*hit) + " instead"};
}

}  // namespace

void Ui::layout(PixelSize size, float devicePixelRatio) { layOut(*tree_, size, devicePixelRatio); }

UiTransform Ui::transform() const { return tree_->laidOut ? tree_->laidOut->transform : UiTransform{}; }

void UiInternals::prepareFrame(Ui& ui, PixelSize size, float devicePixelRatio, FrameDescription& frame) {
    UiTree& tree = *ui.tree_;
    layOut(tree, size, devicePixelRatio);
    collectDrawList(tree, frame.commands);
    if (tree.display.reduceTransparency) makeGlassOpaque(frame.commands);
    applyGlassStep(frame.commands, tree.frameBudget.step());
    const UiTransform& transform = tree.laidOut->transform;
    toFramebufferPixels(frame.commands, transform);
    FrameSettings& settings = frame.settings;
    settings.size = size;
    settings.background = tree.background;
    settings.viewerDistance = tree.viewerDistance * transform.scale;
    settings.scale = transform.scale;
    settings.display = tree.display;
    settings.glassStep = tree.frameBudget.step();
    settings.lighting = tree.lighting;
    settings.sourcePath = tree.sourcePath;
}

bool Ui::handlePointer(const PointerEvent& event) {
    layOutIfNever(*tree_);
    return pointAt(*tree_, toUiUnits(event, tree_->laidOut->transform));
}
bool Ui::handleKey(NavigationKey key) { return glint::handleKey(*tree_, key); }
bool Ui::handleKey(const KeyEvent& event) { return glint::handleKey(*tree_, event); }
bool Ui::handleText(std::string_view utf8) { return glint::handleText(*tree_, utf8); }
bool Ui::wantsText() const { return glint::wantsText(*tree_); }
void Ui::setClipboard(std::shared_ptr<Clipboard> clipboard) {
    tree_->clipboard = clipboard ? std::move(clipboard) : std::make_shared<MemoryClipboard>();
}
bool Ui::handleWheel(const WheelEvent& event) {
    layOutIfNever(*tree_);
    return glint::handleWheel(*tree_, toUiUnits(event, tree_->laidOut->transform));
}

std::string Ui::hitTest(float x, float y) const {
    layOutIfNever(*tree_);
    const PointerEvent at = toUiUnits({PointerEvent::Type::Move, x, y}, tree_->laidOut->transform);
    const Widget* hit = glint::hitTest(tree_->root, at.x, at.y);
    return hit ? hit->id : std::string();
}

Result<UiRect> Ui::frameOf(const std::string& id) const {
    layOutIfNever(*tree_);
    const Widget* widget = id.empty() ? nullptr : findById(tree_->root, id);
    if (!widget) return Error{unknownId(tree_->root, id)};
    return UiRect{widget->frame.x, widget->frame.y, widget->frame.width, widget->frame.height};
}

Result<bool> Ui::hover(const std::string& id) {
    const Result<PointerTarget> centre = pointerTarget(*tree_, id, {});
    if (!centre) return Error{centre.error()};
    return pointAt(*tree_, {PointerEvent::Type::Move, centre.value().x, centre.value().y});
}

Result<bool> Ui::press(const std::string& id) {
    const Result<PointerTarget> centre = pointerTarget(*tree_, id, {});
    if (!centre) return Error{centre.error()};
    const bool moved = pointAt(*tree_, {PointerEvent::Type::Move, centre.value().x, centre.value().y});
    return pointAt(*tree_, {PointerEvent::Type::Press, centre.value().x, centre.value().y}) || moved;
}

Result<bool> Ui::click(const std::string& id) { return drag(id, {}, {}); }

Result<bool> Ui::drag(const std::string& id, FramePoint from, FramePoint to) {
    const Result<PointerTarget> start = pointerTarget(*tree_, id, from);
    if (!start) return Error{start.error()};
    const PointerTarget end = pointIn(findById(tree_->root, id)->frame, to);
    bool changed = pointAt(*tree_, {PointerEvent::Type::Move, start.value().x, start.value().y});
    changed = pointAt(*tree_, {PointerEvent::Type::Press, start.value().x, start.value().y}) || changed;
    changed = pointAt(*tree_, {PointerEvent::Type::Move, end.x, end.y}) || changed;
    return pointAt(*tree_, {PointerEvent::Type::Release, end.x, end.y}) || changed;
}

Result<bool> Ui::scroll(const std::string& id, float dx, float dy) {
    layOutIfNever(*tree_);
    Widget* view = id.empty() ? nullptr : findById(tree_->root, id);
    if (!view) return Error{unknownId(tree_->root, id)};
    if (!isScrollView(*view)) return Error{nameOf(*view) + " is a <" + std::string(elementName(classOf(*view))) + ">, not a scroll view"};
    const PointerTarget centre = pointIn(view->frame, {});
    const Widget* reached = glint::scrollViewAt(tree_->root, centre.x, centre.y, dx != 0.0f, dy != 0.0f);
    if (reached != view) {
        const std::string where = "a wheel at " + formatPoint(centre.x, centre.y) + " in '" + id + "'";
        if (!reached) return Error{where + " reaches no scroll view: '" + id + "' is hidden, disabled or does not scroll that way"};
        return Error{where + " reaches " + nameOf(*reached) + " instead"};
    }
    return glint::handleWheel(*tree_, {centre.x, centre.y, dx, dy});
}

Result<bool> Ui::type(const std::string& id, std::string_view utf8) {
    layOutIfNever(*tree_);
    Widget* widget = id.empty() ? nullptr : findById(tree_->root, id);
    if (!widget) return Error{unknownId(tree_->root, id)};
    if (!isTextField(*widget)) return Error{nameOf(*widget) + " is a <" + std::string(elementName(classOf(*widget))) + ">, not a text field"};
    if (!isFocusable(*tree_, *widget)) return Error{nameOf(*widget) + " takes no focus: it is hidden or disabled"};
    const bool focused = tree_->input.focused != widget && focusByKeyboard(*tree_, *widget);
    return glint::handleText(*tree_, utf8) || focused;
}

Result<bool> Ui::pressKey(const std::string& id, const KeyEvent& key) {
    layOutIfNever(*tree_);
    Widget* widget = id.empty() ? nullptr : findById(tree_->root, id);
    if (!widget) return Error{unknownId(tree_->root, id)};
    if (!isFocusable(*tree_, *widget)) return Error{nameOf(*widget) + " takes no focus: it is hidden, disabled or no control"};
    const bool focused = tree_->input.focused != widget && focusByKeyboard(*tree_, *widget);
    return glint::handleKey(*tree_, key) || focused;
}

std::string Ui::focusedId() const { return tree_->input.focused ? tree_->input.focused->id : std::string(); }

}  // namespace glint
