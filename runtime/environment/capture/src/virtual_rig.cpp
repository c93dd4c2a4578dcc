#include "virtual_rig.h"

#include "lighting/environment_image.h"
#include "lighting/equirect.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace glint::capture {
namespace {

double srgbEncode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double filmEncode(double linear) {
    const double toe = std::pow(linear, 0.45);
    return std::clamp(toe + 0.08 * std::sin(2.0 * std::numbers::pi * toe) * (1.0 - toe), 0.0, 1.0);
}

}  // namespace

Result<std::function<double(double)>> simulatedResponse(const std::string& name) {
    if (name == "srgb") return std::function<double(double)>(srgbEncode);
    if (name == "film") return std::function<double(double)>(filmEncode);
    if (name.rfind("gamma:", 0) == 0) {
        char* end = nullptr;
        const double exponent = std::strtod(name.c_str() + 6, &end);
        if (end != name.c_str() + 6 && *end == '\0' && exponent > 0.1 && exponent < 10.0) {
            return std::function<double(double)>([exponent](double linear) { return std::pow(linear, 1.0 / exponent); });
        }
    }
    return Error{"simulated response '" + name + "' is not srgb, film or gamma:G"};
}

Result<std::unique_ptr<VirtualRig>> VirtualRig::open(const VirtualRigSettings& settings, std::string description) {
    if (settings.frontExposures < 1 || settings.frontExposures > camera::kMaxExposures || settings.backExposures < 0 ||
        settings.backExposures > camera::kMaxExposures) {
        return Error{"virtual rig: exposures per camera must be within 1.." + std::to_string(camera::kMaxExposures)};
    }
    if (settings.supersample < 1 || settings.supersample > 4) return Error{"virtual rig: supersample must be 1..4"};
    Result<camera::CameraModel> front = camera::CameraModel::fromHorizontalFov(camera::CameraFacing::Front, settings.width,
                                                                               settings.height, settings.frontFovDegrees);
    if (!front) return front.failure().in("virtual rig");
    std::unique_ptr<VirtualRig> rig(new VirtualRig);
    rig->rig_.front = front.value();
    if (settings.backExposures > 0) {
        Result<camera::CameraModel> back = camera::CameraModel::fromHorizontalFov(camera::CameraFacing::Back, settings.width,
                                                                                  settings.height, settings.backFovDegrees);
        if (!back) return back.failure().in("virtual rig");
        rig->rig_.back = back.value();
    }
    Result<std::function<double(double)>> encode = simulatedResponse(settings.response);
    if (!encode) return encode.failure().in("virtual rig");
    rig->encode_ = std::move(encode.value());
    Result<RadianceImage> probe = loadEnvironmentImage(settings.probePath);
    if (!probe) return probe.failure().in("virtual rig");
    rig->probe_ = std::move(probe.value());
    rig->settings_ = settings;
    rig->description_ = description.empty() ? "virtual:" + settings.probePath : std::move(description);

    if (settings.longExposureSeconds > 0.0) {
        rig->longSeconds_ = settings.longExposureSeconds;
    } else {
        // Auto exposure of the long (normal) exposure: the probe's log-average luminance (the "key", solid-angle
        // weighted) at 18% of full scale, so that lamps and the sun clip the long exposure and not the room.
        double logLuminance = 0.0, total = 0.0;
        const int w = rig->probe_.width(), h = rig->probe_.height();
        for (int y = 0; y < h; ++y) {
            const double solidAngle = equirect::texelSolidAngle(y, w, h);
            for (int x = 0; x < w; ++x) {
                const glm::vec3 l = rig->probe_.at(x, y);
                logLuminance += solidAngle * std::log(1e-6 + 0.2126 * l.x + 0.7152 * l.y + 0.0722 * l.z);
                total += solidAngle;
            }
        }
        const double luminance = std::exp(logLuminance / total);
        if (!(luminance > 1e-5)) return Error{"virtual rig: probe '" + settings.probePath + "' is black"};
        rig->longSeconds_ = 0.18 / luminance;
    }
    return rig;
}

Result<std::unique_ptr<VirtualRig>> VirtualRig::open(const SourceSpec& spec) {
    VirtualRigSettings settings;
    settings.probePath = spec.targets.front();
#define GLINT_READ(field, call)                         \
    {                                                   \
        auto parsed = call;                             \
        if (!parsed) return parsed.failure();      \
        field = parsed.value();                         \
    }
    std::pair<int, int> size{settings.width, settings.height};
    GLINT_READ(size, spec.sizeOption("size", size));
    settings.width = size.first;
    settings.height = size.second;
    GLINT_READ(settings.frontFovDegrees, spec.doubleOption("front-fov", settings.frontFovDegrees, 1.0, 179.0));
    GLINT_READ(settings.backFovDegrees, spec.doubleOption("back-fov", settings.backFovDegrees, 1.0, 179.0));
    GLINT_READ(settings.frontExposures, spec.intOption("bracket", settings.frontExposures, 1, camera::kMaxExposures));
    GLINT_READ(settings.backExposures, spec.intOption("back-exposures", settings.backExposures, 0, camera::kMaxExposures));
    GLINT_READ(settings.bracketStops, spec.doubleOption("stops", settings.bracketStops, 0.0, 16.0));
    GLINT_READ(settings.longExposureSeconds, spec.doubleOption("exposure", 0.0, 0.0, 1e6));
    GLINT_READ(settings.readNoise, spec.doubleOption("noise", settings.readNoise, 0.0, 0.5));
    GLINT_READ(settings.fullWellElectrons, spec.doubleOption("well", settings.fullWellElectrons, 0.0, 1e9));
    int seed = 1;
    GLINT_READ(seed, spec.intOption("seed", 1, 0, 1 << 30));
    settings.seed = static_cast<unsigned>(seed);
    GLINT_READ(settings.startSeconds, spec.doubleOption("time", 0.0, -1e6, 1e6));
    GLINT_READ(settings.intervalSeconds, spec.doubleOption("interval", settings.intervalSeconds, 0.0, 1e3));
    GLINT_READ(settings.turnDegreesPerSecond, spec.doubleOption("rate", settings.turnDegreesPerSecond, -3600.0, 3600.0));
    GLINT_READ(settings.supersample, spec.intOption("supersample", settings.supersample, 1, 4));
#undef GLINT_READ
    settings.response = spec.option("response").value_or("srgb");
    const std::string path = spec.option("path").value_or("still");
    if (path == "still") settings.path = RigPath::Still;
    else if (path == "turn") settings.path = RigPath::Turn;
    else if (path == "sway") settings.path = RigPath::Sway;
    else return spec.error("path=" + path + " is not still, turn or sway");
    return open(settings, spec.text);
}

Orientation VirtualRig::orientationAt(double seconds) const {
    switch (settings_.path) {
        case RigPath::Still: return Orientation{};
        case RigPath::Turn:
            return Orientation::fromYawPitchRoll({static_cast<float>(settings_.turnDegreesPerSecond * seconds), 0.0f, 0.0f});
        case RigPath::Sway:
            // A hand-held device: slow yaw and pitch oscillations with a little roll.
            return Orientation::fromYawPitchRoll({static_cast<float>(25.0 * std::sin(0.9 * seconds)),
                                                  static_cast<float>(12.0 * std::sin(0.6 * seconds + 1.0)),
                                                  static_cast<float>(4.0 * std::sin(1.3 * seconds))});
    }
    return Orientation{};
}

std::vector<double> VirtualRig::exposureSeconds(camera::CameraFacing facing) const {
    const int count = facing == camera::CameraFacing::Front ? settings_.frontExposures : settings_.backExposures;
    std::vector<double> times;
    for (int i = 0; i < count; ++i) {
        // Evenly spaced in stops from 2^-stops of the long exposure up to the long exposure; one exposure is the long one.
        const double stops = count == 1 ? 0.0 : settings_.bracketStops * (1.0 - static_cast<double>(i) / (count - 1));
        times.push_back(longSeconds_ * std::pow(2.0, -stops));
    }
    return times;
}

RadianceImage VirtualRig::trueRadiance(camera::CameraFacing facing, const Orientation& orientation) const {
    const camera::CameraModel& model = facing == camera::CameraFacing::Front ? rig_.front : *rig_.back;
    const glm::mat3 deviceToProbe = glm::mat3_cast(glm::inverse(orientation.deviceToWorld()));
    RadianceImage radiance(model.width(), model.height());
    const int n = settings_.supersample;
    const float weight = 1.0f / static_cast<float>(n * n);
    for (int y = 0; y < model.height(); ++y) {
        for (int x = 0; x < model.width(); ++x) {
            glm::vec3 sum(0.0f);
            for (int sy = 0; sy < n; ++sy) {
                for (int sx = 0; sx < n; ++sx) {
                    const glm::vec2 pixel(static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / static_cast<float>(n),
                                          static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / static_cast<float>(n));
                    sum += equirect::sampleBilinear(probe_.view(), deviceToProbe * model.ray(pixel));
                }
            }
            radiance.at(x, y) = sum * weight;
        }
    }
    return radiance;
}

camera::RawFrame VirtualRig::expose(const RadianceImage& radiance, double seconds, std::uint64_t streamSeed) const {
    camera::RawFrame frame;
    frame.format = camera::PixelFormat::Rgb24;
    frame.width = radiance.width();
    frame.height = radiance.height();
    frame.bytes.resize(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height) * 3);
    frame.exposureSeconds = seconds;
    std::mt19937_64 random(streamSeed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const double readVariance = settings_.readNoise * settings_.readNoise;
    std::size_t i = 0;
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const glm::vec3 l = radiance.at(x, y);
            for (int c = 0; c < 3; ++c) {
                double signal = static_cast<double>(l[c]) * seconds;
                double variance = readVariance;
                if (settings_.fullWellElectrons > 0.0) variance += std::max(0.0, signal) / settings_.fullWellElectrons;
                if (variance > 0.0) signal += std::sqrt(variance) * gauss(random);
                const double encoded = encode_(std::clamp(signal, 0.0, 1.0));
                frame.bytes[i++] = static_cast<std::uint8_t>(std::clamp(std::lround(encoded * 255.0), 0L, 255L));
            }
        }
    }
    return frame;
}

Result<camera::RigFrames> VirtualRig::grab() {
    camera::RigFrames frames;
    const double now = settings_.startSeconds + static_cast<double>(grabs_) * settings_.intervalSeconds;
    frames.capturedAt = orientationAt(now);
    frames.timestampSeconds = now;
    frames.sequence = grabs_;
    // One noise stream per (seed, grab, camera, exposure): a grab is reproducible on its own.
    const auto streamSeed = [&](int cameraIndex, std::size_t exposure) {
        return (static_cast<std::uint64_t>(settings_.seed) << 40) ^ (grabs_ << 8) ^ (static_cast<std::uint64_t>(cameraIndex) << 4) ^ exposure;
    };
    const RadianceImage front = trueRadiance(camera::CameraFacing::Front, frames.capturedAt);
    const std::vector<double> frontTimes = exposureSeconds(camera::CameraFacing::Front);
    for (std::size_t i = 0; i < frontTimes.size(); ++i) {
        frames.front.push_back(expose(front, frontTimes[i], streamSeed(0, i)));
        frames.front.back().timestampSeconds = now;
    }
    if (rig_.back) {
        const RadianceImage back = trueRadiance(camera::CameraFacing::Back, frames.capturedAt);
        const std::vector<double> backTimes = exposureSeconds(camera::CameraFacing::Back);
        for (std::size_t i = 0; i < backTimes.size(); ++i) {
            frames.back.push_back(expose(back, backTimes[i], streamSeed(1, i)));
            frames.back.back().timestampSeconds = now;
        }
    }
    ++grabs_;
    return frames;
}

}  // namespace glint::capture
