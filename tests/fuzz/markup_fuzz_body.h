#pragma once
// One fuzz input through the whole markup compiler, then through the runtime the tree drives (states,
// transitions, events, user input) and through the formatter. Besides crashes and sanitizer reports it checks
// two properties: every diagnostic points inside its file, and formatting reaches a fixed point at once.
// Shared by the libFuzzer target (markup_fuzz.cpp) and the regression test that replays kept inputs.
#include "tests/fuzz/fuzz_check.h"

#include "markup/include_expander.h"
#include "markup/markup_formatter.h"
#include "markup/ui_compiler.h"
#include "widgets/custom_widget_type.h"
#include "widgets/bindings.h"
#include "widgets/events.h"
#include "widgets/pages.h"
#include "widgets/text_field.h"
#include "widgets/transitions.h"
#include "widgets/widget_states.h"

#include <map>

namespace glint::fuzz {

// Includes read from this table, never from disk: the fuzzer reaches fragments, components from fragments and
// include cycles without touching the file system.
inline std::optional<std::string> readFuzzFile(const std::string& path) {
    static const std::map<std::string, std::string> files = {
        {"fragment.xml", "<ui-fragment><component name=\"F\"><param name=\"p\" default=\"0.5\"/>"
                         "<button opacity=\"{p}\"><slot/></button></component></ui-fragment>"},
        {"cycle.xml", "<ui-fragment><include src=\"cycle.xml\"/></ui-fragment>"},
        {"broken.xml", "<ui-fragment><row></ui-fragment>"},
    };
    const auto found = files.find(path);
    if (found == files.end()) return std::nullopt;
    return found->second;
}

// Widget types as an application registers them, so that the fuzzer reaches custom elements, their declared
// properties in styles, states and bindings, a drag (<dial value label accent lit>) and children (<card>).
inline const glint::WidgetRegistry& fuzzWidgetTypes() {
    static const glint::WidgetRegistry types = [] {
        glint::WidgetRegistry registry;
        (void)registry.add(glint::WidgetType::Builder("dial")
                               .number("value", 0.5, 0.0, 1.0)
                               .text("label", "")
                               .color("accent", {1.0f, 0.5f, 0.0f, 1.0f})
                               .boolean("lit", false)
                               .drag("value", glint::DragAxis::Rotary)
                               .draw([](const glint::WidgetInstance&, glint::WidgetCanvas&) {})
                               .build()
                               .value());
        (void)registry.add(glint::WidgetType::Builder("card")
                               .children()
                               .draw([](const glint::WidgetInstance&, glint::WidgetCanvas&) {})
                               .build()
                               .value());
        return registry;
    }();
    return types;
}

// <import plugin> is answered from this table, never by loading a library: a plugin with a widget type,
// materials and sample data, one whose type clashes with it, one whose materials are malformed, one whose
// registration fails and one whose types take the names of markup elements that are not widgets; any other name
// is not found.
inline glint::Result<glint::Plugin> importFuzzPlugin(const std::string& named, const std::string&) {
    const auto meter = [](std::string element) {
        return glint::WidgetType::Builder(std::move(element))
            .number("value", 0.0, 0.0, 1.0)
            .number("segments", 10, 1, 64)
            .drag("value", glint::DragAxis::Horizontal)
            .draw([](const glint::WidgetInstance&, glint::WidgetCanvas&) {})
            .build();
    };
    if (named == "meters" || named == "gauges") {
        return glint::Plugin::define(named, [&](glint::PluginRegistrar& registrar) {
            registrar.widgetType(meter("level-meter"));
            registrar.materials(R"(<material name="meter-pad" extends="plastic" roughness="0.3"/>)");
            registrar.sampleData("player.volume", "0.6");
        });
    }
    if (named == "broken") {
        return glint::Plugin::define(named, [](glint::PluginRegistrar& registrar) {
            registrar.materials(R"(<material name="pad" roughness="2"/><material)");
        });
    }
    if (named == "reserved") {
        return glint::Plugin::define(named, [&](glint::PluginRegistrar& registrar) {
            registrar.widgetType(meter("repeat"));
            registrar.widgetType(meter("item"));
        });
    }
    if (named == "builtin") {
        return glint::Plugin::define(named, [&](glint::PluginRegistrar& registrar) { registrar.widgetType(meter("slider")); });
    }
    return glint::Error{"plugin '" + named + "' not found (the fuzzer loads no library)"};
}

// A text input sequence the input itself writes: the placeholder typed, then each of its bytes read as a key with
// modifiers (so a seed's placeholder is a script of edits: word jumps, selections, cuts, pastes, max-length cuts),
// a press and a drag where its bytes say, the text typed again, and the frame's draw list.
inline void typeInto(glint::UiTree& tree, glint::Widget& field) {
    constexpr int kKeys = static_cast<int>(glint::Key::Z) + 1;
    tree.input.focused = &field;
    glint::textFieldText(tree, field, field.placeholder);
    for (const char c : field.placeholder) {
        const int byte = static_cast<unsigned char>(c);
        const auto modifiers = static_cast<glint::KeyModifiers>((byte / kKeys) % 4);  // none, Shift, Control, both
        glint::textFieldKey(tree, field, {static_cast<glint::Key>(byte % kKeys), modifiers});
        glint::pressTextField(tree, field, field.frame.x + static_cast<float>(byte));
        glint::dragTextField(tree, field, field.frame.x + static_cast<float>(255 - byte));
    }
    const std::string again = field.text;
    glint::textFieldText(tree, field, again);
    std::vector<glint::DrawCommand> commands;
    glint::collectDrawList(tree, commands);
    tree.input.focused = nullptr;
}

inline void exercise(glint::UiTree& tree, glint::Widget& widget) {
    for (const std::string_view state : glint::interactionStateNames()) glint::setInteractionState(tree, widget, state, true);
    glint::advanceTime(tree, 0.05);
    glint::dispatch(tree, widget, "click");
    if (widget.kind == glint::WidgetKind::Slider) glint::applyUserInput(tree, widget, "value", 0.25f);
    if (widget.kind == glint::WidgetKind::Toggle) glint::applyUserInput(tree, widget, "checked", true);
    if (widget.customType) glint::applyUserInput(tree, widget, "value", 2.0f);  // past its range: held in it
    if (glint::isTextField(widget)) typeInto(tree, widget);
    for (const std::string_view state : glint::interactionStateNames()) glint::setInteractionState(tree, widget, state, false);
    for (auto& child : widget.children) exercise(tree, *child);
}

inline void fuzzMarkupOnce(const std::string& text) {
    std::size_t lines = 1;
    for (const char c : text) lines += c == '\n' ? 1 : 0;

    const auto checkDiagnostics = [&](const std::vector<glint::Diagnostic>& diagnostics) {
        for (const glint::Diagnostic& d : diagnostics) {
            if (d.file == "fuzz.xml") check(d.line >= 1 && static_cast<std::size_t>(d.line) <= lines, "line inside the file");
            check(d.column >= 1, "a column");
            (void)glint::formatDiagnostic(d);
        }
    };
    // As `glint lint` reads it: a <ui-fragment> checked alone.
    std::vector<glint::Diagnostic> linted;
    const bool lintedTree = glint::markup::compileUi("fuzz.xml", text, readFuzzFile, fuzzWidgetTypes(), linted,
                                                     glint::markup::Fragments::CheckAlone, importFuzzPlugin) != nullptr;
    check(lintedTree != glint::hasErrors(linted), "a linted tree exactly when there is no error");
    checkDiagnostics(linted);

    std::vector<glint::Diagnostic> diagnostics;
    std::unique_ptr<glint::UiTree> tree = glint::markup::compileUi(
        "fuzz.xml", text, readFuzzFile, fuzzWidgetTypes(), diagnostics, glint::markup::Fragments::Refuse, importFuzzPlugin);
    check(!tree == glint::hasErrors(diagnostics), "a tree exactly when there is no error");
    checkDiagnostics(diagnostics);
    if (tree) {
        glint::connectBindings(*tree);
        tree->behaviour.handlers->registerHandler("h", [](const glint::Event&) {});
        exercise(*tree, tree->root);
        glint::advanceTime(*tree, 10.0);
        glint::advancePages(*tree, 10.0);
    }

    std::vector<glint::Diagnostic> formatDiagnostics;
    if (const std::optional<std::string> once = glint::markup::formatMarkupText("fuzz.xml", text, formatDiagnostics)) {
        const std::optional<std::string> twice = glint::markup::formatMarkupText("fuzz.xml", *once, formatDiagnostics);
        check(twice.has_value(), "formatted markup parses");
        check(*twice == *once, "formatting is idempotent");
    }
}

}  // namespace glint::fuzz
