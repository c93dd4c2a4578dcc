// A widget's own material values (roughness, att-reflection, frost, ...) over the material it names: set in markup,
// by a style, by a state, moved by a transition or an animation, bound to data, and carried to the renderer in the
// frame description's lit surfaces.
#include "markup_test_support.h"

#include "widgets/frame_description.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace glint {
namespace {

using test::loadClean;

// The material of the first lit surface the frame draws for the widget's frame.
Material drawnMaterial(Ui& ui, const Widget& widget) {
    FrameDescription frame;
    UiInternals::prepareFrame(ui, ui.declaredSize(), 1.0f, frame);
    for (const DrawCommand& command : frame.commands) {
        const LitSurface* surface = std::get_if<LitSurface>(&command);
        if (surface && surface->rect == widget.frame) return surface->material;
    }
    ADD_FAILURE() << "no lit surface drawn for widget '" << widget.id << "'";
    return {};
}

TEST(MaterialProperties, EachOverridesTheNamedMaterialAndTheTintAppliesLast) {
    auto ui = loadClean(R"(<ui width="200" height="100">
  <button id="b" material="gold" roughness="0.42" att-diffuse="0.3" att-reflection="0.6" metallic="false"
          specular="#808080" anisotropy="0.7" brush-angle="90deg" tint="#ff0000"/>
  <glass-panel id="g" frost="0.8" ior="1.2"/>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    const Material drawn = drawnMaterial(*ui, test::widgetById(tree.root, "b"));
    EXPECT_FLOAT_EQ(drawn.roughness, 0.42f);
    EXPECT_FLOAT_EQ(drawn.attDiffuse, 0.3f);
    EXPECT_FLOAT_EQ(drawn.attReflection, 0.6f);
    EXPECT_FALSE(drawn.metallic);
    EXPECT_FLOAT_EQ(drawn.anisotropy, 0.7f);
    EXPECT_NEAR(drawn.brushAngleDegrees, 90.0f, 1e-4f);
    EXPECT_NEAR(drawn.specularColor.g, 0.2159f, 1e-4f);  // #80 in linear light; a dielectric's is not tinted
    // No longer metallic, gold's tint goes to its albedo (0 for a metal), as <material extends="gold"
    // metallic="false" tint="#f00"> would.
    EXPECT_EQ(drawn.albedo, glm::vec3(0.0f));
    const Material glass = drawnMaterial(*ui, test::widgetById(tree.root, "g"));
    EXPECT_FLOAT_EQ(glass.frost, 0.8f);
    EXPECT_FLOAT_EQ(glass.indexOfRefraction, 1.2f);
    EXPECT_FLOAT_EQ(glass.roughness, builtinMaterial("frosted-glass")->roughness);  // what it does not set stays
}

TEST(MaterialProperties, AnUnsetValueReadsAsTheMaterialsAndAChangeOfMaterialKeepsTheWidgetsOwn) {
    auto ui = loadClean(R"(<ui><button id="b" material="chrome" anisotropy="0.5">
  <state name="pressed" material="gold"/>
</button></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    EXPECT_EQ(findPropertyByName("roughness")->get(b), PropertyValue(builtinMaterial("chrome")->roughness));
    setInteractionState(tree, b, "pressed", true);
    EXPECT_EQ(findPropertyByName("roughness")->get(b), PropertyValue(builtinMaterial("gold")->roughness));
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).anisotropy, 0.5f);
    EXPECT_EQ(drawnMaterial(*ui, b).specularColor, builtinMaterial("gold")->specularColor);
}

TEST(MaterialProperties, AStyleAndAStateSetThem) {
    auto ui = loadClean(R"(<ui>
  <style selector=".satin" roughness="0.55" att-reflection="0.5"/>
  <button id="b" class="satin"><state name="hovered" roughness="0.05"/></button>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    EXPECT_FLOAT_EQ(b.surfaceMaterial().roughness, 0.55f);
    EXPECT_FLOAT_EQ(b.surfaceMaterial().attReflection, 0.5f);
    setInteractionState(tree, b, "hovered", true);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).roughness, 0.05f);
    setInteractionState(tree, b, "hovered", false);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).roughness, 0.55f);
}

TEST(MaterialProperties, ATransitionIsAtTheInterpolatedValueAtAStatedTime) {
    auto ui = loadClean(R"(<ui><glass-panel id="p" frost="0.2" roughness="0.8">
  <state name="hovered" frost="1" roughness="0.2"/>
  <transition property="frost" duration="400ms" easing="linear"/>
  <transition property="roughness" duration="200ms" easing="linear"/>
</glass-panel></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& p = test::widgetById(tree.root, "p");
    setInteractionState(tree, p, "hovered", true);
    advanceTime(tree, 0.1);
    const Material drawn = drawnMaterial(*ui, p);
    std::printf("at 100 ms: frost %.6f (expected 0.4), roughness %.6f (expected 0.5)\n", drawn.frost, drawn.roughness);
    EXPECT_NEAR(drawn.frost, 0.4f, 1e-5f);      // a quarter of 0.2 -> 1
    EXPECT_NEAR(drawn.roughness, 0.5f, 1e-5f);  // half of 0.8 -> 0.2
    advanceTime(tree, 0.3);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, p).frost, 1.0f);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, p).roughness, 0.2f);
}

TEST(MaterialProperties, ALensThicknessAndDispersionFollowAStyleAStateATransitionAndABinding) {
    auto ui = loadClean(R"(<ui>
  <data><value name="lens.spread" type="number" default="0.1"/></data>
  <style selector=".slab" thickness="12px"/>
  <glass-panel id="p" class="slab" material="liquid-glass" dispersion="{lens.spread}">
    <state name="hovered" thickness="36"/>
    <transition property="thickness" duration="400ms" easing="linear"/>
  </glass-panel>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& p = test::widgetById(tree.root, "p");
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, p).thickness, 12.0f);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, p).dispersion, 0.1f);
    setInteractionState(tree, p, "hovered", true);
    advanceTime(tree, 0.1);
    const float quarter = drawnMaterial(*ui, p).thickness;
    std::printf("thickness at 100 ms of 400 ms: %.6f (expected 18)\n", quarter);
    EXPECT_NEAR(quarter, 18.0f, 1e-4f);  // a quarter of 12 -> 36
    advanceTime(tree, 0.3);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, p).thickness, 36.0f);
    tree.behaviour.model->set("lens.spread", 0.25);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, p).dispersion, 0.25f);
    tree.behaviour.model->set("lens.spread", 2.0);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, p).dispersion, 0.5f);  // held within the property's range
}

// The lit surface the frame draws for the widget's frame.
LitSurface drawnSurface(Ui& ui, const Widget& widget) {
    FrameDescription frame;
    UiInternals::prepareFrame(ui, ui.declaredSize(), 1.0f, frame);
    for (const DrawCommand& command : frame.commands) {
        const LitSurface* surface = std::get_if<LitSurface>(&command);
        if (surface && surface->rect == widget.frame) return *surface;
    }
    ADD_FAILURE() << "no lit surface drawn for widget '" << widget.id << "'";
    return {};
}

TEST(MaterialProperties, AGlassVariantVeilsForTheFirstTextOnTheGlassThinsItsFrostOrLaysItsTint) {
    auto ui = loadClean(R"(<ui>
  <style selector=".adaptive" variant="regular"/>
  <column>
  <glass-panel id="none"><label text="a" color="#ffffff"/></glass-panel>
  <glass-panel id="regular" class="adaptive">
    <button text="on the button" color="#00ff00"/>
    <column><label text="first on the glass" color="#808080"/><label text="second" color="#000000"/></column>
  </glass-panel>
  <glass-panel id="clear" variant="clear" tint="#ff0000"><label text="c"/></glass-panel>
  <glass-panel id="tinted" variant="tinted" tint="#ff0000"><label text="t" color="#000000"/></glass-panel>
  <button id="glass-button" material="liquid-glass" variant="regular" text="caption" color="#ffffff"/>
  <button id="opaque" variant="regular" text="plastic" color="#ffffff"/>
</column></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    const Material frosted = *builtinMaterial("frosted-glass");
    const LitSurface none = drawnSurface(*ui, test::widgetById(tree.root, "none"));
    // Glass of every variant knows its text (the plate reduce-transparency makes is chosen against it); only
    // regular and tinted glass veil themselves for it.
    EXPECT_EQ(none.glass.legibleText, glm::vec3(1.0f));
    EXPECT_FALSE(none.glass.veilsForText);
    EXPECT_EQ(none.glass.tintAmount, 0.0f);
    EXPECT_EQ(none.material, frosted);
    // A button on the glass carries its caption on its own face: the glass veils for the label after it.
    const LitSurface regular = drawnSurface(*ui, test::widgetById(tree.root, "regular"));
    ASSERT_TRUE(regular.glass.legibleText);
    EXPECT_TRUE(regular.glass.veilsForText);
    EXPECT_NEAR(regular.glass.legibleText->g, 0.2159f, 1e-4f);  // #80 in linear light
    EXPECT_EQ(regular.glass.tintAmount, 0.0f);
    EXPECT_EQ(regular.material, frosted);
    const LitSurface clear = drawnSurface(*ui, test::widgetById(tree.root, "clear"));
    EXPECT_FLOAT_EQ(clear.material.frost, kClearGlassFrost * frosted.frost);
    EXPECT_EQ(clear.material.transmissionTint, glm::vec3(1.0f, 0.0f, 0.0f));  // the tint colours the light as ever
    EXPECT_FALSE(clear.glass.veilsForText);
    const LitSurface tinted = drawnSurface(*ui, test::widgetById(tree.root, "tinted"));
    EXPECT_EQ(tinted.material.transmissionTint, glm::vec3(1.0f));  // the tint is a layer of its own
    EXPECT_EQ(tinted.glass.tintColor, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_FLOAT_EQ(tinted.glass.tintAmount, 0.5f);
    EXPECT_EQ(tinted.glass.legibleText, glm::vec3(0.0f));
    EXPECT_EQ(drawnSurface(*ui, test::widgetById(tree.root, "glass-button")).glass.legibleText, glm::vec3(1.0f));
    EXPECT_EQ(drawnSurface(*ui, test::widgetById(tree.root, "opaque")).glass, GlassAdaptation{});  // no glass
    // An opaque plate has nothing to veil.
    ui->setReduceTransparency(true);
    EXPECT_EQ(drawnSurface(*ui, test::widgetById(tree.root, "tinted")).glass, GlassAdaptation{});
}

// A variant, like every name from a fixed set, is set by styles and states and switches at the end of a
// transition; the tinted variant's tint is a colour, bound and blended as any.
TEST(MaterialProperties, AVariantFollowsAStyleAndAStateAndItsTintABinding) {
    auto ui = loadClean(R"(<ui>
  <data><value name="accent" type="color" default="#0000ff"/></data>
  <style selector=".see-through" variant="clear"/>
  <glass-panel id="p" class="see-through" tint="{accent}">
    <state name="hovered" variant="tinted"/><label text="x"/>
  </glass-panel>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& p = test::widgetById(tree.root, "p");
    EXPECT_EQ(p.glassVariant, GlassVariant::Clear);
    setInteractionState(tree, p, "hovered", true);
    EXPECT_EQ(p.glassVariant, GlassVariant::Tinted);
    EXPECT_EQ(drawnSurface(*ui, p).glass.tintColor, glm::vec3(0.0f, 0.0f, 1.0f));
    tree.behaviour.model->set("accent", glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(drawnSurface(*ui, p).glass.tintColor, glm::vec3(1.0f, 0.0f, 0.0f));
    setInteractionState(tree, p, "hovered", false);
    EXPECT_EQ(p.glassVariant, GlassVariant::Clear);
}

TEST(MaterialProperties, AnAnimationMovesOneAndTheSpecularColourBlendsPerChannel) {
    auto ui = loadClean(R"(<ui><button id="b" material="plastic">
  <animation property="att-reflection" from="0" to="2" duration="1s" easing="linear"/>
  <state name="hovered" specular="#ffffff"/>
  <transition property="specular" duration="1s" easing="linear"/>
</button></ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    setInteractionState(tree, b, "hovered", true);
    advanceTime(tree, 0.25);
    const Material drawn = drawnMaterial(*ui, b);
    EXPECT_NEAR(drawn.attReflection, 0.5f, 1e-5f);
    // Plastic's F0 of 0.04 is sRGB 0.2208; a quarter of the way to white in sRGB is 0.4156, linear 0.1441.
    std::printf("specular at 250 ms of 1 s: %.4f (expected 0.1441)\n", drawn.specularColor.r);
    EXPECT_NEAR(drawn.specularColor.r, 0.1441f, 2e-4f);
}

TEST(MaterialProperties, ABindingFollowsTheDataAndAnExpressionOfIt) {
    auto ui = loadClean(R"(<ui>
  <data><value name="dimmer.level" type="number" default="0.25"/></data>
  <button id="b" roughness="{dimmer.level}" att-reflection="{1 - dimmer.level}"/>
</ui>)");
    UiTree& tree = UiInternals::tree(*ui);
    Widget& b = test::widgetById(tree.root, "b");
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).roughness, 0.25f);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).attReflection, 0.75f);
    tree.behaviour.model->set("dimmer.level", 0.9);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).roughness, 0.9f);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).attReflection, 0.1f);
    tree.behaviour.model->set("dimmer.level", 3.0);
    EXPECT_FLOAT_EQ(drawnMaterial(*ui, b).roughness, 1.0f);  // held within the property's range
}

TEST(MaterialProperties, AMistakeIsReportedAtItsColumnWithTheRangeOrADidYouMean) {
    UiLoadResult loaded = Ui::loadString(R"(<ui><button roughness="1.5" roughnes="0.2"/></ui>)", "case.xml");
    ASSERT_EQ(loaded.diagnostics.size(), 2u);
    EXPECT_EQ(formatDiagnostic(loaded.diagnostics[0]) + formatDiagnostic(loaded.diagnostics[1]),
              "case.xml:1:24: error: invalid value '1.5' for 'roughness': expected a number from 0 to 1\n"
              " <ui><button roughness=\"1.5\" roughnes=\"0.2\"/></ui>\n"
              "                        ^\n"
              "case.xml:1:29: error: unknown attribute 'roughnes' on <button>; did you mean 'roughness'?\n"
              " <ui><button roughness=\"1.5\" roughnes=\"0.2\"/></ui>\n"
              "                             ^\n");
}

}  // namespace
}  // namespace glint
