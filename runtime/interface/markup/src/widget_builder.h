#pragma once
// Widget elements (and component instances) to widgets: defaults, then matching styles, then the element's own
// attributes, all through the property table; bindings, states and transitions go to the tree's behaviour.
#include "binding_names.h"
#include "components.h"
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "property_reader.h"
#include "style_rules.h"
#include "unchecked_uses.h"
#include "widgets/data_model.h"
#include "widgets/repeat.h"
#include "widgets/ui_tree.h"

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace glint::markup {

class WidgetBuilder {
public:
    // `misdeclaredData`: paths whose <value> was reported as wrong, which bindings may name without a second error.
    // `unchecked` counts the uses of unknown elements a failed import would have provided, instead of each an error.
    WidgetBuilder(UiTree& tree, DiagnosticSink& sink, const ComponentLibrary& components, const StyleSheet& styles,
                  const std::set<std::string, std::less<>>& misdeclaredData, UncheckedUses& unchecked);

    // A widget for the element, or nothing after reporting why.
    std::unique_ptr<Widget> build(const MarkupNode& element);
    // The element as a child of `parent`: a widget it holds, or a <repeat> whose rows it will hold.
    void buildChild(const MarkupNode& element, Widget& parent);
    // A <list-view> shows as many rows as its size holds: each built under `root` must have a width and a height
    // that do not come from its content, in containers whose sizes do not either.
    void checkListViewSizes(const Widget& root);
    // The last key a widget was given, template widgets' included.
    WidgetKey lastKey() const { return static_cast<WidgetKey>(widgetCount_); }

private:
    void buildRepeat(const MarkupNode& repeat, Widget& parent);
    void buildListView(const MarkupNode& element, Widget& view, const std::vector<const MarkupNode*>& templates);
    const ListDeclaration* repeatedList(const MarkupAttribute& model, std::string_view element);
    std::shared_ptr<RowTemplate> buildTemplate(const MarkupNode& owner, const std::vector<const MarkupNode*>& children,
                                               const ListDeclaration* list);
    std::unique_ptr<Widget> buildInstance(const MarkupNode& instance);
    std::unique_ptr<Widget> buildWidget(const MarkupNode& element, const WidgetClass& kind);
    // The text between the element's tags as a text attribute, or nothing (after reporting it where the element
    // has no text property or also has the attribute).
    std::optional<MarkupAttribute> textContent(const MarkupNode& element, const WidgetClass& kind);
    void readChildren(const MarkupNode& element, Widget& widget, std::vector<StateOverrides>& states,
                      std::vector<const MarkupNode*>& transitions, std::vector<Animation>& animations);
    void checkPages(const MarkupNode& element, const Widget& pages);
    void bind(Widget& widget, const BindingRequest& request);
    bool bindRunningToRow(const Widget& widget, Animation& animation, std::size_t index, const MarkupAttribute& running);
    void readSetAction(const MarkupAttribute& attribute, const Widget& widget, std::string_view event);
    void checkPicture(const MarkupNode& element, Widget& widget, bool bound);
    void checkMaterialAttributes(const MarkupNode& element, const Widget& widget, const WidgetClass& kind,
                                 bool materialLater);
    void claimId(const MarkupNode& element, const MarkupAttribute& attribute);
    // Whether the widget's surface is glass that a <glass-group> around it merges; warns at an opaque surface in a
    // group that lies on none of its glass (content on a glass tile, a toggle say, is no mistake), and at glass of
    // another material than the group's first, which the merged glass does not show.
    bool checkGlassGroupMember(const MarkupNode& element, const Widget& widget);
    void reportMisplaced(const MarkupNode& element);

    UiTree& tree_;
    DiagnosticSink& sink_;
    const ComponentLibrary& components_;
    const StyleSheet& styles_;
    UncheckedUses& unchecked_;
    BindingNames names_;
    std::map<std::string, const ListDeclaration*, std::less<>> lists_;
    // The <repeat> templates being built, innermost last, and the lists whose rows they show (null: a list that
    // could not be read).
    std::vector<RowTemplate*> templates_;
    std::vector<const ListDeclaration*> rows_;
    std::map<WidgetKey, Site> listViewSites_;  // each <list-view> built, for checkListViewSizes
    // Each <glass-group> being built, innermost last: how many of the widgets being built inside it are its glass,
    // and the material of its first glass, which the merged glass is drawn in.
    struct GlassGroupBuild {
        int glassAround = 0;
        std::string firstGlass;
    };
    std::vector<GlassGroupBuild> glassGroups_;
    std::map<std::string, Site, std::less<>> ids_;  // each id where it was first given
    std::vector<std::string> instancing_;  // the components being expanded, outermost first
    std::size_t widgetCount_ = 0;
    bool tooMany_ = false;
};

}  // namespace glint::markup
