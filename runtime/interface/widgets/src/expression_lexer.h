#pragma once
// The tokens of a binding expression (widgets/expression.h), read on demand from an attribute value: the parser
// asks for one at a time, since what follows a hole's ':' is a format, read as raw text, not as tokens.
#include <cstddef>
#include <string>
#include <string_view>

namespace glint::expression {

enum class TokenKind {
    Number, Text, Color, Name, True, False,
    Plus, Minus, Star, Slash, Percent, Bang, AndAnd, OrOr,
    EqualEqual, BangEqual, Less, LessEqual, Greater, GreaterEqual,
    Question, Colon, Open, Close, Comma, CloseBrace,
    End,    // the end of the value
    Error,  // `text` says what is wrong
};

struct Token {
    TokenKind kind = TokenKind::End;
    std::size_t offset = 0;  // in the value
    std::string text;        // a name, a text literal's content, a colour's spelling, or an error's message
    double number = 0.0;
};

class Lexer {
public:
    Lexer(std::string_view value, std::size_t at) : value_(value), at_(at) {}

    Token next();
    // The raw text from here up to the next '}' (not taken), for a hole's format.
    std::string_view rawUntilCloseBrace();
    std::size_t position() const { return at_; }

private:
    Token number(std::size_t start);
    Token text(std::size_t start, char quote);
    Token name(std::size_t start);

    std::string_view value_;
    std::size_t at_;
};

// How a token reads in a message: "'+'", "the end of the value", "name 'x'".
std::string describeToken(const Token& token);

}  // namespace glint::expression
