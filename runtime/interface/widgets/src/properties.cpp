#include "widgets/properties.h"

#include "widgets/custom_widget_type.h"
#include "widgets/easing.h"
#include "widgets/pages.h"
#include "widgets/property_values.h"

#include <glint/Color.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace glint {
namespace {

constexpr unsigned bit(WidgetKind kind) { return 1u << static_cast<unsigned>(kind); }
constexpr unsigned kContainers = bit(WidgetKind::Column) | bit(WidgetKind::Row) | bit(WidgetKind::Stack) |
                                 bit(WidgetKind::Grid) | bit(WidgetKind::GlassPanel) | bit(WidgetKind::ScrollView) |
                                 bit(WidgetKind::Pages) | bit(WidgetKind::Page) | bit(WidgetKind::ListView) |
                                 bit(WidgetKind::GlassGroup);
constexpr unsigned kListViews = bit(WidgetKind::ListView);
constexpr unsigned kScrollViews = bit(WidgetKind::ScrollView) | kListViews;
constexpr unsigned kTextFields = bit(WidgetKind::TextField);
constexpr unsigned kControls = bit(WidgetKind::Button) | bit(WidgetKind::Toggle) | bit(WidgetKind::Slider) | kTextFields;
// A custom widget takes the surface attributes: what it draws with its own material uses them.
constexpr unsigned kSurfaces = kContainers | kControls | bit(WidgetKind::Model) | bit(WidgetKind::Custom);
constexpr unsigned kTexts = bit(WidgetKind::Label) | bit(WidgetKind::Button);
constexpr unsigned kTextColours = kTexts | kTextFields;  // a text field's text is flat: it takes no relief
constexpr unsigned kAll = kSurfaces | bit(WidgetKind::Label) | bit(WidgetKind::Image) | bit(WidgetKind::Spacer);

constexpr std::array<std::string_view, 3> kAlignmentNames = {"start", "center", "end"};
constexpr std::array<std::string_view, 4> kJustificationNames = {"start", "center", "end", "space-between"};
constexpr unsigned kLines = bit(WidgetKind::Column) | bit(WidgetKind::Row) | bit(WidgetKind::ScrollView);
constexpr std::array<std::string_view, 2> kFontWeightNames = {"normal", "bold"};
constexpr std::array<std::string_view, 3> kBevelNames = {"flat", "round", "chamfer"};
constexpr std::array<std::string_view, 3> kReliefNames = {"none", "engraved", "embossed"};
constexpr std::array<std::string_view, 4> kGlassVariantNames = {"none", "regular", "clear", "tinted"};
constexpr std::array<std::string_view, 3> kDirectionNames = {"vertical", "horizontal", "both"};
constexpr std::array<std::string_view, 4> kPageTransitionNames = {"none", "slide", "fade", "zoom"};

// Accessors for plain fields, so that each table row names its field once.
template <auto Field>
void setField(Widget& w, const PropertyValue& v) {
    using T = std::remove_reference_t<decltype(w.*Field)>;
    w.*Field = std::get<T>(v);
}
template <auto Field>
PropertyValue getField(const Widget& w) {
    return w.*Field;
}
template <auto Field>
void setShapeField(Widget& w, const PropertyValue& v) {
    w.shape.*Field = std::get<float>(v);
}
template <auto Field>
PropertyValue getShapeField(const Widget& w) {
    return w.shape.*Field;
}

template <typename Enum, auto Field>
void setEnumField(Widget& w, const PropertyValue& v) {
    w.*Field = static_cast<Enum>(std::get<std::size_t>(v));
}
template <auto Field>
PropertyValue getEnumField(const Widget& w) {
    return static_cast<std::size_t>(w.*Field);
}

void setMaterial(Widget& w, const PropertyValue& v) {
    w.materialName = std::get<std::string>(v);
    w.drawsSurface = true;
}
PropertyValue getMaterial(const Widget& w) { return w.materialName; }

void setTint(Widget& w, const PropertyValue& v) { w.tint = srgbToLinear(glm::vec3(std::get<glm::vec4>(v))); }
PropertyValue getTint(const Widget& w) {
    if (!w.tint) return glm::vec4(1.0f);
    return glm::vec4(linearToSrgb(w.tint->r), linearToSrgb(w.tint->g), linearToSrgb(w.tint->b), 1.0f);
}

// A material value the widget sets over its named material's (MaterialOverrides); reading one it has not set gives
// the material's, so that a transition starts from what is drawn.
template <auto Override, auto Field>
void setOverride(Widget& w, const PropertyValue& v) {
    using T = typename std::remove_reference_t<decltype(w.materialOverrides.*Override)>::value_type;
    w.materialOverrides.*Override = std::get<T>(v);
}
template <auto Override, auto Field>
PropertyValue getOverride(const Widget& w) {
    return (w.materialOverrides.*Override).value_or(w.material.*Field);
}
void setSpecular(Widget& w, const PropertyValue& v) {
    w.materialOverrides.specularColor = srgbToLinear(glm::vec3(std::get<glm::vec4>(v)));
}
PropertyValue getSpecular(const Widget& w) {
    const glm::vec3 f0 = w.materialOverrides.specularColor.value_or(w.material.specularColor);
    return glm::vec4(linearToSrgb(f0.r), linearToSrgb(f0.g), linearToSrgb(f0.b), 1.0f);
}
void setBrushAngle(Widget& w, const PropertyValue& v) {
    w.materialOverrides.brushAngleDegrees = brushAngleDegrees(std::get<float>(v));
}
PropertyValue getBrushAngle(const Widget& w) {
    return brushAngleRadians(w.materialOverrides.brushAngleDegrees.value_or(w.material.brushAngleDegrees));
}

void setColumns(Widget& w, const PropertyValue& v) { w.columns = static_cast<int>(std::get<float>(v)); }
PropertyValue getColumns(const Widget& w) { return static_cast<float>(w.columns); }

void setBevel(Widget& w, const PropertyValue& v) { w.shape.bevel = static_cast<BevelProfile>(std::get<std::size_t>(v)); }
PropertyValue getBevel(const Widget& w) { return static_cast<std::size_t>(w.shape.bevel); }

void setDirection(Widget& w, const PropertyValue& v) {
    w.scroll.direction = static_cast<ScrollDirection>(std::get<std::size_t>(v));
}
PropertyValue getDirection(const Widget& w) { return static_cast<std::size_t>(w.scroll.direction); }

void setCurrentPage(Widget& w, const PropertyValue& v) { showPage(w, std::get<std::string>(v)); }
void setPageTransition(Widget& w, const PropertyValue& v) {
    w.pageChange.transition = static_cast<PageTransition>(std::get<std::size_t>(v));
}
PropertyValue getPageTransition(const Widget& w) { return static_cast<std::size_t>(w.pageChange.transition); }
void setPageDuration(Widget& w, const PropertyValue& v) { w.pageChange.durationSeconds = std::get<float>(v); }
PropertyValue getPageDuration(const Widget& w) { return w.pageChange.durationSeconds; }
void setPageEasing(Widget& w, const PropertyValue& v) { w.pageChange.easing = std::get<std::string>(v); }
PropertyValue getPageEasing(const Widget& w) { return w.pageChange.easing; }

// Setting a scroll position stops the axis's motion there; setting the offset it already reads changes nothing,
// so that the model a scroll writes back through a binding does not stop the flick that wrote it.
void setScrollPosition(ScrollAxis& axis, float position) {
    if (position == axis.offset()) return;
    axis.position = position;
    axis.velocity = 0.0f;
    axis.motion = AxisMotion::Still;
}
void setScrollX(Widget& w, const PropertyValue& v) { setScrollPosition(w.scroll.x, std::get<float>(v)); }
PropertyValue getScrollX(const Widget& w) { return w.scroll.x.offset(); }
void setScrollY(Widget& w, const PropertyValue& v) { setScrollPosition(w.scroll.y, std::get<float>(v)); }
PropertyValue getScrollY(const Widget& w) { return w.scroll.y.offset(); }

// A selected index is a row number: a fraction would name no row.
void setSelectedIndex(Widget& w, const PropertyValue& v) { w.selectedIndex = std::floor(std::get<float>(v)); }

// A text field's caret and selection stay on its text when the text is set from outside (a binding, setProperty):
// at their offsets where the text still reaches, else at its end, and always at a cluster boundary.
void setText(Widget& w, const PropertyValue& v) {
    w.text = std::get<std::string>(v);
    if (w.kind != WidgetKind::TextField) return;
    TextFieldState& field = w.textField;
    const TextEditState placed = placeCaret({w.text, field.caret, field.anchor}, std::min(field.anchor, w.text.size()), false);
    field.anchor = placed.caret;
    field.caret = placeCaret(placed, std::min(field.caret, w.text.size()), false).caret;
}

void setMaxLength(Widget& w, const PropertyValue& v) { w.maxLength = std::floor(std::get<float>(v)); }
void setMaxLines(Widget& w, const PropertyValue& v) { w.maxLines = std::floor(std::get<float>(v)); }

const std::array kProperties = {
    PropertyDescriptor{"id", PropertyType::Text, kAll, 0, 0, {},
                       "names the widget for #id styles and for C++; unique in the UI", setField<&Widget::id>,
                       getField<&Widget::id>},
    PropertyDescriptor{"class", PropertyType::Names, kAll, 0, 0, {}, "what .class styles select",
                       setField<&Widget::styleClasses>, getField<&Widget::styleClasses>},
    PropertyDescriptor{"on-click", PropertyType::Name, kAll, 0, 0, {}, "the handler a click calls",
                       setField<&Widget::clickHandler>, getField<&Widget::clickHandler>},
    PropertyDescriptor{"on-change", PropertyType::Name,
                       bit(WidgetKind::Toggle) | bit(WidgetKind::Slider) | kTextFields | bit(WidgetKind::Custom), 0, 0, {},
                       "the handler called when the user changes the value", setField<&Widget::changeHandler>,
                       getField<&Widget::changeHandler>},
    PropertyDescriptor{"on-scroll", PropertyType::Name, kScrollViews, 0, 0, {},
                       "the handler called when the content's scroll position changes", setField<&Widget::scrollHandler>,
                       getField<&Widget::scrollHandler>},
    PropertyDescriptor{"on-select", PropertyType::Name, kListViews, 0, 0, {},
                       "the handler called when the user selects a row (a click, or a key that moves the selection)",
                       setField<&Widget::selectHandler>, getField<&Widget::selectHandler>},
    PropertyDescriptor{"on-submit", PropertyType::Name, kTextFields, 0, 0, {},
                       "the handler Enter calls in the text field", setField<&Widget::submitHandler>,
                       getField<&Widget::submitHandler>},
    PropertyDescriptor{"width", PropertyType::Length, kAll, 0, 0, {}, "the widget's width", setField<&Widget::width>,
                       getField<&Widget::width>},
    PropertyDescriptor{"height", PropertyType::Length, kAll, 0, 0, {}, "the widget's height", setField<&Widget::height>,
                       getField<&Widget::height>},
    PropertyDescriptor{"padding", PropertyType::Number, kContainers | kTextFields | bit(WidgetKind::Custom), 0, 4096, {},
                       "space inside the edge", setField<&Widget::padding>, getField<&Widget::padding>},
    PropertyDescriptor{"spacing", PropertyType::Number, kContainers, 0, 4096, {}, "space between children; in a glass-group, the gap under which its glass shapes fuse",
                       setField<&Widget::spacing>, getField<&Widget::spacing>},
    PropertyDescriptor{"align", PropertyType::Enum, kContainers | bit(WidgetKind::Custom), 0, 0, kAlignmentNames,
                       "cross-axis placement of children (both axes in a stack)",
                       setEnumField<Alignment, &Widget::alignment>, getEnumField<&Widget::alignment>},
    PropertyDescriptor{"justify", PropertyType::Enum, kLines, 0, 0, kJustificationNames,
                       "main-axis placement of the children when they leave space over",
                       setEnumField<Justification, &Widget::justification>, getEnumField<&Widget::justification>},
    PropertyDescriptor{"wrap", PropertyType::Boolean, bit(WidgetKind::Row) | bit(WidgetKind::Label), 0, 0, {},
                       "a row's children that do not fit its width, or a label's words, go on to further lines below",
                       setField<&Widget::wrap>, getField<&Widget::wrap>},
    PropertyDescriptor{"min-width", PropertyType::Number, kAll, 0, Widget::kUnbounded, {},
                       "the least width the widget resolves to", setField<&Widget::minWidth>,
                       getField<&Widget::minWidth>},
    PropertyDescriptor{"max-width", PropertyType::Number, kAll, 0, Widget::kUnbounded, {},
                       "the most width the widget resolves to", setField<&Widget::maxWidth>,
                       getField<&Widget::maxWidth>},
    PropertyDescriptor{"min-height", PropertyType::Number, kAll, 0, Widget::kUnbounded, {},
                       "the least height the widget resolves to", setField<&Widget::minHeight>,
                       getField<&Widget::minHeight>},
    PropertyDescriptor{"max-height", PropertyType::Number, kAll, 0, Widget::kUnbounded, {},
                       "the most height the widget resolves to", setField<&Widget::maxHeight>,
                       getField<&Widget::maxHeight>},
    PropertyDescriptor{"columns", PropertyType::Number, bit(WidgetKind::Grid), 1, 64, {}, "cells per row", setColumns,
                       getColumns},
    PropertyDescriptor{"visible", PropertyType::Boolean, kAll, 0, 0, {}, "an invisible widget takes no space",
                       setField<&Widget::visible>, getField<&Widget::visible>},
    PropertyDescriptor{"enabled", PropertyType::Boolean, kAll, 0, 0, {},
                       "false turns the disabled state on; a disabled widget dispatches no events",
                       setField<&Widget::enabled>, getField<&Widget::enabled>},
    PropertyDescriptor{"opacity", PropertyType::Number, kAll, 0, 1, {}, "multiplies the opacity of everything inside",
                       setField<&Widget::opacity>, getField<&Widget::opacity>},
    PropertyDescriptor{"material", PropertyType::Text, kAll, 0, 0, {},
                       "the lit surface: a built-in or defined material", setMaterial, getMaterial},
    PropertyDescriptor{"tint", PropertyType::Color, kAll, 0, 0, {},
                       "colours a metal's reflectance, a dielectric's albedo, the light through glass", setTint,
                       getTint},
    PropertyDescriptor{"variant", PropertyType::Enum, kAll, 0, 0, kGlassVariantNames,
                       "glass over its backdrop: regular veils itself for its text's 4.5:1, clear keeps a quarter of "
                       "its frost and no veil, tinted lays its tint over what is behind and veils as regular does",
                       setEnumField<GlassVariant, &Widget::glassVariant>, getEnumField<&Widget::glassVariant>},
    PropertyDescriptor{"roughness", PropertyType::Number, kAll, 0, 1, {},
                       "the material's perceptual roughness, 0 a mirror: picks the reflection map's blur level",
                       setOverride<&MaterialOverrides::roughness, &Material::roughness>,
                       getOverride<&MaterialOverrides::roughness, &Material::roughness>},
    PropertyDescriptor{"att-diffuse", PropertyType::Number, kAll, 0, 4, {},
                       "the material's attenuation of the diffuse term",
                       setOverride<&MaterialOverrides::attDiffuse, &Material::attDiffuse>,
                       getOverride<&MaterialOverrides::attDiffuse, &Material::attDiffuse>},
    PropertyDescriptor{"att-reflection", PropertyType::Number, kAll, 0, 4, {},
                       "the material's attenuation of the reflection term",
                       setOverride<&MaterialOverrides::attReflection, &Material::attReflection>,
                       getOverride<&MaterialOverrides::attReflection, &Material::attReflection>},
    PropertyDescriptor{"metallic", PropertyType::Boolean, kAll, 0, 0, {},
                       "the material is a metal: its colour is its specular, with no diffuse term",
                       setOverride<&MaterialOverrides::metallic, &Material::metallic>,
                       getOverride<&MaterialOverrides::metallic, &Material::metallic>},
    PropertyDescriptor{"specular", PropertyType::Color, kAll, 0, 0, {},
                       "the material's reflectance at normal incidence (Schlick's F0)", setSpecular, getSpecular},
    PropertyDescriptor{"frost", PropertyType::Number, kAll, 0, 1, {},
                       "a glass material's frost, 0 clear, 1 fully diffusing",
                       setOverride<&MaterialOverrides::frost, &Material::frost>,
                       getOverride<&MaterialOverrides::frost, &Material::frost>},
    PropertyDescriptor{"ior", PropertyType::Number, kAll, 1, 3, {},
                       "a glass material's index of refraction",
                       setOverride<&MaterialOverrides::indexOfRefraction, &Material::indexOfRefraction>,
                       getOverride<&MaterialOverrides::indexOfRefraction, &Material::indexOfRefraction>},
    PropertyDescriptor{"thickness", PropertyType::Number, kAll, 0, 256, {},
                       "liquid glass: the height in pixels of a lensing slab whose rounded rim bends what is behind; "
                       "0 a flat pane",
                       setOverride<&MaterialOverrides::thickness, &Material::thickness>,
                       getOverride<&MaterialOverrides::thickness, &Material::thickness>},
    PropertyDescriptor{"dispersion", PropertyType::Number, kAll, 0, 0.5f, {},
                       "a lensing glass's spread of the index of refraction from red to blue",
                       setOverride<&MaterialOverrides::dispersion, &Material::dispersion>,
                       getOverride<&MaterialOverrides::dispersion, &Material::dispersion>},
    PropertyDescriptor{"anisotropy", PropertyType::Number, kAll, 0, 1, {},
                       "stretches the material's highlight along the brush direction",
                       setOverride<&MaterialOverrides::anisotropy, &Material::anisotropy>,
                       getOverride<&MaterialOverrides::anisotropy, &Material::anisotropy>},
    PropertyDescriptor{"brush-angle", PropertyType::Angle, kAll, 0, 0, {},
                       "the material's brush direction in the screen plane, 0 along x", setBrushAngle, getBrushAngle},
    PropertyDescriptor{"background", PropertyType::Color, kContainers, 0, 0, {},
                       "a flat fill behind the children, unlit, with the corner radius; transparent when unset",
                       setField<&Widget::background>, getField<&Widget::background>},
    PropertyDescriptor{"corner-radius", PropertyType::Number, kSurfaces, 0, 4096, {},
                       "clamped to half the shorter side (a pill)", setShapeField<&Shape::cornerRadius>,
                       getShapeField<&Shape::cornerRadius>},
    PropertyDescriptor{"bevel", PropertyType::Enum, kSurfaces, 0, 0, kBevelNames,
                       "the edge profile the normals come from", setBevel, getBevel},
    PropertyDescriptor{"bevel-width", PropertyType::Number, kSurfaces, 0, 4096, {},
                       "how far the bevel reaches in from the edge", setShapeField<&Shape::bevelWidth>,
                       getShapeField<&Shape::bevelWidth>},
    PropertyDescriptor{"curvature", PropertyType::Number, kSurfaces, 0, 1, {},
                       "slope of the gently domed face at its edges; 0 is flat", setShapeField<&Shape::curvature>,
                       getShapeField<&Shape::curvature>},
    PropertyDescriptor{"text", PropertyType::Text, kTextColours, 0, 0, {},
                       "the caption, the label's line or what the text field holds (two-way in a text field)",
                       setText, getField<&Widget::text>},
    PropertyDescriptor{"font-size", PropertyType::Number, kTextColours, 4, 512, {}, "the text's size in pixels",
                       setField<&Widget::fontSize>, getField<&Widget::fontSize>},
    PropertyDescriptor{"font-weight", PropertyType::Enum, kTextColours, 0, 0, kFontWeightNames,
                       "the bundled face the text is set in: DejaVu Sans or DejaVu Sans Bold",
                       setEnumField<FontWeight, &Widget::fontWeight>, getEnumField<&Widget::fontWeight>},
    PropertyDescriptor{"text-align", PropertyType::Enum, kTextColours, 0, 0, kAlignmentNames,
                       "where each line sits across the widget; start and end follow the text's direction",
                       setEnumField<Alignment, &Widget::textAlignment>, getEnumField<&Widget::textAlignment>},
    PropertyDescriptor{"max-lines", PropertyType::Number, bit(WidgetKind::Label), 0, 1000, {},
                       "the most lines of a wrapping label, the last ending in an ellipsis where text is cut (0: no limit); "
                       "on a label that does not wrap, any value cuts its one line at the width it is given",
                       setMaxLines, getField<&Widget::maxLines>},
    PropertyDescriptor{"line-height", PropertyType::Number, bit(WidgetKind::Label), 0.5f, 4, {},
                       "a label's distance from baseline to baseline, in the font's own line heights",
                       setField<&Widget::lineHeight>, getField<&Widget::lineHeight>},
    PropertyDescriptor{"color", PropertyType::Color, kTextColours, 0, 0, {},
                       "the text's colour; unused by relief text, which has the surface's material",
                       setField<&Widget::textColor>, getField<&Widget::textColor>},
    PropertyDescriptor{"legibility-guard", PropertyType::Boolean, kTextColours, 0, 0, {},
                       "false draws the text in its colour whatever is behind it, never toned or backed for contrast",
                       setField<&Widget::legibilityGuard>, getField<&Widget::legibilityGuard>},
    PropertyDescriptor{"relief", PropertyType::Enum, kTexts, 0, 0, kReliefNames,
                       "the text cut into the surface or raised out of it", setEnumField<TextRelief, &Widget::relief>,
                       getEnumField<&Widget::relief>},
    PropertyDescriptor{"relief-depth", PropertyType::Number, kTexts, 0, 16, {},
                       "how far the letters go in or stand out", setField<&Widget::reliefDepth>,
                       getField<&Widget::reliefDepth>},
    PropertyDescriptor{"placeholder", PropertyType::Text, kTextFields, 0, 0, {},
                       "what the text field shows, dimmed, while it is empty", setField<&Widget::placeholder>,
                       getField<&Widget::placeholder>},
    PropertyDescriptor{"max-length", PropertyType::Number, kTextFields, 0, 1e6f, {},
                       "the most characters (grapheme clusters) the user can enter; 0 for no limit", setMaxLength,
                       getField<&Widget::maxLength>},
    PropertyDescriptor{"password", PropertyType::Boolean, kTextFields, 0, 0, {},
                       "shows a bullet for each character, and copy and cut give nothing",
                       setField<&Widget::password>, getField<&Widget::password>},
    PropertyDescriptor{"read-only", PropertyType::Boolean, kTextFields, 0, 0, {},
                       "the text can be selected and copied, not edited", setField<&Widget::readOnly>,
                       getField<&Widget::readOnly>},
    PropertyDescriptor{"checked", PropertyType::Boolean, bit(WidgetKind::Toggle), 0, 0, {},
                       "on or off; turns the checked state on", setField<&Widget::checked>, getField<&Widget::checked>},
    PropertyDescriptor{"value", PropertyType::Number, bit(WidgetKind::Slider), -1e6f, 1e6f, {},
                       "kept within minimum..maximum by user input", setField<&Widget::value>,
                       getField<&Widget::value>},
    PropertyDescriptor{"minimum", PropertyType::Number, bit(WidgetKind::Slider), -1e6f, 1e6f, {},
                       "the slider's lowest value", setField<&Widget::minimum>, getField<&Widget::minimum>},
    PropertyDescriptor{"maximum", PropertyType::Number, bit(WidgetKind::Slider), -1e6f, 1e6f, {},
                       "the slider's highest value", setField<&Widget::maximum>, getField<&Widget::maximum>},
    PropertyDescriptor{"direction", PropertyType::Enum, bit(WidgetKind::ScrollView), 0, 0, kDirectionNames,
                       "the axes the content scrolls along; a column, a row or a stack of children", setDirection,
                       getDirection},
    PropertyDescriptor{"current", PropertyType::Text, bit(WidgetKind::Pages), 0, 0, {},
                       "the name of the <page> shown; one naming no page keeps the page shown before",
                       setCurrentPage, getField<&Widget::currentPage>},
    PropertyDescriptor{"transition", PropertyType::Enum, bit(WidgetKind::Pages), 0, 0, kPageTransitionNames,
                       "how a change of page moves: none, slide (by page order), fade or zoom", setPageTransition,
                       getPageTransition},
    PropertyDescriptor{"duration", PropertyType::Duration, bit(WidgetKind::Pages), 0, 60, {},
                       "how long a change of page moves for", setPageDuration, getPageDuration},
    PropertyDescriptor{"easing", PropertyType::Easing, bit(WidgetKind::Pages), 0, 0, {},
                       "the curve a change of page moves along", setPageEasing, getPageEasing},
    PropertyDescriptor{"name", PropertyType::Text, bit(WidgetKind::Page), 0, 0, {},
                       "what the <pages>' current names to show this page", setField<&Widget::pageName>,
                       getField<&Widget::pageName>},
    PropertyDescriptor{"model", PropertyType::Text, kListViews, 0, 0, {},
                       "the list, as {path}, whose rows it shows: a copy of its one template for each row near its "
                       "viewport", setField<&Widget::listPath>, getField<&Widget::listPath>},
    PropertyDescriptor{"row-height", PropertyType::Number, kListViews, 0, 4096, {},
                       "every row's height in pixels; 0 measures each row as it is laid out",
                       setField<&Widget::rowHeight>, getField<&Widget::rowHeight>},
    PropertyDescriptor{"selected-index", PropertyType::Number, kListViews, -1, 1e9f, {},
                       "the selected row from 0, -1 for none; follows clicks and keys (two-way)",
                       setSelectedIndex, getField<&Widget::selectedIndex>},
    PropertyDescriptor{"scroll-x", PropertyType::Number, bit(WidgetKind::ScrollView), 0, 1e6f, {},
                       "pixels the content is scrolled left by, held within its range; follows the user (two-way)",
                       setScrollX, getScrollX},
    PropertyDescriptor{"scroll-y", PropertyType::Number, kScrollViews, 0, 1e6f, {},
                       "pixels the content is scrolled up by, held within its range; follows the user (two-way)",
                       setScrollY, getScrollY},
    PropertyDescriptor{"yaw", PropertyType::Number, bit(WidgetKind::Model), -360, 360, {},
                       "a model's turn about the vertical axis, in degrees", setField<&Widget::yawDegrees>,
                       getField<&Widget::yawDegrees>},
    PropertyDescriptor{"pitch", PropertyType::Number, bit(WidgetKind::Model), -90, 90, {},
                       "a model's turn toward the viewer, in degrees", setField<&Widget::pitchDegrees>,
                       getField<&Widget::pitchDegrees>},
    PropertyDescriptor{"emission", PropertyType::Color, kSurfaces, 0, 0, {},
                       "the colour of the light the surface gives off", setField<&Widget::emission>,
                       getField<&Widget::emission>},
    PropertyDescriptor{"emission-strength", PropertyType::Number, kSurfaces, 0, 64, {},
                       "the radiance of that light; above 1 it blooms", setField<&Widget::emissionStrength>,
                       getField<&Widget::emissionStrength>},
    PropertyDescriptor{"lift", PropertyType::Number, kSurfaces, 0, 64, {},
                       "pixels above the surface; a soft shadow beneath grows with it", setField<&Widget::lift>,
                       getField<&Widget::lift>},
    PropertyDescriptor{"src", PropertyType::Text, bit(WidgetKind::Image) | bit(WidgetKind::Model), 0, 0, {},
                       "the picture or model file, resolved against the UI file", setField<&Widget::source>,
                       getField<&Widget::source>},
    PropertyDescriptor{"rotation", PropertyType::Angle, bit(WidgetKind::Image) | bit(WidgetKind::Model), 0, 0, {},
                       "a turn about the axis out of the screen, clockwise", setField<&Widget::rotationRadians>,
                       getField<&Widget::rotationRadians>},
};

// In WidgetKind order.
constexpr std::array<std::string_view, 18> kElementNames = {
    "column", "row", "stack", "grid", "button", "toggle", "slider", "glass-panel", "label", "image", "model", "spacer",
    "scroll-view", "pages", "page", "list-view", "text-field", "glass-group"};

std::string enumList(std::span<const std::string_view> names) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + std::string(names[i]);
    return list;
}

}  // namespace

WidgetClass classOf(const Widget& widget) {
    return widget.customType ? WidgetClass(*widget.customType) : WidgetClass(widget.kind);
}

void PropertyDescriptor::set(Widget& widget, const PropertyValue& value) const {
    if (owner) {
        widget.customValues[slot] = value;
    } else {
        setter(widget, value);
    }
}

PropertyValue PropertyDescriptor::get(const Widget& widget) const {
    return owner ? widget.customValues[slot] : getter(widget);
}

bool PropertyDescriptor::appliesTo(const WidgetClass& widgetClass) const {
    if (owner) return owner == widgetClass.custom;
    return (kinds & bit(widgetClass.kind)) != 0;
}

const PropertyDescriptor* findProperty(const WidgetClass& widgetClass, std::string_view name) {
    if (widgetClass.custom) {
        if (const PropertyDescriptor* own = widgetClass.custom->findProperty(name)) return own;
    }
    for (const PropertyDescriptor& property : kProperties) {
        if (property.name == name && property.appliesTo(widgetClass)) return &property;
    }
    return nullptr;
}

const PropertyDescriptor* findPropertyByName(std::string_view name) {
    for (const PropertyDescriptor& property : kProperties) {
        if (property.name == name) return &property;
    }
    return nullptr;
}

std::vector<const PropertyDescriptor*> propertiesNamed(std::string_view name, const WidgetRegistry& types) {
    std::vector<const PropertyDescriptor*> found;
    if (const PropertyDescriptor* builtIn = findPropertyByName(name)) found.push_back(builtIn);
    for (const WidgetType& type : types.types()) {
        if (const PropertyDescriptor* declared = type.definition()->findProperty(name)) found.push_back(declared);
    }
    return found;
}

std::vector<std::string_view> allPropertyNames(const WidgetRegistry& types) {
    std::vector<std::string_view> names;
    for (const PropertyDescriptor& property : kProperties) names.push_back(property.name);
    for (const WidgetType& type : types.types()) {
        for (const PropertyDescriptor& property : type.definition()->properties) names.push_back(property.name);
    }
    return names;
}

std::vector<std::string_view> propertyNames(const WidgetClass& widgetClass) {
    std::vector<std::string_view> names;
    if (widgetClass.custom) {
        for (const PropertyDescriptor& property : widgetClass.custom->properties) names.push_back(property.name);
    }
    for (const PropertyDescriptor& property : kProperties) {
        if (property.appliesTo(widgetClass)) names.push_back(property.name);
    }
    return names;
}

bool isCommonProperty(std::string_view name) {
    const PropertyDescriptor* property = findPropertyByName(name);
    return property && property->appliesTo(WidgetKind::Custom);
}

bool shadesMaterial(const PropertyDescriptor& property) {
    constexpr std::string_view kMaterialNames[] = {"material",  "tint",      "roughness", "att-diffuse",
                                                   "att-reflection", "metallic", "specular", "frost",
                                                   "ior",       "thickness", "dispersion", "anisotropy",
                                                   "brush-angle"};
    return !property.owner && std::find(std::begin(kMaterialNames), std::end(kMaterialNames), property.name) !=
                                  std::end(kMaterialNames);
}

bool measuredInPixels(const PropertyDescriptor& property) {
    constexpr std::string_view kPixelNumbers[] = {"padding",   "spacing",    "corner-radius", "bevel-width",
                                                  "font-size", "relief-depth", "lift",        "scroll-x",
                                                  "scroll-y",  "min-width",  "max-width",     "min-height",
                                                  "max-height", "thickness"};
    return !property.owner && std::find(std::begin(kPixelNumbers), std::end(kPixelNumbers), property.name) !=
                                  std::end(kPixelNumbers);
}

std::optional<PropertyValue> parsePropertyValue(const PropertyDescriptor& property, std::string_view text,
                                                std::string& error) {
    switch (property.type) {
        case PropertyType::Boolean:
            if (auto value = parseBoolean(text)) return *value;
            error = "expected true or false";
            return std::nullopt;
        case PropertyType::Number: {
            const bool pixels = measuredInPixels(property);
            const std::optional<float> value = pixels ? parsePixels(text) : parseNumber(text);
            if (value && *value >= property.minimum && *value <= property.maximum) return *value;
            std::ostringstream expected;
            expected << "expected a number " << (pixels ? "of pixels " : "") << "from " << property.minimum << " to "
                     << property.maximum << (pixels ? " (such as 12 or 12px)" : "");
            error = expected.str();
            return std::nullopt;
        }
        case PropertyType::Length:
            if (auto value = parseLength(text)) return *value;
            error = "expected a length (pixels such as 120 or 120px, a percentage, or fill)";
            return std::nullopt;
        case PropertyType::Color:
            if (auto value = parseColor(text)) return *value;
            error = "expected a colour (#rgb, #rrggbb, #rrggbbaa or a name)";
            return std::nullopt;
        case PropertyType::Enum:
            for (std::size_t i = 0; i < property.names.size(); ++i) {
                if (property.names[i] == text) return i;
            }
            error = "expected one of " + enumList(property.names) + didYouMean(text, property.names);
            return std::nullopt;
        case PropertyType::Text:
            return std::string(text);
        case PropertyType::Name:
            if (isName(text)) return std::string(text);
            error = "expected a name (a letter or '_', then letters, digits, '_', '-' or '.')";
            return std::nullopt;
        case PropertyType::Names: {
            // Canonical form: single spaces, so that styles and the formatter see one spelling.
            std::string names;
            std::size_t at = 0;
            while (at < text.size()) {
                const std::size_t start = text.find_first_not_of(" \t\r\n", at);
                if (start == std::string_view::npos) break;
                const std::size_t end = std::min(text.find_first_of(" \t\r\n", start), text.size());
                const std::string_view name = text.substr(start, end - start);
                if (!isName(name)) {
                    error = "expected names separated by spaces; '" + std::string(name) + "' is not a name";
                    return std::nullopt;
                }
                names += (names.empty() ? "" : " ") + std::string(name);
                at = end;
            }
            return names;
        }
        case PropertyType::Angle:
            if (auto value = parseAngle(text)) return *value;
            error = "expected an angle with its unit (90deg or 1.57rad)";
            return std::nullopt;
        case PropertyType::Duration: {
            const std::optional<double> seconds = parseDuration(text);
            if (seconds && *seconds >= property.minimum && *seconds <= property.maximum) return static_cast<float>(*seconds);
            std::ostringstream expected;
            expected << "expected a duration from " << property.minimum << " to " << property.maximum
                     << " seconds with its unit (350ms or 0.35s)";
            error = expected.str();
            return std::nullopt;
        }
        case PropertyType::Easing:
            if (parseEasing(text)) return std::string(text);
            error = easingExpected(text);
            return std::nullopt;
    }
    return std::nullopt;
}

std::string formatPropertyValue(const PropertyDescriptor& property, const PropertyValue& value) {
    auto number = [](float v) {
        std::ostringstream out;
        out << v;
        return out.str();
    };
    switch (property.type) {
        case PropertyType::Boolean: return std::get<bool>(value) ? "true" : "false";
        case PropertyType::Number: return number(std::get<float>(value));
        case PropertyType::Length: {
            const Length& length = std::get<Length>(value);
            switch (length.unit) {
                case Length::Unit::Fill: return "fill";
                case Length::Unit::Percent: return number(length.value) + "%";
                case Length::Unit::Pixels: return number(length.value);
                case Length::Unit::Auto: return "auto";
            }
            return "auto";
        }
        case PropertyType::Color: {
            const glm::vec4 c = std::get<glm::vec4>(value);
            char text[16];
            auto byte = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
            if (byte(c.a) == 255) {
                std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
            } else {
                std::snprintf(text, sizeof text, "#%02x%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b), byte(c.a));
            }
            return text;
        }
        case PropertyType::Enum: return std::string(property.names[std::get<std::size_t>(value)]);
        case PropertyType::Text:
        case PropertyType::Name:
        case PropertyType::Names:
        case PropertyType::Easing: return std::get<std::string>(value);
        case PropertyType::Angle: return number(std::get<float>(value)) + "rad";  // parseAngle keeps radians
        case PropertyType::Duration: return number(std::get<float>(value)) + "s";
    }
    return {};
}

std::string_view elementName(const WidgetClass& widgetClass) {
    if (widgetClass.custom) return widgetClass.custom->element;
    return kElementNames[static_cast<std::size_t>(widgetClass.kind)];
}

std::optional<WidgetKind> widgetKindFromElement(std::string_view element) {
    for (std::size_t i = 0; i < kElementNames.size(); ++i) {
        if (kElementNames[i] == element) return static_cast<WidgetKind>(i);
    }
    return std::nullopt;
}

std::span<const std::string_view> widgetElementNames() { return kElementNames; }

}  // namespace glint
