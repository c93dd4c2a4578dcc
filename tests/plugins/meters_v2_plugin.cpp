// The meters plugin as rebuilt with another default: <level-meter> of 16 segments. The reload test puts it where
// the first build was.
#include <glint/Plugin.h>

GLINT_PLUGIN(registrar) {
    registrar.widgetType(glint::WidgetType::Builder("level-meter")
                             .number("value", 0.0, 0.0, 1.0)
                             .number("segments", 16, 1, 64)
                             .draw([](const glint::WidgetInstance&, glint::WidgetCanvas&) {})
                             .build());
}
