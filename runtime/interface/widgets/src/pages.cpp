#include "widgets/pages.h"

namespace glint {
namespace {

const Widget* pageNamed(const Widget& pages, const std::string& name) {
    for (const auto& child : pages.children) {
        if (child->kind == WidgetKind::Page && child->pageName == name) return child.get();
    }
    return nullptr;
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

void settleShownPage(Widget& pages) {
    if (const Widget* page = shownPage(pages)) pages.shownPage = page->pageName;
}

}  // namespace glint
