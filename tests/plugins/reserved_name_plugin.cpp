// A plugin that registers <repeat>, an element of the markup that is not a widget: its types build, and a UI or
// glint schema refuses them.
#include <glint/Plugin.h>

GLINT_PLUGIN(registrar) {
    registrar.widgetType(glint::WidgetType::Builder("repeat")
                             .draw([](const glint::WidgetInstance&, glint::WidgetCanvas&) {})
                             .build());
}
