#include "widgets/pages.h"

#include "widgets/easing.h"
#include "widgets/input.h"
#include "widgets/property_values.h"
#include "widgets/ui_tree.h"

#include <algorithm>
#include <cstdio>

namespace glint {
namespace {

const Widget* pageNamed(const Widget& pages, const std::string& name) {
    for (const auto& child : pages.children) {
        if (child->kind == WidgetKind::Page && child->pageName == name) return child.get();
    }
    return nullptr;
}

std::ptrdiff_t indexOf(const Widget& pages, const Widget* page) {
    const auto found = std::find_if(pages.children.begin(), pages.children.end(),
                                    [&](const auto& child) { return child.get() == page; });
    return found - pages.children.begin();
}

void reportUnknownPage(Widget& pages, const std::string& name) {
    std::vector<std::string>& reported = pages.pageChange.reportedNames;
    if (std::find(reported.begin(), reported.end(), name) != reported.end()) return;
    reported.push_back(name);
    std::vector<std::string_view> names;
    std::string listed;
    for (const auto& child : pages.children) {
        if (child->kind != WidgetKind::Page) continue;
        names.push_back(child->pageName);
        listed += (listed.empty() ? "'" : ", '") + child->pageName + "'";
    }
    const std::string where = pages.id.empty() ? "<pages>" : "<pages id=\"" + pages.id + "\">";
    const Widget* shown = shownPage(pages);
    std::fprintf(stderr, "glint: %s keeps showing '%s': current='%s' names none of its pages (%s)%s\n", where.c_str(),
                 shown ? shown->pageName.c_str() : "", name.c_str(), listed.c_str(), didYouMean(name, names).c_str());
}

void advance(UiTree& tree, Widget& widget, double seconds) {
    if (isPages(widget)) {
        PageChange& change = widget.pageChange;
        if (!change.leaving.empty()) {
            change.elapsedSeconds += seconds;
            // In the duration's own precision: 0.3 s of updates ends a transition of 0.3f s.
            if (static_cast<float>(change.elapsedSeconds) >= change.durationSeconds) {
                change.leaving.clear();
                change.reversed = false;
            }
        }
        if (change.focusPending) {
            change.focusPending = false;
            const Widget* shown = shownPage(widget);
            for (auto& child : widget.children) {
                if (child.get() == shown) focusInto(tree, *child);
            }
        }
    }
    for (auto& child : widget.children) advance(tree, *child, seconds);
}

}  // namespace

bool isPages(const Widget& widget) { return widget.kind == WidgetKind::Pages; }

const Widget* shownPage(const Widget& pages) {
    if (const Widget* current = pageNamed(pages, pages.currentPage)) return current;
    if (const Widget* kept = pageNamed(pages, pages.shownPage)) return kept;
    for (const auto& child : pages.children) {
        if (child->kind == WidgetKind::Page) return child.get();
    }
    return nullptr;
}

bool isHiddenPage(const Widget& parent, const Widget& child) {
    return isPages(parent) && &child != shownPage(parent);
}

const Widget* leavingPage(const Widget& pages) {
    if (!isPages(pages) || pages.pageChange.leaving.empty()) return nullptr;
    const Widget* leaving = pageNamed(pages, pages.pageChange.leaving);
    return leaving != shownPage(pages) ? leaving : nullptr;
}

bool isLeavingPage(const Widget& parent, const Widget& child) {
    return isPages(parent) && &child == leavingPage(parent);
}

void settleShownPage(Widget& pages) {
    if (const Widget* page = shownPage(pages)) pages.shownPage = page->pageName;
}

void showPage(Widget& pages, const std::string& name) {
    const Widget* target = pageNamed(pages, name);
    const bool turningBack = target && leavingPage(pages) == target;
    pages.currentPage = name;
    if (!target) {
        // While the markup is being built the pages are not there yet; a written value is checked by the markup.
        if (!name.empty() && !pages.children.empty()) reportUnknownPage(pages, name);
        return;
    }
    // Before the first layout nothing has been shown: the page appears without a transition.
    if (pages.shownPage.empty() || pages.shownPage == name) return;
    PageChange& change = pages.pageChange;
    change.focusPending = true;
    const Widget* before = pageNamed(pages, pages.shownPage);
    if (turningBack) {
        // Back to the page leaving, mid-transition: the pages turn round where they are and retrace their way,
        // as a route's animation reverses, rather than jumping to the start of a new transition.
        change.leaving = pages.shownPage;
        change.elapsedSeconds = change.durationSeconds - change.elapsedSeconds;
        change.reversed = !change.reversed;
    } else if (change.transition != PageTransition::None && change.durationSeconds > 0.0f && before) {
        change.leaving = pages.shownPage;
        change.elapsedSeconds = 0.0;
        change.forward = indexOf(pages, target) > indexOf(pages, before);
        change.reversed = false;
    } else {
        change.leaving.clear();
    }
    pages.shownPage = name;
}

PagePlacement pagePlacement(const Widget& pages, bool leaving) {
    const PageChange& change = pages.pageChange;
    float p = 1.0f;  // the progress along the easing, from 0 at the start to 1 at the end
    if (leavingPage(pages)) {
        double fraction = std::clamp(change.elapsedSeconds / change.durationSeconds, 0.0, 1.0);
        if (change.reversed) {
            // The change before this one run backwards: its progress along the same curve, and its pages' parts
            // swapped (the page now leaving is the one that was arriving).
            fraction = 1.0 - fraction;
            leaving = !leaving;
        }
        p = easedProgress(parseEasing(change.easing).value_or(Easing{}), static_cast<float>(fraction));
    }
    const bool forward = change.forward;
    PagePlacement placement;
    switch (pages.pageChange.transition) {
        case PageTransition::None: break;
        case PageTransition::Slide: {
            // Going forward the pages move left: the leaving one out to the left, the new one in from the right.
            const float width = pages.frame.width * (forward ? -1.0f : 1.0f);
            placement.dx = leaving ? p * width : (p - 1.0f) * width;
            break;
        }
        case PageTransition::Fade: placement.opacity = leaving ? 1.0f - p : p; break;
        case PageTransition::Zoom: {
            const float toward = forward ? kZoomDepth : -kZoomDepth;  // the leaving page's growth at the end
            placement.scale = leaving ? 1.0f + p * toward : 1.0f - (1.0f - p) * toward;
            placement.opacity = leaving ? 1.0f - p : p;
            break;
        }
    }
    return placement;
}

void advancePages(UiTree& tree, double seconds) { advance(tree, tree.root, seconds); }

}  // namespace glint
