#include "expression_parser.h"

#include "expression_lexer.h"
#include "widgets/property_values.h"

#include <optional>

namespace glint::expression {
namespace {

using Index = std::optional<std::uint32_t>;

class Parser {
public:
    Parser(std::string_view value) : value_(value), lexer_(value, 0) {}

    std::variant<ParsedValue, ExpressionProblem> parse(bool asText) {
        Index root = asText ? interpolation() : wholeHole();
        if (!root) return *problem_;
        return std::move(out_);
    }

private:
    // value="{expression}", for a property that is not text.
    Index wholeHole() {
        if (value_.empty() || value_.front() != '{' || value_.starts_with("{{")) {
            return fail(0, "text outside the braces: only a text property shows words around a binding");
        }
        restartAt(1);
        const Index hole = expression();
        if (!hole) return hole;
        const Token after = take();
        if (after.kind == TokenKind::Colon) {
            return fail(after.offset, "a format (':') shows a number as text; only a text property takes one");
        }
        if (after.kind != TokenKind::CloseBrace) return unexpected(after, "'}' to close the binding");
        if (lexer_.position() != value_.size()) {
            return fail(lexer_.position(), "text outside the braces: only a text property shows words around a binding");
        }
        return hole;
    }

    // text="{car.speed} km/h": literal pieces and holes, joined; "{{" and "}}" are braces.
    Index interpolation() {
        Index joined;
        std::string literal;
        std::size_t literalStart = 0;
        auto append = [&](Index piece) -> Index {
            if (!piece || !joined) return piece;
            return push({ExpressionOp::Concatenate, DataType::Text, 2, {*joined, *piece, 0}, 0, 0});
        };
        auto flushLiteral = [&]() -> bool {
            if (literal.empty()) return true;
            joined = append(constant(std::move(literal), literalStart));
            literal.clear();
            return joined.has_value();
        };
        std::size_t at = 0;
        while (at < value_.size()) {
            const char c = value_[at];
            if ((c == '{' || c == '}') && at + 1 < value_.size() && value_[at + 1] == c) {
                if (literal.empty()) literalStart = at;
                literal += c;
                at += 2;
                continue;
            }
            if (c == '}') return fail(at, "'}' outside a binding; write '}}' for a brace");
            if (c != '{') {
                if (literal.empty()) literalStart = at;
                literal += c;
                ++at;
                continue;
            }
            if (!flushLiteral()) return std::nullopt;
            restartAt(at + 1);
            const Index hole = expression();
            if (!hole) return hole;
            Token after = take();
            ExpressionNode shown{ExpressionOp::ToText, DataType::Text, 1, {*hole, 0, 0}, 0, at};
            if (after.kind == TokenKind::Colon) {
                std::size_t specStart = lexer_.position();
                std::string_view spec = lexer_.rawUntilCloseBrace();
                while (!spec.empty() && spec.front() == ' ') spec.remove_prefix(1), ++specStart;
                while (!spec.empty() && spec.back() == ' ') spec.remove_suffix(1);
                out_.formats.push_back({std::string(spec), specStart});
                shown.op = ExpressionOp::Format;
                shown.argument = static_cast<std::uint32_t>(out_.formats.size() - 1);
                after = take();
            }
            if (after.kind != TokenKind::CloseBrace) return unexpected(after, "'}' to close the binding");
            joined = append(push(shown));
            if (!joined) return joined;
            at = lexer_.position();
        }
        if (!flushLiteral()) return std::nullopt;
        return joined ? joined : constant(std::string(), 0);  // an empty value is empty text
    }

    // condition ? a : b, right-associative, below every binary operator.
    Index expression() {
        const Deeper deeper(*this);
        if (tooDeep()) return fail(lexer_.position(), depthMessage());
        const Index condition = binary(0);
        if (!condition) return condition;
        const Token question = peek();
        if (question.kind != TokenKind::Question) return condition;
        take();
        const Index whenTrue = expression();
        if (!whenTrue) return whenTrue;
        const Token colon = take();
        if (colon.kind != TokenKind::Colon) return unexpected(colon, "':' after the '?'");
        const Index whenFalse = expression();
        if (!whenFalse) return whenFalse;
        return push({ExpressionOp::Choose, DataType::Number, 3, {*condition, *whenTrue, *whenFalse}, 0, question.offset});
    }

    // The binary operators by precedence, loosest first; each level is left-associative.
    struct Level {
        TokenKind tokens[4];
        ExpressionOp ops[4];
        int count;
    };
    static constexpr Level kLevels[] = {
        {{TokenKind::OrOr}, {ExpressionOp::Or}, 1},
        {{TokenKind::AndAnd}, {ExpressionOp::And}, 1},
        {{TokenKind::EqualEqual, TokenKind::BangEqual}, {ExpressionOp::Equal, ExpressionOp::NotEqual}, 2},
        {{TokenKind::Less, TokenKind::LessEqual, TokenKind::Greater, TokenKind::GreaterEqual},
         {ExpressionOp::Less, ExpressionOp::LessOrEqual, ExpressionOp::Greater, ExpressionOp::GreaterOrEqual}, 4},
        {{TokenKind::Plus, TokenKind::Minus}, {ExpressionOp::Add, ExpressionOp::Subtract}, 2},
        {{TokenKind::Star, TokenKind::Slash, TokenKind::Percent},
         {ExpressionOp::Multiply, ExpressionOp::Divide, ExpressionOp::Remainder}, 3},
    };
    static constexpr int kLevelCount = sizeof(kLevels) / sizeof(kLevels[0]);

    Index binary(int level) {
        if (level == kLevelCount) return unary();
        Index left = binary(level + 1);
        while (left) {
            const Token op = peek();
            const Level& ops = kLevels[level];
            int found = -1;
            for (int i = 0; i < ops.count; ++i) {
                if (ops.tokens[i] == op.kind) found = i;
            }
            if (found < 0) return left;
            take();
            const Index right = binary(level + 1);
            if (!right) return right;
            left = push({ops.ops[found], DataType::Number, 2, {*left, *right, 0}, 0, op.offset});
        }
        return left;
    }

    Index unary() {
        const Token op = peek();
        if (op.kind != TokenKind::Bang && op.kind != TokenKind::Minus) return primary();
        take();
        const Deeper deeper(*this);
        if (tooDeep()) return fail(op.offset, depthMessage());
        const Index operand = unary();
        if (!operand) return operand;
        const ExpressionOp kind = op.kind == TokenKind::Bang ? ExpressionOp::Not : ExpressionOp::Negate;
        return push({kind, DataType::Number, 1, {*operand, 0, 0}, 0, op.offset});
    }

    Index primary() {
        const Token token = take();
        switch (token.kind) {
            case TokenKind::Number: return constant(token.number, token.offset);
            case TokenKind::Text: return constant(token.text, token.offset);
            case TokenKind::True: return constant(true, token.offset);
            case TokenKind::False: return constant(false, token.offset);
            case TokenKind::Color: return constant(*parseColor(token.text), token.offset);
            case TokenKind::Open: {
                const Index inner = expression();
                if (!inner) return inner;
                const Token close = take();
                if (close.kind != TokenKind::Close) return unexpected(close, "')' to close the '('");
                return inner;
            }
            case TokenKind::Name: {
                if (peek().kind == TokenKind::Open) return call(token);
                out_.names.push_back({token.text, token.offset});
                return push({ExpressionOp::Input, DataType::Number, 0, {0, 0, 0},
                             static_cast<std::uint32_t>(out_.names.size() - 1), token.offset});
            }
            case TokenKind::Error: return fail(token.offset, token.text);
            default: return unexpected(token, "a value");
        }
    }

    Index call(const Token& function) {
        const Token open = take();
        const Deeper deeper(*this);
        if (tooDeep()) return fail(open.offset, depthMessage());
        ExpressionNode node{ExpressionOp::Call, DataType::Number, 0, {0, 0, 0}, 0, function.offset};
        if (peek().kind == TokenKind::Close) {
            take();
        } else {
            while (true) {
                const Index argument = expression();
                if (!argument) return argument;
                if (node.count == 3) return fail(node.offset, "'" + function.text + "' is given more than three arguments");
                node.operands[node.count++] = *argument;
                const Token separator = take();
                if (separator.kind == TokenKind::Close) break;
                if (separator.kind != TokenKind::Comma) return unexpected(separator, "',' or ')' in the call of '" + function.text + "'");
            }
        }
        out_.names.push_back({function.text, function.offset});
        node.argument = static_cast<std::uint32_t>(out_.names.size() - 1);
        return push(node);
    }

    Index constant(DataValue value, std::size_t offset) {
        const DataType type = typeOf(value);
        out_.constants.push_back(std::move(value));
        return push({ExpressionOp::Constant, type, 0, {0, 0, 0}, static_cast<std::uint32_t>(out_.constants.size() - 1), offset});
    }

    Index push(const ExpressionNode& node) {
        if (out_.nodes.size() == kMaxExpressionNodes) {
            return fail(node.offset, "the value is too large: more than " + std::to_string(kMaxExpressionNodes) +
                                         " operands and operators");
        }
        out_.nodes.push_back(node);
        return static_cast<std::uint32_t>(out_.nodes.size() - 1);
    }

    void restartAt(std::size_t at) {
        lexer_ = Lexer(value_, at);
        peeked_.reset();
    }
    Token peek() {
        if (!peeked_) peeked_ = lexer_.next();
        return *peeked_;
    }
    Token take() {
        Token token = peek();
        peeked_.reset();
        return token;
    }

    Index fail(std::size_t offset, std::string message) {
        problem_ = ExpressionProblem{offset, std::move(message), {}};
        return std::nullopt;
    }
    Index unexpected(const Token& found, const std::string& expected) {
        if (found.kind == TokenKind::Error) return fail(found.offset, found.text);
        return fail(found.offset, "expected " + expected + ", found " + describeToken(found));
    }

    struct Deeper {
        Parser& parser;
        explicit Deeper(Parser& p) : parser(p) { ++parser.depth_; }
        ~Deeper() { --parser.depth_; }
    };
    bool tooDeep() const { return depth_ > kMaxExpressionDepth; }
    static std::string depthMessage() {
        return "the expression nests more than " + std::to_string(kMaxExpressionDepth) +
               " deep (brackets, '?', '!', '-' and calls)";
    }

    std::string_view value_;
    Lexer lexer_;
    std::optional<Token> peeked_;
    int depth_ = 0;
    std::optional<ExpressionProblem> problem_;
    ParsedValue out_;
};

}  // namespace

std::variant<ParsedValue, ExpressionProblem> parseBindingValue(std::string_view value, bool asText) {
    return Parser(value).parse(asText);
}

}  // namespace glint::expression
