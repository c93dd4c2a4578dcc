#include <glint/Lighting.h>

#include "lighting/environment_baker.h"
#include "scene/environment_source.h"

#include <mutex>

namespace glint {

struct Lighting::State {
    std::string sourceSpec;
    BakeSettings bakeSettings;
    mutable std::mutex mutex;  // guards the two fields below; baking happens outside it
    std::shared_ptr<const EnvironmentMaps> maps;
    Orientation orientation;
};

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

Result<std::unique_ptr<Lighting>> Lighting::Builder::build() const {
    if (reflectionWidth_ < 16 || reflectionWidth_ > 2048) {
        return Error{"reflection width " + std::to_string(reflectionWidth_) + " is outside 16..2048"};
    }
    if (specularLevels_ < 2 || specularLevels_ > 8) {
        return Error{"specular levels " + std::to_string(specularLevels_) + " is outside 2..8"};
    }
    if ((reflectionWidth_ >> (specularLevels_ - 1)) < 4) {
        return Error{"reflection width " + std::to_string(reflectionWidth_) + " is too small for " +
                     std::to_string(specularLevels_) + " specular levels (the roughest level needs 4 texels)"};
    }
    Result<std::unique_ptr<EnvironmentSource>> source = openEnvironmentSource(sourceSpec_);
    if (!source) return Error{source.error()};
    Result<EnvironmentCapture> environment = source.value()->capture();
    if (!environment) return Error{"environment source '" + sourceSpec_ + "': " + environment.error()};

    auto state = std::make_unique<State>();
    state->sourceSpec = sourceSpec_;
    state->bakeSettings.reflectionWidth = reflectionWidth_;
    state->bakeSettings.specularLevels = specularLevels_;
    state->bakeSettings.diffuseMethod = diffuseMethod_;
    state->orientation = orientation_;
    std::unique_ptr<Lighting> lighting(new Lighting(std::move(state)));
    // An image is captured with the device at rest (R0 = I), so --orientation turns the lookups; a camera source
    // reports the orientation its frames were taken at.
    lighting->submit(environment.value().equirect.view(), environment.value().capturedAt);
    return lighting;
}

Lighting::Lighting(std::unique_ptr<State> state) : state_(std::move(state)) {}
Lighting::~Lighting() = default;

std::shared_ptr<const EnvironmentMaps> Lighting::maps() const {
    std::lock_guard lock(state_->mutex);
    return state_->maps;
}

void Lighting::submit(RadianceView equirect, Orientation capturedAt) {
    auto baked = std::make_shared<const EnvironmentMaps>(bakeEnvironment(equirect, state_->bakeSettings, capturedAt));
    std::lock_guard lock(state_->mutex);
    state_->maps = std::move(baked);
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
