#pragma once
// Environment source strings, shared by <lighting source="...">, --env and the camera commands, parsed here once into
// one value with one set of error messages (docs/capture.md lists the forms and the keys each camera kind takes):
//   default | area-light                        a built-in environment (lighting/studio_environment.h)
//   PATH                                        an equirect image file (.hdr, .exr, .png, .jpg); any other string
//   virtual:PROBE.hdr[?KEY=VALUE&...]           a simulated dual-camera rig looking into an HDR probe
//   frames:DIR[?...]                            a recorded frame set (manifest.yml + PNG frames)
//   video:FRONT[,BACK][?...]                    video files through OpenCV
//   v4l2:/dev/videoN[,/dev/videoM][?...]        V4L2 devices through OpenCV
//   libcamera[:FRONT_ID[,BACK_ID]][?...]        cameras through libcamera (GLINT_WITH_LIBCAMERA)
//   faults:PLAN|SOURCE                          a camera source with faults injected (capture/fault_injection.h)
// The parser checks the form: the kind, how many names it takes, KEY=VALUE syntax and only the keys the kind takes
// (a key given again overrides the earlier value). What a value means (its range, a file that must exist) is checked by whoever reads it, through
// the typed readers below, whose messages all start "source 'TEXT': ".
#include <glint/Result.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glint {

enum class SourceKind { BuiltIn, Image, Virtual, Frames, Video, V4l2, Libcamera, Faults };

// "virtual", "frames", ...; the built-ins and images, which have no prefix, are "built-in" and "image".
std::string_view sourceKindName(SourceKind kind);

struct SourceSpec {
    std::string text;  // as given
    SourceKind kind = SourceKind::BuiltIn;
    // Built-in: its name. Image: the path. Camera kinds: what follows "KIND:" up to '?', split at ',' where the kind
    // names two cameras (video, v4l2, libcamera). Faults: none.
    std::vector<std::string> targets;
    std::vector<std::pair<std::string, std::string>> options;  // each key once, where it was first given
    std::string faultPlan;                                      // faults: PLAN, as given
    std::shared_ptr<const SourceSpec> inner;                    // faults: the camera source it wraps

    // Whether a camera rig delivers it (every kind but the built-ins and images): a live source.
    bool camera() const;
    // The camera source under any fault plans: where the rig's and the pipeline's options are.
    const SourceSpec& rig() const;
    // The source string the parts make (`text` without empty or overridden options; markup writes back resolved
    // paths).
    std::string format() const;

    std::optional<std::string> option(const std::string& key) const;
    Result<int> intOption(const std::string& key, int fallback, int low, int high) const;
    Result<double> doubleOption(const std::string& key, double fallback, double low, double high) const;
    // "WxH", sides in 8..8192
    Result<std::pair<int, int>> sizeOption(const std::string& key, std::pair<int, int> fallback) const;
    // A failure of this source, placed at it: "source 'TEXT': WHAT", the place every message about a source names.
    Error error(const std::string& what) const;
    Error error(const Error& cause) const;
};

Result<SourceSpec> parseSourceSpec(const std::string& text);

}  // namespace glint
