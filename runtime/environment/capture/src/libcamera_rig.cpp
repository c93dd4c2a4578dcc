#include "libcamera_rig.h"

#if GLINT_WITH_LIBCAMERA

#include "bracket_slots.h"

#include <libcamera/libcamera.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>

namespace glint::capture {
namespace {

Result<camera::PixelFormat> formatFor(const libcamera::PixelFormat& format) {
    // libcamera's RGB888 is DRM RG24: bytes B, G, R in memory (frame_decode.h).
    if (format == libcamera::formats::YUYV) return camera::PixelFormat::Yuyv;
    if (format == libcamera::formats::NV12) return camera::PixelFormat::Nv12;
    if (format == libcamera::formats::MJPEG) return camera::PixelFormat::Mjpeg;
    if (format == libcamera::formats::RGB888) return camera::PixelFormat::Bgr24;
    if (format == libcamera::formats::BGR888) return camera::PixelFormat::Rgb24;
    return Error{"libcamera pixel format " + format.toString() + " is not YUYV, NV12, MJPEG, RGB888 or BGR888"};
}

struct MappedPlane {
    const std::uint8_t* data = nullptr;
    std::size_t length = 0;
    void* base = nullptr;
    std::size_t mapLength = 0;
};

class LibcameraCamera {
public:
    std::shared_ptr<libcamera::Camera> camera;
    std::unique_ptr<libcamera::CameraConfiguration> configuration;
    std::unique_ptr<libcamera::FrameBufferAllocator> allocator;
    std::vector<std::unique_ptr<libcamera::Request>> requests;
    std::map<const libcamera::FrameBuffer*, std::vector<MappedPlane>> planes;
    libcamera::Stream* stream = nullptr;
    camera::PixelFormat format = camera::PixelFormat::Yuyv;
    int width = 0, height = 0, stride = 0;
    bool fullRange = false;
    bool acquired = false, started = false;
    std::optional<BracketSlots> bracket;  // guarded by the rig's mutex: libcamera's thread and grab() share it
    std::string lastError;

    ~LibcameraCamera() {
        if (started) camera->stop();
        camera->requestCompleted.disconnect();
        requests.clear();
        for (auto& [buffer, mapped] : planes)
            for (MappedPlane& plane : mapped)
                if (plane.base) munmap(plane.base, plane.mapLength);
        allocator.reset();
        if (acquired) camera->release();
    }
};

class LibcameraRig final : public RigSource {
public:
    ~LibcameraRig() override {
        cameras_.clear();
        if (manager_) manager_->stop();
    }

    Result<void> open(const SourceSpec& spec) {
        description_ = spec.text;
        Result<std::pair<int, int>> size = spec.sizeOption("size", {640, 480});
        Result<int> bracket = spec.intOption("bracket", 2, 1, camera::kMaxExposures);
        Result<double> stops = spec.doubleOption("stops", 3.0, 0.0, 12.0);
        Result<double> exposure = spec.doubleOption("exposure", 0.02, 1e-5, 1.0);
        Result<double> gain = spec.doubleOption("gain", 1.0, 1.0, 64.0);
        Result<int> timeout = spec.intOption("timeout", 2000, 10, 60000);
        Result<double> frontFov = spec.doubleOption("front-fov", camera::kDefaultFrontFovDegrees, 1.0, 179.0);
        Result<double> backFov = spec.doubleOption("back-fov", camera::kDefaultBackFovDegrees, 1.0, 179.0);
        if (!size) return size.failure();
        if (!bracket) return bracket.failure();
        if (!stops) return stops.failure();
        if (!exposure) return exposure.failure();
        if (!gain) return gain.failure();
        if (!timeout) return timeout.failure();
        if (!frontFov) return frontFov.failure();
        if (!backFov) return backFov.failure();
        gain_ = gain.value();
        timeout_ = std::chrono::milliseconds(timeout.value());

        manager_ = std::make_unique<libcamera::CameraManager>();
        if (manager_->start() != 0) return Error{"libcamera: the camera manager did not start"};
        const std::vector<std::shared_ptr<libcamera::Camera>> all = manager_->cameras();
        if (all.empty()) {
            return Error{"libcamera found no camera (none connected; for a virtual one load the vimc kernel module)"};
        }
        std::vector<std::shared_ptr<libcamera::Camera>> chosen;
        if (!spec.targets.empty()) {
            for (const std::string& id : spec.targets) {
                std::shared_ptr<libcamera::Camera> found = manager_->get(id);
                if (!found) {
                    std::string list;
                    for (const auto& candidate : all) list += (list.empty() ? "" : ", ") + candidate->id();
                    return Error{"libcamera has no camera '" + id + "' (cameras: " + list + ")"};
                }
                chosen.push_back(found);
            }
        } else {
            std::shared_ptr<libcamera::Camera> front, back;
            for (const auto& candidate : all) {
                const auto location = candidate->properties().get(libcamera::properties::Location);
                if (location && *location == libcamera::properties::CameraLocationFront && !front) front = candidate;
                if (location && *location == libcamera::properties::CameraLocationBack && !back) back = candidate;
            }
            if (!front) front = all[0];
            if (!back && all.size() > 1) back = all[0] == front ? all[1] : all[0];
            chosen.push_back(front);
            if (back && back != front) chosen.push_back(back);
        }

        for (std::size_t i = 0; i < chosen.size(); ++i) {
            const bool isFront = i == 0;
            std::vector<double> seconds;
            const int exposures = isFront ? bracket.value() : 1;
            for (int e = 0; e < exposures; ++e) {
                seconds.push_back(exposure.value() * std::pow(2.0, exposures == 1 ? 0.0 : -stops.value() * (1.0 - double(e) / (exposures - 1))));
            }
            Result<void> opened = openCamera(chosen[i], size.value(), seconds);
            if (!opened) return opened;
            LibcameraCamera& cam = *cameras_.back();
            Result<camera::CameraModel> model = camera::CameraModel::fromHorizontalFov(
                isFront ? camera::CameraFacing::Front : camera::CameraFacing::Back, cam.width, cam.height,
                isFront ? frontFov.value() : backFov.value());
            if (!model) return model.failure();
            (isFront ? rig_.front : rig_.back.emplace()) = model.value();
        }
        return {};
    }

    Result<camera::RigFrames> grab() override {
        std::unique_lock lock(mutex_);
        // Wait until every slot of every camera holds a frame newer than the last grab.
        const auto ready = [&] {
            return std::all_of(cameras_.begin(), cameras_.end(), [](const auto& cam) { return cam->bracket->full(); });
        };
        if (!wake_.wait_for(lock, timeout_, ready)) {
            std::string missing;
            for (const auto& cam : cameras_) {
                if (!cam->lastError.empty()) missing += " " + cam->camera->id() + ": " + cam->lastError;
            }
            return Error{"libcamera: no complete bracket within " + std::to_string(timeout_.count()) + " ms (camera stalled or disconnected)" + missing};
        }
        camera::RigFrames frames;
        frames.sequence = sequence_++;
        for (std::size_t i = 0; i < cameras_.size(); ++i) {
            for (camera::RawFrame& frame : cameras_[i]->bracket->take()) {
                frames.timestampSeconds = std::max(frames.timestampSeconds, frame.timestampSeconds);
                (i == 0 ? frames.front : frames.back).push_back(std::move(frame));
            }
        }
        return frames;
    }

    std::string describe() const override {
        std::string text = description_ + " (";
        for (std::size_t i = 0; i < cameras_.size(); ++i) {
            text += (i ? "; " : "") + std::string(i == 0 ? "front " : "back ") + cameras_[i]->camera->id() + " " +
                    std::to_string(cameras_[i]->width) + "x" + std::to_string(cameras_[i]->height) + " " +
                    std::string(camera::pixelFormatName(cameras_[i]->format));
        }
        return text + ")";
    }
    const camera::RigDescription& rig() const override { return rig_; }

private:
    Result<void> openCamera(const std::shared_ptr<libcamera::Camera>& handle, std::pair<int, int> size, std::vector<double> seconds) {
        cameras_.push_back(std::make_unique<LibcameraCamera>());
        LibcameraCamera& cam = *cameras_.back();
        cam.camera = handle;
        const std::string id = handle->id();
        if (handle->acquire() != 0) return Error{"libcamera camera '" + id + "' is in use by another process"};
        cam.acquired = true;
        cam.configuration = handle->generateConfiguration({libcamera::StreamRole::Viewfinder});
        if (!cam.configuration || cam.configuration->empty()) return Error{"libcamera camera '" + id + "' offers no viewfinder stream"};
        libcamera::StreamConfiguration& config = cam.configuration->at(0);
        config.size = {static_cast<unsigned>(size.first), static_cast<unsigned>(size.second)};
        // Prefer a format the decoder reads without OpenCV; the camera adjusts to what it can.
        for (const libcamera::PixelFormat& preferred : {libcamera::formats::YUYV, libcamera::formats::NV12, libcamera::formats::RGB888,
                                                        libcamera::formats::BGR888, libcamera::formats::MJPEG}) {
            const auto formats = config.formats().pixelformats();
            if (std::find(formats.begin(), formats.end(), preferred) != formats.end()) {
                config.pixelFormat = preferred;
                break;
            }
        }
        if (cam.configuration->validate() == libcamera::CameraConfiguration::Invalid) {
            return Error{"libcamera camera '" + id + "': no usable stream configuration"};
        }
        Result<camera::PixelFormat> format = formatFor(config.pixelFormat);
        if (!format) return format.failure().in("libcamera camera '" + id + "'");
        if (handle->configure(cam.configuration.get()) != 0) return Error{"libcamera camera '" + id + "': configure failed"};
        cam.format = format.value();
        cam.width = static_cast<int>(config.size.width);
        cam.height = static_cast<int>(config.size.height);
        cam.stride = static_cast<int>(config.stride);
        cam.fullRange = config.colorSpace && config.colorSpace->range == libcamera::ColorSpace::Range::Full;
        cam.stream = config.stream();
        cam.bracket.emplace(std::move(seconds));

        cam.allocator = std::make_unique<libcamera::FrameBufferAllocator>(handle);
        if (cam.allocator->allocate(cam.stream) < 0) return Error{"libcamera camera '" + id + "': cannot allocate buffers"};
        for (const std::unique_ptr<libcamera::FrameBuffer>& buffer : cam.allocator->buffers(cam.stream)) {
            std::vector<MappedPlane> mapped;
            for (const libcamera::FrameBuffer::Plane& plane : buffer->planes()) {
                const std::size_t mapLength = plane.offset + plane.length;
                void* base = mmap(nullptr, mapLength, PROT_READ, MAP_SHARED, plane.fd.get(), 0);
                if (base == MAP_FAILED) return Error{"libcamera camera '" + id + "': cannot mmap a frame buffer"};
                mapped.push_back({static_cast<const std::uint8_t*>(base) + plane.offset, plane.length, base, mapLength});
            }
            cam.planes[buffer.get()] = std::move(mapped);
            std::unique_ptr<libcamera::Request> request = handle->createRequest(cameras_.size() - 1);
            if (!request || request->addBuffer(cam.stream, buffer.get()) != 0) {
                return Error{"libcamera camera '" + id + "': cannot create a request"};
            }
            cam.requests.push_back(std::move(request));
        }
        handle->requestCompleted.connect(this, &LibcameraRig::onRequestCompleted);
        if (handle->start() != 0) return Error{"libcamera camera '" + id + "': start failed"};
        cam.started = true;
        for (std::unique_ptr<libcamera::Request>& request : cam.requests) queue(cam, request.get());
        return {};
    }

    // Manual exposure per request: the runtime, not the camera's AE, chooses each frame's exposure. The request
    // remembers what it asked for, for when the camera reports no exposure with the frame.
    void queue(LibcameraCamera& cam, libcamera::Request* request) {
        double seconds = 0.0;
        {
            std::lock_guard lock(mutex_);
            seconds = cam.bracket->queue(requestKey(request));
        }
        request->controls().set(libcamera::controls::AeEnable, false);
        request->controls().set(libcamera::controls::ExposureTime, static_cast<std::int32_t>(std::lround(seconds * 1e6)));
        request->controls().set(libcamera::controls::AnalogueGain, static_cast<float>(gain_));
        if (cam.camera->queueRequest(request) != 0) cam.lastError = "queueRequest failed";
    }

    // Runs on libcamera's thread: copy the frame out, file it under its bracket slot, and requeue at once.
    void onRequestCompleted(libcamera::Request* request) {
        if (request->status() == libcamera::Request::RequestCancelled) return;
        const std::size_t index = static_cast<std::size_t>(request->cookie());
        if (index >= cameras_.size()) return;
        LibcameraCamera& cam = *cameras_[index];
        libcamera::FrameBuffer* buffer = request->findBuffer(cam.stream);
        camera::RawFrame frame;
        frame.format = cam.format;
        frame.width = cam.width;
        frame.height = cam.height;
        frame.strideBytes = cam.format == camera::PixelFormat::Mjpeg ? 0 : cam.stride;
        frame.yuvFullRange = cam.fullRange;
        const auto found = buffer ? cam.planes.find(buffer) : cam.planes.end();
        if (found != cam.planes.end()) {
            const auto& metadataPlanes = buffer->metadata().planes();
            for (std::size_t p = 0; p < found->second.size(); ++p) {
                const MappedPlane& plane = found->second[p];
                const std::size_t used = p < metadataPlanes.size() ? std::min<std::size_t>(metadataPlanes[p].bytesused, plane.length) : plane.length;
                frame.bytes.insert(frame.bytes.end(), plane.data, plane.data + used);
            }
        }
        const libcamera::ControlList& metadata = request->metadata();
        const auto exposure = metadata.get(libcamera::controls::ExposureTime);
        const auto gain = metadata.get(libcamera::controls::AnalogueGain);
        const auto timestamp = metadata.get(libcamera::controls::SensorTimestamp);
        frame.analogueGain = gain ? static_cast<double>(*gain) : gain_;
        frame.timestampSeconds = timestamp ? static_cast<double>(*timestamp) * 1e-9 : 0.0;
        {
            std::lock_guard lock(mutex_);
            cam.bracket->complete(requestKey(request), std::move(frame),
                                  exposure ? std::optional<double>(*exposure * 1e-6) : std::nullopt);
            if (request->status() != libcamera::Request::RequestComplete) cam.lastError = "request failed";
        }
        wake_.notify_all();
        request->reuse(libcamera::Request::ReuseBuffers);
        queue(cam, request);
    }

    // A request is reused for the camera's life, so its address names it among those in flight.
    static std::uint64_t requestKey(const libcamera::Request* request) { return reinterpret_cast<std::uintptr_t>(request); }

    std::string description_;
    std::unique_ptr<libcamera::CameraManager> manager_;
    std::vector<std::unique_ptr<LibcameraCamera>> cameras_;
    camera::RigDescription rig_;
    double gain_ = 1.0;
    std::chrono::milliseconds timeout_{2000};
    std::mutex mutex_;
    std::condition_variable wake_;
    std::uint64_t sequence_ = 0;
};

}  // namespace

bool libcameraAvailable() { return true; }

Result<std::unique_ptr<RigSource>> openLibcameraRig(const SourceSpec& spec) {
    auto rig = std::make_unique<LibcameraRig>();
    if (Result<void> opened = rig->open(spec); !opened) return opened.failure();
    return std::unique_ptr<RigSource>(std::move(rig));
}

}  // namespace glint::capture

#else

namespace glint::capture {

bool libcameraAvailable() { return false; }

Result<std::unique_ptr<RigSource>> openLibcameraRig(const SourceSpec& spec) {
    return spec.error("this Glint was built without libcamera (configure with -DGLINT_WITH_LIBCAMERA=ON)");
}

}  // namespace glint::capture

#endif
