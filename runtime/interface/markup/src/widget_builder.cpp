#include "widget_builder.h"

#include "animation_reader.h"
#include "behaviour_reader.h"
#include "data_declarations.h"
#include "binding_compiler.h"
#include "element_checks.h"
#include "property_reader.h"
#include "schema.h"
#include "widgets/bindings.h"
#include "widgets/custom_widget_type.h"
#include "widgets/property_values.h"
#include "widgets/ui_files.h"
#include "widgets/widget_defaults.h"

#include <algorithm>
#include <filesystem>

namespace glint::markup {
namespace {

// Bounds what a component used many times over by another, used many times over, can expand to.
constexpr std::size_t kMaxWidgets = 100000;

constexpr std::string_view kReadsRowAndData =
    "a value that reads the row (item.*) cannot read data too; put what it needs from the data in the list's rows";

// Where an element that is not a widget belongs, for "not allowed here" messages.
std::string placeOf(std::string_view element) {
    if (element == "lighting" || element == "materials" || element == "data" || element == "style" ||
        element == "component") {
        return "<" + std::string(element) + "> must be a direct child of <ui>";
    }
    if (element == "material") return "<material> belongs inside <materials>";
    if (element == "value" || element == "list") return "<" + std::string(element) + "> belongs inside <data>";
    if (element == "field" || element == "item") return "<" + std::string(element) + "> belongs inside a <list>";
    if (element == "param") return "<param> belongs inside <component>";
    if (element == "slot") return "<slot/> belongs inside a component's body";
    if (element == "state" || element == "transition") {
        return "<" + std::string(element) + "> belongs inside a widget or a <style>";
    }
    if (element == "animation") return "<animation> belongs inside a widget";
    if (element == "keyframe") return "<keyframe> belongs inside an <animation>";
    if (element == "import") return "<import> belongs at the top of <ui> or of a fragment";
    return "<" + std::string(element) + "> is not allowed here";
}

// The event of a handler attribute that sets data (on-click="set(...)"); none for any other attribute.
std::optional<std::string_view> setActionEvent(const MarkupAttribute& attribute) {
    if (!attribute.value.starts_with("set(")) return std::nullopt;
    for (std::string_view event : eventNames()) {
        if (attribute.name == "on-" + std::string(event)) return event;
    }
    return std::nullopt;
}

std::string_view trimmed(std::string_view text) {
    const std::size_t start = text.find_first_not_of(' ');
    if (start == std::string_view::npos) return {};
    return text.substr(start, text.find_last_not_of(' ') - start + 1);
}

// Text between an element's tags reads as HTML's does: each run of spaces, tabs and line breaks is one space, and
// none at either end, so a long caption may be written over several lines.
std::string collapsedWhitespace(std::string_view text) {
    std::string out;
    bool space = false;
    for (const char c : text) {
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
            space = !out.empty();
            continue;
        }
        if (space) out += ' ';
        space = false;
        out += c;
    }
    return out;
}

// Where the text an element opens with begins: past its start tag's '>' (one inside a quoted value does not end
// it) and the blanks after it. Text after a child element is placed at the start of its line.
Site contentSite(const MarkupNode& element, const MarkupNode& text) {
    if (!element.site.file || element.children.empty() || &element.children.front() != &text) return text.site;
    const std::string& source = element.site.file->text.text();
    char quote = 0;
    for (std::size_t at = element.site.offset; at < source.size(); ++at) {
        const char c = source[at];
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '>') {
            const std::size_t first = source.find_first_not_of(" \t\r\n", at + 1);
            return {element.site.file, first == std::string::npos ? at + 1 : first};
        }
    }
    return text.site;
}

}  // namespace

WidgetBuilder::WidgetBuilder(UiTree& tree, DiagnosticSink& sink, const ComponentLibrary& components,
                             const StyleSheet& styles, const std::set<std::string, std::less<>>& misdeclaredData,
                             UncheckedUses& unchecked)
    : tree_(tree), sink_(sink), components_(components), styles_(styles), unchecked_(unchecked),
      names_(tree.behaviour.data, misdeclaredData) {
    for (const ListDeclaration& list : tree.behaviour.lists) lists_.emplace(list.path, &list);
}

std::unique_ptr<Widget> WidgetBuilder::build(const MarkupNode& element) {
    if (tooMany_) return nullptr;
    if (components_.find(element.name)) return buildInstance(element);
    std::optional<WidgetClass> kind;
    if (const std::optional<WidgetKind> builtIn = widgetKindFromElement(element.name)) {
        kind = *builtIn;
    } else if (const WidgetType* custom = tree_.behaviour.widgetTypes.find(element.name)) {
        kind = WidgetClass(*custom->definition());
    }
    if (!kind) {
        reportMisplaced(element);
        return nullptr;
    }
    if (++widgetCount_ > kMaxWidgets) {
        tooMany_ = true;
        sink_.error(element.site, "the UI expands to more than " + std::to_string(kMaxWidgets) + " widgets");
        return nullptr;
    }
    return buildWidget(element, *kind);
}

void WidgetBuilder::reportMisplaced(const MarkupNode& element) {
    if (element.name == "slot") {
        // A fragment may be included in a component's body.
        sink_.unresolved(Severity::Error, element.site, placeOf(element.name), "where its <slot/> is");
        return;
    }
    if (findElement(element.name)) {
        sink_.error(element.site, placeOf(element.name));
        return;
    }
    std::vector<std::string_view> names(elementNames().begin(), elementNames().end());
    for (std::string_view component : components_.names()) names.push_back(component);
    for (const WidgetType& custom : tree_.behaviour.widgetTypes.types()) names.push_back(custom.element());
    const std::string suggestion = didYouMean(element.name, names, "<", ">");
    if (suggestion.empty() && !isComponentName(element.name) && unchecked_.take(element.name)) return;
    std::string message = "unknown element <" + element.name + ">" + suggestion;
    if (isComponentName(element.name)) {
        sink_.unresolved(Severity::Error, element.site, std::move(message), "component <" + element.name + ">");
    } else {
        sink_.error(element.site, std::move(message));
    }
}

std::unique_ptr<Widget> WidgetBuilder::buildInstance(const MarkupNode& instance) {
    if (std::find(instancing_.begin(), instancing_.end(), instance.name) != instancing_.end()) {
        std::string chain;
        for (const std::string& name : instancing_) chain += "<" + name + "> -> ";
        sink_.error(instance.site, "component <" + instance.name + "> uses itself: " + chain + "<" + instance.name + ">");
        return nullptr;
    }
    std::optional<MarkupNode> expanded = components_.instantiate(instance, sink_);
    if (!expanded) return nullptr;
    instancing_.push_back(instance.name);
    sink_.enterInstance(instance.site, instance.name);
    std::unique_ptr<Widget> widget = build(*expanded);
    sink_.leaveInstance();
    instancing_.pop_back();
    return widget;
}

std::unique_ptr<Widget> WidgetBuilder::buildWidget(const MarkupNode& element, const WidgetClass& kind) {
    std::unique_ptr<Widget> widget =
        kind.custom ? makeCustomWidget(tree_.behaviour.widgetTypes.find(kind.custom->element)->definition())
                    : makeWidget(kind.kind);
    widget->key = static_cast<WidgetKey>(widgetCount_);  // build() counted this widget: 1, 2, ... in build order
    tree_.widgetPlaces[widget->key] = placedDiagnostic(Severity::Warning, element.site, {});
    const PropertyReader reader{tree_.behaviour, sink_};

    std::vector<MarkupAttribute> attributes = element.attributes;
    if (std::optional<MarkupAttribute> content = textContent(element, kind)) attributes.push_back(std::move(*content));
    std::vector<PropertySetting> own;
    std::vector<BindingRequest> bindings;
    for (const MarkupAttribute& a : attributes) {
        if (const std::optional<std::string_view> event = setActionEvent(a)) {
            readSetAction(a, *widget, *event);
            continue;
        }
        if (kind == WidgetKind::ListView && a.name == "model") continue;  // the list, which buildListView reads
        auto read = reader.read(a, kind, element.name, PropertyPlace::Widget);
        if (!read) continue;
        if (auto* setting = std::get_if<PropertySetting>(&*read)) {
            if (setting->property->name == "id") claimId(element, a);
            own.push_back(std::move(*setting));
        } else {
            bindings.push_back(std::get<BindingRequest>(*read));
        }
    }

    // Styles select by the element's own id and classes, so read those before anything else applies.
    std::string id, classes;
    for (const PropertySetting& setting : own) {
        if (setting.property->name == "id") id = std::get<std::string>(setting.value);
        if (setting.property->name == "class") classes = std::get<std::string>(setting.value);
    }
    std::vector<StateOverrides> states;
    std::vector<Transition> transitions;
    for (const StyleRule* rule : styles_.matching(kind, id, classes)) {
        for (const PropertySetting& setting : rule->settings) {
            if (setting.property->appliesTo(kind)) writeProperty(tree_.behaviour.materials, *widget, *setting.property, setting.value);
        }
        std::vector<StateOverrides> ruleStates = rule->states;
        for (StateOverrides& state : ruleStates) {
            std::erase_if(state.overrides, [&](const PropertyOverride& o) { return !o.property->appliesTo(kind); });
        }
        mergeStates(states, ruleStates);
        std::vector<Transition> ruleTransitions = rule->transitions;
        std::erase_if(ruleTransitions, [&](const Transition& t) { return !t.property->appliesTo(kind); });
        mergeTransitions(transitions, ruleTransitions);
    }
    for (const PropertySetting& setting : own) writeProperty(tree_.behaviour.materials, *widget, *setting.property, setting.value);
    for (const BindingRequest& request : bindings) bind(*widget, request);
    const auto namesMaterial = [](const PropertyDescriptor* property) { return property->name == "material"; };
    bool materialLater = std::any_of(bindings.begin(), bindings.end(),
                                     [&](const BindingRequest& b) { return namesMaterial(b.property); });
    if (kind == WidgetKind::Image) {
        checkPicture(element, *widget, std::any_of(bindings.begin(), bindings.end(), [](const BindingRequest& b) {
                         return b.property->name == "src";
                     }));
    }

    std::vector<StateOverrides> ownStates;
    std::vector<const MarkupNode*> transitionElements;
    std::vector<Animation> animations;
    const bool groupGlass = checkGlassGroupMember(element, *widget);
    if (kind == WidgetKind::GlassGroup) glassGroups_.emplace_back();
    if (groupGlass) ++glassGroups_.back().glassAround;
    readChildren(element, *widget, ownStates, transitionElements, animations);
    if (groupGlass) --glassGroups_.back().glassAround;
    if (kind == WidgetKind::GlassGroup) glassGroups_.pop_back();
    if (kind == WidgetKind::Pages) checkPages(element, *widget);
    mergeStates(states, ownStates);
    for (const StateOverrides& state : states) {
        for (const PropertyOverride& o : state.overrides) materialLater = materialLater || namesMaterial(o.property);
    }
    checkMaterialAttributes(element, *widget, kind, materialLater);
    std::vector<Transition> ownTransitions;
    for (const MarkupNode* t : transitionElements) {
        const std::vector<Transition> read = readTransition(*t, kind, tree_.behaviour.widgetTypes, sink_);
        if (read.empty()) continue;
        const Transition* transition = &read.front();  // the widget's class is known: one property
        ownTransitions.push_back(*transition);
        // A transition nothing can trigger is a mistake the author cannot see on screen.
        const bool changedByState = std::any_of(states.begin(), states.end(), [&](const StateOverrides& s) {
            return std::any_of(s.overrides.begin(), s.overrides.end(),
                               [&](const PropertyOverride& o) { return o.property == transition->property; });
        });
        const bool changedByBinding = std::any_of(bindings.begin(), bindings.end(), [&](const BindingRequest& b) {
            return b.property == transition->property;
        });
        if (!changedByState && !changedByBinding) {
            // The including file's styles may give it states.
            sink_.unresolved(Severity::Warning, t->site,
                             "transition of '" + std::string(transition->property->name) +
                                 "' has no effect: no state or binding of this <" + element.name + "> changes it",
                             "what triggers the transition of '" + std::string(transition->property->name) + "'");
        }
    }
    mergeTransitions(transitions, ownTransitions);

    if (!states.empty() || !transitions.empty() || !animations.empty()) {
        WidgetBehaviour& behaviour = tree_.behaviour.widgets[widget->key];
        behaviour.states = std::move(states);
        behaviour.transitions = std::move(transitions);
        behaviour.animations = std::move(animations);
    }
    return widget;
}

std::optional<MarkupAttribute> WidgetBuilder::textContent(const MarkupNode& element, const WidgetClass& kind) {
    const auto text = std::find_if(element.children.begin(), element.children.end(),
                                   [](const MarkupNode& child) { return child.kind == MarkupNode::Kind::Text; });
    if (text == element.children.end()) return std::nullopt;
    const Site site = contentSite(element, *text);
    if (!findProperty(kind, "text")) {
        sink_.error(site, "text is not allowed between the tags of <" + element.name +
                              ">: only an element with a text property (<label>, <button>, <text-field>) takes it");
        return std::nullopt;
    }
    if (element.attribute("text")) {
        sink_.error(site, "<" + element.name + "> has both a text attribute and text between its tags: keep one");
        return std::nullopt;
    }
    std::string joined;
    for (const MarkupNode& child : element.children) {
        if (child.kind == MarkupNode::Kind::Text) joined += " " + child.name;
    }
    return MarkupAttribute{"text", collapsedWhitespace(joined), site, site};
}

void WidgetBuilder::readChildren(const MarkupNode& element, Widget& widget, std::vector<StateOverrides>& states,
                                 std::vector<const MarkupNode*>& transitions, std::vector<Animation>& animations) {
    const PropertyReader reader{tree_.behaviour, sink_};
    bool reportedLeaf = false;
    std::vector<const MarkupNode*> templates;  // a list view's
    for (const MarkupNode& child : element.children) {
        if (!child.isElement()) continue;
        if (child.name == "state") {
            std::vector<const MarkupNode*> stateAnimations;
            std::optional<StateOverrides> state = readState(child, classOf(widget), reader, &stateAnimations);
            if (!state) continue;
            if (std::any_of(states.begin(), states.end(), [&](const StateOverrides& s) { return s.state == state->state; })) {
                sink_.error(child.site, "<" + element.name + "> has two <state name=\"" +
                                            std::string(interactionStateName(state->state)) + "\"> elements");
                continue;
            }
            for (const MarkupNode* node : stateAnimations) {
                std::optional<Animation> animation = readAnimation(*node, classOf(widget), names_, sink_);
                if (!animation) continue;
                if (const MarkupAttribute* running = node->attribute("running")) {
                    sink_.error(running->nameSite, "an <animation> inside a <state> runs while the state is on: it takes "
                                               "no 'running'");
                    continue;
                }
                animation->whileState = state->state;
                animation->running = false;  // until the state turns on (settleBehaviour turns on the first states)
                animations.push_back(std::move(*animation));
            }
            states.push_back(std::move(*state));
            continue;
        }
        if (child.name == "transition") {
            transitions.push_back(&child);
            continue;
        }
        if (child.name == "animation") {
            std::optional<Animation> animation = readAnimation(child, classOf(widget), names_, sink_);
            if (!animation) continue;
            if (animation->runningWhen && !templates_.empty() &&
                !bindRunningToRow(widget, *animation, animations.size(), *child.attribute("running"))) {
                continue;
            }
            animations.push_back(std::move(*animation));
            continue;
        }
        if (widget.kind == WidgetKind::Pages && child.name != "page") {
            sink_.error(child.site, "<pages> holds only <page> elements, not <" + child.name + ">");
            continue;
        }
        if (widget.kind == WidgetKind::ListView) {
            templates.push_back(&child);
            continue;
        }
        if (!widget.isContainer()) {
            if (!reportedLeaf) sink_.error(child.site, "<" + element.name + "> cannot contain elements");
            reportedLeaf = true;
            continue;
        }
        buildChild(child, widget);
    }
    if (widget.kind == WidgetKind::ListView) buildListView(element, widget, templates);
}

void WidgetBuilder::buildChild(const MarkupNode& element, Widget& parent) {
    if (element.name == "repeat") {
        buildRepeat(element, parent);
    } else if (std::unique_ptr<Widget> built = build(element)) {
        parent.children.push_back(std::move(built));
    }
}

// The list a <repeat>'s model names, or none after reporting why (nothing more when its declaration was wrong).
const ListDeclaration* WidgetBuilder::repeatedList(const MarkupAttribute& model, std::string_view element) {
    const std::string_view value = model.value;
    const std::optional<std::string> path =
        value.size() > 2 && value.front() == '{' && value.back() == '}' && isDataPath(value.substr(1, value.size() - 2))
            ? std::optional<std::string>(value.substr(1, value.size() - 2))
            : std::nullopt;
    if (!path) {
        reportInvalidValue(model, "expected a list as {path}, such as {library.tracks}", sink_);
        return nullptr;
    }
    if (const auto list = lists_.find(*path); list != lists_.end()) return list->second;
    const ResolvedName declared = names_.resolve(*path);
    if (declared.type) {
        sink_.error(model.valueSite, "'" + *path + "' is a value, not a list: <" + std::string(element) + "> " +
                                         (element == "repeat" ? "repeats" : "shows") + " the rows of a <list> in <data>");
        return nullptr;
    }
    if (declared.problem.empty()) return nullptr;  // its declaration was reported
    std::vector<std::string_view> paths;
    for (const auto& entry : lists_) paths.push_back(entry.first);
    const std::string hint = didYouMean(*path, paths);
    sink_.unresolved(Severity::Error, model.valueSite,
                     "unknown list '" + *path + "'" +
                         (hint.empty() ? "; declare it in <data> with <list name=\"" + *path + "\">" : hint),
                     "list '" + *path + "'");
    return nullptr;
}

// A <repeat> builds its one child once, as the template (RowTemplate) that each row of the list gets a copy of
// when the tree runs (widgets/repeat.h), and is declared where its rows go: in `parent`, after the children built
// so far.
void WidgetBuilder::buildRepeat(const MarkupNode& repeat, Widget& parent) {
    checkAttributes(repeat, sink_);
    checkNoText(repeat, sink_);
    const MarkupAttribute* model = requireAttribute(repeat, "model", sink_);
    const ListDeclaration* list = model ? repeatedList(*model, "repeat") : nullptr;
    std::vector<const MarkupNode*> children;
    for (const MarkupNode& child : repeat.children) {
        if (child.isElement()) children.push_back(&child);
    }
    std::shared_ptr<RowTemplate> row = buildTemplate(repeat, children, list);
    if (!row) return;
    RepeatDeclaration declaration{list->path, parent.key, parent.children.size(), std::move(row)};
    (templates_.empty() ? tree_.repeats : templates_.back()->repeats).push_back(std::move(declaration));
}

// A <list-view>'s one widget child is the template of its rows (widgets/list_view.h), built as a <repeat>'s is.
// A list view shows the rows of a template's row in no tree of its own, so it cannot be in a template.
void WidgetBuilder::buildListView(const MarkupNode& element, Widget& view, const std::vector<const MarkupNode*>& templates) {
    listViewSites_.emplace(view.key, element.site);
    const MarkupAttribute* model = requireAttribute(element, "model", sink_);
    const ListDeclaration* list = model ? repeatedList(*model, "list-view") : nullptr;
    if (!templates_.empty()) {
        sink_.error(element.site, "a <list-view> cannot be inside a <repeat>'s or another <list-view>'s template: put "
                                  "it beside the repeat, or show the inner rows with a <repeat>");
        return;
    }
    std::shared_ptr<RowTemplate> row = buildTemplate(element, templates, list);
    if (!row) return;
    tree_.listViewDeclarations.push_back({list->path, view.key, std::move(row)});
}

// The template of a <repeat> or <list-view>, `owner`, from its element children: one widget, built once with the
// row's names in scope, taking the keys, bindings and behaviours built for it out of the tree. None after
// reporting why (or when the list could not be read).
std::shared_ptr<RowTemplate> WidgetBuilder::buildTemplate(const MarkupNode& owner,
                                                          const std::vector<const MarkupNode*>& children,
                                                          const ListDeclaration* list) {
    const std::string name = "<" + owner.name + ">";
    if (children.empty()) {
        sink_.error(owner.site, name + " has no template: give it one widget, which each row of the list gets a copy of");
        return nullptr;
    }
    if (children.size() > 1) {
        sink_.error(children[1]->site, name + " takes one template, and this is a second: put the row's widgets in "
                                              "one <row>, <column> or <stack>");
    }
    auto row = std::make_shared<RowTemplate>();
    const WidgetKey firstKey = static_cast<WidgetKey>(widgetCount_ + 1);
    const std::size_t bindingsBefore = tree_.behaviour.bindings.size();
    templates_.push_back(row.get());
    names_.enterRow(list ? &list->fields : nullptr);
    rows_.push_back(list);
    std::unique_ptr<Widget> built = build(*children.front());
    templates_.pop_back();
    names_.leaveRow();
    rows_.pop_back();

    std::vector<Binding>& bindings = tree_.behaviour.bindings;
    row->dataBindings.assign(bindings.begin() + static_cast<std::ptrdiff_t>(bindingsBefore), bindings.end());
    bindings.resize(bindingsBefore);
    row->firstKey = firstKey;
    row->keyCount = widgetCount_ + 1 - firstKey;
    for (WidgetKey key = firstKey; key < firstKey + row->keyCount; ++key) {
        if (auto found = tree_.behaviour.widgets.extract(key)) row->behaviours.insert(std::move(found));
    }
    if (!built || !list || children.size() > 1) return nullptr;
    row->prototype = std::move(built);
    return row;
}

namespace {

// Whether a child's extent along one axis is known before its content is: pixels, or a share of a parent whose
// extent is known and that hands its children a share of it (a scroll view's content along the axes it scrolls,
// and a grid's rows, are as large as what they hold).
bool extentIsDefinite(const Length& length, const Widget& parent, bool parentDefinite, bool vertical) {
    switch (length.unit) {
        case Length::Unit::Pixels: return true;
        case Length::Unit::Auto: return false;
        case Length::Unit::Percent:
        case Length::Unit::Fill: {
            const bool scrolled = parent.kind == WidgetKind::ScrollView &&
                                  (vertical ? parent.scroll.scrollsY() : parent.scroll.scrollsX());
            return parentDefinite && !scrolled && !(vertical && parent.kind == WidgetKind::Grid);
        }
    }
    return false;
}

}  // namespace

void WidgetBuilder::checkListViewSizes(const Widget& root) {
    const auto visit = [&](const auto& self, const Widget& widget, bool definiteWidth, bool definiteHeight) -> void {
        for (const auto& child : widget.children) {
            const bool width = extentIsDefinite(child->width, widget, definiteWidth, false);
            const bool height = extentIsDefinite(child->height, widget, definiteHeight, true);
            const auto site = listViewSites_.find(child->key);
            const auto report = [&](const Length& length, const std::string& extent) {
                sink_.error(site->second,
                            length.unit == Length::Unit::Auto
                                ? "<list-view> has no " + extent + ": it shows as many rows as its " + extent +
                                      " holds; give it " + extent + "=\"N\", a percentage or fill"
                                : "<list-view> takes its " + extent + " from a container whose " + extent +
                                      " comes from its content: give the list view a " + extent +
                                      " in pixels, or the container one");
            };
            if (site != listViewSites_.end() && !height) report(child->height, "height");
            if (site != listViewSites_.end() && !width) report(child->width, "width");
            self(self, *child, width, height);
        }
    };
    visit(visit, root, true, true);
}

// A binding that reads the row (item.FIELD, item.index) belongs to the template being built, whose rows each
// evaluate it with their own values; any other follows the data model.
// Page names are unique among their <pages>, and a `current` written out names one of them; a bound one is
// checked as it changes (widgets/pages.h keeps the page shown before).
void WidgetBuilder::checkPages(const MarkupNode& element, const Widget& pages) {
    std::vector<std::string_view> names;
    std::size_t page = 0;
    for (const MarkupNode& child : element.children) {
        if (!child.isElement() || child.name != "page") continue;
        if (page >= pages.children.size()) break;
        const std::string& name = pages.children[page++]->pageName;
        if (std::find(names.begin(), names.end(), name) != names.end()) {
            const MarkupAttribute* attribute = child.attribute("name");
            sink_.error(attribute ? attribute->valueSite : child.site, "<pages> has two pages named '" + name + "'");
        }
        names.push_back(name);
    }
    const MarkupAttribute* current = element.attribute("current");
    if (!current || current->value.find('{') != std::string::npos) return;
    if (std::find(names.begin(), names.end(), current->value) != names.end()) return;
    sink_.error(current->valueSite, "current='" + current->value + "' names no <page> of this <pages>" +
                                        didYouMean(current->value, names));
}

void WidgetBuilder::bind(Widget& widget, const BindingRequest& request) {
    const bool twoWay = isTwoWay(widget, *request.property);
    std::optional<Expression> value =
        compileBinding(*request.attribute, *request.property, elementName(classOf(widget)), twoWay, names_, sink_);
    if (!value) return;
    const auto readsRow = std::count_if(value->inputs.begin(), value->inputs.end(),
                                        [](const std::string& input) { return isRowPath(input); });
    if (readsRow == 0) {
        std::string path = value->plainPath().value_or(request.attribute->value);
        tree_.behaviour.bindings.push_back(
            {widget.key, request.property, std::move(path), std::make_shared<const Expression>(std::move(*value)), twoWay});
        return;
    }
    if (static_cast<std::size_t>(readsRow) != value->inputs.size()) {
        sink_.error(request.attribute->valueSite, std::string(kReadsRowAndData));
        return;
    }
    // A template whose list could not be read (already reported) has no fields to bind to.
    if (rows_.empty() || rows_.back() == nullptr) return;
    ItemBinding binding{widget.key, request.property, std::nullopt, nullptr, {}};
    for (const std::string& input : value->inputs) binding.inputs.push_back(*rowInput(input, rows_.back()->fields));
    binding.value = std::make_shared<const Expression>(std::move(*value));
    RowTemplate& row = *templates_.back();
    row.showsIndex = row.showsIndex || binding.readsIndex();
    row.itemBindings.push_back(std::move(binding));
}

// A bound `running` in a <repeat>'s or <list-view>'s template: one that reads the row (item.*) becomes an item
// binding of animation `index`, so that each row's follows its own item; one that reads data only stays with the
// animation, and each row follows the data (instantiateRow). False after reporting one that reads both.
bool WidgetBuilder::bindRunningToRow(const Widget& widget, Animation& animation, std::size_t index,
                                     const MarkupAttribute& running) {
    const std::vector<std::string>& inputs = animation.runningWhen->inputs;
    const auto readsRow = std::count_if(inputs.begin(), inputs.end(), [](const std::string& input) { return isRowPath(input); });
    if (readsRow == 0) return true;
    if (static_cast<std::size_t>(readsRow) != inputs.size()) {
        sink_.error(running.valueSite, std::string(kReadsRowAndData));
        return false;
    }
    // A template whose list could not be read (already reported) has no fields to bind to.
    if (rows_.empty() || rows_.back() == nullptr) return false;
    ItemBinding binding{widget.key, nullptr, index, std::move(animation.runningWhen), {}};
    for (const std::string& input : binding.value->inputs) binding.inputs.push_back(*rowInput(input, rows_.back()->fields));
    RowTemplate& row = *templates_.back();
    row.showsIndex = row.showsIndex || binding.readsIndex();
    row.itemBindings.push_back(std::move(binding));
    return true;
}

// on-click="set(PATH, VALUE)": PATH a declared data path, VALUE an expression of its type over data, each
// problem reported at its column.
void WidgetBuilder::readSetAction(const MarkupAttribute& a, const Widget& widget, std::string_view event) {
    constexpr std::string_view kOpen = "set(";
    const std::string_view text = a.value;
    const std::size_t comma = text.find(',');
    if (!text.ends_with(')') || comma == std::string_view::npos) {
        reportInvalidValue(a, "expected set(PATH, VALUE), such as set(nav.page, 'settings')", sink_);
        return;
    }
    if (!templates_.empty()) {
        sink_.error(a.valueSite, "set(...) in a <repeat>'s template is not supported: every row would write the same "
                                 "data; name a handler registered from C++");
        return;
    }
    const std::string_view written = text.substr(kOpen.size(), comma - kOpen.size());
    const std::string path(trimmed(written));
    const Site pathSite = siteInValue(a, kOpen.size() + written.find_first_not_of(' '));
    const ResolvedName declared = isDataPath(path) && !isRowPath(path) ? names_.resolve(path) : ResolvedName{};
    if (!declared.type) {
        if (!declared.problem.empty()) {
            sink_.unresolved(Severity::Error, pathSite, declared.problem, "data '" + path + "'");
        } else if (!isDataPath(path) || isRowPath(path)) {
            sink_.error(pathSite, "set(...) writes declared data: expected a data path such as nav.page, not '" + path + "'");
        }
        return;
    }
    // The value is read as one braced expression, so that every column it reports is found again in the attribute.
    const std::size_t valueStart = comma + 1;
    const std::string expression = "{" + std::string(text.substr(valueStart, text.size() - 1 - valueStart)) + "}";
    std::variant<Expression, ExpressionProblem> compiled =
        compileBindingValue(expression, false, [&](std::string_view name) { return names_.resolve(name); });
    if (const ExpressionProblem* problem = std::get_if<ExpressionProblem>(&compiled)) {
        if (problem->message.empty()) return;
        const Site site = siteInValue(a, valueStart + (problem->offset > 0 ? problem->offset - 1 : 0));
        // The closing brace the parser saw is the author's ')'.
        std::string message = problem->message;
        if (const std::size_t brace = message.find("'}'"); brace != std::string::npos && problem->offset + 1 == expression.size()) {
            message.replace(brace, 3, "')'");
        }
        if (problem->name.empty()) {
            sink_.error(site, message);
        } else {
            sink_.unresolved(Severity::Error, site, message, "data '" + problem->name + "'");
        }
        return;
    }
    Expression& value = std::get<Expression>(compiled);
    if (value.type() != *declared.type) {
        sink_.error(siteInValue(a, valueStart + text.substr(valueStart).find_first_not_of(' ')),
                    "set(" + path + ", ...) gives " + describeType(value.type()) + ", and '" + path + "' is " +
                        describeType(*declared.type));
        return;
    }
    tree_.behaviour.setActions.push_back(
        {widget.key, event, path, std::make_shared<const Expression>(std::move(value))});
}

// A picture is read when it is first drawn, and one that cannot be read is drawn as nothing; so that a typo shows
// before that, the file must exist now (resolved as the renderer resolves it, against the UI file). A missing src
// and a missing file are warnings: the UI still runs, with the backplate a material asks for. A bound src is the
// data's to decide. The place goes with the widget, for the renderer's message if the file cannot be read.
void WidgetBuilder::checkPicture(const MarkupNode& element, Widget& widget, bool bound) {
    const MarkupAttribute* src = element.attribute("src");
    const Site site = src ? src->valueSite : element.site;
    widget.sourcePlace = describeSite(site);
    if (bound) return;
    if (widget.source.empty()) {
        sink_.warning(site, src ? "empty 'src' on <image>: it draws no picture"
                                : "missing attribute 'src' on <image>: it draws no picture");
        return;
    }
    const std::filesystem::path path = widgetFilePath(std::filesystem::path(tree_.sourcePath).parent_path(), widget.source);
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        sink_.warning(site, "image '" + widget.source + "' not found" + lookedFor(path));
    }
}

bool WidgetBuilder::checkGlassGroupMember(const MarkupNode& element, const Widget& widget) {
    if (glassGroups_.empty() || !widget.drawsSurface) return false;
    const std::optional<Material> material = tree_.behaviour.materials.find(widget.materialName);
    if (!material) return false;  // bound, or reported as unknown
    GlassGroupBuild& group = glassGroups_.back();
    const std::string where = "<" + element.name + "> in a <glass-group> is '" + widget.materialName + "'";
    if (material->transmission <= 0.0f) {
        if (group.glassAround == 0) {
            sink_.warning(element.site, where + ", not glass: it is drawn on its own, not merged with the group's glass");
        }
        return false;
    }
    if (group.firstGlass.empty()) {
        group.firstGlass = widget.materialName;
    } else if (widget.materialName != group.firstGlass) {
        sink_.warning(element.site, where + ": the group's merged glass is drawn in its first glass's material, '" +
                                        group.firstGlass + "'");
    }
    return true;
}

// A material attribute on a widget that draws no lit surface shades nothing: the author meant the surface of
// another widget (the one a label lies on), or forgot the container's material. A material that a binding or a
// state gives the widget later may give it one.
void WidgetBuilder::checkMaterialAttributes(const MarkupNode& element, const Widget& widget, const WidgetClass& kind,
                                            bool materialLater) {
    if (widget.shadesSurface() || materialLater) return;
    const bool canHaveOne = kind != WidgetKind::Label && kind != WidgetKind::Spacer;
    const std::string why = canHaveOne ? "this <" + element.name + "> names no material, so it draws no lit surface"
                                       : "a <" + element.name + "> draws no lit surface; set it on the widget it lies on";
    for (const MarkupAttribute& a : element.attributes) {
        const PropertyDescriptor* property = findProperty(kind, a.name);
        if (property && shadesMaterial(*property)) sink_.warning(a.nameSite, "'" + a.name + "' has no effect: " + why);
    }
}

void WidgetBuilder::claimId(const MarkupNode& element, const MarkupAttribute& attribute) {
    if (attribute.value.empty()) return;
    if (!templates_.empty()) {
        sink_.error(attribute.valueSite, "an id names one widget, and every row of a <repeat> gets a copy of this "
                                         "one: give it a class, and bind what differs to {item.FIELD}");
        return;
    }
    const auto [first, claimed] = ids_.emplace(attribute.value, attribute.valueSite);
    if (claimed) return;
    if (!element.fromComponent.empty() && !attribute.fromArgument) {
        sink_.error(element.instanceSite, "duplicate id '" + attribute.value + "': every <" + element.fromComponent +
                                              "> gets this id from its component; pass the id as a parameter");
        return;
    }
    sink_.error(attribute.valueSite, "duplicate id '" + attribute.value + "'",
                {{first->second, "the first widget with id '" + attribute.value + "' is here"}});
}

}  // namespace glint::markup
