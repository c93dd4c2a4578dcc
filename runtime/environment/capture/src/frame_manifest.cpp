#include "capture/frame_manifest.h"

#include "io/yaml_document.h"

#include <cmath>

namespace glint::capture {
namespace {

Result<camera::CameraFacing> readFacing(const YAML::Node& node, const std::string& where) {
    Result<std::string> name = readYamlString(node, where + ": a camera");
    if (!name) return name.failure();
    if (name.value() == "front") return camera::CameraFacing::Front;
    if (name.value() == "back") return camera::CameraFacing::Back;
    return Error{where + ": camera '" + name.value() + "' is not front or back"};
}

Result<void> readCameras(const YAML::Node& cameras, const std::string& where, camera::RigDescription& rig) {
    if (!isPresent(cameras) || !cameras.IsSequence() || cameras.size() == 0) return Error{where + ": no 'cameras' list"};
    bool haveFront = false;
    for (const YAML::Node& node : cameras) {
        Result<camera::CameraFacing> facing = readFacing(node["facing"], where);
        if (!facing) return facing.failure();
        const std::string camera = where + ": " + std::string(camera::facingName(facing.value())) + " camera";
        Result<int> width = readYamlInteger(node["width"], camera + ": width", 1, 16384);
        if (!width) return width.failure();
        Result<int> height = readYamlInteger(node["height"], camera + ": height", 1, 16384);
        if (!height) return height.failure();
        double intrinsics[4] = {};
        const char* names[4] = {"fx", "fy", "cx", "cy"};
        for (int i = 0; i < 4; ++i) {
            Result<double> value = readYamlNumber(node[names[i]], camera + ": " + names[i], -1e6, 1e6);
            if (!value) return value.failure();
            intrinsics[i] = value.value();
        }
        const camera::Intrinsics k{intrinsics[0], intrinsics[1], intrinsics[2], intrinsics[3]};
        Result<camera::CameraModel> model = camera::CameraModel::fromIntrinsics(facing.value(), width.value(), height.value(), k);
        if (!model) return model.failure().in(where);
        if (facing.value() == camera::CameraFacing::Front) {
            rig.front = model.value();
            haveFront = true;
        } else {
            rig.back = model.value();
        }
    }
    if (!haveFront) return Error{where + ": no front camera"};
    return {};
}

Result<ManifestFrame> readFrame(const YAML::Node& node, const std::string& where) {
    Result<camera::CameraFacing> facing = readFacing(node["camera"], where);
    if (!facing) return facing.failure();
    if (!isPresent(node["file"])) return Error{where + ": a frame names no file"};
    Result<std::string> file = readYamlString(node["file"], where + ": a frame's file");
    if (!file) return file.failure();
    if (file.value().empty()) return Error{where + ": a frame names no file"};
    const std::string frame = where + ": frame '" + file.value() + "'";
    Result<double> exposure = readYamlNumber(node["exposure_seconds"], frame + ": exposure_seconds", 1e-9, 1e4);
    if (!exposure) return exposure.failure();
    // A frame without a gain was taken at unit gain.
    Result<double> gain = isPresent(node["gain"]) ? readYamlNumber(node["gain"], frame + ": gain", 1e-6, 1e6) : Result<double>(1.0);
    if (!gain) return gain.failure();
    return ManifestFrame{facing.value(), exposure.value(), gain.value(), file.value()};
}

Result<ManifestCapture> readCapture(const YAML::Node& node, const std::string& where) {
    ManifestCapture entry;
    // Written as a real (cv::FileStorage has no 64-bit integers); 2^53 keeps every count exact and the cast
    // defined. A capture without a sequence or a timestamp counts from 0.
    Result<double> sequence = isPresent(node["sequence"])
                                  ? readYamlNumber(node["sequence"], where + ": a capture's sequence", 0.0, 9007199254740992.0)
                                  : Result<double>(0.0);
    if (!sequence) return sequence.failure();
    entry.sequence = static_cast<std::uint64_t>(sequence.value());
    const std::string capture = where + ": capture " + std::to_string(entry.sequence);
    Result<double> timestamp = isPresent(node["timestamp"]) ? readYamlNumber(node["timestamp"], capture + ": timestamp", -1e12, 1e12)
                                                            : Result<double>(0.0);
    if (!timestamp) return timestamp.failure();
    entry.timestamp = timestamp.value();
    // A capture without a usable orientation was taken upright (the identity).
    if (Result<std::vector<double>> q = readYamlNumbers(node["orientation"], capture + ": orientation"); q && q.value().size() == 4) {
        const glm::dquat rotation(q.value()[0], q.value()[1], q.value()[2], q.value()[3]);
        const double length = glm::length(rotation);
        if (std::isfinite(length) && length > 0.5) entry.orientation = Orientation(glm::quat(rotation / length));
    }
    const YAML::Node frames = node["frames"];
    if (isPresent(frames) && !frames.IsSequence()) return Error{capture + ": 'frames' is not a list"};
    if (isPresent(frames)) {
        for (const YAML::Node& frameNode : frames) {
            Result<ManifestFrame> frame = readFrame(frameNode, capture);
            if (!frame) return frame.failure();
            entry.frames.push_back(std::move(frame.value()));
        }
    }
    if (entry.frames.empty()) return Error{capture + " lists no frames"};
    return entry;
}

}  // namespace

Result<FrameManifest> parseFrameManifest(const std::string& text, const std::string& name) {
    const std::string where = "manifest '" + name + "'";
    Result<YAML::Node> root = parseYamlMap(text);
    if (!root) return root.failure().in(where);
    try {
        const YAML::Node& storage = root.value();
        Result<int> version = readYamlInteger(storage["glint_frames"], where + ": glint_frames", 1, 1);
        if (!version) return Error{where + ": missing 'glint_frames: 1'"};
        FrameManifest manifest;
        if (isPresent(storage["response_profile"])) {
            Result<std::string> profile = readYamlString(storage["response_profile"], where + ": response_profile");
            if (!profile) return profile.failure();
            manifest.responseProfile = profile.value();
        }
        if (Result<void> cameras = readCameras(storage["cameras"], where, manifest.rig); !cameras) return cameras.failure();

        const YAML::Node captures = storage["captures"];
        if (!isPresent(captures) || !captures.IsSequence() || captures.size() == 0) return Error{where + ": no 'captures' list"};
        for (const YAML::Node& node : captures) {
            Result<ManifestCapture> capture = readCapture(node, where);
            if (!capture) return capture.failure();
            manifest.captures.push_back(std::move(capture.value()));
        }
        return manifest;
    } catch (const YAML::Exception& exception) {
        return Error{describeYamlException(exception)}.in(where);
    }
}

}  // namespace glint::capture
