#pragma once
// The fixed set of functions a binding expression may call (docs/markup.md lists them from here): each overload
// with its signature, and what it computes. format() is typed here but compiled as a hole's format
// (ExpressionOp::ToText), since its format must be a literal, read at load time.
#include "widgets/data_model.h"

#include <cstdint>
#include <span>
#include <string_view>

namespace glint::expression {

struct FunctionOverload {
    std::string_view name;
    DataType result;
    std::uint8_t arity;
    DataType parameters[3];
    std::string_view doc;
    // Given arguments of the parameter types; null for format, which is compiled as ToText.
    DataValue (*apply)(const DataValue* const* arguments);
};

std::span<const FunctionOverload> functionOverloads();

}  // namespace glint::expression
