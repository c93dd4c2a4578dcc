#pragma once
// An attribute value with braces, parsed into an untyped tree (widgets/expression.h): literal text and holes,
// each hole an expression with an optional format. Names and functions are kept as written, for
// expression_types to resolve. Nesting deeper than kMaxExpressionDepth and trees larger than
// kMaxExpressionNodes are refused here, so no later step recurses or grows without bound.
#include "widgets/expression.h"

#include <string>
#include <variant>
#include <vector>

namespace glint::expression {

struct Spelling {
    std::string text;
    std::size_t offset = 0;
};

// Nodes as in Expression, except that an Input's and a Call's `argument` numbers a name in `names`, and a
// Format's a format in `formats`.
struct ParsedValue {
    std::vector<ExpressionNode> nodes;
    std::vector<DataValue> constants;
    std::vector<Spelling> names;
    std::vector<Spelling> formats;
};

std::variant<ParsedValue, ExpressionProblem> parseBindingValue(std::string_view value, bool asText);

}  // namespace glint::expression
