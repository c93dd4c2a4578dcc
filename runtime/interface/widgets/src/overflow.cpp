#include "widgets/overflow.h"

#include "widgets/pages.h"
#include "widgets/properties.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

std::string pixels(float value) { return std::to_string(static_cast<long>(std::lround(value))); }

std::string describeContainer(const Widget& widget) {
    const std::string element(elementName(classOf(widget)));
    return widget.id.empty() ? "<" + element + ">" : "<" + element + " id=\"" + widget.id + "\">";
}

void findOverflow(const Widget& widget, std::vector<Overflow>& out) {
    if (!widget.visible) return;
    const bool column = widget.kind == WidgetKind::Column, row = widget.kind == WidgetKind::Row;
    if ((column || row) && !(row && widget.wrap)) {
        float needed = 0.0f;
        int shown = 0;
        for (const auto& child : widget.children) {
            if (!child->visible) continue;
            needed += column ? child->frame.height : child->frame.width;
            ++shown;
        }
        needed += widget.spacing * static_cast<float>(std::max(shown - 1, 0));
        const float inner = std::max((column ? widget.frame.height : widget.frame.width) - 2.0f * widget.padding, 0.0f);
        if (needed > inner + 0.5f) {
            out.push_back({widget.key, describeContainer(widget) + " is " + pixels(inner) + " pixels " + (column ? "tall" : "wide") +
                          " inside its padding, and its children need " + pixels(needed) + ": they run " +
                          pixels(needed - inner) + " pixels past its edge (" +
                          (row ? "wrap=\"true\" or a <scroll-view>" : "a <scroll-view>") + " would show them)"});
        }
    }
    for (const auto& child : widget.children) {
        if (!isHiddenPage(widget, *child)) findOverflow(*child, out);
    }
}

}  // namespace

std::vector<Overflow> describeOverflow(const Widget& root) {
    std::vector<Overflow> out;
    findOverflow(root, out);
    return out;
}

std::vector<Diagnostic> overflowWarnings(const UiTree& tree, const std::string& file) {
    std::vector<Diagnostic> warnings;
    for (Overflow& overflow : describeOverflow(tree.root)) {
        const auto place = tree.widgetPlaces.find(overflow.container);
        Diagnostic warning;
        if (place != tree.widgetPlaces.end()) warning = place->second;
        else warning.file = file;
        warning.severity = Severity::Warning;
        warning.message = std::move(overflow.message);
        warnings.push_back(std::move(warning));
    }
    return warnings;
}

}  // namespace glint
