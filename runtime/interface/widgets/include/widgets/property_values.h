#pragma once
// Strict parsing of attribute values: the whole text must be one value of the expected kind.
#include "widgets/widget.h"

#include <glm/vec4.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

std::optional<float> parseNumber(std::string_view text);
std::optional<int> parseInteger(std::string_view text);
// A number of pixels, written bare or with the unit as lengths are ("48" or "48px").
std::optional<float> parsePixels(std::string_view text);
std::optional<int> parseWholePixels(std::string_view text);
std::optional<bool> parseBoolean(std::string_view text);  // "true" or "false"
// "120", "120px", "50%", "fill".
std::optional<Length> parseLength(std::string_view text);
// "#rgb", "#rrggbb", "#rrggbbaa" or a CSS basic colour name; returns sRGB components in [0, 1].
std::optional<glm::vec4> parseColor(std::string_view text);
// The colour names parseColor takes, `transparent` last.
std::vector<std::string_view> colorNames();
// "90deg" or "1.5rad", in radians; a unit is required so that a bare number is never guessed at.
std::optional<float> parseAngle(std::string_view text);
// "150ms" or "0.2s", in seconds, not negative; a unit is required.
std::optional<double> parseDuration(std::string_view text);
// A name that markup can refer to (a handler, a class, a data path part): a letter or '_', then letters,
// digits, '_', '-' or '.'.
bool isName(std::string_view text);

// The closest of `candidates` to a misspelt `word`, when it is near enough to be what was meant.
std::optional<std::string> closestName(std::string_view word, std::span<const std::string_view> candidates);

// " (did you mean 'X'?)"-style hint text, or empty.
std::string didYouMean(std::string_view word, std::span<const std::string_view> candidates,
                       std::string_view open = "'", std::string_view close = "'");

}  // namespace glint
