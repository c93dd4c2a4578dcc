#include "widgets/expression.h"

#include "expression_parser.h"
#include "expression_types.h"

namespace glint {

std::optional<std::string> Expression::plainPath() const {
    if (nodes.empty() || nodes.front().op != ExpressionOp::Input) return std::nullopt;
    const bool alone = nodes.size() == 1;
    const bool shownAsText = nodes.size() == 2 && nodes[1].op == ExpressionOp::ToText && nodes[0].type == DataType::Text;
    if (!alone && !shownAsText) return std::nullopt;
    return inputs.front();
}

bool holdsBinding(std::string_view value) { return value.find_first_of("{}") != std::string_view::npos; }

std::variant<Expression, ExpressionProblem> compileBindingValue(std::string_view value, bool asText,
                                                               const NameResolver& resolve) {
    std::variant<expression::ParsedValue, ExpressionProblem> parsed = expression::parseBindingValue(value, asText);
    if (ExpressionProblem* problem = std::get_if<ExpressionProblem>(&parsed)) return std::move(*problem);
    return expression::typeCheck(std::move(std::get<expression::ParsedValue>(parsed)), resolve);
}

std::string describeType(DataType type) {
    switch (type) {
        case DataType::Number: return "a number";
        case DataType::Boolean: return "a boolean";
        case DataType::Text: return "text";
        case DataType::Color: return "a colour";
    }
    return "a value";
}

}  // namespace glint
