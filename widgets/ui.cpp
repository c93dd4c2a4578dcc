#include <glint/Ui.h>

#include "ui_tree.h"

namespace glint {

Ui::Ui(std::unique_ptr<UiTree> tree) : tree_(std::move(tree)) {}
Ui::~Ui() = default;

PixelSize Ui::declaredSize() const { return tree_->declaredSize; }
const LightingDeclaration& Ui::lighting() const { return tree_->lighting; }
const DisplayDeclaration& Ui::display() const { return tree_->display; }

}  // namespace glint
