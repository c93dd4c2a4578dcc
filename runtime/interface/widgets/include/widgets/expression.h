#pragma once
// The expressions a binding may hold: value="{player.volume}", text="{car.speed} km/h",
// visible="{player.playing &amp;&amp; !player.muted}", text="{thermo.target:0.1} °C". docs/markup.md has the
// grammar and the function table. A value with braces is compiled once, at load time, against the names it may
// use (a NameResolver: declared data, component parameters); every operand is typed then, so evaluating cannot
// fail. The language has no loops, no user functions and no side effects; its nodes are stored children first,
// so evaluation is one pass over an array, with no recursion, however deep the expression.
//
// Compiling runs in four steps, each in its own file: expression_lexer (tokens), expression_parser (the tree,
// its depth and size bounded), expression_types (names resolved, every node typed), expression_evaluate.
#include "widgets/data_model.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace glint {

// Hostile input is refused, not followed: nesting (brackets, operators, calls) deeper than this, or a value
// that compiles to more nodes than kMaxExpressionNodes, is an error.
inline constexpr int kMaxExpressionDepth = 32;
inline constexpr std::size_t kMaxExpressionNodes = 512;
// A number literal longer than this is refused before it is read (1e999 is refused as out of range).
inline constexpr std::size_t kMaxNumberLiteralLength = 32;

// How a number is shown as text: with a fixed count of decimals ("0.1" one, "1" none) or as a duration in
// seconds ("m:ss", "mm:ss", "h:mm:ss"). Without a format, a number shows with up to six significant digits.
struct NumberFormat {
    enum class Kind { Decimals, Duration };
    Kind kind = Kind::Decimals;
    int decimals = 0;       // Decimals: digits after the point
    int durationParts = 2;  // Duration: 2 for m:ss, 3 for h:mm:ss
    bool padFirst = false;  // Duration: "mm:ss" pads the first part to two digits
};
// The format a spec names; nothing for one that is not a format.
std::optional<NumberFormat> parseNumberFormat(std::string_view spec);
std::string formatNumber(double value, const std::optional<NumberFormat>& format);

enum class ExpressionOp : std::uint8_t {
    Constant,  // constants[argument]
    Input,     // inputs[argument], the value of a data path
    Not, Negate,
    Add, Subtract, Multiply, Divide, Remainder, Concatenate,
    Less, LessOrEqual, Greater, GreaterOrEqual, Equal, NotEqual,
    And, Or,
    Choose,    // operands[0] ? operands[1] : operands[2]
    Call,      // the function numbered `argument` (expression_functions.h) of `count` operands
    ToText,    // operands[0] as text (a hole of a text value)
    Format,    // the number operands[0] as text in formats[argument] ({t:0.1}, format(t, "0.1"))
};

struct ExpressionNode {
    ExpressionOp op = ExpressionOp::Constant;
    DataType type = DataType::Number;
    std::uint8_t count = 0;  // operands in use
    std::uint32_t operands[3] = {0, 0, 0};  // indices of earlier nodes
    std::uint32_t argument = 0;
    std::size_t offset = 0;  // where it was written, in the attribute value
};

// A compiled binding value. The root is the last node; every node's operands come before it.
struct Expression {
    std::vector<ExpressionNode> nodes;
    std::vector<DataValue> constants;
    std::vector<std::string> inputs;  // the data paths it reads, each once
    std::vector<DataType> inputTypes;  // the type each was compiled against
    std::vector<NumberFormat> formats;

    DataType type() const { return nodes.back().type; }
    // The data path when the value is one whole {path} and nothing else (in a text value, a path of text): what
    // a two-way binding needs.
    std::optional<std::string> plainPath() const;
};

// A name as the markup around the value resolves it: its type and the data path it reads, or why it cannot be
// used (`problem`; empty when the problem was reported already, so the value is refused without a second
// message).
struct ResolvedName {
    std::optional<DataType> type;
    std::string path;
    std::string problem;
};
using NameResolver = std::function<ResolvedName(std::string_view name)>;

struct ExpressionProblem {
    std::size_t offset = 0;  // in the attribute value
    std::string message;     // empty: reported already
    std::string name;        // the name the resolver refused, when that is the problem
};

// Whether a value is read as a binding value: it holds a brace ('{' opens a binding; in text, "{{" and "}}"
// stand for braces, and a lone '}' is an error rather than a brace shown by mistake).
bool holdsBinding(std::string_view value);

// Compiles an attribute value that holds a binding. `asText`: the value is for a text property, so it may
// interpolate ("{car.speed} km/h", "{{" and "}}" for braces) and each hole may carry a format ({t:0.1},
// {t:mm:ss}); otherwise the value must be one whole {expression}, of any type, for the caller to check.
std::variant<Expression, ExpressionProblem> compileBindingValue(std::string_view value, bool asText,
                                                               const NameResolver& resolve);

// The value, given the current value of each of its inputs (in `inputs` order). Every input must be present
// and of its type; compiling made sure every operation is defined (dividing by zero gives 0).
DataValue evaluate(const Expression& expression, const std::vector<const DataValue*>& inputs);

// "a number", "text", ...: for messages.
std::string describeType(DataType type);

}  // namespace glint
