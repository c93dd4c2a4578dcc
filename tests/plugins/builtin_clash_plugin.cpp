// A plugin that registers <slider>, a built-in element: its registration error refuses it.
#include <glint/Plugin.h>

GLINT_PLUGIN(registrar) {
    registrar.widgetType(glint::WidgetType::Builder("slider")
                             .draw([](const glint::WidgetInstance&, glint::WidgetCanvas&) {})
                             .build());
}
