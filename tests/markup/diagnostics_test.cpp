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
     "case.xml:3:5: error: unknown element <buton>; did you mean <button>?\n"
     "     <buton/>\n"
     "     ^\n"},
    {"UnknownElementSuggestsComponent",
     "<ui>\n"
     "  <component name=\"Card\"><button/></component>\n"
     "  <Crad/>\n"
     "</ui>",
     "case.xml:3:3: error: unknown element <Crad>; did you mean <Card>?\n"
     "   <Crad/>\n"
     "   ^\n"},
    {"UnknownAttributeOnWidget",
     "<ui>\n  <slider valeu=\"0.5\"/>\n</ui>",
     "case.xml:2:11: error: unknown attribute 'valeu' on <slider>; did you mean 'value'?\n"
     "   <slider valeu=\"0.5\"/>\n"
     "           ^\n"},
    {"UnknownAttributeOnMaterial",
     "<ui>\n"
     "  <materials>\n"
     "    <material name=\"brass\" extends=\"gold\" roughnes=\"0.2\"/>\n"
     "  </materials>\n"
     "</ui>",
     "case.xml:3:43: error: unknown attribute 'roughnes' on <material>; did you mean 'roughness'?\n"
     "     <material name=\"brass\" extends=\"gold\" roughnes=\"0.2\"/>\n"
     "                                           ^\n"},
    {"UnknownPropertyInStyle",
     "<ui>\n"
     "  <style selector=\"button\" bevl=\"flat\"/>\n"
     "  <button/>\n"
     "</ui>",
     "case.xml:2:28: error: unknown attribute 'bevl' on <style>; did you mean 'bevel'?\n"
     "   <style selector=\"button\" bevl=\"flat\"/>\n"
     "                            ^\n"},
    {"PropertyTheStyledElementLacks",
     "<ui>\n"
     "  <style selector=\"label\" bevel=\"flat\"/>\n"
     "  <label/>\n"
     "</ui>",
     "case.xml:2:27: error: <label> has no property 'bevel'\n"
     "   <style selector=\"label\" bevel=\"flat\"/>\n"
     "                           ^\n"},
    {"UnknownArgumentOfComponent",
     "<ui>\n"
     "  <component name=\"Card\"><param name=\"title\" default=\"\"/><label text=\"{title}\"/></component>\n"
     "  <Card titel=\"Audio\"/>\n"
     "</ui>",
     "case.xml:3:9: error: unknown attribute 'titel' on <Card>; did you mean 'title'?\n"
     "   <Card titel=\"Audio\"/>\n"
     "         ^\n"},
    {"BadLength",
     "<ui>\n  <button width=\"12em\"/>\n</ui>",
     "case.xml:2:18: error: invalid value '12em' for 'width': expected a length (pixels such as 120 or 120px, a percentage, or fill)\n"
     "   <button width=\"12em\"/>\n"
     "                  ^\n"},
    {"BadColour",
     "<ui>\n  <button tint=\"#12345\"/>\n</ui>",
     "case.xml:2:17: error: invalid value '#12345' for 'tint': expected a colour (#rgb, #rrggbb, #rrggbbaa or a name)\n"
     "   <button tint=\"#12345\"/>\n"
     "                 ^\n"},
    {"MisspeltEnum",
     "<ui>\n  <button bevel=\"rounded\"/>\n</ui>",
     "case.xml:2:18: error: invalid value 'rounded' for 'bevel': expected one of flat, round, chamfer; did you mean 'round'?\n"
     "   <button bevel=\"rounded\"/>\n"
     "                  ^\n"},
    {"NumberOutOfRange",
     "<ui>\n  <button opacity=\"1.5\"/>\n</ui>",
     "case.xml:2:20: error: invalid value '1.5' for 'opacity': expected a number from 0 to 1\n"
     "   <button opacity=\"1.5\"/>\n"
     "                    ^\n"},
    {"MisspeltRelief",
     "<ui>\n  <label text=\"Brass\" relief=\"engrave\"/>\n</ui>",
     "case.xml:2:31: error: invalid value 'engrave' for 'relief': expected one of none, engraved, embossed; did you mean 'engraved'?\n"
     "   <label text=\"Brass\" relief=\"engrave\"/>\n"
     "                               ^\n"},
    {"ReliefDepthOutOfRange",
     "<ui>\n  <button relief=\"embossed\" relief-depth=\"20\"/>\n</ui>",
     "case.xml:2:43: error: invalid value '20' for 'relief-depth': expected a number of pixels from 0 to 16 (such as 12 or 12px)\n"
     "   <button relief=\"embossed\" relief-depth=\"20\"/>\n"
     "                                           ^\n"},
    {"ParallaxWithoutBumpMap",
     "<ui>\n"
     "  <materials>\n"
     "    <material name=\"deep\" extends=\"chrome\" parallax=\"true\"/>\n"
     "  </materials>\n"
     "</ui>",
     "case.xml:3:54: error: parallax needs a bump-map: its heights are what the view ray meets\n"
     "     <material name=\"deep\" extends=\"chrome\" parallax=\"true\"/>\n"
     "                                                      ^\n"},
    {"AngleNeedsUnit",
     "<ui>\n  <model rotation=\"90\"/>\n</ui>",
     "case.xml:2:20: error: invalid value '90' for 'rotation': expected an angle with its unit (90deg or 1.57rad)\n"
     "   <model rotation=\"90\"/>\n"
     "                    ^\n"},
    {"DurationNeedsUnit",
     "<ui>\n"
     "  <button>\n"
     "    <state name=\"pressed\" opacity=\"0.5\"/>\n"
     "    <transition property=\"opacity\" duration=\"150\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:4:46: error: invalid value '150' for 'duration': expected a duration from 0 to 60 seconds with its unit (150ms or 0.2s)\n"
     "     <transition property=\"opacity\" duration=\"150\"/>\n"
     "                                              ^\n"},
    {"MisspeltEasing",
     "<ui>\n"
     "  <button>\n"
     "    <state name=\"pressed\" opacity=\"0.5\"/>\n"
     "    <transition property=\"opacity\" duration=\"150ms\" easing=\"ease-inn\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:4:61: error: invalid value 'ease-inn' for 'easing': expected linear, ease, ease-in, ease-out, ease-in-out or cubic-bezier(x1, y1, x2, y2) with x1 and x2 from 0 to 1; did you mean 'ease-in'?\n"
     "     <transition property=\"opacity\" duration=\"150ms\" easing=\"ease-inn\"/>\n"
     "                                                             ^\n"},
    {"BadCubicBezier",
     "<ui>\n"
     "  <button>\n"
     "    <state name=\"pressed\" opacity=\"0.5\"/>\n"
     "    <transition property=\"opacity\" duration=\"1s\" easing=\"cubic-bezier(1.5,0,1,1)\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:4:58: error: invalid value 'cubic-bezier(1.5,0,1,1)' for 'easing': expected linear, ease, ease-in, ease-out, ease-in-out or cubic-bezier(x1, y1, x2, y2) with x1 and x2 from 0 to 1\n"
     "     <transition property=\"opacity\" duration=\"1s\" easing=\"cubic-bezier(1.5,0,1,1)\"/>\n"
     "                                                          ^\n"},
    {"MisspeltStateName",
     "<ui>\n"
     "  <button>\n"
     "    <state name=\"presed\" opacity=\"0.5\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:3:18: error: invalid value 'presed' for 'name': expected one of hovered, focused, pressed, checked, selected, disabled; did you mean 'pressed'?\n"
     "     <state name=\"presed\" opacity=\"0.5\"/>\n"
     "                  ^\n"},
    {"BadDataDefault",
     "<ui>\n"
     "  <data>\n"
     "    <value name=\"player.volume\" type=\"number\" default=\"loud\"/>\n"
     "  </data>\n"
     "</ui>",
     "case.xml:3:56: error: invalid value 'loud' for 'default': expected a number\n"
     "     <value name=\"player.volume\" type=\"number\" default=\"loud\"/>\n"
     "                                                        ^\n"},
    {"MisspeltDataType",
     "<ui>\n"
     "  <data>\n"
     "    <value name=\"player.volume\" type=\"nubmer\"/>\n"
     "  </data>\n"
     "</ui>",
     "case.xml:3:39: error: invalid value 'nubmer' for 'type': expected one of number, boolean, text, color; did you mean 'number'?\n"
     "     <value name=\"player.volume\" type=\"nubmer\"/>\n"
     "                                       ^\n"},
    {"MissingMaterialName",
     "<ui>\n"
     "  <materials>\n"
     "    <material extends=\"gold\"/>\n"
     "  </materials>\n"
     "</ui>",
     "case.xml:3:5: error: missing required attribute 'name' on <material>\n"
     "     <material extends=\"gold\"/>\n"
     "     ^\n"},
    {"MissingValueType",
     "<ui>\n"
     "  <data>\n"
     "    <value name=\"player.volume\"/>\n"
     "  </data>\n"
     "</ui>",
     "case.xml:3:5: error: missing required attribute 'type' on <value>\n"
     "     <value name=\"player.volume\"/>\n"
     "     ^\n"},
    {"MissingIncludeSrc",
     "<ui>\n  <include/>\n</ui>",
     "case.xml:2:3: error: missing required attribute 'src' on <include>\n"
     "   <include/>\n"
     "   ^\n"},
    {"ImageWithoutPicture",
     "<ui>\n  <image material=\"gold\"/>\n</ui>",
     "case.xml:2:3: warning: missing attribute 'src' on <image>: it draws no picture\n"
     "   <image material=\"gold\"/>\n"
     "   ^\n"},
    {"MaterialAttributeOnALabel",
     "<ui>\n  <label text=\"Hi\" roughness=\"0.2\"/>\n</ui>",
     "case.xml:2:20: warning: 'roughness' has no effect: a <label> draws no lit surface; set it on the widget it "
     "lies on\n"
     "   <label text=\"Hi\" roughness=\"0.2\"/>\n"
     "                    ^\n"},
    {"MaterialAttributeOnAContainerWithoutMaterial",
     "<ui>\n  <column frost=\"0.4\"/>\n</ui>",
     "case.xml:2:11: warning: 'frost' has no effect: this <column> names no material, so it draws no lit surface\n"
     "   <column frost=\"0.4\"/>\n"
     "           ^\n"},
    {"ImageWithEmptySrc",
     "<ui>\n  <image src=\"\"/>\n</ui>",
     "case.xml:2:15: warning: empty 'src' on <image>: it draws no picture\n"
     "   <image src=\"\"/>\n"
     "               ^\n"},
    {"ImagePictureNotFound",
     "<ui>\n  <image src=\"/no/such/cover.png\"/>\n</ui>",
     "case.xml:2:15: warning: image '/no/such/cover.png' not found (looked for '/no/such/cover.png')\n"
     "   <image src=\"/no/such/cover.png\"/>\n"
     "               ^\n"},
    {"MissingComponentName",
     "<ui>\n  <component><button/></component>\n</ui>",
     "case.xml:2:3: error: missing required attribute 'name' on <component>\n"
     "   <component><button/></component>\n"
     "   ^\n"},
    {"MissingStyleSelector",
     "<ui>\n  <style opacity=\"0.5\"/>\n</ui>",
     "case.xml:2:3: error: missing required attribute 'selector' on <style>\n"
     "   <style opacity=\"0.5\"/>\n"
     "   ^\n"},
    {"MissingTransitionDuration",
     "<ui>\n"
     "  <button>\n"
     "    <state name=\"pressed\" opacity=\"0.5\"/>\n"
     "    <transition property=\"opacity\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:4:5: error: missing required attribute 'duration' on <transition>\n"
     "     <transition property=\"opacity\"/>\n"
     "     ^\n"},
    {"MissingComponentArgument",
     "<ui>\n"
     "  <component name=\"Card\"><param name=\"title\"/><label text=\"{title}\"/></component>\n"
     "  <Card/>\n"
     "</ui>",
     "case.xml:3:3: error: missing required attribute 'title' on <Card>\n"
     "   <Card/>\n"
     "   ^\n"},
    {"DuplicateId",
     "<ui>\n"
     "  <button id=\"play\"/>\n"
     "  <button id=\"play\"/>\n"
     "</ui>",
     "case.xml:3:15: error: duplicate id 'play'\n"
     "   <button id=\"play\"/>\n"
     "               ^\n"
     "case.xml:2:15: note: the first widget with id 'play' is here\n"
     "   <button id=\"play\"/>\n"
     "               ^\n"},
    {"DuplicateIdFromComponent",
     "<ui>\n"
     "  <component name=\"Card\"><button id=\"ok\"/></component>\n"
     "  <Card/>\n"
     "  <Card/>\n"
     "</ui>",
     "case.xml:4:3: error: duplicate id 'ok': every <Card> gets this id from its component; pass the id as a parameter\n"
     "   <Card/>\n"
     "   ^\n"},
    {"DuplicateIdFromComponentArgument",
     "<ui>\n"
     "  <component name=\"Card\"><param name=\"id\"/><button id=\"{id}\"/></component>\n"
     "  <Card id=\"a\"/>\n"
     "  <Card id=\"a\"/>\n"
     "</ui>",
     "case.xml:4:13: error: duplicate id 'a'\n"
     "   <Card id=\"a\"/>\n"
     "             ^\n"
     "case.xml:3:13: note: the first widget with id 'a' is here\n"
     "   <Card id=\"a\"/>\n"
     "             ^\n"},
    {"UnknownMaterialOnWidget",
     "<ui>\n  <button material=\"crome\"/>\n</ui>",
     "case.xml:2:21: error: unknown material 'crome'; did you mean 'chrome'?\n"
     "   <button material=\"crome\"/>\n"
     "                     ^\n"},
    {"UnknownMaterialExtended",
     "<ui>\n"
     "  <materials>\n"
     "    <material name=\"brass\" extends=\"gld\"/>\n"
     "  </materials>\n"
     "</ui>",
     "case.xml:3:37: error: unknown material 'gld'; did you mean 'gold'?\n"
     "     <material name=\"brass\" extends=\"gld\"/>\n"
     "                                     ^\n"},
    {"BuiltInMaterialRedefined",
     "<ui>\n"
     "  <materials>\n"
     "    <material name=\"gold\" roughness=\"0.5\"/>\n"
     "  </materials>\n"
     "</ui>",
     "case.xml:3:21: error: material 'gold' is built in; give yours another name and extend it\n"
     "     <material name=\"gold\" roughness=\"0.5\"/>\n"
     "                     ^\n"},
    {"MaterialCycle",
     "<ui>\n"
     "  <materials>\n"
     "    <material name=\"a\" extends=\"b\"/>\n"
     "    <material name=\"b\" extends=\"a\"/>\n"
     "  </materials>\n"
     "</ui>",
     "case.xml:4:33: error: materials extend each other in a cycle: a -> b -> a\n"
     "     <material name=\"b\" extends=\"a\"/>\n"
     "                                 ^\n"},
    {"ComponentUsesItself",
     "<ui>\n"
     "  <component name=\"Loop\"><column><Loop/></column></component>\n"
     "  <Loop/>\n"
     "</ui>",
     "case.xml:2:34: error: component <Loop> uses itself: <Loop> -> <Loop>\n"
     "   <component name=\"Loop\"><column><Loop/></column></component>\n"
     "                                  ^\n"
     "case.xml:3:3: note: in the <Loop> used here\n"
     "   <Loop/>\n"
     "   ^\n"},
    {"UndeclaredBindingWithSuggestion",
     "<ui>\n"
     "  <data><value name=\"player.volume\" type=\"number\"/></data>\n"
     "  <slider value=\"{player.volum}\"/>\n"
     "</ui>",
     "case.xml:3:19: error: binding to undeclared data 'player.volum'; did you mean 'player.volume'?\n"
     "   <slider value=\"{player.volum}\"/>\n"
     "                   ^\n"},
    {"UndeclaredBinding",
     "<ui>\n  <slider value=\"{mixer.gain}\"/>\n</ui>",
     "case.xml:2:19: error: binding to undeclared data 'mixer.gain'; declare it in <data> with <value name=\"mixer.gain\" type=\"...\"/>\n"
     "   <slider value=\"{mixer.gain}\"/>\n"
     "                   ^\n"},
    {"BindingOfTheWrongType",
     "<ui>\n"
     "  <data><value name=\"title\" type=\"text\"/></data>\n"
     "  <slider value=\"{title}\"/>\n"
     "</ui>",
     "case.xml:3:18: error: cannot bind 'value' (a number) to 'title' (text)\n"
     "   <slider value=\"{title}\"/>\n"
     "                  ^\n"},
    {"ExpressionTypeErrorAtItsOperator",
     "<ui>\n"
     "  <data><value name=\"car.speed\" type=\"number\"/><value name=\"car.name\" type=\"text\"/></data>\n"
     "  <label text=\"{car.name - car.speed} km/h\"/>\n"
     "</ui>",
     "case.xml:3:26: error: cannot apply '-' to text and a number\n"
     "   <label text=\"{car.name - car.speed} km/h\"/>\n"
     "                          ^\n"},
    {"UndeclaredNameInAnExpressionAfterAnEntity",
     "<ui>\n"
     "  <data><value name=\"player.playing\" type=\"boolean\"/><value name=\"player.muted\" type=\"boolean\"/></data>\n"
     "  <button visible=\"{player.playing &amp;&amp; !player.mute}\"/>\n"
     "</ui>",
     "case.xml:3:48: error: binding to undeclared data 'player.mute'; did you mean 'player.muted'?\n"
     "   <button visible=\"{player.playing &amp;&amp; !player.mute}\"/>\n"
     "                                                ^\n"},
    {"ExpressionBoundTwoWay",
     "<ui>\n"
     "  <data><value name=\"v\" type=\"number\"/></data>\n"
     "  <slider value=\"{v * 2}\"/>\n"
     "</ui>",
     "case.xml:3:18: error: 'value' of <slider> is edited by the user and written back to the data, so it binds "
     "one plain path such as {player.volume}, not an expression\n"
     "   <slider value=\"{v * 2}\"/>\n"
     "                  ^\n"},
    {"TextAroundABindingOfANumber",
     "<ui>\n"
     "  <data><value name=\"w\" type=\"number\"/></data>\n"
     "  <button width=\"{w}px\"/>\n"
     "</ui>",
     "case.xml:3:21: error: text outside the braces: only a text property shows words around a binding\n"
     "   <button width=\"{w}px\"/>\n"
     "                     ^\n"},
    {"ExpressionOfTheWrongType",
     "<ui>\n"
     "  <data><value name=\"t\" type=\"number\"/></data>\n"
     "  <button visible=\"{t * 2}\"/>\n"
     "</ui>",
     "case.xml:3:20: error: cannot bind 'visible' (a boolean) to '{t * 2}' (a number)\n"
     "   <button visible=\"{t * 2}\"/>\n"
     "                    ^\n"},
    {"BindingInAStyle",
     "<ui>\n"
     "  <data><value name=\"o\" type=\"number\"/></data>\n"
     "  <style selector=\"button\" opacity=\"{o}\"/>\n"
     "  <button/>\n"
     "</ui>",
     "case.xml:3:37: error: bindings are not allowed in <style>; bind the widget's own attribute\n"
     "   <style selector=\"button\" opacity=\"{o}\"/>\n"
     "                                     ^\n"},
    {"StateCannotChangeEnabled",
     "<ui>\n"
     "  <button>\n"
     "    <state name=\"pressed\" enabled=\"false\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:3:27: error: 'enabled' cannot be set in <state>: it turns the disabled state on and off\n"
     "     <state name=\"pressed\" enabled=\"false\"/>\n"
     "                           ^\n"},
    {"TransitionOfAnEnum",
     "<ui>\n"
     "  <button>\n"
     "    <state name=\"pressed\" bevel=\"flat\"/>\n"
     "    <transition property=\"bevel\" duration=\"1s\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:4:27: error: 'bevel' cannot be animated: it has no values in between; numbers, angles, colours and lengths can\n"
     "     <transition property=\"bevel\" duration=\"1s\"/>\n"
     "                           ^\n"},
    {"TextInsideAWidgetWithoutATextProperty",
     "<ui>\n  <toggle>On</toggle>\n</ui>",
     "case.xml:2:11: error: text is not allowed between the tags of <toggle>: only an element with a text property "
     "(<label>, <button>, <text-field>) takes it\n"
     "   <toggle>On</toggle>\n"
     "           ^\n"},
    {"UnmatchedStyleWarns",
     "<ui>\n"
     "  <style selector=\".primry\" opacity=\"0.5\"/>\n"
     "  <button class=\"primary\"/>\n"
     "</ui>",
     "case.xml:2:20: warning: style '.primry' matches no widget; did you mean '.primary'?\n"
     "   <style selector=\".primry\" opacity=\"0.5\"/>\n"
     "                    ^\n"},
    {"UnmatchedIdStyleSuggestsTheNearestId",
     "<ui>\n"
     "  <style selector=\"#paly\" opacity=\"0.5\"/>\n"
     "  <button id=\"play\"/>\n"
     "</ui>",
     "case.xml:2:20: warning: style '#paly' matches no widget; did you mean '#play'?\n"
     "   <style selector=\"#paly\" opacity=\"0.5\"/>\n"
     "                    ^\n"},
    {"DescendantSelectorIsNotTaken",
     "<ui>\n"
     "  <style selector=\"#bedroom .card-title\" opacity=\"0.5\"/>\n"
     "  <column id=\"bedroom\"><label class=\"card-title\"/></column>\n"
     "</ui>",
     "case.xml:2:20: error: invalid value '#bedroom .card-title' for 'selector': '#bedroom .card-title' selects by "
     "where a widget stands, which styles do not: a selector names one widget's element, .class and #id; give those "
     "widgets a class of their own\n"
     "   <style selector=\"#bedroom .card-title\" opacity=\"0.5\"/>\n"
     "                    ^\n"},
    {"PixelsWithTheirUnitOnEveryPixelAttribute",
     "<ui viewer-distance=\"1200px\">\n"
     "  <materials><material name=\"tile\" extends=\"gold\" bump-depth=\"2px\"/></materials>\n"
     "  <label font-size=\"48px\" relief-depth=\"2px\"/>\n"
     "  <scroll-view scroll-y=\"10px\" padding=\"4px\"/>\n"
     "  <label font-size=\"48pt\"/>\n"
     "</ui>",
     "case.xml:5:21: error: invalid value '48pt' for 'font-size': expected a number of pixels from 4 to 512 (such as "
     "12 or 12px)\n"
     "   <label font-size=\"48pt\"/>\n"
     "                     ^\n"},
    {"TransitionWithoutEffectWarns",
     "<ui>\n"
     "  <button>\n"
     "    <transition property=\"opacity\" duration=\"1s\"/>\n"
     "  </button>\n"
     "</ui>",
     "case.xml:3:5: warning: transition of 'opacity' has no effect: no state or binding of this <button> changes it\n"
     "     <transition property=\"opacity\" duration=\"1s\"/>\n"
     "     ^\n"},
    {"EveryErrorInTheFileIsReported",
     "<ui>\n"
     "  <button width=\"wide\"/>\n"
     "  <buton/>\n"
     "  <slider value=\"{volume}\"/>\n"
     "</ui>",
     "case.xml:2:18: error: invalid value 'wide' for 'width': expected a length (pixels such as 120 or 120px, a percentage, or fill)\n"
     "   <button width=\"wide\"/>\n"
     "                  ^\n"
     "case.xml:3:3: error: unknown element <buton>; did you mean <button>?\n"
     "   <buton/>\n"
     "   ^\n"
     "case.xml:4:19: error: binding to undeclared data 'volume'; declare it in <data> with <value name=\"volume\" type=\"...\"/>\n"
     "   <slider value=\"{volume}\"/>\n"
     "                   ^\n"},
    {"SyntaxErrorAtItsPlace",
     "<ui>\n  <row>\n    <button/>\n  </column>\n</ui>",
     "case.xml:4:3: error: closing tag </column> does not match <row>\n"
     "   </column>\n"
     "   ^\n"
     "case.xml:2:3: note: <row> is opened here\n"
     "   <row>\n"
     "   ^\n"},
    {"MismatchedClosingTagDoesNotStopTheCheck",
     "<ui>\n  <row>\n    <button material=\"chrome\">\n  </row>\n  <buton/>\n</ui>",
     "case.xml:4:3: error: closing tag </row> does not match <button>\n"
     "   </row>\n"
     "   ^\n"
     "case.xml:3:5: note: <button> is opened here\n"
     "     <button material=\"chrome\">\n"
     "     ^\n"
     "case.xml:5:3: error: unknown element <buton>; did you mean <button>?\n"
     "   <buton/>\n"
     "   ^\n"},
    {"ElementNeverClosedDoesNotStopTheCheck",
     "<ui>\n  <column>\n    <slider valeu=\"1\"/>\n",
     "case.xml:2:3: error: element <column> is never closed\n"
     "   <column>\n"
     "   ^\n"
     "case.xml:3:13: error: unknown attribute 'valeu' on <slider>; did you mean 'value'?\n"
     "     <slider valeu=\"1\"/>\n"
     "             ^\n"},
    {"BrokenTagSaysHowMuchIsNotChecked",
     "<ui>\n  <button id=a/>\n  <buton/>\n</ui>",
     "case.xml:2:14: error: the value of attribute 'id' must be in quotes; nothing else in the file is checked until "
     "this is fixed (lines 3-4 are not read)\n"
     "   <button id=a/>\n"
     "              ^\n"},
    {"InvalidUtf8InAnAttributeValue",
     "<ui>\n  <label text=\"caf\xE9\"/>\n</ui>",
     "case.xml:2:19: error: invalid UTF-8: byte 0xE9 begins a character that the bytes after it do not complete "
     "(markup files are UTF-8)\n"
     "   <label text=\"caf\xE9\"/>\n"
     "                   ^\n"},
    {"DoubleHyphenInAComment",
     "<ui>\n  <!-- snap it with --env studio -->\n</ui>",
     "case.xml:2:21: error: '--' is not allowed inside a comment; a comment ends at the first '--', which must be "
     "'-->'\n"
     "   <!-- snap it with --env studio -->\n"
     "                     ^\n"},
    {"AmpersandsThatBeginNoReference",
     "<ui>\n  <label id=\"a\" text=\"Salt & pepper\"/>\n  <label text=\"&copy; 2026\"/>\n</ui>",
     "case.xml:2:28: error: '&' begins no reference; write &amp; for the character '&'\n"
     "   <label id=\"a\" text=\"Salt & pepper\"/>\n"
     "                            ^\n"
     "case.xml:3:16: error: unknown entity '&copy;': XML knows &amp; &lt; &gt; &quot; &apos; and character "
     "references such as &#160;\n"
     "   <label text=\"&copy; 2026\"/>\n"
     "                ^\n"},
    {"MaterialReportsEveryError",
     "<ui>\n  <materials>\n    <material tint=\"#12\"/>\n  </materials>\n</ui>",
     "case.xml:3:5: error: missing required attribute 'name' on <material>\n"
     "     <material tint=\"#12\"/>\n"
     "     ^\n"
     "case.xml:3:21: error: invalid value '#12' for 'tint': expected a colour (#rgb, #rrggbb, #rrggbbaa or a name)\n"
     "     <material tint=\"#12\"/>\n"
     "                     ^\n"},
    {"TransitionReportsEveryError",
     "<ui>\n  <button>\n    <transition duration=\"fast\"/>\n  </button>\n</ui>",
     "case.xml:3:5: error: missing required attribute 'property' on <transition>\n"
     "     <transition duration=\"fast\"/>\n"
     "     ^\n"
     "case.xml:3:27: error: invalid value 'fast' for 'duration': expected a duration from 0 to 60 seconds with its "
     "unit (150ms or 0.2s)\n"
     "     <transition duration=\"fast\"/>\n"
     "                           ^\n"},
    {"ValueReportsEveryError",
     "<ui>\n  <data>\n    <value name=\"9lives\" type=\"nmber\"/>\n  </data>\n</ui>",
     "case.xml:3:18: error: invalid value '9lives' for 'name': expected a data path (names joined by dots, such as "
     "player.volume)\n"
     "     <value name=\"9lives\" type=\"nmber\"/>\n"
     "                  ^\n"
     "case.xml:3:32: error: invalid value 'nmber' for 'type': expected one of number, boolean, text, color; did you "
     "mean 'number'?\n"
     "     <value name=\"9lives\" type=\"nmber\"/>\n"
     "                                ^\n"},
    {"BindingToAValueWithoutATypeIsNotReportedAgain",
     "<ui>\n"
     "  <data><value name=\"thermo.target\"/></data>\n"
     "  <slider value=\"{thermo.target}\"/>\n"
     "</ui>",
     "case.xml:2:9: error: missing required attribute 'type' on <value>\n"
     "   <data><value name=\"thermo.target\"/></data>\n"
     "         ^\n"},
    {"StyleWithoutSelectorStillChecksWhatItSets",
     "<ui>\n  <style opacity=\"lots\"/>\n</ui>",
     "case.xml:2:3: error: missing required attribute 'selector' on <style>\n"
     "   <style opacity=\"lots\"/>\n"
     "   ^\n"
     "case.xml:2:19: error: invalid value 'lots' for 'opacity': expected a number from 0 to 1\n"
     "   <style opacity=\"lots\"/>\n"
     "                   ^\n"},
    {"ComponentWithoutNameStillChecksItsParameters",
     "<ui>\n  <component>\n    <param name=\"1st\"/>\n    <label/>\n  </component>\n</ui>",
     "case.xml:2:3: error: missing required attribute 'name' on <component>\n"
     "   <component>\n"
     "   ^\n"
     "case.xml:3:18: error: invalid value '1st' for 'name': expected a name (a letter or '_', then letters, digits, "
     "'_' or '-')\n"
     "     <param name=\"1st\"/>\n"
     "                  ^\n"},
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
                         [](const testing::TestParamInfo<DiagnosticCase>& testInfo) { return std::string(testInfo.param.name); });

}  // namespace
}  // namespace glint
