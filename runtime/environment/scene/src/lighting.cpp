#include <glint/Lighting.h>
#include <glint/Ui.h>

#include "camera/camera_pipeline.h"
#include "camera/frame_preview.h"
#include "lighting/environment_baker.h"
#include "scene/environment_source.h"
#include "scene/live_environment.h"

#include <mutex>
#include <optional>

namespace glint {

struct Lighting::State {
    std::string sourceSpec;
    BakeSettings bakeSettings;
    mutable std::mutex mutex;  // guards the two fields below; baking happens outside it
    std::shared_ptr<const EnvironmentMaps> maps;
    Orientation orientation;

    // submitCameraFrames: the pipeline for the last rig geometry it saw, rebuilt when that changes.
    std::mutex cameraMutex;
    std::optional<camera::CameraPipeline> cameraPipeline;
    RadianceImage cameraEquirect;

    // Captures a live source and submits into the Lighting that owns this state; stopped before the state goes.
    std::unique_ptr<LiveEnvironment> live;
};

namespace {

camera::RawFrame toRawFrame(const CameraExposure& exposure) {
    camera::RawFrame frame;
    frame.format = static_cast<camera::PixelFormat>(exposure.format);
    frame.width = exposure.width;
    frame.height = exposure.height;
    frame.strideBytes = exposure.strideBytes;
    if (exposure.bytes) frame.bytes.assign(exposure.bytes, exposure.bytes + exposure.byteCount);
    frame.exposureSeconds = exposure.exposureSeconds;
    frame.analogueGain = exposure.analogueGain;
    frame.yuvFullRange = exposure.yuvFullRange;
    return frame;
}

static_assert(static_cast<int>(CameraPixelFormat::Mjpeg) == static_cast<int>(camera::PixelFormat::Mjpeg));

// Whether `pipeline` was built for cameras of these sizes and fields of view.
bool sameRig(const camera::PipelineSettings& built, const camera::PipelineSettings& wanted) {
    const auto same = [](const camera::CameraModel& a, const camera::CameraModel& b) {
        return a.width() == b.width() && a.height() == b.height() && a.intrinsics() == b.intrinsics();
    };
    if (!same(built.rig.front, wanted.rig.front) || built.rig.back.has_value() != wanted.rig.back.has_value()) return false;
    return !built.rig.back || same(*built.rig.back, *wanted.rig.back);
}

}  // namespace

Lighting::Builder Lighting::Builder::from(const LightingDeclaration& declared) {
    Builder builder;
    builder.source(declared.source)
        .reflectionWidth(declared.reflectionWidth)
        .specularLevels(declared.specularLevels)
        .diffuseMethod(declared.diffuseMethod);
    return builder;
}

Lighting::Builder& Lighting::Builder::source(std::string sourceSpec) {
    sourceSpec_ = std::move(sourceSpec);
    return *this;
}
Lighting::Builder& Lighting::Builder::reflectionWidth(int texels) {
    reflectionWidth_ = texels;
    return *this;
}
Lighting::Builder& Lighting::Builder::specularLevels(int levels) {
    specularLevels_ = levels;
    return *this;
}
Lighting::Builder& Lighting::Builder::diffuseMethod(DiffuseMethod method) {
    diffuseMethod_ = method;
    return *this;
}
Lighting::Builder& Lighting::Builder::orientation(Orientation deviceOrientation) {
    orientation_ = deviceOrientation;
    return *this;
}
Lighting::Builder& Lighting::Builder::live(bool updates) {
    live_ = updates;
    return *this;
}

Result<std::unique_ptr<Lighting>> Lighting::Builder::build() const {
    const auto outside = [](const std::string& what, int value, IntRange range) {
        return Error{what + " " + std::to_string(value) + " is outside " + std::to_string(range.minimum) + ".." +
                     std::to_string(range.maximum)};
    };
    if (!LightingDeclaration::kReflectionWidths.contains(reflectionWidth_)) {
        return outside("reflection width", reflectionWidth_, LightingDeclaration::kReflectionWidths);
    }
    if (!LightingDeclaration::kSpecularLevels.contains(specularLevels_)) {
        return outside("specular levels", specularLevels_, LightingDeclaration::kSpecularLevels);
    }
    if ((reflectionWidth_ >> (specularLevels_ - 1)) < 4) {
        return Error{"reflection width " + std::to_string(reflectionWidth_) + " is too small for " +
                     std::to_string(specularLevels_) + " specular levels (the roughest level needs 4 texels)"};
    }
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(sourceSpec_);
    if (!source) return source.failure();
    Result<EnvironmentCapture> environment = source.value()->capture();
    if (!environment) return environment.failure().in("environment source '" + sourceSpec_ + "'");

    auto state = std::make_unique<State>();
    state->sourceSpec = sourceSpec_;
    state->bakeSettings.reflectionWidth = reflectionWidth_;
    state->bakeSettings.specularLevels = specularLevels_;
    state->bakeSettings.diffuseMethod = diffuseMethod_;
    state->orientation = orientation_;
    std::unique_ptr<Lighting> lighting(new Lighting(std::move(state)));
    // An image is captured with the device at rest (R0 = I), so --orientation turns the lookups; a camera source
    // reports the orientation its frames were taken at.
    lighting->submit(environment.value().equirect.view(), environment.value().capturedAt,
                     std::move(environment.value().cameraInputs));
    if (live_ && source.value()->live()) {
        lighting->state_->live = std::make_unique<LiveEnvironment>(std::move(source).value(), *lighting);
    }
    return lighting;
}

Lighting::Lighting(std::unique_ptr<State> state) : state_(std::move(state)) {}

Lighting::~Lighting() {
    // The workers submit into this object: end them while it is whole.
    if (state_->live) state_->live->stop();
}

bool Lighting::updating() const { return state_->live != nullptr; }

std::shared_ptr<const EnvironmentMaps> Lighting::maps() const {
    std::lock_guard lock(state_->mutex);
    return state_->maps;
}

void Lighting::submit(RadianceView equirect, Orientation capturedAt, std::vector<Rgba8Image> cameraInputs) {
    EnvironmentMaps maps = bakeEnvironment(equirect, state_->bakeSettings, capturedAt);
    maps.cameraInputs = std::move(cameraInputs);
    auto baked = std::make_shared<const EnvironmentMaps>(std::move(maps));
    std::lock_guard lock(state_->mutex);
    // Bakes on two threads (a live source and the application, say) can finish out of order: the set whose bake
    // started last (the higher generation) wins, so the maps never step back to an older environment.
    if (!state_->maps || baked->generation > state_->maps->generation) state_->maps = std::move(baked);
}

Result<bool> Lighting::submitCameraFrames(const CameraFrames& frames) {
    if (frames.front.empty()) return Error{"camera frames: no front camera exposure"};
    camera::RigFrames rigFrames;
    for (const CameraExposure& exposure : frames.front) rigFrames.front.push_back(toRawFrame(exposure));
    for (const CameraExposure& exposure : frames.back) rigFrames.back.push_back(toRawFrame(exposure));
    rigFrames.capturedAt = frames.capturedAt;

    camera::RigDescription rig;
    Result<camera::CameraModel> front = camera::CameraModel::fromHorizontalFov(
        camera::CameraFacing::Front, frames.front[0].width, frames.front[0].height, frames.frontFovDegrees);
    if (!front) return front.failure().in("front camera").in("camera frames");
    rig.front = front.value();
    if (!frames.back.empty()) {
        Result<camera::CameraModel> back = camera::CameraModel::fromHorizontalFov(
            camera::CameraFacing::Back, frames.back[0].width, frames.back[0].height, frames.backFovDegrees);
        if (!back) return back.failure().in("back camera").in("camera frames");
        rig.back = back.value();
    }
    const camera::PipelineSettings settings =
        camera::environmentPipelineSettings(rig, state_->bakeSettings.reflectionWidth);

    std::lock_guard lock(state_->cameraMutex);
    if (!state_->cameraPipeline || !sameRig(state_->cameraPipeline->settings(), settings)) {
        Result<camera::CameraPipeline> pipeline = camera::CameraPipeline::build(settings);
        if (!pipeline) return pipeline.failure().in("camera frames");
        state_->cameraPipeline = std::move(pipeline).value();
        state_->cameraEquirect = RadianceImage(settings.equirectWidth, settings.equirectWidth / 2);
    }
    Result<camera::PipelineStats> processed =
        state_->cameraPipeline->process(rigFrames, state_->cameraEquirect.view());
    if (!processed) return processed.failure().in("camera frames");
    submit(state_->cameraEquirect.view(), frames.capturedAt, camera::previewFrames(rigFrames));
    return true;
}

void Lighting::setOrientation(Orientation deviceOrientation) {
    std::lock_guard lock(state_->mutex);
    state_->orientation = deviceOrientation;
}

Orientation Lighting::orientation() const {
    std::lock_guard lock(state_->mutex);
    return state_->orientation;
}

std::string Lighting::sourceSpec() const { return state_->sourceSpec; }

}  // namespace glint
