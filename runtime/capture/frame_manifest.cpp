#include "capture/frame_manifest.h"

#include "io/storage_text.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>

namespace glint::capture {
namespace {

Result<camera::CameraFacing> facingFromName(const std::string& name, const std::string& where) {
    if (name == "front") return camera::CameraFacing::Front;
    if (name == "back") return camera::CameraFacing::Back;
    return Error{where + ": camera '" + name + "' is not front or back"};
}

Result<bool> readCameras(const cv::FileNode& cameras, const std::string& where, camera::RigDescription& rig) {
    if (cameras.type() != cv::FileNode::SEQ || cameras.size() == 0) return Error{where + ": no 'cameras' list"};
    bool haveFront = false;
    for (const cv::FileNode& node : cameras) {
        std::string facingName;
        node["facing"] >> facingName;
        Result<camera::CameraFacing> facing = facingFromName(facingName, where);
        if (!facing) return Error{facing.error()};
        const camera::Intrinsics k{static_cast<double>(node["fx"]), static_cast<double>(node["fy"]),
                                   static_cast<double>(node["cx"]), static_cast<double>(node["cy"])};
        Result<camera::CameraModel> model = camera::CameraModel::fromIntrinsics(
            facing.value(), static_cast<int>(node["width"]), static_cast<int>(node["height"]), k);
        if (!model) return Error{where + ": " + model.error()};
        if (facing.value() == camera::CameraFacing::Front) {
            rig.front = model.value();
            haveFront = true;
        } else {
            rig.back = model.value();
        }
    }
    if (!haveFront) return Error{where + ": no front camera"};
    return true;
}

std::string shortNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

// A number the manifest must give as a finite value in [low, high]; `what` names it in the error.
Result<double> readNumber(const cv::FileNode& node, const std::string& what, double low, double high) {
    if (!node.isReal() && !node.isInt()) return Error{what + " is missing or not a number"};
    const double value = static_cast<double>(node);
    if (!(value >= low && value <= high)) {
        return Error{what + " is " + shortNumber(value) + ", outside " + shortNumber(low) + ".." + shortNumber(high)};
    }
    return value;
}

Result<ManifestFrame> readFrame(const cv::FileNode& node, const std::string& where) {
    std::string cameraName, file;
    node["camera"] >> cameraName;
    node["file"] >> file;
    Result<camera::CameraFacing> facing = facingFromName(cameraName, where);
    if (!facing) return Error{facing.error()};
    if (file.empty()) return Error{where + ": a frame names no file"};
    const std::string frame = where + ": frame '" + file + "'";
    Result<double> exposure = readNumber(node["exposure_seconds"], frame + ": exposure_seconds", 1e-9, 1e4);
    if (!exposure) return Error{exposure.error()};
    // A frame without a gain was taken at unit gain.
    Result<double> gain = node["gain"].empty() ? Result<double>(1.0) : readNumber(node["gain"], frame + ": gain", 1e-6, 1e6);
    if (!gain) return Error{gain.error()};
    return ManifestFrame{facing.value(), exposure.value(), gain.value(), file};
}

Result<ManifestCapture> readCapture(const cv::FileNode& node, const std::string& where) {
    ManifestCapture entry;
    // Stored as a real (FileStorage has no 64-bit integers); 2^53 keeps every count exact and the cast defined.
    // A capture without a sequence or a timestamp counts from 0.
    Result<double> sequence = node["sequence"].empty()
                                  ? Result<double>(0.0)
                                  : readNumber(node["sequence"], where + ": a capture's sequence", 0.0, 9007199254740992.0);
    if (!sequence) return Error{sequence.error()};
    entry.sequence = static_cast<std::uint64_t>(sequence.value());
    const std::string capture = where + ": capture " + std::to_string(entry.sequence);
    Result<double> timestamp = node["timestamp"].empty() ? Result<double>(0.0)
                                                         : readNumber(node["timestamp"], capture + ": timestamp", -1e12, 1e12);
    if (!timestamp) return Error{timestamp.error()};
    entry.timestamp = timestamp.value();
    // A capture without a usable orientation was taken upright (the identity).
    std::vector<double> q;
    node["orientation"] >> q;
    if (q.size() == 4 && std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]) && std::isfinite(q[3])) {
        const glm::dquat rotation(q[0], q[1], q[2], q[3]);
        const double length = glm::length(rotation);
        if (std::isfinite(length) && length > 0.5) entry.orientation = Orientation(glm::quat(rotation / length));
    }
    for (const cv::FileNode& frameNode : node["frames"]) {
        Result<ManifestFrame> frame = readFrame(frameNode, capture);
        if (!frame) return Error{frame.error()};
        entry.frames.push_back(std::move(frame.value()));
    }
    if (entry.frames.empty()) return Error{capture + " lists no frames"};
    return entry;
}

}  // namespace

Result<FrameManifest> parseFrameManifest(const std::string& text, const std::string& name) {
    const std::string where = "manifest '" + name + "'";
    if (Result<bool> checked = checkStorageText(text); !checked) return Error{where + ": " + checked.error()};
    try {
        cv::FileStorage storage(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
        if (!storage.isOpened()) return Error{where + ": not a FileStorage file"};
        if (static_cast<int>(storage["glint_frames"]) != 1) return Error{where + ": missing 'glint_frames: 1'"};
        FrameManifest manifest;
        if (!storage["response_profile"].empty()) storage["response_profile"] >> manifest.responseProfile;
        if (Result<bool> cameras = readCameras(storage["cameras"], where, manifest.rig); !cameras) return Error{cameras.error()};

        const cv::FileNode captures = storage["captures"];
        if (captures.type() != cv::FileNode::SEQ || captures.size() == 0) return Error{where + ": no 'captures' list"};
        for (const cv::FileNode& node : captures) {
            Result<ManifestCapture> capture = readCapture(node, where);
            if (!capture) return Error{capture.error()};
            manifest.captures.push_back(std::move(capture.value()));
        }
        return manifest;
    } catch (const cv::Exception& exception) {
        return Error{where + ": " + exception.what()};
    } catch (const std::exception& exception) {
        // OpenCV's YAML parser lets standard exceptions through on some malformed text (std::length_error, found
        // by fuzzing).
        return Error{where + ": malformed (" + std::string(exception.what()) + ")"};
    }
}

}  // namespace glint::capture
