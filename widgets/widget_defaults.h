#pragma once
// A new widget of a kind, with that kind's defaults: what markup and the C++ API both start from.
#include "widget.h"

#include <memory>

namespace glint {

std::unique_ptr<Widget> makeWidget(WidgetKind kind);

}  // namespace glint
