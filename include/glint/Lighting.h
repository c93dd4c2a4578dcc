#pragma once
// The shared lighting state: one environment, its baked maps and the device orientation, read by every widget.
// Built in the manner of Filament's IndirectLight::Builder.
#include <glint/CameraFrames.h>
#include <glint/EnvironmentMaps.h>
#include <glint/Export.h>
#include <glint/Orientation.h>
#include <glint/Result.h>

#include <memory>
#include <string>

namespace glint {

struct LightingDeclaration;  // glint/Ui.h: what a UI's <lighting> element asks for

class GLINT_API Lighting {
public:
    class Builder {
    public:
        // A builder set as a UI's <lighting> asks (Ui::lighting()): its source, reflection size, specular levels
        // and diffuse method. Its exposure and tone mapping are not the lighting's: the renderer reads them from
        // the Ui it draws. Set anything else (orientation, live) or override a field on the result.
        static Builder from(const LightingDeclaration& declared);

        // "default" (the built-in studio) or the path of an equirect image (.hdr, .exr, .png, .jpg).
        Builder& source(std::string sourceSpec);
        // Width of the mirror reflection map in texels (height is half); LightingDeclaration::kReflectionWidths.
        Builder& reflectionWidth(int texels);
        // Number of roughness levels in the specular chain, mirror ... fully rough; LightingDeclaration::kSpecularLevels.
        Builder& specularLevels(int levels);
        Builder& diffuseMethod(DiffuseMethod method);
        Builder& orientation(Orientation deviceOrientation);
        // Whether a live source (cameras, the simulated rig, recorded frames or video) goes on updating the maps
        // after build(), capturing and baking on worker threads; default on. Off keeps the first capture, as
        // snapshots need. Sources that never change (the studio, an image file) are captured once either way.
        Builder& live(bool updates);

        // Opens the source and bakes the first map set; the error names the source or the bad parameter.
        Result<std::unique_ptr<Lighting>> build() const;

    private:
        std::string sourceSpec_ = "default";
        int reflectionWidth_ = 256;
        int specularLevels_ = 5;
        DiffuseMethod diffuseMethod_ = DiffuseMethod::Convolution;
        Orientation orientation_;
        bool live_ = true;
    };

    // The newest complete map set. The pointer keeps that set alive while the caller uses it, so a renderer
    // never mixes maps from two environment updates.
    std::shared_ptr<const EnvironmentMaps> maps() const;

    // Bakes a new map set from an equirect radiance image captured at `capturedAt` and publishes it whole;
    // `cameraInputs` become the set's EnvironmentMaps::cameraInputs.
    void submit(RadianceView equirect, Orientation capturedAt, std::vector<Rgba8Image> cameraInputs = {});
    // Merges the application's own camera exposures into radiance (sRGB response, the seed's rejection and
    // weights, scaled so that the brightest well-exposed value is 1), stitches front and back into the
    // environment, bakes and publishes it. A frame too short for its size, an exposure time <= 0, frames of one
    // camera that differ in size, or no front frame is an error naming the camera and exposure, and the current
    // maps stay. Safe to call from a capture thread; calls are serialised.
    Result<bool> submitCameraFrames(const CameraFrames& frames);

    void setOrientation(Orientation deviceOrientation);
    Orientation orientation() const;

    // The source this lighting was built from, as given to Builder::source.
    std::string sourceSpec() const;
    // True while worker threads keep capturing a live source into this lighting.
    bool updating() const;

    ~Lighting();
    Lighting(const Lighting&) = delete;
    Lighting& operator=(const Lighting&) = delete;

private:
    struct State;
    explicit Lighting(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

}  // namespace glint
