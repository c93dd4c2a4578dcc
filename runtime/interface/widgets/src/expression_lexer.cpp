#include "expression_lexer.h"

#include "widgets/expression.h"
#include "widgets/property_values.h"

#include <charconv>
#include <cmath>

namespace glint::expression {
namespace {

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isHexDigit(char c) { return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

Token make(TokenKind kind, std::size_t offset, std::string text = {}) { return {kind, offset, std::move(text), 0.0}; }

}  // namespace

Token Lexer::next() {
    while (at_ < value_.size() && (value_[at_] == ' ' || value_[at_] == '\t' || value_[at_] == '\n' || value_[at_] == '\r')) ++at_;
    const std::size_t start = at_;
    if (at_ >= value_.size()) return make(TokenKind::End, start);
    const char c = value_[at_];
    if (isDigit(c)) return number(start);
    if (c == '"' || c == '\'') return text(start, c);
    if (isLetter(c)) return name(start);
    const char following = at_ + 1 < value_.size() ? value_[at_ + 1] : '\0';
    auto one = [&](TokenKind kind) { ++at_; return make(kind, start); };
    auto two = [&](TokenKind kind) { at_ += 2; return make(kind, start); };
    switch (c) {
        case '+': return one(TokenKind::Plus);
        case '-': return one(TokenKind::Minus);
        case '*': return one(TokenKind::Star);
        case '/': return one(TokenKind::Slash);
        case '%': return one(TokenKind::Percent);
        case '?': return one(TokenKind::Question);
        case ':': return one(TokenKind::Colon);
        case '(': return one(TokenKind::Open);
        case ')': return one(TokenKind::Close);
        case ',': return one(TokenKind::Comma);
        case '}': return one(TokenKind::CloseBrace);
        case '!': return following == '=' ? two(TokenKind::BangEqual) : one(TokenKind::Bang);
        case '<': return following == '=' ? two(TokenKind::LessEqual) : one(TokenKind::Less);
        case '>': return following == '=' ? two(TokenKind::GreaterEqual) : one(TokenKind::Greater);
        case '=':
            if (following == '=') return two(TokenKind::EqualEqual);
            ++at_;
            return make(TokenKind::Error, start, "'=' is not an operator; compare with '=='");
        case '&':
            if (following == '&') return two(TokenKind::AndAnd);
            ++at_;
            return make(TokenKind::Error, start, "'&' is not an operator; write '&&' (in XML, &amp;&amp;)");
        case '|':
            if (following == '|') return two(TokenKind::OrOr);
            ++at_;
            return make(TokenKind::Error, start, "'|' is not an operator; write '||'");
        case '#': {
            std::size_t end = at_ + 1;
            while (end < value_.size() && isHexDigit(value_[end])) ++end;
            const std::string spelling(value_.substr(start, end - start));
            at_ = end;
            if (!parseColor(spelling)) {
                return make(TokenKind::Error, start, "invalid colour '" + spelling + "': expected #rgb, #rrggbb or #rrggbbaa");
            }
            return make(TokenKind::Color, start, spelling);
        }
        case '{': ++at_; return make(TokenKind::Error, start, "'{' inside a binding: an expression is not nested in braces");
        default: break;
    }
    // One whole UTF-8 sequence, so that the message quotes a character, not a byte of one.
    std::size_t end = at_ + 1;
    while (end < value_.size() && (static_cast<unsigned char>(value_[end]) & 0xC0) == 0x80) ++end;
    at_ = end;
    return make(TokenKind::Error, start, "unexpected '" + std::string(value_.substr(start, end - start)) + "' in an expression");
}

Token Lexer::number(std::size_t start) {
    std::size_t end = start;
    while (end < value_.size() && isDigit(value_[end])) ++end;
    if (end + 1 < value_.size() && value_[end] == '.' && isDigit(value_[end + 1])) {
        ++end;
        while (end < value_.size() && isDigit(value_[end])) ++end;
    }
    if (end < value_.size() && (value_[end] == 'e' || value_[end] == 'E')) {
        std::size_t exponent = end + 1;
        if (exponent < value_.size() && (value_[exponent] == '+' || value_[exponent] == '-')) ++exponent;
        if (exponent < value_.size() && isDigit(value_[exponent])) {
            end = exponent;
            while (end < value_.size() && isDigit(value_[end])) ++end;
        }
    }
    at_ = end;
    const std::string_view spelling = value_.substr(start, end - start);
    if (spelling.size() > kMaxNumberLiteralLength) {
        return make(TokenKind::Error, start,
                    "number literal of " + std::to_string(spelling.size()) + " characters; at most " +
                        std::to_string(kMaxNumberLiteralLength) + " are read");
    }
    Token token = make(TokenKind::Number, start);
    const auto [stop, error] = std::from_chars(spelling.data(), spelling.data() + spelling.size(), token.number);
    if (error != std::errc{} || stop != spelling.data() + spelling.size() || !std::isfinite(token.number)) {
        return make(TokenKind::Error, start, "number '" + std::string(spelling) + "' is out of range");
    }
    return token;
}

Token Lexer::text(std::size_t start, char quote) {
    std::string content;
    std::size_t at = start + 1;
    while (at < value_.size() && value_[at] != quote) {
        if (value_[at] == '\\' && at + 1 < value_.size() &&
            (value_[at + 1] == '\\' || value_[at + 1] == '"' || value_[at + 1] == '\'')) {
            ++at;
        }
        content += value_[at++];
    }
    if (at >= value_.size()) {
        at_ = at;
        return make(TokenKind::Error, start, std::string("text that starts here has no closing ") + quote);
    }
    at_ = at + 1;
    return make(TokenKind::Text, start, std::move(content));
}

// A data path: names joined by dots. As in <value name>, a name may hold '-' (ui.dark-mode), so subtracting one
// name from another needs spaces: a - b.
Token Lexer::name(std::size_t start) {
    std::size_t end = start;
    while (end < value_.size()) {
        const char c = value_[end];
        if (isLetter(c) || isDigit(c)) {
            ++end;
        } else if ((c == '.' || c == '-') && end + 1 < value_.size() && isLetter(value_[end + 1])) {
            end += 2;
        } else {
            break;
        }
    }
    at_ = end;
    const std::string_view spelling = value_.substr(start, end - start);
    if (spelling == "true") return make(TokenKind::True, start);
    if (spelling == "false") return make(TokenKind::False, start);
    return make(TokenKind::Name, start, std::string(spelling));
}

std::string_view Lexer::rawUntilCloseBrace() {
    const std::size_t start = at_;
    while (at_ < value_.size() && value_[at_] != '}') ++at_;
    return value_.substr(start, at_ - start);
}

std::string describeToken(const Token& token) {
    switch (token.kind) {
        case TokenKind::Number: return "a number";
        case TokenKind::Text: return "text";
        case TokenKind::Color: return "colour " + token.text;
        case TokenKind::Name: return "'" + token.text + "'";
        case TokenKind::True: return "'true'";
        case TokenKind::False: return "'false'";
        case TokenKind::End: return "the end of the value";
        case TokenKind::CloseBrace: return "'}'";
        case TokenKind::Error: return token.text;
        default: break;
    }
    static constexpr const char* kSymbols[] = {"+", "-", "*", "/", "%", "!", "&&", "||", "==", "!=", "<", "<=",
                                               ">", ">=", "?", ":", "(", ")", ","};
    return std::string("'") + kSymbols[static_cast<int>(token.kind) - static_cast<int>(TokenKind::Plus)] + "'";
}

}  // namespace glint::expression
