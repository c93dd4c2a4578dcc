#include <glint/Ui.h>

#include "test_paths.h"
#include "markup/ui_internals.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

UiLoadResult load(const std::string& text) { return Ui::loadString(text, "case.xml"); }

// The one error a case must produce, printed so that a failing expectation shows what the author would see.
Diagnostic onlyError(const UiLoadResult& result) {
    EXPECT_FALSE(result.ui);
    EXPECT_EQ(result.diagnostics.size(), 1u);
    for (const Diagnostic& d : result.diagnostics) std::printf("%s", formatDiagnostic(d).c_str());
    return result.diagnostics.empty() ? Diagnostic{} : result.diagnostics.front();
}

TEST(UiLoader, BuildsTheTreeWithLightingAndMaterials) {
    const UiLoadResult result = load(R"(<ui width="400" height="200" background="#000">
  <lighting source="default" exposure="-1" tone-mapping="aces" diffuse="sh9"/>
  <row spacing="8"><button id="a" material="gold" tint="#ff0000"/><spacer width="fill"/></row>
</ui>)");
    ASSERT_TRUE(result.ui) << (result.diagnostics.empty() ? "" : formatDiagnostic(result.diagnostics[0]));
    EXPECT_TRUE(result.diagnostics.empty());
    EXPECT_EQ(result.ui->declaredSize().width, 400);
    EXPECT_EQ(result.ui->lighting().toneMap, ToneMapOperator::Aces);
    EXPECT_EQ(result.ui->lighting().diffuseMethod, DiffuseMethod::Sh9);
    EXPECT_EQ(result.ui->lighting().exposureEv, -1.0f);
    const Widget& row = *UiInternals::tree(*result.ui).root.children.at(0);
    ASSERT_EQ(row.children.size(), 2u);
    const Widget& button = *row.children[0];
    EXPECT_EQ(button.id, "a");
    EXPECT_EQ(button.materialName, "gold");
    EXPECT_TRUE(button.material.metallic);
    ASSERT_TRUE(button.tint);
    // Gold tinted red keeps only gold's red reflectance.
    const Material drawn = tinted(button.material, *button.tint);
    EXPECT_NEAR(drawn.specularColor.r, 1.0f, 1e-6f);
    EXPECT_NEAR(drawn.specularColor.g, 0.0f, 1e-6f);
}

TEST(UiLoader, MisspeltElementGetsPositionAndSuggestion) {
    const Diagnostic d = onlyError(load("<ui>\n  <column>\n    <buton/>\n  </column>\n</ui>"));
    EXPECT_EQ(d.file, "case.xml");
    EXPECT_EQ(d.line, 3);
    EXPECT_EQ(d.column, 5);
    EXPECT_EQ(d.message, "unknown element <buton>; did you mean <button>?");
    EXPECT_EQ(formatDiagnostic(d),
              "case.xml:3:5: error: unknown element <buton>; did you mean <button>?\n     <buton/>\n     ^\n");
}

TEST(UiLoader, UnknownAttributePointsAtItsName) {
    const Diagnostic d = onlyError(load("<ui>\n  <button id=\"x\" materal=\"chrome\"/>\n</ui>"));
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(d.column, 18);
    EXPECT_EQ(d.message, "unknown attribute 'materal' on <button>; did you mean 'material'?");
}

TEST(UiLoader, BadValuesPointAtTheValue) {
    Diagnostic d = onlyError(load("<ui>\n  <button width=\"12em\"/>\n</ui>"));
    EXPECT_EQ(d.column, 18);
    EXPECT_NE(d.message.find("invalid value '12em' for 'width'"), std::string::npos);
    d = onlyError(load("<ui><button bevel=\"rounded\"/></ui>"));
    EXPECT_NE(d.message.find("did you mean 'round'?"), std::string::npos);
    d = onlyError(load("<ui><button opacity=\"1.5\"/></ui>"));
    EXPECT_NE(d.message.find("expected a number from 0 to 1"), std::string::npos);
    d = onlyError(load("<ui><button material=\"crome\"/></ui>"));
    EXPECT_EQ(d.message, "unknown material 'crome'; did you mean 'chrome'?");
    d = onlyError(load("<ui background=\"#12345\"/>"));
    EXPECT_NE(d.message.find("expected a colour"), std::string::npos);
}

TEST(UiLoader, DuplicateIdsAndMisplacedElementsAreErrors) {
    const UiLoadResult duplicate = load("<ui><button id=\"a\"/><button id=\"a\"/></ui>");
    ASSERT_EQ(duplicate.diagnostics.size(), 2u);
    EXPECT_EQ(duplicate.diagnostics[0].message, "duplicate id 'a'");
    EXPECT_EQ(duplicate.diagnostics[0].column, 33);
    EXPECT_EQ(duplicate.diagnostics[1].severity, Severity::Note);
    EXPECT_EQ(duplicate.diagnostics[1].column, 17);
    Diagnostic d = onlyError(load("<ui><button><button/></button></ui>"));
    EXPECT_EQ(d.message, "<button> cannot contain elements");
    d = onlyError(load("<ui><lighting/><lighting/></ui>"));
    EXPECT_EQ(d.message, "a <ui> has at most one <lighting> element");
    d = onlyError(load("<ui><toggle>On</toggle></ui>"));
    EXPECT_EQ(d.message, "text is not allowed between the tags of <toggle>: only an element with a text property "
                         "(<label>, <button>, <text-field>) takes it");
    d = onlyError(load("<column/>"));
    EXPECT_EQ(d.message, "the root element must be <ui>, not <column>");
}

TEST(UiLoader, MissingEnvironmentImageIsReportedAtTheSource) {
    const Diagnostic d = onlyError(load("<ui>\n  <lighting source=\"no/such/probe.hdr\"/>\n</ui>"));
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(d.column, 21);
    EXPECT_NE(d.message.find("environment image 'no/such/probe.hdr' not found"), std::string::npos);
}

TEST(UiLoader, CameraSourcesResolveTheirFilesAgainstTheUiFile) {
    const std::string ui = test::sourcePath("samples/seed/teapot.xml");
    UiLoadResult loaded = Ui::loadString(
        R"(<ui><lighting source="virtual:../../assets/probes/venice_sunset_256.hdr?size=64x48&amp;path=turn"/></ui>)", ui);
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    ASSERT_TRUE(loaded.ui);
    const std::string& source = loaded.ui->lighting().source;
    EXPECT_EQ(source.rfind("virtual:", 0), 0u) << source;
    EXPECT_NE(source.find("samples/seed/../../assets/probes/venice_sunset_256.hdr?size=64x48&path=turn"),
              std::string::npos)
        << source;

    loaded = Ui::loadString(R"(<ui><lighting source="area-light"/></ui>)", ui);
    ASSERT_TRUE(loaded.ui);
    EXPECT_EQ(loaded.ui->lighting().source, "area-light");
    loaded = Ui::loadString(R"(<ui><lighting source="libcamera"/></ui>)", ui);
    EXPECT_TRUE(loaded.ui) << "devices are opened when the lighting is built, not by the markup";

    const Diagnostic d = onlyError(load("<ui>\n  <lighting source=\"frames:no/such/folder\"/>\n</ui>"));
    EXPECT_EQ(d.line, 2);
    EXPECT_NE(d.message.find("frames folder 'no/such/folder' not found"), std::string::npos) << d.message;
}

// The source string is parsed where it is written (source/source_spec.h), so a malformed one is an error at the
// attribute rather than when the lighting is built; the files under a fault plan are checked like any other.
TEST(UiLoader, MalformedSourceStringsAreReportedAtTheSource) {
    Diagnostic d = onlyError(load("<ui>\n  <lighting source=\"virtual:probe.hdr?sise=10x10\"/>\n</ui>"));
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(d.column, 21);
    EXPECT_EQ(d.message, "source 'virtual:probe.hdr?sise=10x10': unknown option 'sise' (virtual takes back-exposures, "
                         "back-fov, bracket, exposure, fill, front-fov, highlights, interval, map, noise, path, profile, "
                         "rate, response, seed, size, stops, supersample, time, well)");
    d = onlyError(load("<ui>\n  <lighting source=\"video:a.avi,b.avi,c.avi\"/>\n</ui>"));
    EXPECT_EQ(d.message, "source 'video:a.avi,b.avi,c.avi': expected video:FRONT[,BACK]");
    d = onlyError(load("<ui>\n  <lighting source=\"faults:disconnect@2|frames:no/such/folder\"/>\n</ui>"));
    EXPECT_EQ(d.line, 2);
    EXPECT_NE(d.message.find("frames folder 'no/such/folder' not found"), std::string::npos) << d.message;
}

TEST(UiLoader, SyntaxErrorsGiveOneErrorWithLineAndColumn) {
    const UiLoadResult result = load("<ui>\n  <row>\n    <button/>\n  </column>\n</ui>\n");
    EXPECT_FALSE(result.ui);
    ASSERT_EQ(result.diagnostics.size(), 2u);
    const Diagnostic& d = result.diagnostics[0];
    EXPECT_EQ(d.line, 4);
    EXPECT_EQ(d.column, 3);
    EXPECT_EQ(d.message, "closing tag </column> does not match <row>");
    EXPECT_EQ(result.diagnostics[1].severity, Severity::Note);
    EXPECT_EQ(result.diagnostics[1].line, 2);
    EXPECT_EQ(result.diagnostics[1].message, "<row> is opened here");
}

TEST(UiLoader, MissingFileIsAnErrorNamingIt) {
    const UiLoadResult result = Ui::loadFile("no-such-ui.xml");
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(formatDiagnostic(result.diagnostics[0]), "no-such-ui.xml: error: cannot open UI file\n");
}

TEST(UiLoader, EverySampleLoadsWithoutDiagnostics) {
    for (const char* sample : {"samples/first-button/first-button.xml", "samples/showcase/showcase.xml"}) {
        const UiLoadResult result = Ui::loadFile(test::sourcePath(sample));
        EXPECT_TRUE(result.ui) << sample;
        for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    }
}

}  // namespace
}  // namespace glint
