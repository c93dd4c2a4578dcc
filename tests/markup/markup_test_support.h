#pragma once
// What the markup tests share: loading text, printing diagnostics as an author sees them, scratch files, and a
// dump of a built tree through the property table, so that two trees compare property by property.
#include <glint/Ui.h>

#include "test_paths.h"

#include <gtest/gtest.h>
#include "widgets/properties.h"
#include "markup/ui_internals.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace glint::test {

inline UiLoadResult loadMarkup(const std::string& text, const std::string& fileName = "case.xml") {
    return Ui::loadString(text, fileName);
}

// Every diagnostic as `glint lint` prints it, printed to the test log as well.
inline std::string printed(const std::vector<Diagnostic>& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d);
    std::printf("%s", out.c_str());
    return out;
}

// Loads markup that must compile without a single diagnostic; any diagnostic fails the test and is printed.
inline std::unique_ptr<Ui> loadClean(const std::string& markup) {
    UiLoadResult result = loadMarkup(markup);
    EXPECT_TRUE(result.diagnostics.empty()) << printed(result.diagnostics);
    return std::move(result.ui);
}

// An empty folder for one test's files under the build tree.
inline std::filesystem::path scratchFolder(const std::string& name) {
    const std::filesystem::path folder = std::filesystem::path(outputPath("markup/" + name + "/x")).parent_path();
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline std::string writeText(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

inline std::optional<std::string> readFile(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return std::nullopt;
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

inline Widget* findWidget(Widget& root, std::string_view id) {
    if (root.id == id) return &root;
    for (auto& child : root.children) {
        if (Widget* found = findWidget(*child, id)) return found;
    }
    return nullptr;
}

inline Widget& widgetById(Widget& root, std::string_view id) {
    Widget* found = findWidget(root, id);
    if (!found) throw std::out_of_range("no widget with id '" + std::string(id) + "'");
    return *found;
}

inline std::string describeValue(const PropertyValue& value) {
    std::ostringstream out;
    out.precision(6);
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, Length>) {
                out << static_cast<int>(v.unit) << ":" << v.value;
            } else if constexpr (std::is_same_v<T, glm::vec4>) {
                out << v.r << "," << v.g << "," << v.b << "," << v.a;
            } else {
                out << v;
            }
        },
        value);
    return out.str();
}

inline void dumpWidget(const Widget& widget, int depth, std::ostringstream& out) {
    out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << elementName(widget.kind);
    for (std::string_view name : propertyNames(widget.kind)) {
        out << " " << name << "=" << describeValue(findProperty(widget.kind, name)->get(widget));
    }
    const Material& m = widget.material;
    out << " | albedo=" << m.albedo.r << "," << m.albedo.g << "," << m.albedo.b << " f0=" << m.specularColor.r << ","
        << m.specularColor.g << "," << m.specularColor.b << " roughness=" << m.roughness << " metallic=" << m.metallic
        << " transmission=" << m.transmission << " frost=" << m.frost << " bump=" << m.bumpMapPath << ":" << m.bumpDepth
        << "\n";
    for (const auto& child : widget.children) dumpWidget(*child, depth + 1, out);
}

// The whole tree: <ui> values, every widget's properties and material, and the behaviour markup gave it.
inline std::string dumpTree(const UiTree& tree) {
    std::ostringstream out;
    out << "ui " << tree.declaredSize.width << "x" << tree.declaredSize.height << " background=" << tree.background.r
        << "," << tree.background.g << "," << tree.background.b << " viewer=" << tree.viewerDistance
        << " lighting=" << tree.lighting.source << "," << tree.lighting.exposureEv << ","
        << static_cast<int>(tree.lighting.toneMap) << "\n";
    dumpWidget(tree.root, 0, out);
    for (const DataDeclaration& d : tree.behaviour.data) out << "data " << d.path << " type=" << d.initial.index() << "\n";
    for (const Binding& b : tree.behaviour.bindings) {
        out << "binding " << tree.widgets.find(b.widget)->id << "." << b.property->name << " <- " << b.path << (b.twoWay ? " two-way" : "")
            << "\n";
    }
    std::vector<std::string> behaviours;
    for (const auto& [key, behaviour] : tree.behaviour.widgets) {
        std::ostringstream line;
        line << "behaviour " << tree.widgets.find(key)->id << " states=" << behaviour.states.size();
        for (const StateOverrides& s : behaviour.states) line << " " << interactionStateName(s.state) << ":" << s.overrides.size();
        line << " transitions=" << behaviour.transitions.size();
        for (const Transition& t : behaviour.transitions) line << " " << t.property->name << ":" << t.durationSeconds;
        behaviours.push_back(line.str());
    }
    std::sort(behaviours.begin(), behaviours.end());
    for (const std::string& line : behaviours) out << line << "\n";
    return out.str();
}

}  // namespace glint::test
