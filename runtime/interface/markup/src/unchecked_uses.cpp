#include "unchecked_uses.h"

#include <algorithm>

namespace glint::markup {

void UncheckedUses::importFailed(Site import) {
    if (!firstFailed_) firstFailed_ = import;
    ++failedImports_;
}

bool UncheckedUses::take(std::string_view element) {
    if (!firstFailed_) return false;
    ++uses_;
    if (std::ranges::find(elements_, element) == elements_.end()) elements_.emplace_back(element);
    return true;
}

void UncheckedUses::report(DiagnosticSink& sink) const {
    if (uses_ == 0) return;
    std::string named;
    for (const std::string& element : elements_) named += (named.empty() ? "<" : ", <") + element + ">";
    sink.report(Severity::Note, *firstFailed_,
                std::to_string(uses_) + (uses_ == 1 ? " use" : " uses") + " of elements the " +
                    (failedImports_ == 1 ? "plugin" : "plugins") + " would have provided " +
                    (uses_ == 1 ? "is" : "are") + " not checked (" + named + ")");
}

}  // namespace glint::markup
