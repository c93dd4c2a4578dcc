#include <glint/Ui.h>

#include "input.h"
#include "layout.h"
#include "ui_tree.h"

namespace glint {

Ui::Ui(std::unique_ptr<UiTree> tree) : tree_(std::move(tree)) {}
Ui::~Ui() = default;

PixelSize Ui::declaredSize() const { return tree_->declaredSize; }
const LightingDeclaration& Ui::lighting() const { return tree_->lighting; }
const DisplayDeclaration& Ui::display() const { return tree_->display; }

void Ui::layout(PixelSize size) {
    glint::layout(tree_->root, {0.0f, 0.0f, static_cast<float>(size.width), static_cast<float>(size.height)});
}

bool Ui::handlePointer(const PointerEvent& event) { return glint::handlePointer(*tree_, event); }
bool Ui::handleKey(NavigationKey key) { return glint::handleKey(*tree_, key); }

std::string Ui::hitTest(float x, float y) const {
    const Widget* hit = glint::hitTest(tree_->root, x, y);
    return hit ? hit->id : std::string();
}

std::string Ui::focusedId() const { return tree_->input.focused ? tree_->input.focused->id : std::string(); }

}  // namespace glint
