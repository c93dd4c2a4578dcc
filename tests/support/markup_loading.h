#pragma once
// Loading markup in tests through the public API: a UI that must load without any diagnostic, and the printed
// diagnostics of one that must not load.
#include <glint/Diagnostic.h>
#include <glint/Ui.h>
#include <glint/WidgetType.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace glint::test {

// `name` is the file name diagnostics print. Every diagnostic, warnings too, fails the test.
inline std::unique_ptr<Ui> loadClean(const std::string& markup, const std::string& name, const WidgetRegistry& types = {}) {
    UiLoadResult loaded = Ui::loadString(markup, name, types);
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    return std::move(loaded.ui);
}

// The diagnostics, one printed per line; the test fails if the markup loads.
inline std::string loadErrors(const std::string& markup, const std::string& name, const WidgetRegistry& types = {}) {
    UiLoadResult loaded = Ui::loadString(markup, name, types);
    EXPECT_FALSE(loaded.ui);
    std::string text;
    for (const Diagnostic& d : loaded.diagnostics) text += formatDiagnostic(d) + "\n";
    return text;
}

}  // namespace glint::test
