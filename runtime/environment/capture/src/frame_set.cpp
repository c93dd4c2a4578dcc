#include "capture/frame_set.h"

#include "io/png_image.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint::capture {
namespace fs = std::filesystem;

Result<std::unique_ptr<FrameSetSource>> FrameSetSource::open(const SourceSpec& spec) {
    const std::string& directory = spec.targets.front();
    const fs::path manifestPath = fs::path(directory) / "manifest.yml";
    std::error_code ignored;
    if (!fs::is_directory(directory, ignored)) return Error{"recorded frames '" + directory + "': no such directory"};
    if (!fs::is_regular_file(manifestPath, ignored)) return Error{"recorded frames '" + directory + "': no manifest.yml"};
    Result<int> loop = spec.intOption("loop", 1, 0, 1);
    if (!loop) return loop.failure();

    std::ifstream file(manifestPath, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) return Error{"manifest '" + manifestPath.string() + "': the file could not be read"};
    Result<FrameManifest> manifest = parseFrameManifest(text.str(), manifestPath.string());
    if (!manifest) return manifest.failure();

    std::unique_ptr<FrameSetSource> source(new FrameSetSource);
    source->directory_ = directory;
    source->description_ = spec.text;
    source->loop_ = loop.value() == 1;
    source->manifest_ = std::move(manifest.value());
    if (!source->manifest_.responseProfile.empty()) {
        source->responseProfile_ = (fs::path(directory) / source->manifest_.responseProfile).string();
    }
    return source;
}

Result<camera::RigFrames> FrameSetSource::grab() {
    const std::vector<ManifestCapture>& captures = manifest_.captures;
    if (next_ >= captures.size()) {
        if (!loop_) return Error{"recorded frames '" + directory_ + "': end of the set (" + std::to_string(captures.size()) + " captures)"};
        next_ = 0;
    }
    const ManifestCapture& entry = captures[next_++];
    camera::RigFrames frames;
    frames.capturedAt = entry.orientation;
    frames.timestampSeconds = entry.timestamp;
    frames.sequence = entry.sequence;
    for (const ManifestFrame& frameEntry : entry.frames) {
        const std::string path = (fs::path(directory_) / frameEntry.file).string();
        Result<Rgba8Image> image = readImage8(path);
        if (!image) return image.failure().in("recorded frame");
        const Rgba8Image& pixels = image.value();
        camera::RawFrame frame;
        frame.format = camera::PixelFormat::Rgb24;
        frame.width = pixels.width();
        frame.height = pixels.height();
        frame.strideBytes = pixels.width() * 3;
        frame.bytes.resize(static_cast<std::size_t>(pixels.width()) * static_cast<std::size_t>(pixels.height()) * 3);
        std::uint8_t* out = frame.bytes.data();
        for (int y = 0; y < pixels.height(); ++y) {
            for (int x = 0; x < pixels.width(); ++x, out += 3) {
                const Rgba8 pixel = pixels.at(x, y);
                out[0] = pixel.r;
                out[1] = pixel.g;
                out[2] = pixel.b;
            }
        }
        frame.exposureSeconds = frameEntry.exposureSeconds;
        frame.analogueGain = frameEntry.gain;
        frame.timestampSeconds = entry.timestamp;
        (frameEntry.camera == camera::CameraFacing::Front ? frames.front : frames.back).push_back(std::move(frame));
    }
    return frames;
}

Result<int> recordFrameSet(RigSource& source, const std::string& directory, int count, const std::string& responseProfile) {
    if (count < 1) return Error{"record: count must be at least 1"};
    std::error_code error;
    fs::create_directories(directory, error);
    if (error) return Error{"record: cannot create '" + directory + "': " + error.message()};
    const camera::RigDescription& rig = source.rig();
    try {
        cv::FileStorage storage((fs::path(directory) / "manifest.yml").string(), cv::FileStorage::WRITE);
        if (!storage.isOpened()) return Error{"record: cannot write '" + directory + "/manifest.yml'"};
        storage << "glint_frames" << 1;
        storage << "source" << source.describe();
        storage << "response_profile" << responseProfile;
        storage << "cameras" << "[";
        for (const camera::CameraModel* model : {&rig.front, rig.back ? &*rig.back : nullptr}) {
            if (!model) continue;
            const camera::Intrinsics& k = model->intrinsics();
            storage << "{" << "facing" << std::string(camera::facingName(model->facing())) << "width" << model->width()
                    << "height" << model->height() << "fx" << k.fx << "fy" << k.fy << "cx" << k.cx << "cy" << k.cy << "}";
        }
        storage << "]";
        storage << "captures" << "[";
        Rgba8Image decoded;
        for (int i = 0; i < count; ++i) {
            Result<camera::RigFrames> grabbed = source.grab();
            if (!grabbed) {
                storage << "]";
                storage.release();
                return Error{"grab " + std::to_string(i) + " failed", grabbed.failure()}.in("record");
            }
            const camera::RigFrames& frames = grabbed.value();
            const glm::quat q = frames.capturedAt.deviceToWorld();
            storage << "{" << "sequence" << static_cast<double>(frames.sequence) << "timestamp" << frames.timestampSeconds
                    << "orientation" << std::vector<float>{q.w, q.x, q.y, q.z} << "frames" << "[";
            for (const auto* list : {&frames.front, &frames.back}) {
                const bool front = list == &frames.front;
                for (std::size_t e = 0; e < list->size(); ++e) {
                    const camera::RawFrame& frame = (*list)[e];
                    decoded = Rgba8Image(frame.width, frame.height);
                    if (Result<void> ok = camera::decodeFrame(frame, decoded.view()); !ok) {
                        storage << "]" << "}" << "]";
                        storage.release();
                        return ok.failure().in("grab " + std::to_string(i)).in("record");
                    }
                    cv::Mat bgr(frame.height, frame.width, CV_8UC3);
                    for (int y = 0; y < frame.height; ++y)
                        for (int x = 0; x < frame.width; ++x) {
                            const Rgba8 p = decoded.at(x, y);
                            bgr.at<cv::Vec3b>(y, x) = {p.b, p.g, p.r};
                        }
                    char name[64];
                    std::snprintf(name, sizeof name, "c%04d_%s_e%zu.png", i, front ? "front" : "back", e);
                    if (!cv::imwrite((fs::path(directory) / name).string(), bgr, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
                        return Error{"record: cannot write '" + (fs::path(directory) / name).string() + "'"};
                    }
                    storage << "{" << "camera" << (front ? "front" : "back") << "exposure_seconds" << frame.exposureSeconds
                            << "gain" << frame.analogueGain << "file" << name << "}";
                }
            }
            storage << "]" << "}";
        }
        storage << "]";
        storage.release();
    } catch (const cv::Exception& exception) {
        return Error{"record: " + std::string(exception.what())};
    }
    return count;
}

}  // namespace glint::capture
