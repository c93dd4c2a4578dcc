#include "source/source_spec.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace glint {
namespace {

// What the grammar knows of each camera kind: the form its message names, how many names follow "KIND:", and the
// keys it takes besides the pipeline's (docs/capture.md says what each one does).
struct CameraGrammar {
    SourceKind kind;
    std::string_view name;
    std::string_view form;
    std::size_t fewestNames;
    std::size_t mostNames;  // more than one: the names are split at ','
    std::vector<std::string_view> keys;
};

// Every camera source feeds the camera pipeline, which reads these (capture/camera_environment.h).
constexpr std::array<std::string_view, 4> kPipelineKeys = {"fill", "map", "profile", "highlights"};

const std::vector<CameraGrammar>& cameraGrammars() {
    static const std::vector<CameraGrammar> grammars = {
        {SourceKind::Virtual, "virtual", "virtual:PROBE.hdr", 1, 1,
         {"size", "front-fov", "back-fov", "bracket", "back-exposures", "stops", "exposure", "response", "noise", "well",
          "seed", "path", "time", "interval", "rate", "supersample"}},
        {SourceKind::Frames, "frames", "frames:DIR", 1, 1, {"loop"}},
        {SourceKind::Video, "video", "video:FRONT[,BACK]", 1, 2,
         {"front-fov", "back-fov", "bracket", "stops", "exposure", "settle"}},
        {SourceKind::V4l2, "v4l2", "v4l2:/dev/videoN[,/dev/videoM]", 1, 2,
         {"front-fov", "back-fov", "bracket", "stops", "exposure", "settle"}},
        {SourceKind::Libcamera, "libcamera", "libcamera[:FRONT_ID[,BACK_ID]]", 0, 2,
         {"size", "bracket", "stops", "exposure", "gain", "timeout", "front-fov", "back-fov"}},
    };
    return grammars;
}

constexpr std::string_view kFaultsPrefix = "faults:";
constexpr std::string_view kFaultsForm = "faults:PLAN|SOURCE";

bool startsWith(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// The camera kind a string names, and where its body (after "KIND:", or after "libcamera" alone) starts.
const CameraGrammar* cameraGrammarOf(const std::string& text, std::size_t& body) {
    for (const CameraGrammar& grammar : cameraGrammars()) {
        const std::string prefix = std::string(grammar.name) + ":";
        if (startsWith(text, prefix)) {
            body = prefix.size();
            return &grammar;
        }
    }
    // libcamera alone picks the cameras by location: "libcamera" and "libcamera?KEY=VALUE" need no colon.
    if (text == "libcamera" || startsWith(text, "libcamera?")) {
        body = std::string_view("libcamera").size();
        for (const CameraGrammar& grammar : cameraGrammars()) {
            if (grammar.kind == SourceKind::Libcamera) return &grammar;
        }
    }
    return nullptr;
}

Result<SourceSpec> parseCamera(SourceSpec spec, const CameraGrammar& grammar, std::size_t body) {
    spec.kind = grammar.kind;
    const std::string rest = spec.text.substr(body);
    const std::size_t question = rest.rfind('?');
    const std::string names = rest.substr(0, question);
    if (!names.empty()) {
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = grammar.mostNames > 1 ? names.find(',', start) : std::string::npos;
            spec.targets.push_back(names.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    const bool emptyName = std::any_of(spec.targets.begin(), spec.targets.end(), [](const std::string& n) { return n.empty(); });
    if (emptyName || spec.targets.size() < grammar.fewestNames || spec.targets.size() > grammar.mostNames) {
        return spec.error("expected " + std::string(grammar.form));
    }
    if (question == std::string::npos) return spec;

    const std::string query = rest.substr(question + 1);
    std::size_t start = 0;
    while (start <= query.size()) {
        const std::size_t amp = query.find('&', start);
        const std::string pair = query.substr(start, amp == std::string::npos ? std::string::npos : amp - start);
        if (!pair.empty()) {
            const std::size_t equals = pair.find('=');
            if (equals == std::string::npos || equals == 0) return spec.error("option '" + pair + "' is not KEY=VALUE");
            const std::string key = pair.substr(0, equals);
            const bool known = std::find(grammar.keys.begin(), grammar.keys.end(), key) != grammar.keys.end() ||
                               std::find(kPipelineKeys.begin(), kPipelineKeys.end(), key) != kPipelineKeys.end();
            if (!known) {
                std::vector<std::string_view> keys(grammar.keys);
                keys.insert(keys.end(), kPipelineKeys.begin(), kPipelineKeys.end());
                std::sort(keys.begin(), keys.end());
                std::string list;
                for (std::string_view name : keys) list += (list.empty() ? "" : ", ") + std::string(name);
                return spec.error("unknown option '" + key + "' (" + std::string(grammar.name) + " takes " + list + ")");
            }
            // A key given again overrides the earlier value, so that a source string can be extended.
            const auto given = std::find_if(spec.options.begin(), spec.options.end(), [&](const auto& o) { return o.first == key; });
            if (given != spec.options.end()) given->second = pair.substr(equals + 1);
            else spec.options.emplace_back(key, pair.substr(equals + 1));
        }
        if (amp == std::string::npos) break;
        start = amp + 1;
    }
    return spec;
}

Result<SourceSpec> parseFaults(SourceSpec spec) {
    spec.kind = SourceKind::Faults;
    // A plan has no '|', so the first one ends it and the wrapped source may hold more.
    const std::size_t bar = spec.text.find('|');
    if (bar == std::string::npos || bar == kFaultsPrefix.size()) return spec.error("expected " + std::string(kFaultsForm));
    spec.faultPlan = spec.text.substr(kFaultsPrefix.size(), bar - kFaultsPrefix.size());
    const std::string innerText = spec.text.substr(bar + 1);
    Result<SourceSpec> inner = parseSourceSpec(innerText);
    if (!inner) return inner.failure();
    if (!inner.value().camera()) return spec.error("faults wrap a camera source, not '" + innerText + "'");
    spec.inner = std::make_shared<const SourceSpec>(std::move(inner.value()));
    return spec;
}

}  // namespace

std::string_view sourceKindName(SourceKind kind) {
    switch (kind) {
        case SourceKind::BuiltIn: return "built-in";
        case SourceKind::Image: return "image";
        case SourceKind::Faults: return "faults";
        default: break;
    }
    for (const CameraGrammar& grammar : cameraGrammars()) {
        if (grammar.kind == kind) return grammar.name;
    }
    return "unknown";
}

bool SourceSpec::camera() const { return kind != SourceKind::BuiltIn && kind != SourceKind::Image; }

const SourceSpec& SourceSpec::rig() const { return kind == SourceKind::Faults ? inner->rig() : *this; }

std::string SourceSpec::format() const {
    if (!camera()) return targets.front();
    if (kind == SourceKind::Faults) return std::string(kFaultsPrefix) + faultPlan + "|" + inner->format();
    std::string formatted(sourceKindName(kind));
    for (std::size_t i = 0; i < targets.size(); ++i) formatted += (i == 0 ? ":" : ",") + targets[i];
    for (std::size_t i = 0; i < options.size(); ++i) {
        formatted += (i == 0 ? "?" : "&") + options[i].first + "=" + options[i].second;
    }
    return formatted;
}

Error SourceSpec::error(const std::string& what) const { return error(Error{what}); }

Error SourceSpec::error(const Error& cause) const { return cause.in("source '" + text + "'"); }

std::optional<std::string> SourceSpec::option(const std::string& key) const {
    for (const auto& [name, value] : options) {
        if (name == key) return value;
    }
    return std::nullopt;
}

Result<int> SourceSpec::intOption(const std::string& key, int fallback, int low, int high) const {
    const std::optional<std::string> value = option(key);
    if (!value) return fallback;
    char* end = nullptr;
    errno = 0;
    const long parsed = std::strtol(value->c_str(), &end, 10);
    if (value->empty() || *end != '\0' || errno != 0 || parsed < low || parsed > high) {
        return error(key + "=" + *value + " is not an integer in " + std::to_string(low) + ".." + std::to_string(high));
    }
    return static_cast<int>(parsed);
}

Result<double> SourceSpec::doubleOption(const std::string& key, double fallback, double low, double high) const {
    const std::optional<std::string> value = option(key);
    if (!value) return fallback;
    char* end = nullptr;
    const double parsed = std::strtod(value->c_str(), &end);
    if (value->empty() || *end != '\0' || !std::isfinite(parsed) || parsed < low || parsed > high) {
        return error(key + "=" + *value + " is not a number in " + std::to_string(low) + ".." + std::to_string(high));
    }
    return parsed;
}

Result<std::pair<int, int>> SourceSpec::sizeOption(const std::string& key, std::pair<int, int> fallback) const {
    const std::optional<std::string> value = option(key);
    if (!value) return fallback;
    const std::size_t x = value->find('x');
    char* end = nullptr;
    if (x == std::string::npos) return error(key + "=" + *value + " is not WxH");
    const long width = std::strtol(value->c_str(), &end, 10);
    if (end != value->c_str() + x) return error(key + "=" + *value + " is not WxH");
    const long height = std::strtol(value->c_str() + x + 1, &end, 10);
    if (*end != '\0' || width < 8 || height < 8 || width > 8192 || height > 8192) {
        return error(key + "=" + *value + " is not WxH with sides in 8..8192");
    }
    return std::pair{static_cast<int>(width), static_cast<int>(height)};
}

Result<SourceSpec> parseSourceSpec(const std::string& text) {
    SourceSpec spec;
    spec.text = text;
    if (text.empty()) return Error{"empty environment source (use 'default', an image path or a camera source)"};
    if (text == "default" || text == "area-light") {
        spec.kind = SourceKind::BuiltIn;
        spec.targets = {text};
        return spec;
    }
    if (startsWith(text, kFaultsPrefix)) return parseFaults(std::move(spec));
    std::size_t body = 0;
    if (const CameraGrammar* grammar = cameraGrammarOf(text, body)) return parseCamera(std::move(spec), *grammar, body);
    // Anything else names an image file, whatever it holds (':' and '?' included); the loader says if it is none.
    spec.kind = SourceKind::Image;
    spec.targets = {text};
    return spec;
}

}  // namespace glint
