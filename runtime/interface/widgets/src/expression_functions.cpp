#include "expression_functions.h"

#include <algorithm>
#include <array>

namespace glint::expression {
namespace {

constexpr DataType N = DataType::Number;
constexpr DataType C = DataType::Color;
constexpr DataType T = DataType::Text;

double number(const DataValue* value) { return std::get<double>(*value); }
glm::vec4 color(const DataValue* value) { return std::get<glm::vec4>(*value); }

const std::array<FunctionOverload, 6> kOverloads = {{
    {"format", T, 2, {N, T, N},
     "the number as text in a literal format: \"0.1\" (one decimal), \"1\" (none), \"m:ss\", \"mm:ss\", "
     "\"h:mm:ss\" (seconds as a duration)",
     nullptr},
    {"min", N, 2, {N, N, N}, "the smaller of two numbers",
     [](const DataValue* const* a) -> DataValue { return std::min(number(a[0]), number(a[1])); }},
    {"max", N, 2, {N, N, N}, "the larger of two numbers",
     [](const DataValue* const* a) -> DataValue { return std::max(number(a[0]), number(a[1])); }},
    {"clamp", N, 3, {N, N, N}, "x held within [low, high]; high wins when low > high",
     [](const DataValue* const* a) -> DataValue { return std::min(std::max(number(a[0]), number(a[1])), number(a[2])); }},
    {"mix", N, 3, {N, N, N}, "a + (b - a) * t, t not clamped",
     [](const DataValue* const* a) -> DataValue { return number(a[0]) + (number(a[1]) - number(a[0])) * number(a[2]); }},
    {"mix", C, 3, {C, C, N}, "the colours mixed channel by channel (sRGB values and alpha), t clamped to [0, 1]",
     [](const DataValue* const* a) -> DataValue {
         const float t = static_cast<float>(std::clamp(number(a[2]), 0.0, 1.0));
         return color(a[0]) + (color(a[1]) - color(a[0])) * t;
     }},
}};

}  // namespace

std::span<const FunctionOverload> functionOverloads() { return kOverloads; }

}  // namespace glint::expression
