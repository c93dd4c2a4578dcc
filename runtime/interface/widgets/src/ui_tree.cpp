#include "widgets/ui_tree.h"

namespace glint {

EventContext::EventContext(UiTree& tree)
    : EventContext(*tree.behaviour.handlers, *tree.behaviour.model, tree.behaviour.setActions) {}

StateContext::StateContext(UiTree& tree) : StateContext(tree.behaviour.widgets, tree.behaviour.materials) {}

AnimationContext::AnimationContext(UiTree& tree) : AnimationContext(tree.behaviour.widgets, tree.widgets) {}

BindingContext::BindingContext(UiTree& tree)
    : BindingContext(*tree.behaviour.model, tree.behaviour.bindings, tree.widgets, tree, tree) {}

void connectBindings(UiTree& tree) {
    UiBehaviour& behaviour = tree.behaviour;
    for (const DataDeclaration& declaration : behaviour.data) behaviour.model->declare(declaration.path, declaration.initial);
    for (const ListDeclaration& list : behaviour.lists) behaviour.model->declareList(list.path, list.fields, list.cells);
    for (const auto& follow : {followBindings, followAnimationSwitches}) {
        std::vector<DataModel::ObserverId> observers = follow(tree);
        behaviour.observers.insert(behaviour.observers.end(), observers.begin(), observers.end());
    }
    startRepeaters(tree);
    startListViews(tree);
}

}  // namespace glint
