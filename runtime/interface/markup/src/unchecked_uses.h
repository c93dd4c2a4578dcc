#pragma once
// What a failed <import plugin> leaves behind: the elements its plugin would have provided are unknown, and each
// use of one would be an error of its own after the one at the import. While an import has failed, a use of an
// unknown element that is close to no known one (no "did you mean") is counted here instead, and the count becomes
// one note at the first failed import.
#include "markup/diagnostic_sink.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint::markup {

class UncheckedUses {
public:
    void importFailed(Site import);
    // Counts a use of the unknown element `element` (a widget, a style's selector) when an import failed: true when
    // counted, false when it is to be reported as it would be without imports.
    bool take(std::string_view element);
    // The note at the first failed import: "3 uses of elements the plugin would have provided are not checked
    // (<level-meter>)"; none when nothing was counted.
    void report(DiagnosticSink& sink) const;

private:
    std::optional<Site> firstFailed_;
    int failedImports_ = 0;
    int uses_ = 0;
    std::vector<std::string> elements_;  // each counted element once, in the order first used
};

}  // namespace glint::markup
