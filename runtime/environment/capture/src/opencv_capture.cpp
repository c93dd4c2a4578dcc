#include "opencv_capture.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <filesystem>
#include <vector>

namespace glint::capture {
namespace {

struct Stream {
    std::string path;
    camera::CameraFacing facing = camera::CameraFacing::Front;
    cv::VideoCapture capture;
    bool manualExposure = false;
};

class OpenCvRig final : public RigSource {
public:
    OpenCvRig(std::string description, bool device, int bracket, double stops, double exposureSeconds, int settle)
        : description_(std::move(description)), device_(device), bracket_(bracket), stops_(stops),
          exposureSeconds_(exposureSeconds), settle_(settle) {}

    Result<void> addStream(const std::string& path, camera::CameraFacing facing, double fovDegrees) {
        streams_.push_back(std::make_unique<Stream>());
        Stream& stream = *streams_.back();
        stream.path = path;
        stream.facing = facing;
        if (Result<void> opened = openStream(stream); !opened) return opened;
        cv::Mat first;
        if (Result<void> read = readFrame(stream, first); !read) return read;
        Result<camera::CameraModel> model = camera::CameraModel::fromHorizontalFov(facing, first.cols, first.rows, fovDegrees);
        if (!model) return model.failure();
        (facing == camera::CameraFacing::Front ? rig_.front : rig_.back.emplace()) = model.value();
        return {};
    }

    Result<camera::RigFrames> grab() override {
        camera::RigFrames frames;
        frames.sequence = sequence_++;
        for (const auto& stream : streams_) {
            if (!stream->capture.isOpened()) {
                if (Result<void> reopened = openStream(*stream); !reopened) return reopened.failure();
            }
            std::vector<camera::RawFrame>& list = stream->facing == camera::CameraFacing::Front ? frames.front : frames.back;
            const int exposures = stream->manualExposure && stream->facing == camera::CameraFacing::Front ? bracket_ : 1;
            for (int i = 0; i < exposures; ++i) {
                double seconds = exposureSeconds_;
                if (stream->manualExposure) {
                    seconds = exposureSeconds_ * std::pow(2.0, exposures == 1 ? 0.0 : -stops_ * (1.0 - double(i) / (exposures - 1)));
                    try {
                        stream->capture.set(cv::CAP_PROP_EXPOSURE, std::max(1.0, std::round(seconds / 1e-4)));
                        seconds = std::max(1.0, stream->capture.get(cv::CAP_PROP_EXPOSURE)) * 1e-4;
                    } catch (const cv::Exception&) {
                    }
                    cv::Mat discard;
                    for (int s = 0; s < settle_; ++s) {
                        if (Result<void> read = readFrame(*stream, discard); !read) return read.failure();
                    }
                }
                cv::Mat image;
                if (Result<void> read = readFrame(*stream, image); !read) return read.failure();
                camera::RawFrame frame;
                frame.format = camera::PixelFormat::Bgr24;
                frame.width = image.cols;
                frame.height = image.rows;
                const cv::Mat packed = image.isContinuous() ? image : image.clone();
                frame.bytes.assign(packed.data, packed.data + packed.total() * packed.elemSize());
                frame.exposureSeconds = seconds;
                list.push_back(std::move(frame));
            }
        }
        return frames;
    }

    std::string describe() const override {
        std::string text = description_;
        for (const auto& stream : streams_) {
            if (device_ && !stream->manualExposure) text += " (" + stream->path + ": driver refused manual exposure, one auto-exposed frame)";
        }
        return text;
    }
    const camera::RigDescription& rig() const override { return rig_; }

private:
    Result<void> openStream(Stream& stream) {
        std::error_code ignored;
        if (!std::filesystem::exists(stream.path, ignored)) {
            return Error{device_ ? "V4L2 device '" + stream.path + "' does not exist (no camera connected?)"
                                 : "video file '" + stream.path + "' does not exist"};
        }
        try {
            stream.capture.open(stream.path, device_ ? cv::CAP_V4L2 : cv::CAP_ANY);
            if (!stream.capture.isOpened()) {
                return Error{std::string(device_ ? "cannot open V4L2 device '" : "cannot open video file '") + stream.path + "'"};
            }
            if (device_) {
                // OpenCV's V4L2 backend maps CAP_PROP_AUTO_EXPOSURE to V4L2_CID_EXPOSURE_AUTO: 1 is manual.
                stream.manualExposure = stream.capture.set(cv::CAP_PROP_AUTO_EXPOSURE, 1) &&
                                        stream.capture.set(cv::CAP_PROP_EXPOSURE, std::max(1.0, std::round(exposureSeconds_ / 1e-4)));
            }
        } catch (const cv::Exception& exception) {
            return Error{"cannot open '" + stream.path + "': " + exception.what()};
        }
        return {};
    }

    Result<void> readFrame(Stream& stream, cv::Mat& image) {
        try {
            if (!stream.capture.read(image) || image.empty()) {
                if (!device_) {
                    // A video file loops: rewind once, then give up.
                    stream.capture.set(cv::CAP_PROP_POS_FRAMES, 0);
                    if (stream.capture.read(image) && !image.empty()) return checkDepth(stream, image);
                }
                stream.capture.release();
                return Error{(device_ ? "V4L2 device '" : "video file '") + stream.path + "' delivered no frame" +
                             (device_ ? " (disconnected?)" : "")};
            }
        } catch (const cv::Exception& exception) {
            stream.capture.release();
            return Error{"reading '" + stream.path + "': " + exception.what()};
        }
        return checkDepth(stream, image);
    }

    static Result<void> checkDepth(const Stream& stream, cv::Mat& image) {
        if (image.type() == CV_8UC1) cv::merge(std::vector<cv::Mat>{image, image, image}, image);
        if (image.type() != CV_8UC3) return Error{"'" + stream.path + "' delivers frames that are not 8-bit colour"};
        return {};
    }

    std::string description_;
    bool device_;
    int bracket_;
    double stops_;
    double exposureSeconds_;
    int settle_;
    std::vector<std::unique_ptr<Stream>> streams_;
    camera::RigDescription rig_;
    std::uint64_t sequence_ = 0;
};

}  // namespace

Result<std::unique_ptr<RigSource>> openOpenCvRig(const SourceSpec& spec) {
    const bool device = spec.kind == SourceKind::V4l2;
    const std::vector<std::string>& paths = spec.targets;
    Result<double> frontFov = spec.doubleOption("front-fov", camera::kDefaultFrontFovDegrees, 1.0, 179.0);
    Result<double> backFov = spec.doubleOption("back-fov", camera::kDefaultBackFovDegrees, 1.0, 179.0);
    Result<int> bracket = spec.intOption("bracket", device ? 2 : 1, 1, camera::kMaxExposures);
    Result<double> stops = spec.doubleOption("stops", 3.0, 0.0, 12.0);
    Result<double> exposure = spec.doubleOption("exposure", device ? 0.01 : 1.0, 1e-6, 1e3);
    Result<int> settle = spec.intOption("settle", 2, 0, 30);
    for (const std::string* error : {frontFov ? nullptr : &frontFov.error(), backFov ? nullptr : &backFov.error(),
                                     bracket ? nullptr : &bracket.error(), stops ? nullptr : &stops.error(),
                                     exposure ? nullptr : &exposure.error(), settle ? nullptr : &settle.error()}) {
        if (error) return Error{*error};
    }
    auto rig = std::make_unique<OpenCvRig>(spec.text, device, bracket.value(), stops.value(), exposure.value(), settle.value());
    if (Result<void> front = rig->addStream(paths[0], camera::CameraFacing::Front, frontFov.value()); !front) return front.failure();
    if (paths.size() == 2) {
        if (Result<void> back = rig->addStream(paths[1], camera::CameraFacing::Back, backFov.value()); !back) return back.failure();
    }
    return std::unique_ptr<RigSource>(std::move(rig));
}

}  // namespace glint::capture
