#include "capture/source_spec.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace glint::capture {

std::optional<std::string> SourceSpec::option(const std::string& key) const {
    const auto found = options.find(key);
    if (found == options.end()) return std::nullopt;
    return found->second;
}

Result<int> SourceSpec::intOption(const std::string& key, int fallback, int low, int high) const {
    const std::optional<std::string> value = option(key);
    if (!value) return fallback;
    char* end = nullptr;
    errno = 0;
    const long parsed = std::strtol(value->c_str(), &end, 10);
    if (value->empty() || *end != '\0' || errno != 0 || parsed < low || parsed > high) {
        return Error{"source '" + text + "': " + key + "=" + *value + " is not an integer in " + std::to_string(low) + ".." +
                     std::to_string(high)};
    }
    return static_cast<int>(parsed);
}

Result<double> SourceSpec::doubleOption(const std::string& key, double fallback, double low, double high) const {
    const std::optional<std::string> value = option(key);
    if (!value) return fallback;
    char* end = nullptr;
    const double parsed = std::strtod(value->c_str(), &end);
    if (value->empty() || *end != '\0' || !std::isfinite(parsed) || parsed < low || parsed > high) {
        return Error{"source '" + text + "': " + key + "=" + *value + " is not a number in " + std::to_string(low) + ".." +
                     std::to_string(high)};
    }
    return parsed;
}

Result<std::pair<int, int>> SourceSpec::sizeOption(const std::string& key, std::pair<int, int> fallback) const {
    const std::optional<std::string> value = option(key);
    if (!value) return fallback;
    const std::size_t x = value->find('x');
    char* end = nullptr;
    if (x == std::string::npos) return Error{"source '" + text + "': " + key + "=" + *value + " is not WxH"};
    const long width = std::strtol(value->c_str(), &end, 10);
    if (end != value->c_str() + x) return Error{"source '" + text + "': " + key + "=" + *value + " is not WxH"};
    const long height = std::strtol(value->c_str() + x + 1, &end, 10);
    if (*end != '\0' || width < 8 || height < 8 || width > 8192 || height > 8192) {
        return Error{"source '" + text + "': " + key + "=" + *value + " is not WxH with sides in 8..8192"};
    }
    return std::pair{static_cast<int>(width), static_cast<int>(height)};
}

Result<bool> SourceSpec::rejectUnknown(const std::set<std::string>& known) const {
    for (const auto& [key, value] : options) {
        if (!known.count(key)) {
            std::string list;
            for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
            return Error{"source '" + text + "': unknown option '" + key + "' (" + kind + " takes " + list + ")"};
        }
    }
    return true;
}

Result<SourceSpec> parseSourceSpec(const std::string& text) {
    SourceSpec spec;
    spec.text = text;
    const std::size_t colon = text.find(':');
    std::string rest;
    if (colon == std::string::npos) {
        spec.kind = text.substr(0, text.find('?'));
        rest = text.substr(spec.kind.size());
    } else {
        spec.kind = text.substr(0, colon);
        rest = text.substr(colon + 1);
    }
    const std::size_t question = rest.rfind('?');
    spec.target = rest.substr(0, question);
    if (!rest.empty() && rest[0] == '?') spec.target.clear();
    if (question != std::string::npos) {
        std::string query = rest.substr(question + 1);
        std::size_t start = 0;
        while (start <= query.size()) {
            const std::size_t amp = query.find('&', start);
            const std::string pair = query.substr(start, amp == std::string::npos ? std::string::npos : amp - start);
            if (!pair.empty()) {
                const std::size_t equals = pair.find('=');
                if (equals == std::string::npos || equals == 0) {
                    return Error{"source '" + text + "': option '" + pair + "' is not KEY=VALUE"};
                }
                spec.options[pair.substr(0, equals)] = pair.substr(equals + 1);
            }
            if (amp == std::string::npos) break;
            start = amp + 1;
        }
    }
    return spec;
}

}  // namespace glint::capture
