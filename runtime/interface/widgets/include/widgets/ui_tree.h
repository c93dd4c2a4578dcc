#pragma once
// What a loaded UI holds: the declared root size, the background, the lighting declaration and the widgets. Each
// part of the runtime is handed the parts it uses (EventContext, StateContext, AnimationContext, BindingContext,
// a TextMeasurer), which the tree gives (ui_tree.cpp).
#include <glint/Clipboard.h>
#include <glint/Diagnostic.h>
#include <glint/Ui.h>

#include "widgets/frame_budget.h"
#include "widgets/input.h"
#include "widgets/list_view.h"
#include "widgets/repeat.h"
#include "widgets/text_measurer.h"
#include "widgets/ui_behaviour.h"
#include "widgets/widget.h"
#include "widgets/widget_index.h"

#include <glm/vec3.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct UiTree {
    std::string sourcePath;
    std::vector<std::string> sourceFiles;  // what Ui::sourceFiles reports
    PixelSize declaredSize{640, 360};  // in UI units
    ScalePolicy scalePolicy = ScalePolicy::Device;
    glm::vec3 background{0.0f};  // linear radiance behind every widget
    LightingDeclaration lighting;
    DisplayDeclaration display;
    FrameBudget frameBudget;  // the step glass is at against display.frameBudgetSeconds
    // Distance of the eye from the screen in UI pixels; 0 picks 2.5 times the larger side of the UI.
    float viewerDistance = 0.0f;
    Widget root;  // a Stack covering the whole UI
    // Where each widget's element is written, as a diagnostic there names it (its message empty): what a warning
    // about the laid-out widget (overflow.h) points at. A <repeat>'s rows have none.
    std::map<WidgetKey, Diagnostic> widgetPlaces;
    WidgetIndex widgets;    // every widget under root by its key, once the tree is built
    UiBehaviour behaviour;  // materials, data, bindings, handlers, states and transitions
    // What Ui::loadFile was given, which reload() compiles with again; behaviour.widgetTypes holds these types and
    // those of the imported plugins.
    WidgetRegistry programWidgetTypes;
    PluginImports pluginImports;
    std::vector<Plugin> plugins;  // what the markup imported (Ui::plugins)
    InputState input;       // hover, press, focus and drag (runtime/interface/widgets/include/widgets/input.h)
    std::shared_ptr<const TextMeasurer> text = bundledTextMeasurer();  // what layout measures labels with
    // Where a text field's cut and copy put text and its paste takes it (Ui::setClipboard); a reload keeps it.
    std::shared_ptr<Clipboard> clipboard = std::make_shared<MemoryClipboard>();
    // The framebuffer and device pixel ratio Ui::layout last placed the widgets for, and the transform it chose;
    // none before the first.
    struct LaidOut {
        PixelSize framebuffer;
        float devicePixelRatio = 1.0f;
        UiTransform transform;
    };
    std::optional<LaidOut> laidOut;
    std::vector<RepeatDeclaration> repeats;  // the <repeat>s outside any template, in source order
    // Their rows, following the lists; last, so that they let go of the model before the rest of the tree goes.
    std::vector<std::unique_ptr<Repeater>> repeaters;
    std::vector<ListViewDeclaration> listViewDeclarations;  // the <list-view>s, in source order
    std::vector<std::unique_ptr<ListView>> listViews;        // their rows, following the lists (as repeaters do)
};

// Declares the tree's <data> in its model (values and the rows of lists already there are kept), shows every bound value and keeps
// the bound properties following the model until the tree is destroyed; fills each <repeat> with its rows.
void connectBindings(UiTree& tree);

}  // namespace glint
