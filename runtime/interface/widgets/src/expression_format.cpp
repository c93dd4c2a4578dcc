// How a binding shows a number as text (widgets/expression.h NumberFormat).
#include "widgets/expression.h"

#include <cmath>
#include <cstdio>

namespace glint {

std::optional<NumberFormat> parseNumberFormat(std::string_view spec) {
    NumberFormat format;
    if (spec == "1") return format;
    // 0.1, 0.01, ...: as many decimals as the step has.
    if (spec.size() >= 3 && spec.size() <= 11 && spec.starts_with("0.") && spec.back() == '1' &&
        spec.substr(2, spec.size() - 3).find_first_not_of('0') == std::string_view::npos) {
        format.decimals = static_cast<int>(spec.size() - 2);
        return format;
    }
    format.kind = NumberFormat::Kind::Duration;
    if (spec == "m:ss") return format;
    format.padFirst = true;
    if (spec == "mm:ss") return format;
    format.durationParts = 3;
    format.padFirst = false;
    if (spec == "h:mm:ss") return format;
    format.padFirst = true;
    if (spec == "hh:mm:ss") return format;
    return std::nullopt;
}

std::string formatNumber(double value, const std::optional<NumberFormat>& format) {
    char text[64];
    if (!std::isfinite(value)) return value != value ? "0" : (value > 0 ? "inf" : "-inf");
    if (!format) {
        std::snprintf(text, sizeof text, "%.6g", value == 0.0 ? 0.0 : value);  // never "-0"
        return text;
    }
    if (format->kind == NumberFormat::Kind::Decimals) {
        std::snprintf(text, sizeof text, "%.*f", format->decimals, value);
        std::string out = text;
        // -0.04 at one decimal is 0.0, not -0.0.
        if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
        return out;
    }
    // A duration in whole seconds; its first part holds what the others cannot (125 minutes as m:ss is 125:00).
    double seconds = std::round(std::fabs(value));
    const bool negative = value < 0.0 && seconds > 0.0;
    if (seconds > 1e15) seconds = 1e15;  // whole seconds stay exact in a double, and fit the buffer
    const double secondsPart = std::fmod(seconds, 60.0);
    const double minutes = std::floor(seconds / 60.0);
    if (format->durationParts == 2) {
        std::snprintf(text, sizeof text, format->padFirst ? "%s%02.0f:%02.0f" : "%s%.0f:%02.0f", negative ? "-" : "",
                      minutes, secondsPart);
    } else {
        std::snprintf(text, sizeof text, format->padFirst ? "%s%02.0f:%02.0f:%02.0f" : "%s%.0f:%02.0f:%02.0f",
                      negative ? "-" : "", std::floor(minutes / 60.0), std::fmod(minutes, 60.0), secondsPart);
    }
    return text;
}

}  // namespace glint
