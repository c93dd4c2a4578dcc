// A second plugin that registers <level-meter>, as the meters plugin does: a UI importing both is refused.
#include <glint/Plugin.h>

GLINT_PLUGIN(registrar) {
    registrar.widgetType(glint::WidgetType::Builder("level-meter")
                             .draw([](const glint::WidgetInstance&, glint::WidgetCanvas&) {})
                             .build());
}
