#pragma once
// The weights the bundled font comes in: DejaVu Sans and DejaVu Sans Bold (assets/fonts), one face each.
#include <array>
#include <string_view>

namespace glint {

enum class FontWeight { Normal, Bold };

// The face file of each weight, relative to the asset folder, in the enum's order.
inline constexpr std::array<std::string_view, 2> kFontFiles = {"fonts/DejaVuSans.ttf", "fonts/DejaVuSans-Bold.ttf"};

}  // namespace glint
