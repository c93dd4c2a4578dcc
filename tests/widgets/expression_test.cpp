// The binding expression language (widgets/expression.h) alone: each operator and function against results
// worked out by hand, formats, interpolation, and each kind of problem with its message and offset in the value.
// Hostile input (deep nesting, long chains, huge literals) gives a problem, not a crash or a hang.
#include "widgets/expression.h"

#include <gtest/gtest.h>

#include <map>

namespace glint {
namespace {

// The names these tests may use, as the markup would declare them.
const std::map<std::string, DataValue, std::less<>>& inputs() {
    static const std::map<std::string, DataValue, std::less<>> values = {
        {"a", 2.0},
        {"speed", 88.5},
        {"car.speed", 88.5},
        {"thermo.target", 21.26},
        {"track.seconds", 222.0},
        {"volume", 0.62},
        {"playing", true},
        {"title", std::string("Audio")},
        {"accent", glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)},
        {"ui.dark-mode", false},
    };
    return values;
}

ResolvedName resolve(std::string_view name) {
    const auto found = inputs().find(name);
    if (found == inputs().end()) return {std::nullopt, {}, "no data '" + std::string(name) + "'"};
    return {typeOf(found->second), std::string(name), {}};
}

std::variant<Expression, ExpressionProblem> compile(std::string_view value, bool asText) {
    return compileBindingValue(value, asText, resolve);
}

DataValue valueOf(std::string_view value, bool asText = false) {
    std::variant<Expression, ExpressionProblem> compiled = compile(value, asText);
    if (const ExpressionProblem* problem = std::get_if<ExpressionProblem>(&compiled)) {
        ADD_FAILURE() << value << ": " << problem->message << " at " << problem->offset;
        return 0.0;
    }
    const Expression& expression = std::get<Expression>(compiled);
    std::vector<const DataValue*> given;
    for (const std::string& path : expression.inputs) given.push_back(&inputs().find(path)->second);
    return evaluate(expression, given);
}

std::string textOf(std::string_view value) { return std::get<std::string>(valueOf(value, true)); }

ExpressionProblem problemOf(std::string_view value, bool asText = false) {
    std::variant<Expression, ExpressionProblem> compiled = compile(value, asText);
    if (const ExpressionProblem* problem = std::get_if<ExpressionProblem>(&compiled)) return *problem;
    ADD_FAILURE() << value << " compiled";
    return {};
}

TEST(Expressions, ArithmeticFollowsPrecedenceAndAssociativity) {
    EXPECT_EQ(valueOf("{1 + 2 * 3}"), DataValue(7.0));
    EXPECT_EQ(valueOf("{(1 + 2) * 3}"), DataValue(9.0));
    EXPECT_EQ(valueOf("{2 - 3 - 4}"), DataValue(-5.0));  // left to right
    EXPECT_EQ(valueOf("{24 / 4 / 2}"), DataValue(3.0));
    EXPECT_EQ(valueOf("{10 / 4}"), DataValue(2.5));
    EXPECT_EQ(valueOf("{7 % 3}"), DataValue(1.0));
    EXPECT_EQ(valueOf("{-7 % 3}"), DataValue(-1.0));  // the sign of the dividend, as fmod
    EXPECT_EQ(valueOf("{-a * 3}"), DataValue(-6.0));
    EXPECT_EQ(valueOf("{- -a}"), DataValue(2.0));
    EXPECT_EQ(valueOf("{1.5e2 + 0.25}"), DataValue(150.25));
    EXPECT_EQ(valueOf("{a / 0}"), DataValue(0.0));  // dividing by zero gives 0, never inf or NaN
    EXPECT_EQ(valueOf("{a % 0}"), DataValue(0.0));
}

TEST(Expressions, ComparisonsAndLogicGiveBooleans) {
    EXPECT_EQ(valueOf("{1 < 2}"), DataValue(true));
    EXPECT_EQ(valueOf("{2 < 2}"), DataValue(false));
    EXPECT_EQ(valueOf("{2 <= 2}"), DataValue(true));
    EXPECT_EQ(valueOf("{3 > 4}"), DataValue(false));
    EXPECT_EQ(valueOf("{4 >= 4}"), DataValue(true));
    EXPECT_EQ(valueOf("{a == 2}"), DataValue(true));
    EXPECT_EQ(valueOf("{title != 'Audio'}"), DataValue(false));
    EXPECT_EQ(valueOf("{accent == #ff0000}"), DataValue(true));
    EXPECT_EQ(valueOf("{!playing}"), DataValue(false));
    EXPECT_EQ(valueOf("{playing && false}"), DataValue(false));
    EXPECT_EQ(valueOf("{false || playing}"), DataValue(true));
    EXPECT_EQ(valueOf("{true || false && false}"), DataValue(true));  // && binds tighter than ||
    EXPECT_EQ(valueOf("{1 + 1 == 2 && a > 1}"), DataValue(true));
    EXPECT_EQ(valueOf("{!ui.dark-mode}"), DataValue(true));  // a name may hold '-', as data paths do
}

TEST(Expressions, ChoiceIsRightAssociativeAndTakesAnyTypeOnBothSides) {
    EXPECT_EQ(valueOf("{playing ? 1 : 2}"), DataValue(1.0));
    EXPECT_EQ(valueOf("{false ? 1 : true ? 2 : 3}"), DataValue(2.0));
    EXPECT_EQ(valueOf("{playing ? 'Pause' : 'Play'}"), DataValue(std::string("Pause")));
    EXPECT_EQ(valueOf("{!playing ? #000000 : accent}"), DataValue(glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)));
    EXPECT_EQ(valueOf("{title + ' settings'}"), DataValue(std::string("Audio settings")));
    EXPECT_EQ(valueOf(R"({"it's" + 'a "quote"' + '\\'})"), DataValue(std::string("it's" "a \"quote\"" "\\")));
}

TEST(Expressions, FunctionsGiveTheirHandComputedResults) {
    EXPECT_EQ(valueOf("{min(3, 5)}"), DataValue(3.0));
    EXPECT_EQ(valueOf("{max(3, 5)}"), DataValue(5.0));
    EXPECT_EQ(valueOf("{clamp(7, 0, 5)}"), DataValue(5.0));
    EXPECT_EQ(valueOf("{clamp(-1, 0, 5)}"), DataValue(0.0));
    EXPECT_EQ(valueOf("{clamp(3, 0, 5)}"), DataValue(3.0));
    EXPECT_EQ(valueOf("{mix(10, 20, 0.25)}"), DataValue(12.5));
    EXPECT_EQ(valueOf("{mix(10, 20, 1.5)}"), DataValue(25.0));  // a number's t is not clamped
    EXPECT_EQ(valueOf("{mix(#000000, #ffffff, 0.5)}"), DataValue(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
    EXPECT_EQ(valueOf("{mix(#00000000, accent, 2)}"), DataValue(glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)));  // clamped
    EXPECT_EQ(valueOf("{format(3.14159, '0.01')}"), DataValue(std::string("3.14")));
    EXPECT_EQ(valueOf("{format(track.seconds, 'mm:ss')}"), DataValue(std::string("03:42")));
}

TEST(Expressions, TextInterpolatesHolesWithFormats) {
    EXPECT_EQ(textOf("{car.speed} km/h"), "88.5 km/h");
    EXPECT_EQ(textOf("{thermo.target:0.1} °C"), "21.3 °C");
    EXPECT_EQ(textOf("{volume * 100:1} %"), "62 %");
    EXPECT_EQ(textOf("{track.seconds:m:ss} of {track.seconds + 3600:h:mm:ss}"), "3:42 of 1:03:42");
    EXPECT_EQ(textOf("{track.seconds:mm:ss}"), "03:42");
    EXPECT_EQ(textOf("{3725:hh:mm:ss}"), "01:02:05");
    EXPECT_EQ(textOf("{-65:m:ss}"), "-1:05");
    EXPECT_EQ(textOf("{7500:m:ss}"), "125:00");  // the first part holds what the others cannot
    EXPECT_EQ(textOf("{playing}/{title}"), "true/Audio");
    EXPECT_EQ(textOf("{0.1 + 0.2}"), "0.3");  // six significant digits without a format
    EXPECT_EQ(textOf("{-0.04:0.1}"), "0.0");  // never -0.0
    EXPECT_EQ(textOf("{1 / 3:0.001}"), "0.333");
    EXPECT_EQ(textOf("{{braces}} and {a}"), "{braces} and 2");
    EXPECT_EQ(textOf("{ a : 0.1 }"), "2.0");
    EXPECT_EQ(textOf(""), "");
}

TEST(Expressions, InputsAreEachPathOnceAndAPlainPathIsKnown) {
    const Expression expression = std::get<Expression>(compile("{a + a * speed}", false));
    EXPECT_EQ(expression.inputs, (std::vector<std::string>{"a", "speed"}));
    EXPECT_EQ(std::get<Expression>(compile("{car.speed}", false)).plainPath(), "car.speed");
    EXPECT_EQ(std::get<Expression>(compile("{title}", true)).plainPath(), "title");
    EXPECT_EQ(std::get<Expression>(compile("{car.speed}", true)).plainPath(), std::nullopt);  // shown as text
    EXPECT_EQ(std::get<Expression>(compile("{(car.speed)}", false)).plainPath(), "car.speed");
    EXPECT_EQ(std::get<Expression>(compile("{car.speed + 0}", false)).plainPath(), std::nullopt);
}

struct ProblemCase {
    const char* value;
    bool asText;
    std::size_t offset;
    const char* message;
};

const ProblemCase kProblems[] = {
    {"{title - 1}", false, 7, "cannot apply '-' to text and a number"},
    {"{title + 1}", false, 7, "cannot apply '+' to text and a number"},
    {"{!a}", false, 1, "cannot apply '!' to a number"},
    {"{a && playing}", false, 3, "cannot apply '&&' to a number and a boolean"},
    {"{title < 'b'}", false, 7, "cannot apply '<' to text and text"},
    {"{a == title}", false, 3, "cannot apply '==' to a number and text"},
    {"{speed ? 1 : 2}", false, 1, "the condition before '?' is a number, not a boolean"},
    {"{playing ? 1 : 'one'}", false, 9, "the two choices of '?' differ: a number and text"},
    {"{clmp(a, 0, 1)}", false, 1, "unknown function 'clmp'; did you mean 'clamp'?"},
    {"{sqrt(a)}", false, 1, "unknown function 'sqrt'; the functions are format, min, max, clamp, mix"},
    {"{mix(title, title, 1)}", false, 1,
     "'mix' takes (number, number, number) or (color, color, number), not (text, text, number)"},
    {"{min(a)}", false, 1, "'min' takes (number, number), not (number)"},
    {"{min(1, 2, 3, 4)}", false, 1, "'min' is given more than three arguments"},
    {"{format(a, title)}", false, 11, "the format of 'format' must be written in place, such as \"0.1\" or \"mm:ss\""},
    {"{format(a, '0.5')}", false, 12,
     "unknown format '0.5': expected decimals (1, 0.1, 0.01, ...) or a duration in seconds (m:ss, mm:ss, h:mm:ss)"},
    {"{a:0.25} m", true, 3,
     "unknown format '0.25': expected decimals (1, 0.1, 0.01, ...) or a duration in seconds (m:ss, mm:ss, h:mm:ss)"},
    {"{playing:0.1}", true, 9, "only a number takes a format, not a boolean"},
    {"{accent}", true, 1, "a colour cannot be shown as text"},
    {"{a:0.1}", false, 2, "a format (':') shows a number as text; only a text property takes one"},
    {"{speed} km/h", false, 7, "text outside the braces: only a text property shows words around a binding"},
    {"km {speed}", false, 0, "text outside the braces: only a text property shows words around a binding"},
    {"a } b", true, 2, "'}' outside a binding; write '}}' for a brace"},
    {"{a +}", false, 4, "expected a value, found '}'"},
    {"{a b}", false, 3, "expected '}' to close the binding, found 'b'"},
    {"{(a + 1}", false, 7, "expected ')' to close the '(', found '}'"},
    {"{playing ? 1}", false, 12, "expected ':' after the '?', found '}'"},
    {"{a", false, 2, "expected '}' to close the binding, found the end of the value"},
    {"{a = 1}", false, 3, "'=' is not an operator; compare with '=='"},
    {"{a & 1}", false, 3, "'&' is not an operator; write '&&' (in XML, &amp;&amp;)"},
    {"{'open}", false, 1, "text that starts here has no closing '"},
    {"{#12345}", false, 1, "invalid colour '#12345': expected #rgb, #rrggbb or #rrggbbaa"},
    {"{a {b}}", false, 3, "'{' inside a binding: an expression is not nested in braces"},
    {"{a ° 1}", false, 3, "unexpected '°' in an expression"},
    {"{1e999}", false, 1, "number '1e999' is out of range"},
    {"{123456789012345678901234567890123}", false, 1, "number literal of 33 characters; at most 32 are read"},
    {"{a + nothing}", false, 5, "no data 'nothing'"},
};

TEST(Expressions, EachProblemHasItsMessageAtItsOffset) {
    for (const ProblemCase& c : kProblems) {
        SCOPED_TRACE(c.value);
        const ExpressionProblem problem = problemOf(c.value, c.asText);
        EXPECT_EQ(problem.message, c.message);
        EXPECT_EQ(problem.offset, c.offset);
    }
    EXPECT_EQ(problemOf("{a + nothing}").name, "nothing");  // for the markup to leave to an including file
    EXPECT_EQ(problemOf("{a +}").name, "");
}

TEST(Expressions, NestingIsBoundedAndHugeInputsAreRefusedQuickly) {
    auto nested = [](int depth, const std::string& open, const std::string& close) {
        std::string value = "{";
        for (int i = 0; i < depth; ++i) value += open;
        value += "1";
        for (int i = 0; i < depth; ++i) value += close;
        return value + "}";
    };
    // Up to the bound, nesting compiles; one more is refused with the bound in the message.
    EXPECT_EQ(valueOf(nested(kMaxExpressionDepth - 1, "(", ")")), DataValue(1.0));
    const std::string deepMessage = "the expression nests more than " + std::to_string(kMaxExpressionDepth) +
                                    " deep (brackets, '?', '!', '-' and calls)";
    EXPECT_EQ(problemOf(nested(kMaxExpressionDepth + 1, "(", ")")).message, deepMessage);
    // A million of each would overflow a parser that recursed without a bound.
    EXPECT_EQ(problemOf(nested(1000000, "(", ")")).message, deepMessage);
    EXPECT_EQ(problemOf(nested(1000000, "-", "")).message, deepMessage);
    EXPECT_EQ(problemOf(nested(1000000, "min(1,", ")")).message, deepMessage);
    EXPECT_EQ(problemOf(nested(1000000, "true?1:", "")).message, deepMessage);
    // A long flat chain nests nothing, but its size is bounded.
    std::string chain = "{1";
    for (int i = 0; i < 1000000; ++i) chain += "+1";
    EXPECT_EQ(problemOf(chain + "}").message,
              "the value is too large: more than " + std::to_string(kMaxExpressionNodes) + " operands and operators");
    std::string holes;
    for (int i = 0; i < 1000; ++i) holes += "{a}";
    EXPECT_EQ(problemOf(holes, true).message,
              "the value is too large: more than " + std::to_string(kMaxExpressionNodes) + " operands and operators");
    // A huge literal is refused by its length before it is read.
    EXPECT_EQ(problemOf("{" + std::string(1000000, '9') + "}").message, "number literal of 1000000 characters; at most 32 are read");
    // A long text literal is only text.
    EXPECT_EQ(std::get<std::string>(valueOf("{'" + std::string(100000, 'x') + "'}", true)).size(), 100000u);
}

TEST(Expressions, ChainsUpToTheBoundEvaluateWithoutRecursion) {
    std::string chain = "{0";
    const int terms = static_cast<int>(kMaxExpressionNodes / 2) - 1;
    for (int i = 0; i < terms; ++i) chain += " + 1";
    EXPECT_EQ(valueOf(chain + "}"), DataValue(static_cast<double>(terms)));
}

}  // namespace
}  // namespace glint
