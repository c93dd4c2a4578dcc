#include "camera/stitch.h"

#include "camera/dual_hemisphere.h"
#include "lighting/equirect.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace glint::camera {
namespace {

constexpr int kBlurWidth = 8;
constexpr int kBlurHeight = 6;
constexpr double kFillFadeRadians = 8.0 * std::numbers::pi / 180.0;
constexpr double kMeanFadeRadians = 60.0 * std::numbers::pi / 180.0;

// Reflects `value` into [low, high] as a triangle wave: the mirrored extension of an interval.
double fold(double value, double low, double high) {
    const double span = high - low;
    if (span <= 0.0) return low;
    double t = std::fmod(value - low, 2.0 * span);
    if (t < 0.0) t += 2.0 * span;
    return low + (t <= span ? t : 2.0 * span - t);
}

double smoothstep(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Fills work in polar angles about the optical axis: theta from the axis, psi around it in the image plane
// (psi = atan2(y_c, x_c)). The image's border is theta = edgeAngle(psi). Reflecting theta at the border keeps the
// fill continuous everywhere except straight behind the camera (theta = pi), which the other camera covers;
// azimuth/elevation angles would instead tear at the poles above and below the camera, inside the blend band.
double edgeAngle(const CameraModel& camera, double psi) {
    const Intrinsics& k = camera.intrinsics();
    const double cosPsi = std::cos(psi), sinPsi = std::sin(psi);
    double reach = std::numeric_limits<double>::infinity();
    if (cosPsi > 1e-12) reach = std::min(reach, (camera.width() - k.cx) / k.fx / cosPsi);
    if (cosPsi < -1e-12) reach = std::min(reach, -k.cx / k.fx / cosPsi);
    if (sinPsi > 1e-12) reach = std::min(reach, (camera.height() - k.cy) / k.fy / sinPsi);
    if (sinPsi < -1e-12) reach = std::min(reach, -k.cy / k.fy / sinPsi);
    return std::atan(reach);
}

glm::vec2 pixelAt(const CameraModel& camera, double theta, double psi) {
    const Intrinsics& k = camera.intrinsics();
    const double radius = std::tan(theta);
    return {static_cast<float>(k.cx + k.fx * radius * std::cos(psi)), static_cast<float>(k.cy + k.fy * radius * std::sin(psi))};
}

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

Result<FillMethod> parseFillMethod(std::string_view name) {
    if (name == "stretch") return FillMethod::Stretch;
    if (name == "mirror") return FillMethod::Mirror;
    if (name == "blur") return FillMethod::Blur;
    return Error{"unknown fill '" + std::string(name) + "' (use stretch, mirror or blur)"};
}

std::string_view fillMethodName(FillMethod method) {
    switch (method) {
        case FillMethod::Stretch: return "stretch";
        case FillMethod::Mirror: return "mirror";
        case FillMethod::Blur: return "blur";
    }
    return "unknown";
}

CameraTap cameraTap(const CameraModel& camera, FillMethod fill, glm::vec3 deviceDirection) {
    const glm::vec3 c = deviceToFacing(camera.facing(), glm::normalize(deviceDirection));
    if (fill == FillMethod::Stretch) {
        const glm::vec2 uv = dual::halfUvFromFacingDirection(c);
        return {uv.x * static_cast<float>(camera.width()), uv.y * static_cast<float>(camera.height()), 0.0f, 0.0f};
    }
    const double theta = std::acos(std::clamp(static_cast<double>(c.z), -1.0, 1.0));
    const double psi = std::atan2(static_cast<double>(c.y), static_cast<double>(c.x));
    const double edge = edgeAngle(camera, psi);
    if (fill == FillMethod::Mirror) {
        const glm::vec2 pixel = pixelAt(camera, fold(theta, 0.0, edge), psi);
        return {pixel.x, pixel.y, 0.0f, 0.0f};
    }
    const double excess = std::max(0.0, theta - edge);
    const glm::vec2 pixel = pixelAt(camera, std::min(theta, edge), psi);
    return {pixel.x, pixel.y, static_cast<float>(smoothstep(0.0, kFillFadeRadians, excess)),
            static_cast<float>(smoothstep(0.0, kMeanFadeRadians, excess))};
}

glm::vec3 samplePixel(RadianceView image, float x, float y) {
    const float fx = std::clamp(x - 0.5f, 0.0f, static_cast<float>(image.width() - 1));
    const float fy = std::clamp(y - 0.5f, 0.0f, static_cast<float>(image.height() - 1));
    const int x0 = static_cast<int>(fx);
    const int y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, image.width() - 1);
    const int y1 = std::min(y0 + 1, image.height() - 1);
    const float tx = fx - static_cast<float>(x0);
    const float ty = fy - static_cast<float>(y0);
    const glm::vec3* row0 = image.row(y0);
    const glm::vec3* row1 = image.row(y1);
    const glm::vec3 top = row0[x0] + (row0[x1] - row0[x0]) * tx;
    const glm::vec3 bottom = row1[x0] + (row1[x1] - row1[x0]) * tx;
    return top + (bottom - top) * ty;
}

namespace {

// The four pixels samplePixel blends at (x, y), as row-major indices, and their weights.
struct PixelFootprint {
    std::uint32_t pixel[4];
    float weight[4];
};

PixelFootprint bilinearFootprint(int width, int height, const CameraTap& tap) {
    const float fx = std::clamp(tap.x - 0.5f, 0.0f, static_cast<float>(width - 1));
    const float fy = std::clamp(tap.y - 0.5f, 0.0f, static_cast<float>(height - 1));
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
    const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
    const auto index = [width](int x, int y) { return static_cast<std::uint32_t>(y * width + x); };
    return {{index(x0, y0), index(x1, y0), index(x0, y1), index(x1, y1)},
            {(1.0f - tx) * (1.0f - ty), tx * (1.0f - ty), (1.0f - tx) * ty, tx * ty}};
}

}  // namespace

Result<Stitcher> Stitcher::build(const StitchSettings& settings) {
    if (settings.dualHeight < 2 || settings.dualHeight > 4096) {
        return Error{"dual map height " + std::to_string(settings.dualHeight) + " is outside 2..4096"};
    }
    if (settings.equirectWidth < 4 || settings.equirectWidth > 8192 || settings.equirectWidth % 2 != 0) {
        return Error{"equirect width " + std::to_string(settings.equirectWidth) + " must be even and within 4..8192"};
    }
    if (settings.front.width() <= 0) return Error{"stitch needs a front camera"};
    if (settings.front.facing() != CameraFacing::Front || (settings.back && settings.back->facing() != CameraFacing::Back)) {
        return Error{"stitch: the front camera must face front and the back camera back"};
    }
    if (!(settings.blendHalfWidth >= 0.0f && settings.blendHalfWidth < 1.0f)) {
        return Error{"blend half width " + std::to_string(settings.blendHalfWidth) + " is outside 0..1"};
    }
    Stitcher stitcher;
    stitcher.settings_ = settings;
    const int dualHeight = settings.dualHeight;
    const int dualWidth = 2 * dualHeight;
    stitcher.dualTaps_.resize(static_cast<std::size_t>(dualWidth) * static_cast<std::size_t>(dualHeight));
    for (int y = 0; y < dualHeight; ++y) {
        for (int x = 0; x < dualWidth; ++x) {
            const glm::vec3 direction = dual::texelDirection(x, y, dualWidth, dualHeight);
            const bool front = x < dualHeight;
            CameraTap tap;
            if (front) tap = cameraTap(settings.front, settings.fill, direction);
            else if (settings.back) tap = cameraTap(*settings.back, settings.fill, direction);
            stitcher.dualTaps_[static_cast<std::size_t>(y) * static_cast<std::size_t>(dualWidth) + static_cast<std::size_t>(x)] = tap;
        }
    }
    const int width = settings.equirectWidth;
    const int height = width / 2;
    const equirect::Tables tables = equirect::Tables::build(width, height);
    const std::size_t texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    stitcher.equirectFront_.resize(texels);
    stitcher.equirectBack_.resize(texels);
    stitcher.equirectFrontWeight_.resize(texels);
    for (std::size_t i = 0; i < texels; ++i) {
        const glm::vec3 direction = tables.texelDirections[i];
        const float weight = dual::frontWeight(direction, settings.blendHalfWidth);
        stitcher.equirectFrontWeight_[i] = weight;
        if (weight > 0.0f) stitcher.equirectFront_[i] = cameraTap(settings.front, settings.fill, direction);
        if (weight < 1.0f && settings.back) stitcher.equirectBack_[i] = cameraTap(*settings.back, settings.fill, direction);
    }

    // Footprints, then each camera's needed pixels and the footprints' indices into them.
    stitcher.frontState_.width = settings.front.width();
    stitcher.frontState_.height = settings.front.height();
    if (settings.back) {
        stitcher.backState_.width = settings.back->width();
        stitcher.backState_.height = settings.back->height();
    }
    const bool wholeImages = settings.fill == FillMethod::Blur;
    const auto footprints = [&](CameraState& state, const std::vector<CameraTap>& taps, const std::vector<bool>& used,
                                std::vector<Footprint>& out, std::vector<std::uint32_t>& read) {
        out.resize(taps.size());
        for (std::size_t i = 0; i < taps.size(); ++i) {
            if (!used[i]) continue;
            const PixelFootprint pixels = bilinearFootprint(state.width, state.height, taps[i]);
            for (int k = 0; k < 4; ++k) {
                out[i].sample[k] = pixels.pixel[k];
                out[i].weight[k] = pixels.weight[k];
                read.push_back(pixels.pixel[k]);
            }
        }
    };
    const auto index = [](const CameraState& state, std::vector<Footprint>& list, const std::vector<bool>& used) {
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (!used[i]) continue;
            for (std::uint32_t& sample : list[i].sample) {
                sample = static_cast<std::uint32_t>(std::lower_bound(state.neededPixels.begin(), state.neededPixels.end(), sample) -
                                                    state.neededPixels.begin());
            }
        }
    };
    std::vector<bool> dualFront(stitcher.dualTaps_.size()), dualBack(stitcher.dualTaps_.size());
    for (std::size_t i = 0; i < stitcher.dualTaps_.size(); ++i) {
        const bool front = static_cast<int>(i % static_cast<std::size_t>(dualWidth)) < dualHeight;
        dualFront[i] = front;
        dualBack[i] = !front && settings.back.has_value();
    }
    std::vector<bool> equirectFront(texels), equirectBack(texels);
    for (std::size_t i = 0; i < texels; ++i) {
        equirectFront[i] = stitcher.equirectFrontWeight_[i] > 0.0f;
        equirectBack[i] = stitcher.equirectFrontWeight_[i] < 1.0f && settings.back.has_value();
    }
    std::vector<Footprint> dualFrontFootprints, dualBackFootprints;
    const auto collect = [&](CameraState& state, bool whole, const std::vector<std::uint32_t>& read) {
        const std::size_t pixels = static_cast<std::size_t>(state.width) * static_cast<std::size_t>(state.height);
        if (whole) {
            state.neededPixels.resize(pixels);
            for (std::size_t p = 0; p < pixels; ++p) state.neededPixels[p] = static_cast<std::uint32_t>(p);
            return;
        }
        state.neededPixels = read;
        std::sort(state.neededPixels.begin(), state.neededPixels.end());
        state.neededPixels.erase(std::unique(state.neededPixels.begin(), state.neededPixels.end()), state.neededPixels.end());
    };
    std::vector<std::uint32_t> frontRead, backRead;
    footprints(stitcher.frontState_, stitcher.dualTaps_, dualFront, dualFrontFootprints, frontRead);
    footprints(stitcher.frontState_, stitcher.equirectFront_, equirectFront, stitcher.equirectFrontFootprints_, frontRead);
    collect(stitcher.frontState_, wholeImages || !settings.back, frontRead);
    index(stitcher.frontState_, dualFrontFootprints, dualFront);
    index(stitcher.frontState_, stitcher.equirectFrontFootprints_, equirectFront);
    if (settings.back) {
        footprints(stitcher.backState_, stitcher.dualTaps_, dualBack, dualBackFootprints, backRead);
        footprints(stitcher.backState_, stitcher.equirectBack_, equirectBack, stitcher.equirectBackFootprints_, backRead);
        collect(stitcher.backState_, wholeImages, backRead);
        index(stitcher.backState_, dualBackFootprints, dualBack);
        index(stitcher.backState_, stitcher.equirectBackFootprints_, equirectBack);
    }
    stitcher.dualFootprints_.resize(stitcher.dualTaps_.size());
    for (std::size_t i = 0; i < stitcher.dualTaps_.size(); ++i) {
        stitcher.dualFootprints_[i] = dualFront[i] ? dualFrontFootprints[i] : (dualBack[i] ? dualBackFootprints[i] : Footprint{});
    }
    stitcher.frontState_.blurred = RadianceImage(kBlurWidth, kBlurHeight);
    stitcher.backState_.blurred = RadianceImage(kBlurWidth, kBlurHeight);
    return stitcher;
}

const std::vector<std::uint32_t>& Stitcher::neededPixels(CameraFacing facing) const {
    return facing == CameraFacing::Front ? frontState_.neededPixels : backState_.neededPixels;
}

Result<bool> Stitcher::gather(RadianceView front, RadianceView back) {
    const CameraModel& f = settings_.front;
    if (front.width() != f.width() || front.height() != f.height()) {
        return Error{"front image is " + sizeText(front.width(), front.height()) + ", the front camera is " +
                     sizeText(f.width(), f.height())};
    }
    if (settings_.back) {
        const CameraModel& b = *settings_.back;
        if (back.width() != b.width() || back.height() != b.height()) {
            return Error{"back image is " + sizeText(back.width(), back.height()) + ", the back camera is " +
                         sizeText(b.width(), b.height())};
        }
    }
    const auto pick = [](RadianceView image, CameraState& state) {
        state.gathered.resize(state.neededPixels.size());
        const auto width = static_cast<std::uint32_t>(image.width());
        for (std::size_t i = 0; i < state.neededPixels.size(); ++i) {
            const std::uint32_t pixel = state.neededPixels[i];
            state.gathered[i] = image.row(static_cast<int>(pixel / width))[pixel % width];
        }
    };
    pick(front, frontState_);
    if (settings_.back) pick(back, backState_);
    return true;
}

void Stitcher::prepare(CameraSamples front, CameraSamples back) {
    // Box means over the whole image (the samples are every pixel then): the mean and an 8 x 6 grid of blocks
    // for the blur fill (whole pixels per block).
    const auto summarise = [&](CameraSamples samples, CameraState& state) {
        const int width = state.width, height = state.height;
        glm::dvec3 total(0.0);
        for (int by = 0; by < kBlurHeight; ++by) {
            const int y0 = by * height / kBlurHeight, y1 = std::max(y0 + 1, (by + 1) * height / kBlurHeight);
            for (int bx = 0; bx < kBlurWidth; ++bx) {
                const int x0 = bx * width / kBlurWidth, x1 = std::max(x0 + 1, (bx + 1) * width / kBlurWidth);
                glm::dvec3 block(0.0);
                for (int y = y0; y < y1; ++y) {
                    const glm::vec3* row = samples + static_cast<std::ptrdiff_t>(y) * width;
                    for (int x = x0; x < x1; ++x) block += glm::dvec3(row[x]);
                }
                total += block;
                state.blurred.at(bx, by) = glm::vec3(block / static_cast<double>((x1 - x0) * (y1 - y0)));
            }
        }
        state.mean = glm::vec3(total / static_cast<double>(width * height));
    };
    const bool blur = settings_.fill == FillMethod::Blur;
    if (blur || !settings_.back) summarise(front, frontState_);
    if (settings_.back && blur) summarise(back, backState_);
    if (!settings_.back) backState_.mean = frontState_.mean;
}

glm::vec3 Stitcher::read(CameraSamples samples, const CameraState& state, const CameraTap& tap, const Footprint& footprint) const {
    glm::vec3 value = footprint.weight[0] * samples[footprint.sample[0]] + footprint.weight[1] * samples[footprint.sample[1]] +
                      footprint.weight[2] * samples[footprint.sample[2]] + footprint.weight[3] * samples[footprint.sample[3]];
    if (tap.fill > 0.0f) {
        const float sx = tap.x * static_cast<float>(kBlurWidth) / static_cast<float>(state.width);
        const float sy = tap.y * static_cast<float>(kBlurHeight) / static_cast<float>(state.height);
        const glm::vec3 blurred = samplePixel(state.blurred.view(), sx, sy);
        const glm::vec3 fill = blurred + (state.mean - blurred) * tap.mean;
        value += (fill - value) * tap.fill;
    }
    return value;
}

void Stitcher::stitchDual(CameraSamples front, CameraSamples back, MutableRadianceView dual) {
    prepare(front, back);
    const int height = settings_.dualHeight;
    const int width = 2 * height;
    for (int y = 0; y < height; ++y) {
        const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
        glm::vec3* row = dual.row(y);
        for (int x = 0; x < height; ++x) row[x] = read(front, frontState_, dualTaps_[base + static_cast<std::size_t>(x)], dualFootprints_[base + static_cast<std::size_t>(x)]);
        for (int x = height; x < width; ++x) {
            const std::size_t i = base + static_cast<std::size_t>(x);
            row[x] = settings_.back ? read(back, backState_, dualTaps_[i], dualFootprints_[i]) : backState_.mean;
        }
    }
}

void Stitcher::stitchEquirect(CameraSamples front, CameraSamples back, MutableRadianceView equirectMap) {
    prepare(front, back);
    const int width = settings_.equirectWidth;
    for (int y = 0; y < width / 2; ++y) {
        const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
        glm::vec3* row = equirectMap.row(y);
        for (int x = 0; x < width; ++x) {
            const std::size_t i = base + static_cast<std::size_t>(x);
            const float weight = equirectFrontWeight_[i];
            glm::vec3 value(0.0f);
            if (weight > 0.0f) value += weight * read(front, frontState_, equirectFront_[i], equirectFrontFootprints_[i]);
            if (weight < 1.0f) {
                const glm::vec3 backValue = settings_.back ? read(back, backState_, equirectBack_[i], equirectBackFootprints_[i]) : backState_.mean;
                value += (1.0f - weight) * backValue;
            }
            row[x] = value;
        }
    }
}

Result<bool> Stitcher::stitchDual(RadianceView front, RadianceView back, MutableRadianceView dual) {
    const int height = settings_.dualHeight;
    if (dual.width() != 2 * height || dual.height() != height) {
        return Error{"dual map is " + sizeText(dual.width(), dual.height()) + ", the stitcher is built for " +
                     sizeText(2 * height, height)};
    }
    if (Result<bool> gathered = gather(front, back); !gathered) return gathered;
    stitchDual(frontState_.gathered.data(), settings_.back ? backState_.gathered.data() : nullptr, dual);
    return true;
}

Result<bool> Stitcher::stitchEquirect(RadianceView front, RadianceView back, MutableRadianceView equirectMap) {
    const int width = settings_.equirectWidth;
    if (equirectMap.width() != width || equirectMap.height() != width / 2) {
        return Error{"equirect map is " + sizeText(equirectMap.width(), equirectMap.height()) +
                     ", the stitcher is built for " + sizeText(width, width / 2)};
    }
    if (Result<bool> gathered = gather(front, back); !gathered) return gathered;
    stitchEquirect(frontState_.gathered.data(), settings_.back ? backState_.gathered.data() : nullptr, equirectMap);
    return true;
}

}  // namespace glint::camera
