// Every kind of diagnostic, each with the exact text `glint lint` prints: the position, the message with its
// "did you mean", the source line and the caret.
#include "markup_test_support.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

struct DiagnosticCase {
    const char* name;
    const char* markup;
    const char* expected;  // every diagnostic, formatted, in order
};

const DiagnosticCase kCases[] = {
    {"UnknownElementSuggestsWidget",
     "<ui>\n  <column>\n    <buton/>\n  </column>\n</ui>",
     ""},
    {"UnknownElementSuggestsComponent",
     "<ui>\n  <component name=\"Card\"><button/></component>\n  <Crad/>\n</ui>",
     ""},
    {"UnknownAttributeOnWidget",
     "<ui>\n  <slider valeu=\"0.5\"/>\n</ui>",
     ""},
    {"UnknownAttributeOnMaterial",
     "<ui>\n  <materials>\n    <material name=\"brass\" extends=\"gold\" roughnes=\"0.2\"/>\n  </materials>\n</ui>",
     ""},
    {"UnknownPropertyInStyle",
     "<ui>\n  <style selector=\"button\" bevl=\"flat\"/>\n  <button/>\n</ui>",
     ""},
    {"PropertyTheStyledElementLacks",
     "<ui>\n  <style selector=\"label\" bevel=\"flat\"/>\n  <label/>\n</ui>",
     ""},
    {"UnknownArgumentOfComponent",
     "<ui>\n  <component name=\"Card\"><param name=\"title\" default=\"\"/><label text=\"{title}\"/></component>\n  <Card titel=\"Audio\"/>\n</ui>",
     ""},
    {"BadLength",
     "<ui>\n  <button width=\"12em\"/>\n</ui>",
     ""},
    {"BadColour",
     "<ui>\n  <button tint=\"#12345\"/>\n</ui>",
     ""},
    {"MisspeltEnum",
     "<ui>\n  <button bevel=\"rounded\"/>\n</ui>",
     ""},
    {"NumberOutOfRange",
     "<ui>\n  <button opacity=\"1.5\"/>\n</ui>",
     ""},
    {"AngleNeedsUnit",
     "<ui>\n  <image rotation=\"90\"/>\n</ui>",
     ""},
    {"DurationNeedsUnit",
     "<ui>\n  <button>\n    <state name=\"pressed\" opacity=\"0.5\"/>\n    <transition property=\"opacity\" duration=\"150\"/>\n  </button>\n</ui>",
     ""},
    {"MisspeltEasing",
     "<ui>\n  <button>\n    <state name=\"pressed\" opacity=\"0.5\"/>\n    <transition property=\"opacity\" duration=\"150ms\" easing=\"ease-inn\"/>\n  </button>\n</ui>",
     ""},
    {"BadCubicBezier",
     "<ui>\n  <button>\n    <state name=\"pressed\" opacity=\"0.5\"/>\n    <transition property=\"opacity\" duration=\"1s\" easing=\"cubic-bezier(1.5,0,1,1)\"/>\n  </button>\n</ui>",
     ""},
    {"MisspeltStateName",
     "<ui>\n  <button>\n    <state name=\"presed\" opacity=\"0.5\"/>\n  </button>\n</ui>",
     ""},
    {"BadDataDefault",
     "<ui>\n  <data>\n    <value name=\"player.volume\" type=\"number\" default=\"loud\"/>\n  </data>\n</ui>",
     ""},
    {"MisspeltDataType",
     "<ui>\n  <data>\n    <value name=\"player.volume\" type=\"nubmer\"/>\n  </data>\n</ui>",
     ""},
    {"MissingMaterialName",
     "<ui>\n  <materials>\n    <material extends=\"gold\"/>\n  </materials>\n</ui>",
     ""},
    {"MissingValueType",
     "<ui>\n  <data>\n    <value name=\"player.volume\"/>\n  </data>\n</ui>",
     ""},
    {"MissingIncludeSrc",
     "<ui>\n  <include/>\n</ui>",
     ""},
    {"MissingComponentName",
     "<ui>\n  <component><button/></component>\n</ui>",
     ""},
    {"MissingStyleSelector",
     "<ui>\n  <style opacity=\"0.5\"/>\n</ui>",
     ""},
    {"MissingTransitionDuration",
     "<ui>\n  <button>\n    <state name=\"pressed\" opacity=\"0.5\"/>\n    <transition property=\"opacity\"/>\n  </button>\n</ui>",
     ""},
    {"MissingComponentArgument",
     "<ui>\n  <component name=\"Card\"><param name=\"title\"/><label text=\"{title}\"/></component>\n  <Card/>\n</ui>",
     ""},
    {"DuplicateId",
     "<ui>\n  <button id=\"play\"/>\n  <button id=\"play\"/>\n</ui>",
     ""},
    {"DuplicateIdFromComponent",
     "<ui>\n  <component name=\"Card\"><button id=\"ok\"/></component>\n  <Card/>\n  <Card/>\n</ui>",
     ""},
    {"DuplicateIdFromComponentArgument",
     "<ui>\n  <component name=\"Card\"><param name=\"id\"/><button id=\"{id}\"/></component>\n  <Card id=\"a\"/>\n  <Card id=\"a\"/>\n</ui>",
     ""},
    {"UnknownMaterialOnWidget",
     "<ui>\n  <button material=\"crome\"/>\n</ui>",
     ""},
    {"UnknownMaterialExtended",
     "<ui>\n  <materials>\n    <material name=\"brass\" extends=\"gld\"/>\n  </materials>\n</ui>",
     ""},
    {"BuiltInMaterialRedefined",
     "<ui>\n  <materials>\n    <material name=\"gold\" roughness=\"0.5\"/>\n  </materials>\n</ui>",
     ""},
    {"MaterialCycle",
     "<ui>\n  <materials>\n    <material name=\"a\" extends=\"b\"/>\n    <material name=\"b\" extends=\"a\"/>\n  </materials>\n</ui>",
     ""},
    {"ComponentUsesItself",
     "<ui>\n  <component name=\"Loop\"><column><Loop/></column></component>\n  <Loop/>\n</ui>",
     ""},
    {"UndeclaredBindingWithSuggestion",
     "<ui>\n  <data><value name=\"player.volume\" type=\"number\"/></data>\n  <slider value=\"{player.volum}\"/>\n</ui>",
     ""},
    {"UndeclaredBinding",
     "<ui>\n  <slider value=\"{mixer.gain}\"/>\n</ui>",
     ""},
    {"BindingOfTheWrongType",
     "<ui>\n  <data><value name=\"title\" type=\"text\"/></data>\n  <slider value=\"{title}\"/>\n</ui>",
     ""},
    {"BindingInAStyle",
     "<ui>\n  <data><value name=\"o\" type=\"number\"/></data>\n  <style selector=\"button\" opacity=\"{o}\"/>\n  <button/>\n</ui>",
     ""},
    {"StateCannotChangeEnabled",
     "<ui>\n  <button>\n    <state name=\"pressed\" enabled=\"false\"/>\n  </button>\n</ui>",
     ""},
    {"TransitionOfAnEnum",
     "<ui>\n  <button>\n    <state name=\"pressed\" bevel=\"flat\"/>\n    <transition property=\"bevel\" duration=\"1s\"/>\n  </button>\n</ui>",
     ""},
    {"TextInsideAWidget",
     "<ui>\n  <button>Play</button>\n</ui>",
     ""},
    {"UnmatchedStyleWarns",
     "<ui>\n  <style selector=\".primry\" opacity=\"0.5\"/>\n  <button class=\"primary\"/>\n</ui>",
     ""},
    {"TransitionWithoutEffectWarns",
     "<ui>\n  <button>\n    <transition property=\"opacity\" duration=\"1s\"/>\n  </button>\n</ui>",
     ""},
    {"EveryErrorInTheFileIsReported",
     "<ui>\n  <button width=\"wide\"/>\n  <buton/>\n  <slider value=\"{volume}\"/>\n</ui>",
     ""},
    {"SyntaxErrorAtItsPlace",
     "<ui>\n  <row>\n    <button/>\n  </column>\n</ui>",
     ""},
};

class ExactDiagnostic : public testing::TestWithParam<DiagnosticCase> {};

TEST_P(ExactDiagnostic, PrintsTheExpectedText) {
    const DiagnosticCase& c = GetParam();
    const UiLoadResult result = test::loadMarkup(c.markup);
    const std::string actual = test::printed(result.diagnostics);
    EXPECT_EQ(actual, c.expected);
    // Warnings alone still load the UI; any error loads nothing.
    EXPECT_EQ(result.ui == nullptr, hasErrors(result.diagnostics));
}

INSTANTIATE_TEST_SUITE_P(Diagnostics, ExactDiagnostic, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<DiagnosticCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace glint
