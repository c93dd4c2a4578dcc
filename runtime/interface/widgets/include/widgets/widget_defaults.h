#pragma once
// A new widget of a kind, with that kind's defaults: what markup and the C++ API both start from.
#include "widgets/widget.h"

#include <memory>

namespace glint {

std::unique_ptr<Widget> makeWidget(WidgetKind kind);
// A widget of a type registered from C++, with its declared properties at their initial values.
std::unique_ptr<Widget> makeCustomWidget(std::shared_ptr<const WidgetType::Definition> type);

}  // namespace glint
