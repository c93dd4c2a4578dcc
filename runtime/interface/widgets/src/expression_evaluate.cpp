// One pass over the nodes, children first: every operand is computed before the node that reads it, so no
// evaluation recurses. Both sides of '&&', '||' and '?' are computed; the language has no side effects, so
// only the time differs.
#include "widgets/expression.h"

#include "expression_functions.h"

#include <cmath>

namespace glint {
namespace {

// Dividing by zero gives 0, and so does anything else whose result is not a number, so that a property never
// receives a NaN.
double finiteOrZero(double value) { return std::isnan(value) ? 0.0 : value; }

}  // namespace

DataValue evaluate(const Expression& expression, const std::vector<const DataValue*>& inputs) {
    std::vector<DataValue> values(expression.nodes.size());
    for (std::size_t i = 0; i < expression.nodes.size(); ++i) {
        const ExpressionNode& node = expression.nodes[i];
        auto value = [&](int operand) -> const DataValue& { return values[node.operands[operand]]; };
        auto number = [&](int operand) { return std::get<double>(value(operand)); };
        auto boolean = [&](int operand) { return std::get<bool>(value(operand)); };
        DataValue& out = values[i];
        switch (node.op) {
            case ExpressionOp::Constant: out = expression.constants[node.argument]; break;
            case ExpressionOp::Input: out = *inputs[node.argument]; break;
            case ExpressionOp::Not: out = !boolean(0); break;
            case ExpressionOp::Negate: out = -number(0); break;
            case ExpressionOp::Add: out = finiteOrZero(number(0) + number(1)); break;
            case ExpressionOp::Subtract: out = finiteOrZero(number(0) - number(1)); break;
            case ExpressionOp::Multiply: out = finiteOrZero(number(0) * number(1)); break;
            case ExpressionOp::Divide: out = number(1) == 0.0 ? 0.0 : finiteOrZero(number(0) / number(1)); break;
            case ExpressionOp::Remainder: out = number(1) == 0.0 ? 0.0 : finiteOrZero(std::fmod(number(0), number(1))); break;
            case ExpressionOp::Concatenate: out = std::get<std::string>(value(0)) + std::get<std::string>(value(1)); break;
            case ExpressionOp::Less: out = number(0) < number(1); break;
            case ExpressionOp::LessOrEqual: out = number(0) <= number(1); break;
            case ExpressionOp::Greater: out = number(0) > number(1); break;
            case ExpressionOp::GreaterOrEqual: out = number(0) >= number(1); break;
            case ExpressionOp::Equal: out = value(0) == value(1); break;
            case ExpressionOp::NotEqual: out = value(0) != value(1); break;
            case ExpressionOp::And: out = boolean(0) && boolean(1); break;
            case ExpressionOp::Or: out = boolean(0) || boolean(1); break;
            case ExpressionOp::Choose: out = boolean(0) ? value(1) : value(2); break;
            case ExpressionOp::Call: {
                const DataValue* arguments[3] = {&value(0), &value(1), &value(2)};
                out = expression::functionOverloads()[node.argument].apply(arguments);
                break;
            }
            case ExpressionOp::ToText:
                if (const double* shown = std::get_if<double>(&value(0))) {
                    out = formatNumber(*shown, std::nullopt);
                } else if (const bool* flag = std::get_if<bool>(&value(0))) {
                    out = std::string(*flag ? "true" : "false");
                } else {
                    out = value(0);
                }
                break;
            case ExpressionOp::Format: out = formatNumber(number(0), expression.formats[node.argument]); break;
        }
    }
    return std::move(values.back());
}

}  // namespace glint
