#include "widgets/property_values.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace glint {
namespace {

std::optional<int> hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return std::nullopt;
}

struct NamedColor {
    std::string_view name;
    unsigned rgb;
};

// The sixteen CSS basic colours, plus transparent.
constexpr std::array kNamedColors = {
    NamedColor{"black", 0x000000},  NamedColor{"silver", 0xc0c0c0}, NamedColor{"gray", 0x808080},
    NamedColor{"white", 0xffffff},  NamedColor{"maroon", 0x800000}, NamedColor{"red", 0xff0000},
    NamedColor{"purple", 0x800080}, NamedColor{"fuchsia", 0xff00ff}, NamedColor{"green", 0x008000},
    NamedColor{"lime", 0x00ff00},   NamedColor{"olive", 0x808000},  NamedColor{"yellow", 0xffff00},
    NamedColor{"navy", 0x000080},   NamedColor{"blue", 0x0000ff},   NamedColor{"teal", 0x008080},
    NamedColor{"aqua", 0x00ffff},
};

// Optimal string alignment distance: Levenshtein plus the swap of two neighbours as one edit, the commonest
// typing slip ("Crad" for "Card").
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, substitution});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[a.size()][b.size()];
}

}  // namespace

std::optional<float> parseNumber(std::string_view text) {
    float value = 0.0f;
    const char* end = text.data() + text.size();
    if (!text.empty() && text.front() == '+') return std::nullopt;
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc{} || stop != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

namespace {

std::string_view withoutPixelUnit(std::string_view text) {
    return text.ends_with("px") ? text.substr(0, text.size() - 2) : text;
}

}  // namespace

std::optional<float> parsePixels(std::string_view text) { return parseNumber(withoutPixelUnit(text)); }
std::optional<int> parseWholePixels(std::string_view text) { return parseInteger(withoutPixelUnit(text)); }

std::optional<int> parseInteger(std::string_view text) {
    int value = 0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc{} || stop != end) return std::nullopt;
    return value;
}

std::optional<bool> parseBoolean(std::string_view text) {
    if (text == "true") return true;
    if (text == "false") return false;
    return std::nullopt;
}

std::optional<Length> parseLength(std::string_view text) {
    if (text == "fill") return Length{Length::Unit::Fill, 0.0f};
    Length::Unit unit = Length::Unit::Pixels;
    if (text.ends_with("px")) {
        text.remove_suffix(2);
    } else if (text.ends_with('%')) {
        text.remove_suffix(1);
        unit = Length::Unit::Percent;
    }
    const std::optional<float> value = parseNumber(text);
    if (!value || *value < 0.0f) return std::nullopt;
    return Length{unit, *value};
}

std::vector<std::string_view> colorNames() {
    std::vector<std::string_view> names;
    for (const NamedColor& named : kNamedColors) names.push_back(named.name);
    names.push_back("transparent");
    return names;
}

std::optional<glm::vec4> parseColor(std::string_view text) {
    for (const NamedColor& named : kNamedColors) {
        if (named.name == text) {
            return glm::vec4(static_cast<float>((named.rgb >> 16) & 0xff) / 255.0f,
                             static_cast<float>((named.rgb >> 8) & 0xff) / 255.0f,
                             static_cast<float>(named.rgb & 0xff) / 255.0f, 1.0f);
        }
    }
    if (text == "transparent") return glm::vec4(0.0f);
    if (text.empty() || text.front() != '#') return std::nullopt;
    text.remove_prefix(1);
    if (text.size() != 3 && text.size() != 6 && text.size() != 8) return std::nullopt;
    std::array<int, 8> digits{};
    for (std::size_t i = 0; i < text.size(); ++i) {
        const std::optional<int> digit = hexDigit(text[i]);
        if (!digit) return std::nullopt;
        digits[i] = *digit;
    }
    auto channel = [&](std::size_t index) {
        if (text.size() == 3) return static_cast<float>(digits[index] * 17) / 255.0f;
        return static_cast<float>(digits[2 * index] * 16 + digits[2 * index + 1]) / 255.0f;
    };
    return glm::vec4(channel(0), channel(1), channel(2), text.size() == 8 ? channel(3) : 1.0f);
}

std::optional<float> parseAngle(std::string_view text) {
    constexpr double kPi = 3.14159265358979323846;
    double radiansPerUnit = 1.0;
    if (text.ends_with("deg")) {
        text.remove_suffix(3);
        radiansPerUnit = kPi / 180.0;
    } else if (text.ends_with("rad")) {
        text.remove_suffix(3);
    } else {
        return std::nullopt;
    }
    const std::optional<float> value = parseNumber(text);
    if (!value) return std::nullopt;
    return static_cast<float>(static_cast<double>(*value) * radiansPerUnit);
}

std::optional<double> parseDuration(std::string_view text) {
    double secondsPerUnit = 1.0;
    if (text.ends_with("ms")) {
        text.remove_suffix(2);
        secondsPerUnit = 1.0e-3;
    } else if (text.ends_with('s')) {
        text.remove_suffix(1);
    } else {
        return std::nullopt;
    }
    const std::optional<float> value = parseNumber(text);
    if (!value || *value < 0.0f) return std::nullopt;
    return static_cast<double>(*value) * secondsPerUnit;
}

bool isName(std::string_view text) {
    if (text.empty()) return false;
    const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
    if (!letter(text.front())) return false;
    return std::all_of(text.begin(), text.end(), [&](char c) {
        return letter(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
    });
}

std::optional<std::string> closestName(std::string_view word, std::span<const std::string_view> candidates) {
    std::optional<std::string> best;
    std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
    const std::size_t near = std::max<std::size_t>(2, word.size() / 3);
    constexpr std::size_t kSharedStart = 3;
    for (std::string_view candidate : candidates) {
        const std::size_t distance = editDistance(word, candidate);
        // A word that starts as the candidate does may be further off, a short form of it ('trax' for 'tracks').
        const bool sameStart = word.size() >= kSharedStart && candidate.starts_with(word.substr(0, kSharedStart));
        const std::size_t limit = sameStart ? std::max(near, candidate.size() / 2) : near;
        if (distance <= limit && distance < bestDistance) {
            bestDistance = distance;
            best = std::string(candidate);
        }
    }
    return best;
}

std::string didYouMean(std::string_view word, std::span<const std::string_view> candidates, std::string_view open,
                       std::string_view close) {
    const std::optional<std::string> suggestion = closestName(word, candidates);
    if (!suggestion) return {};
    return "; did you mean " + std::string(open) + *suggestion + std::string(close) + "?";
}

}  // namespace glint
