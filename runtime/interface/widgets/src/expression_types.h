#pragma once
// Gives every node of a parsed binding value its type, resolving its names through the markup's resolver and
// its functions through the function table: a name nothing declares, an operator given operands it does not
// take, a call no overload fits and a format that is not one are each a problem at their offset.
#include "expression_parser.h"

namespace glint::expression {

std::variant<Expression, ExpressionProblem> typeCheck(ParsedValue parsed, const NameResolver& resolve);

}  // namespace glint::expression
