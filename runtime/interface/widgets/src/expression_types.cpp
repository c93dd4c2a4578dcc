#include "expression_types.h"

#include "expression_functions.h"
#include "widgets/property_values.h"

#include <map>
#include <optional>

namespace glint::expression {
namespace {

std::string_view symbolOf(ExpressionOp op) {
    switch (op) {
        case ExpressionOp::Not: return "!";
        case ExpressionOp::Negate: return "-";
        case ExpressionOp::Add: return "+";
        case ExpressionOp::Subtract: return "-";
        case ExpressionOp::Multiply: return "*";
        case ExpressionOp::Divide: return "/";
        case ExpressionOp::Remainder: return "%";
        case ExpressionOp::Less: return "<";
        case ExpressionOp::LessOrEqual: return "<=";
        case ExpressionOp::Greater: return ">";
        case ExpressionOp::GreaterOrEqual: return ">=";
        case ExpressionOp::Equal: return "==";
        case ExpressionOp::NotEqual: return "!=";
        case ExpressionOp::And: return "&&";
        case ExpressionOp::Or: return "||";
        default: return "?";
    }
}

std::string signature(const FunctionOverload& overload) {
    std::string out = "(";
    for (std::uint8_t i = 0; i < overload.arity; ++i) {
        out += (i ? ", " : "") + std::string(dataTypeName(overload.parameters[i]));
    }
    return out + ")";
}

class TypeChecker {
public:
    TypeChecker(ParsedValue parsed, const NameResolver& resolve) : parsed_(std::move(parsed)), resolve_(resolve) {}

    std::variant<Expression, ExpressionProblem> check() {
        Expression out;
        out.constants = std::move(parsed_.constants);
        out.nodes = std::move(parsed_.nodes);
        for (ExpressionNode& node : out.nodes) {
            if (!type(node, out)) return *problem_;
        }
        return out;
    }

private:
    bool type(ExpressionNode& node, Expression& out) {
        auto operand = [&](int i) { return out.nodes[node.operands[i]].type; };
        switch (node.op) {
            case ExpressionOp::Constant: return true;
            case ExpressionOp::Input: return input(node, out);
            case ExpressionOp::Not: return unary(node, operand(0), DataType::Boolean);
            case ExpressionOp::Negate: return unary(node, operand(0), DataType::Number);
            case ExpressionOp::Add:
                if (operand(0) == DataType::Text && operand(1) == DataType::Text) {
                    node.op = ExpressionOp::Concatenate;
                    node.type = DataType::Text;
                    return true;
                }
                return binary(node, operand(0), operand(1), DataType::Number, DataType::Number);
            case ExpressionOp::Subtract:
            case ExpressionOp::Multiply:
            case ExpressionOp::Divide:
            case ExpressionOp::Remainder: return binary(node, operand(0), operand(1), DataType::Number, DataType::Number);
            case ExpressionOp::Less:
            case ExpressionOp::LessOrEqual:
            case ExpressionOp::Greater:
            case ExpressionOp::GreaterOrEqual: return binary(node, operand(0), operand(1), DataType::Number, DataType::Boolean);
            case ExpressionOp::Equal:
            case ExpressionOp::NotEqual:
                if (operand(0) != operand(1)) return mismatch(node, operand(0), operand(1));
                node.type = DataType::Boolean;
                return true;
            case ExpressionOp::And:
            case ExpressionOp::Or: return binary(node, operand(0), operand(1), DataType::Boolean, DataType::Boolean);
            case ExpressionOp::Concatenate: node.type = DataType::Text; return true;  // the parser's joins of pieces
            case ExpressionOp::Choose:
                if (operand(0) != DataType::Boolean) {
                    return fail(out.nodes[node.operands[0]].offset,
                                "the condition before '?' is " + describeType(operand(0)) + ", not a boolean");
                }
                if (operand(1) != operand(2)) {
                    return fail(node.offset, "the two choices of '?' differ: " + describeType(operand(1)) + " and " +
                                                 describeType(operand(2)));
                }
                node.type = operand(1);
                return true;
            case ExpressionOp::Call: return call(node, out);
            case ExpressionOp::ToText:
            case ExpressionOp::Format: return toText(node, out);
        }
        return false;
    }

    bool input(ExpressionNode& node, Expression& out) {
        const Spelling& name = parsed_.names[node.argument];
        ResolvedName resolved = resolve_(name.text);
        if (!resolved.type) {
            fail(name.offset, std::move(resolved.problem));
            problem_->name = name.text;
            return false;
        }
        const auto [found, added] = inputIndex_.emplace(resolved.path, out.inputs.size());
        if (added) {
            out.inputs.push_back(resolved.path);
            out.inputTypes.push_back(*resolved.type);
        }
        node.type = *resolved.type;
        node.argument = static_cast<std::uint32_t>(found->second);
        return true;
    }

    bool unary(ExpressionNode& node, DataType operand, DataType takes) {
        if (operand != takes) return fail(node.offset, "cannot apply '" + std::string(symbolOf(node.op)) + "' to " + describeType(operand));
        node.type = takes;
        return true;
    }

    bool binary(ExpressionNode& node, DataType left, DataType right, DataType takes, DataType gives) {
        if (left != takes || right != takes) return mismatch(node, left, right);
        node.type = gives;
        return true;
    }

    bool mismatch(const ExpressionNode& node, DataType left, DataType right) {
        return fail(node.offset, "cannot apply '" + std::string(symbolOf(node.op)) + "' to " + describeType(left) +
                                     " and " + describeType(right));
    }

    bool call(ExpressionNode& node, Expression& out) {
        const Spelling& name = parsed_.names[node.argument];
        const std::span<const FunctionOverload> overloads = functionOverloads();
        std::vector<std::string_view> names;
        std::string signatures;
        for (const FunctionOverload& overload : overloads) {
            if (names.empty() || names.back() != overload.name) names.push_back(overload.name);
            if (overload.name == name.text) signatures += (signatures.empty() ? "" : " or ") + signature(overload);
        }
        if (signatures.empty()) {
            const std::string hint = didYouMean(name.text, names);
            std::string list;
            for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
            return fail(name.offset, "unknown function '" + name.text + "'" + (hint.empty() ? "; the functions are " + list : hint));
        }
        for (std::uint32_t i = 0; i < overloads.size(); ++i) {
            const FunctionOverload& overload = overloads[i];
            if (overload.name != name.text || overload.arity != node.count) continue;
            bool fits = true;
            for (std::uint8_t a = 0; a < node.count; ++a) fits = fits && out.nodes[node.operands[a]].type == overload.parameters[a];
            if (!fits) continue;
            node.type = overload.result;
            node.argument = i;
            return overload.apply ? true : formatCall(node, out);
        }
        std::string given = "(";
        for (std::uint8_t a = 0; a < node.count; ++a) given += (a ? ", " : "") + std::string(dataTypeName(out.nodes[node.operands[a]].type));
        return fail(name.offset, "'" + name.text + "' takes " + signatures + ", not " + given + ")");
    }

    // format(x, "0.1") is the hole {x:0.1}: its format must be written in place, to be read now.
    bool formatCall(ExpressionNode& node, Expression& out) {
        const ExpressionNode& spec = out.nodes[node.operands[1]];
        if (spec.op != ExpressionOp::Constant) {
            return fail(spec.offset, "the format of 'format' must be written in place, such as \"0.1\" or \"mm:ss\"");
        }
        return useFormat(node, out, std::get<std::string>(out.constants[spec.argument]), spec.offset + 1);
    }

    bool toText(ExpressionNode& node, Expression& out) {
        const DataType shown = out.nodes[node.operands[0]].type;
        if (shown == DataType::Color) {
            return fail(out.nodes[node.operands[0]].offset, "a colour cannot be shown as text");
        }
        if (node.op == ExpressionOp::ToText) return true;
        const Spelling& spec = parsed_.formats[node.argument];
        if (shown != DataType::Number) {
            return fail(spec.offset, "only a number takes a format, not " + describeType(shown));
        }
        return useFormat(node, out, spec.text, spec.offset);
    }

    bool useFormat(ExpressionNode& node, Expression& out, const std::string& spec, std::size_t offset) {
        const std::optional<NumberFormat> format = parseNumberFormat(spec);
        if (!format) {
            return fail(offset, "unknown format '" + spec + "': expected decimals (1, 0.1, 0.01, ...) or a duration "
                                                           "in seconds (m:ss, mm:ss, h:mm:ss)");
        }
        node.op = ExpressionOp::Format;
        node.type = DataType::Text;
        node.count = 1;
        node.argument = static_cast<std::uint32_t>(out.formats.size());
        out.formats.push_back(*format);
        return true;
    }

    bool fail(std::size_t offset, std::string message) {
        problem_ = ExpressionProblem{offset, std::move(message), {}};
        return false;
    }

    ParsedValue parsed_;
    const NameResolver& resolve_;
    std::map<std::string, std::size_t, std::less<>> inputIndex_;
    std::optional<ExpressionProblem> problem_;
};

}  // namespace

std::variant<Expression, ExpressionProblem> typeCheck(ParsedValue parsed, const NameResolver& resolve) {
    return TypeChecker(std::move(parsed), resolve).check();
}

}  // namespace glint::expression
