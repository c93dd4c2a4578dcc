// The plugin of the viewer's plugin reload test: <swatch level>, a bar `level` of its width long, tinted
// SWATCH_TINT. The test builds it twice, as red and as blue (swatch_red.so, swatch_blue.so), and puts the second in
// place of the first under a running viewer, as a rebuild of a plugin's draw code would.
#include <glint/Plugin.h>

GLINT_PLUGIN(registrar) {
    registrar.widgetType(glint::WidgetType::Builder("swatch")
                             .number("level", 0.5, 0.0, 1.0)
                             .size(240, 40)
                             .draw([](const glint::WidgetInstance& swatch, glint::WidgetCanvas& canvas) {
                                 const glint::UiRect frame = swatch.frame();
                                 glint::SurfaceDraw bar;
                                 bar.rect = {frame.x, frame.y, frame.width * static_cast<float>(swatch.number("level")),
                                             frame.height};
                                 bar.cornerRadius = 6.0f;
                                 bar.tint = glm::vec4(SWATCH_TINT, 1.0f);
                                 canvas.surface(bar);
                             })
                             .build());
}
