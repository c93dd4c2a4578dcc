// Every element and attribute of the markup builds what docs/markup.md says it does.
#include "markup_test_support.h"

#include <glint/Color.h>

#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

using test::loadClean;
using test::loadMarkup;
using test::printed;

// A picture that is there: an <image> without one is a warning.
const std::string kPicture = test::sourcePath("assets/frames/studio_sway/c0000_front_e0.png");

TEST(Elements, EveryWidgetTakesIdMaterialVisibleEnabledOpacityClassAndOnClick) {
    for (std::string_view element : widgetElementNames()) {
        const std::string name(element);
        const std::string picture = name == "image" ? " src=\"" + kPicture + "\"" : "";
        // A list view needs its list, a height and a template.
        const bool list = name == "list-view";
        const std::string data = list ? "<data><list name=\"l\"><field name=\"t\" type=\"text\"/></list></data>" : "";
        const std::string required = list ? " model=\"{l}\" width=\"100\" height=\"100\"" : "";
        const std::string body = list ? "><label/></" + name + ">" : "/>";
        UiLoadResult loaded = loadMarkup("<ui>" + data + "<" + name + picture + required + " id=\"w\" class=\"a b\" material=\"gold\""
                                         " visible=\"false\" enabled=\"false\" opacity=\"0.5\" on-click=\"tapped\"" + body + "</ui>");
        // A label or spacer takes the material too, but draws no surface for it to shade: that is a warning.
        const bool shadesNothing = name == "label" || name == "spacer";
        ASSERT_EQ(loaded.diagnostics.size(), shadesNothing ? 1u : 0u) << printed(loaded.diagnostics);
        if (shadesNothing) {
            EXPECT_NE(loaded.diagnostics[0].message.find("'material' has no effect"), std::string::npos);
        }
        const std::unique_ptr<Ui> ui = std::move(loaded.ui);
        ASSERT_TRUE(ui) << name;
        const Widget& w = *UiInternals::tree(*ui).root.children.at(0);
        EXPECT_EQ(elementName(w.kind), element);
        EXPECT_EQ(w.id, "w");
        EXPECT_EQ(w.styleClasses, "a b");
        EXPECT_EQ(w.materialName, "gold");
        EXPECT_TRUE(w.material.metallic) << name;
        EXPECT_FALSE(w.visible);
        EXPECT_FALSE(w.enabled);
        EXPECT_FLOAT_EQ(w.opacity, 0.5f);
        EXPECT_EQ(w.clickHandler, "tapped");
    }
}

TEST(Elements, ControlsTakeTheirValuesAndChangeHandlers) {
    auto ui = loadClean(R"(<ui>
  <slider minimum="-1" maximum="1" value="0.5" on-change="volumeChanged"/>
  <toggle checked="true" on-change="muteChanged"/>
  <label text="Hi" font-size="20" color="#ff8000"/>
  <image src=")" + kPicture + R"(" rotation="90deg"/>
  <model src="teapot.glb" rotation="0.5rad"/>
  <grid columns="3" padding="4" spacing="2" align="center"/>
</ui>)");
    ASSERT_TRUE(ui);
    const auto& w = UiInternals::tree(*ui).root.children;
    EXPECT_FLOAT_EQ(w[0]->value, 0.5f);
    EXPECT_FLOAT_EQ(w[0]->minimum, -1.0f);
    EXPECT_EQ(w[0]->changeHandler, "volumeChanged");
    EXPECT_TRUE(w[1]->checked);
    EXPECT_EQ(w[2]->text, "Hi");
    EXPECT_FLOAT_EQ(w[2]->textColor.g, 128.0f / 255.0f);
    EXPECT_NEAR(w[3]->rotationRadians, 1.5707963f, 1e-6f);
    EXPECT_FLOAT_EQ(w[4]->rotationRadians, 0.5f);
    EXPECT_EQ(w[5]->columns, 3);
}

TEST(Elements, LabelsAndButtonsTakeTextRelief) {
    auto ui = loadClean(R"(<ui>
  <label text="Engraved" relief="engraved" relief-depth="3.5"/>
  <button text="Raised" relief="embossed"/>
  <label text="Flat"/>
</ui>)");
    ASSERT_TRUE(ui);
    const auto& w = UiInternals::tree(*ui).root.children;
    EXPECT_EQ(w[0]->relief, TextRelief::Engraved);
    EXPECT_FLOAT_EQ(w[0]->reliefDepth, 3.5f);
    EXPECT_EQ(w[1]->relief, TextRelief::Embossed);
    EXPECT_FLOAT_EQ(w[1]->reliefDepth, 2.0f);  // the documented default
    EXPECT_EQ(w[2]->relief, TextRelief::None);
}

// Every attribute measured in pixels takes the unit as lengths do; other numbers do not.
TEST(Elements, PixelAttributesTakeThePxUnit) {
    auto ui = loadClean(R"(<ui width="320px" height="180px">
  <column padding="8px" spacing="4px">
    <label text="Speed" font-size="48px" relief="engraved" relief-depth="2px"/>
    <button corner-radius="12px" bevel-width="6px" lift="3px"/>
  </column>
</ui>)");
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->declaredSize().width, 320);
    EXPECT_EQ(ui->declaredSize().height, 180);
    const Widget& column = *UiInternals::tree(*ui).root.children.at(0);
    EXPECT_FLOAT_EQ(column.padding, 8.0f);
    EXPECT_FLOAT_EQ(column.spacing, 4.0f);
    EXPECT_FLOAT_EQ(column.children.at(0)->fontSize, 48.0f);
    EXPECT_FLOAT_EQ(column.children.at(0)->reliefDepth, 2.0f);
    EXPECT_FLOAT_EQ(column.children.at(1)->shape.cornerRadius, 12.0f);
    EXPECT_FLOAT_EQ(column.children.at(1)->shape.bevelWidth, 6.0f);
    EXPECT_FLOAT_EQ(column.children.at(1)->lift, 3.0f);
    const UiLoadResult opacity = Ui::loadString(R"(<ui><button opacity="1px"/></ui>)", "case.xml");
    ASSERT_EQ(opacity.diagnostics.size(), 1u);
    EXPECT_EQ(opacity.diagnostics[0].message, "invalid value '1px' for 'opacity': expected a number from 0 to 1");
}

TEST(Elements, MaterialsExtendABaseAndSetEveryField) {
    const std::string probe = test::sourcePath("assets/probes/studio_small_03_256.hdr");
    auto ui = loadClean(R"(<ui>
  <materials>
    <material name="custom" extends="plastic" albedo="#808080" specular="#0a0a0a" roughness="0.7" metallic="false"
              att-diffuse="0.9" att-reflection="1.2" bump-map=")" + probe + R"(" normal-map=")" + probe +
                        R"(" gloss-map=")" + probe + R"(" bump-depth="3" parallax="true" ior="1.33" frost="0.2" transmission="0.5"
              anisotropy="0.4" brush-angle="45deg"/>
    <material name="tinted-gold" extends="gold" tint="#ff0000"/>
  </materials>
  <button material="custom"/>
  <button material="tinted-gold"/>
</ui>)");
    ASSERT_TRUE(ui);
    const Material& m = UiInternals::tree(*ui).root.children.at(0)->material;
    EXPECT_NEAR(m.albedo.r, srgbToLinear(128.0f / 255.0f), 1e-6f);
    EXPECT_NEAR(m.specularColor.g, srgbToLinear(10.0f / 255.0f), 1e-6f);
    EXPECT_FLOAT_EQ(m.roughness, 0.7f);
    EXPECT_FALSE(m.metallic);
    EXPECT_FLOAT_EQ(m.attDiffuse, 0.9f);
    EXPECT_FLOAT_EQ(m.attReflection, 1.2f);
    EXPECT_EQ(m.bumpMapPath, probe);
    EXPECT_EQ(m.normalMapPath, probe);
    EXPECT_EQ(m.glossMapPath, probe);
    EXPECT_FLOAT_EQ(m.bumpDepth, 3.0f);
    EXPECT_TRUE(m.parallax);
    EXPECT_FLOAT_EQ(m.indexOfRefraction, 1.33f);
    EXPECT_FLOAT_EQ(m.frost, 0.2f);
    EXPECT_FLOAT_EQ(m.transmission, 0.5f);
    EXPECT_FLOAT_EQ(m.anisotropy, 0.4f);
    EXPECT_NEAR(m.brushAngleDegrees, 45.0f, 1e-4f);
    const Material& gold = UiInternals::tree(*ui).root.children.at(1)->material;
    EXPECT_FLOAT_EQ(gold.specularColor.r, 1.0f);  // gold's red reflectance, tinted by pure red
    EXPECT_FLOAT_EQ(gold.specularColor.g, 0.0f);
    EXPECT_FLOAT_EQ(gold.roughness, builtinMaterial("gold")->roughness);
}

TEST(Elements, MaterialsResolveInAnyOrderAndDefaultsAreDocumented) {
    auto ui = loadClean(R"(<ui>
  <materials>
    <material name="top" extends="middle" roughness="0.9"/>
    <material name="middle" extends="chrome" att-reflection="0.5"/>
    <material name="plain"/>
  </materials>
  <button material="top"/>
  <button material="plain"/>
</ui>)");
    ASSERT_TRUE(ui);
    const Material& top = UiInternals::tree(*ui).root.children.at(0)->material;
    EXPECT_TRUE(top.metallic);
    EXPECT_FLOAT_EQ(top.attReflection, 0.5f);
    EXPECT_FLOAT_EQ(top.roughness, 0.9f);
    const Material& plain = UiInternals::tree(*ui).root.children.at(1)->material;
    EXPECT_FLOAT_EQ(plain.bumpDepth, 1.5f);
    EXPECT_FALSE(plain.parallax);
    EXPECT_FLOAT_EQ(plain.roughness, Material{}.roughness);
}

TEST(Elements, DataDeclaresTypedValuesWithDefaults) {
    auto ui = loadClean(R"(<ui>
  <data>
    <value name="a.number" type="number" default="0.5"/>
    <value name="a.flag" type="boolean" default="true"/>
    <value name="a.text" type="text" default="Hello"/>
    <value name="a.colour" type="color" default="#ff0000"/>
    <value name="zero" type="number"/>
  </data>
</ui>)");
    ASSERT_TRUE(ui);
    const DataModel& model = *UiInternals::tree(*ui).behaviour.model;
    EXPECT_EQ(*model.find("a.number"), DataValue(0.5));
    EXPECT_EQ(*model.find("a.flag"), DataValue(true));
    EXPECT_EQ(*model.find("a.text"), DataValue(std::string("Hello")));
    EXPECT_EQ(*model.find("a.colour"), DataValue(glm::vec4(1, 0, 0, 1)));
    EXPECT_EQ(*model.find("zero"), DataValue(0.0));
}

TEST(Elements, BindingsAcceptEveryBindablePropertyType) {
    auto ui = loadClean(R"(<ui>
  <data>
    <value name="n" type="number" default="30"/>
    <value name="b" type="boolean" default="false"/>
    <value name="t" type="text" default="gold"/>
    <value name="c" type="color" default="#00ff00"/>
  </data>
  <label id="l" text="{t}" color="{c}" visible="{b}" width="{n}"/>
  <image id="i" src="{t}" rotation="{n}"/>
  <button id="m" material="{t}"/>
</ui>)");
    ASSERT_TRUE(ui);
    const auto& w = UiInternals::tree(*ui).root.children;
    EXPECT_EQ(w[0]->text, "gold");
    EXPECT_FLOAT_EQ(w[0]->textColor.g, 1.0f);
    EXPECT_FALSE(w[0]->visible);
    EXPECT_EQ(w[0]->width.unit, Length::Unit::Pixels);
    EXPECT_FLOAT_EQ(w[0]->width.value, 30.0f);
    EXPECT_NEAR(w[1]->rotationRadians, 30.0f * 3.14159265f / 180.0f, 1e-6f);  // numbers bind to degrees
    EXPECT_EQ(w[2]->materialName, "gold");
    EXPECT_TRUE(w[2]->material.metallic);
}

TEST(Elements, StatesAndTransitionsAreRecordedPerWidget) {
    auto ui = loadClean(R"ui(<ui>
  <button id="b">
    <state name="hovered" tint="#ffffff"/>
    <state name="focused" bevel-width="12"/>
    <state name="pressed" opacity="0.5"/>
    <state name="disabled" opacity="0.2"/>
    <transition property="opacity" duration="150ms" easing="ease-out" delay="10ms"/>
    <transition property="tint" duration="0.2s" easing="cubic-bezier(0.1, 0.7, 1.0, 0.1)"/>
  </button>
  <toggle id="t"><state name="checked" tint="#00ff00"/></toggle>
</ui>)ui");
    ASSERT_TRUE(ui);
    UiTree& tree = UiInternals::tree(*ui);
    const WidgetBehaviour& b = tree.behaviour.widgets.at(tree.root.children.at(0)->key);
    EXPECT_EQ(b.states.size(), 4u);
    ASSERT_EQ(b.transitions.size(), 2u);
    EXPECT_DOUBLE_EQ(b.transitions[0].durationSeconds, 0.15);
    EXPECT_DOUBLE_EQ(b.transitions[0].delaySeconds, 0.01);
    EXPECT_FLOAT_EQ(b.transitions[1].easing.y1, 0.7f);
}

TEST(Elements, UiAndLightingAttributesStillApply) {
    auto ui = loadClean(R"(<ui width="320" height="200" background="navy" viewer-distance="900" bloom="0" dither="false">
  <lighting source="default" exposure="1" tone-mapping="reinhard" diffuse="approx" reflection-size="128" specular-levels="4"/>
</ui>)");
    ASSERT_TRUE(ui);
    EXPECT_EQ(ui->declaredSize().width, 320);
    EXPECT_FLOAT_EQ(UiInternals::tree(*ui).viewerDistance, 900.0f);
    EXPECT_EQ(ui->lighting().toneMap, ToneMapOperator::Reinhard);
    EXPECT_EQ(ui->lighting().reflectionWidth, 128);
    EXPECT_EQ(ui->lighting().specularLevels, 4);
    EXPECT_FALSE(ui->display().dither);
}

TEST(Elements, EverySampleLoadsWithoutDiagnostics) {
    int loaded = 0;
    for (const auto& folder : std::filesystem::directory_iterator(test::sourcePath("samples"))) {
        // samples/embed/player.xml uses a widget type its application registers; embed_package runs it there.
        if (!folder.is_directory() || folder.path().filename() == "embed") continue;
        for (const auto& file : std::filesystem::directory_iterator(folder.path())) {
            if (file.path().extension() != ".xml") continue;
            const UiLoadResult result = Ui::loadFile(file.path().string());
            EXPECT_TRUE(result.ui) << file.path();
            for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
            ++loaded;
        }
    }
    std::printf("samples loaded: %d\n", loaded);
    EXPECT_GE(loaded, 3);
}

}  // namespace
}  // namespace glint
