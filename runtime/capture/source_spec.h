#pragma once
// Camera source strings: KIND:TARGET?KEY=VALUE&KEY=VALUE (docs/capture.md lists the keys each kind takes).
#include <glint/Result.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace glint::capture {

struct SourceSpec {
    std::string text;    // as given
    std::string kind;    // "virtual", "frames", "video", "v4l2", "libcamera"
    std::string target;  // what follows "KIND:" up to '?'
    std::map<std::string, std::string> options;

    std::optional<std::string> option(const std::string& key) const;
    Result<int> intOption(const std::string& key, int fallback, int low, int high) const;
    Result<double> doubleOption(const std::string& key, double fallback, double low, double high) const;
    // "WxH"
    Result<std::pair<int, int>> sizeOption(const std::string& key, std::pair<int, int> fallback) const;
    // An option no reader asked for is a typo: the error lists the keys that kind takes.
    Result<bool> rejectUnknown(const std::set<std::string>& known) const;
};

Result<SourceSpec> parseSourceSpec(const std::string& text);

}  // namespace glint::capture
