// The meters plugin: <level-meter value segments accent>, a row of lit pads, the first value * segments of them
// glowing in `accent`. The pads are drawn with the widget's own material (chrome unless markup says) and the shared
// environment; the lit ones with meter-pad, a plastic this plugin defines. Dragging along it sets its value, like a
// slider's; bound two-way, the drag sets what it shows. samples/embed/player.xml imports it.
#include <glint/Plugin.h>

GLINT_PLUGIN(registrar) {
    registrar.widgetType(glint::WidgetType::Builder("level-meter")
                             .number("value", 0.0, 0.0, 1.0)
                             .number("segments", 10, 1, 64)
                             .color("accent", {0.3f, 0.9f, 0.4f, 1.0f})
                             .drag("value", glint::DragAxis::Horizontal)
                             .size(240, 32)
                             .draw([](const glint::WidgetInstance& meter, glint::WidgetCanvas& canvas) {
                                 const glint::UiRect frame = meter.frame();
                                 const int segments = static_cast<int>(meter.number("segments"));
                                 const int lit = static_cast<int>(meter.number("value") * segments + 0.5);
                                 const float pitch = frame.width / static_cast<float>(segments);
                                 const glm::vec4 accent = meter.color("accent");
                                 for (int i = 0; i < segments; ++i) {
                                     glint::SurfaceDraw pad;
                                     pad.rect = {frame.x + pitch * static_cast<float>(i) + 2.0f, frame.y,
                                                 pitch - 4.0f, frame.height};
                                     pad.cornerRadius = 5.0f;
                                     pad.bevelWidth = 4.0f;
                                     if (i < lit) {
                                         pad.material = "meter-pad";
                                         pad.tint = accent;
                                         pad.emission = glm::vec3(accent) * 0.25f;  // a faint glow of the same colour
                                     }
                                     canvas.surface(pad);
                                 }
                             })
                             .build());
    registrar.materials(R"(<material name="meter-pad" extends="plastic"/>)");
    // What glint view and glint snap show a UI that declares the volume, before their own --data.
    registrar.sampleData("player.volume", "0.6");
}
