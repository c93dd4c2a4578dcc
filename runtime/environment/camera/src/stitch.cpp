#include "camera/stitch.h"

#include "camera/dual_hemisphere.h"
#include "lighting/equirect.h"
#include "lighting/simd.h"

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

// A tap in the frame's pixel coordinates -> the same place on a stride grid, whose pixel i is the frame's pixel
// s i + s/2: x_grid = (x - s/2 - 0.5) / s + 0.5.
CameraTap onGrid(CameraTap tap, int stride) {
    const float s = static_cast<float>(stride), offset = static_cast<float>(stride / 2) + 0.5f;
    tap.x = (tap.x - offset) / s + 0.5f;
    tap.y = (tap.y - offset) / s + 0.5f;
    return tap;
}

// A grid of at least 2 x 2 pixels, so that every bilinear footprint has four distinct pixels.
bool dividesFrame(int stride, const CameraModel& camera) {
    return stride >= 1 && camera.width() % stride == 0 && camera.height() % stride == 0 && camera.width() / stride >= 2 &&
           camera.height() / stride >= 2;
}

}  // namespace

int samplingStride(const CameraModel& camera, int equirectWidth, int dualHeight) {
    const double equirectTexel = 2.0 * std::numbers::pi / equirectWidth;
    const double finestTexel = dualHeight > 0 ? std::min(equirectTexel, 2.0 * std::numbers::sqrt2 / dualHeight) : equirectTexel;
    const double pixelPitch = 1.0 / std::min(camera.intrinsics().fx, camera.intrinsics().fy);
    int stride = 1;
    for (int candidate = 2; candidate * pixelPitch <= 0.5 * finestTexel; ++candidate) {
        if (dividesFrame(candidate, camera)) stride = candidate;
    }
    return stride;
}

CameraGrid CameraGrid::of(const CameraModel& camera, int stride) {
    return {stride, camera.width() / stride, camera.height() / stride};
}

Result<Stitcher> Stitcher::build(const StitchSettings& settings) {
    if (settings.dualHeight != 0 && (settings.dualHeight < 2 || settings.dualHeight > 4096)) {
        return Error{"dual map height " + std::to_string(settings.dualHeight) + " is outside 2..4096 (or 0 for none)"};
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
    if (!dividesFrame(settings.frontStride, settings.front) || (settings.back && !dividesFrame(settings.backStride, *settings.back))) {
        return Error{"stitch: a camera's sampling stride must divide its frame's width and height into at least 2 x 2 pixels"};
    }
    Stitcher stitcher;
    stitcher.settings_ = settings;
    stitcher.front_.grid = CameraGrid::of(settings.front, settings.frontStride);
    if (settings.back) stitcher.back_.grid = CameraGrid::of(*settings.back, settings.backStride);
    const auto tapOf = [&](CameraFacing facing, glm::vec3 direction) {
        const bool front = facing == CameraFacing::Front;
        return onGrid(cameraTap(front ? settings.front : *settings.back, settings.fill, direction),
                      front ? settings.frontStride : settings.backStride);
    };

    const int dualHeight = settings.dualHeight;
    const int dualWidth = 2 * dualHeight;
    const std::size_t dualTexels = static_cast<std::size_t>(dualWidth) * static_cast<std::size_t>(dualHeight);
    stitcher.dualTaps_.resize(dualTexels);
    stitcher.dualFootprints_.resize(dualTexels);
    for (int y = 0; y < dualHeight; ++y) {
        for (int x = 0; x < dualWidth; ++x) {
            const bool front = x < dualHeight;
            if (!front && !settings.back) continue;
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(dualWidth) + static_cast<std::size_t>(x);
            const CameraFacing facing = front ? CameraFacing::Front : CameraFacing::Back;
            stitcher.dualTaps_[i] = tapOf(facing, dual::texelDirection(x, y, dualWidth, dualHeight));
            stitcher.dualFootprints_[i] = footprint((front ? stitcher.front_ : stitcher.back_).grid, stitcher.dualTaps_[i]);
        }
    }

    const int width = settings.equirectWidth;
    const int height = width / 2;
    const equirect::Tables tables = equirect::Tables::build(width, height);
    const std::size_t texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    stitcher.equirectFront_.resize(texels);
    stitcher.equirectBack_.resize(texels);
    stitcher.equirectFrontFootprints_.resize(texels);
    stitcher.equirectBackFootprints_.resize(texels);
    stitcher.equirectFrontWeight_.resize(texels);
    for (std::size_t i = 0; i < texels; ++i) {
        const glm::vec3 direction = tables.texelDirections[i];
        const float weight = dual::frontWeight(direction, settings.blendHalfWidth);
        stitcher.equirectFrontWeight_[i] = weight;
        if (weight > 0.0f) {
            stitcher.equirectFront_[i] = tapOf(CameraFacing::Front, direction);
            stitcher.equirectFrontFootprints_[i] = footprint(stitcher.front_.grid, stitcher.equirectFront_[i]);
        }
        if (weight < 1.0f && settings.back) {
            stitcher.equirectBack_[i] = tapOf(CameraFacing::Back, direction);
            stitcher.equirectBackFootprints_[i] = footprint(stitcher.back_.grid, stitcher.equirectBack_[i]);
        }
    }
    stitcher.front_.blurred = RadianceImage(kBlurWidth, kBlurHeight);
    stitcher.back_.blurred = RadianceImage(kBlurWidth, kBlurHeight);
    return stitcher;
}

Stitcher::Footprint Stitcher::footprint(const CameraGrid& grid, const CameraTap& tap) {
    // samplePixel's clamped bilinear read; at the last column (row) the footprint starts one before it with the
    // weight 1 on the last, so that its four pixels always exist.
    const float fx = std::clamp(tap.x - 0.5f, 0.0f, static_cast<float>(grid.width - 1));
    const float fy = std::clamp(tap.y - 0.5f, 0.0f, static_cast<float>(grid.height - 1));
    const int x0 = std::min(static_cast<int>(fx), grid.width - 2), y0 = std::min(static_cast<int>(fy), grid.height - 2);
    return {static_cast<std::uint32_t>(y0 * grid.width + x0), fx - static_cast<float>(x0), fy - static_cast<float>(y0)};
}

const CameraGrid& Stitcher::grid(CameraFacing facing) const { return facing == CameraFacing::Front ? front_.grid : back_.grid; }

Result<void> Stitcher::gather(RadianceView front, RadianceView back) {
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
        const CameraGrid& grid = state.grid;
        if (state.gathered.width() != grid.width || state.gathered.height() != grid.height) {
            state.gathered = RadianceImage(grid.width, grid.height);
        }
        const int offset = grid.stride / 2;
        for (int y = 0; y < grid.height; ++y) {
            const glm::vec3* row = image.row(y * grid.stride + offset);
            for (int x = 0; x < grid.width; ++x) state.gathered.at(x, y) = row[x * grid.stride + offset];
        }
    };
    pick(front, front_);
    if (settings_.back) pick(back, back_);
    return {};
}

void Stitcher::prepare(CameraSamples front, CameraSamples back) {
    // Box means over the camera's grid: the mean and an 8 x 6 grid of blocks for the blur fill (whole grid
    // pixels per block).
    const auto summarise = [&](CameraSamples samples, CameraState& state) {
        const int width = state.grid.width, height = state.grid.height;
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
    if (blur || !settings_.back) summarise(front, front_);
    if (settings_.back && blur) summarise(back, back_);
    if (!settings_.back) back_.mean = front_.mean;
}

glm::vec3 Stitcher::blurFill(const CameraState& state, const CameraTap& tap, glm::vec3 value) const {
    const float sx = tap.x * static_cast<float>(kBlurWidth) / static_cast<float>(state.grid.width);
    const float sy = tap.y * static_cast<float>(kBlurHeight) / static_cast<float>(state.grid.height);
    const glm::vec3 blurred = samplePixel(state.blurred.view(), sx, sy);
    const glm::vec3 fill = blurred + (state.mean - blurred) * tap.mean;
    return value + (fill - value) * tap.fill;
}

namespace {

// A tap's bilinear read as one vector per pixel, (r, g, b) in lanes 0-2: each lane sees the operations of
// glm's a + (b - a) * t, so the values are those of the scalar formula. Every load stays within the two pixels
// of a footprint row (the second pixel is read at float offset 2 and shifted down a lane), so nothing past the
// grid's last pixel is touched.
using Pixel4 = float __attribute__((vector_size(16)));
using UnalignedPixel4 = float __attribute__((vector_size(16), aligned(4), may_alias));

GLINT_ALWAYS_INLINE Pixel4 pixelPair(const float* first, Pixel4& second) {
    const Pixel4 next = *reinterpret_cast<const UnalignedPixel4*>(first + 2);  // (z0, r1, g1, b1)
    second = __builtin_shufflevector(next, next, 1, 2, 3, 3);
    return *reinterpret_cast<const UnalignedPixel4*>(first);  // (r0, g0, b0, r1)
}

GLINT_ALWAYS_INLINE Pixel4 bilinear(const glm::vec3* top, int gridWidth, float tx, float ty) {
    Pixel4 topRight, bottomRight;
    const Pixel4 topLeft = pixelPair(&top->x, topRight);
    const Pixel4 bottomLeft = pixelPair(&top[gridWidth].x, bottomRight);
    const Pixel4 upper = topLeft + (topRight - topLeft) * tx;
    const Pixel4 lower = bottomLeft + (bottomRight - bottomLeft) * tx;
    return upper + (lower - upper) * ty;
}

GLINT_ALWAYS_INLINE void storePixel(glm::vec3& to, Pixel4 value) { to = glm::vec3(value[0], value[1], value[2]); }
GLINT_ALWAYS_INLINE Pixel4 toPixel4(glm::vec3 value) { return Pixel4{value.x, value.y, value.z, 0.0f}; }

}  // namespace

// The stitches' texel loops, compiled for the baseline and for AVX2 (simd.h). The tables' pointers are taken
// once per call: the compiler cannot tell that the maps' stores leave the Stitcher's members alone.
struct Stitcher::Loops {
    struct Camera {
        const Stitcher& stitcher;
        CameraSamples samples;
        const CameraState& state;
        const CameraTap* __restrict taps;
        const Footprint* __restrict footprints;
        bool blur;

        GLINT_ALWAYS_INLINE Pixel4 read(std::size_t i) const {
            const Footprint& footprint = footprints[i];
            Pixel4 value = bilinear(samples + footprint.base, state.grid.width, footprint.tx, footprint.ty);
            // Only the blur fill replaces part of a tap; the other fills' taps carry no fill weight.
            if (blur && taps[i].fill > 0.0f) value = toPixel4(stitcher.blurFill(state, taps[i], glm::vec3(value[0], value[1], value[2])));
            return value;
        }
    };

    GLINT_ALWAYS_INLINE static void fillDual(const Stitcher& stitcher, CameraSamples front, CameraSamples back,
                                             MutableRadianceView dual) {
        const int height = stitcher.settings_.dualHeight;
        const int width = 2 * height;
        const bool blur = stitcher.settings_.fill == FillMethod::Blur;
        const Camera frontCamera{stitcher, front, stitcher.front_, stitcher.dualTaps_.data(), stitcher.dualFootprints_.data(), blur};
        const Camera backCamera{stitcher, back, stitcher.back_, stitcher.dualTaps_.data(), stitcher.dualFootprints_.data(), blur};
        const bool hasBack = stitcher.settings_.back.has_value();
        for (int y = 0; y < height; ++y) {
            const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
            glm::vec3* row = dual.row(y);
            for (int x = 0; x < height; ++x) storePixel(row[x], frontCamera.read(base + static_cast<std::size_t>(x)));
            if (!hasBack) {
                std::fill(row + height, row + width, stitcher.back_.mean);
                continue;
            }
            for (int x = height; x < width; ++x) storePixel(row[x], backCamera.read(base + static_cast<std::size_t>(x)));
        }
    }

    GLINT_ALWAYS_INLINE static void fillEquirect(const Stitcher& stitcher, CameraSamples front, CameraSamples back,
                                                 MutableRadianceView equirectMap) {
        const int width = stitcher.settings_.equirectWidth;
        const bool blur = stitcher.settings_.fill == FillMethod::Blur;
        const Camera frontCamera{stitcher, front, stitcher.front_, stitcher.equirectFront_.data(),
                                 stitcher.equirectFrontFootprints_.data(), blur};
        const Camera backCamera{stitcher, back, stitcher.back_, stitcher.equirectBack_.data(),
                                stitcher.equirectBackFootprints_.data(), blur};
        const bool hasBack = stitcher.settings_.back.has_value();
        const float* __restrict weights = stitcher.equirectFrontWeight_.data();
        const Pixel4 backMean = toPixel4(stitcher.back_.mean);
        for (int y = 0; y < width / 2; ++y) {
            const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
            glm::vec3* row = equirectMap.row(y);
            for (int x = 0; x < width; ++x) {
                const std::size_t i = base + static_cast<std::size_t>(x);
                const float weight = weights[i];
                Pixel4 value{};
                if (weight > 0.0f) value += weight * frontCamera.read(i);
                if (weight < 1.0f) value += (1.0f - weight) * (hasBack ? backCamera.read(i) : backMean);
                storePixel(row[x], value);
            }
        }
    }

    // Either map may be empty.
    GLINT_ALWAYS_INLINE static void fill(const Stitcher& stitcher, CameraSamples front, CameraSamples back,
                                         MutableRadianceView equirectMap, MutableRadianceView dual) {
        if (!equirectMap.empty()) fillEquirect(stitcher, front, back, equirectMap);
        if (!dual.empty()) fillDual(stitcher, front, back, dual);
    }
    static void baseline(const Stitcher& stitcher, CameraSamples front, CameraSamples back,
                         MutableRadianceView equirectMap, MutableRadianceView dual) {
        fill(stitcher, front, back, equirectMap, dual);
    }
#if GLINT_HAVE_AVX2_PATH
    GLINT_TARGET_AVX2 static void wide(const Stitcher& stitcher, CameraSamples front, CameraSamples back,
                                       MutableRadianceView equirectMap, MutableRadianceView dual) {
        fill(stitcher, front, back, equirectMap, dual);
    }
#endif
};

void Stitcher::stitchDual(CameraSamples front, CameraSamples back, MutableRadianceView dual) {
    stitch(front, back, {}, dual);
}

void Stitcher::stitchEquirect(CameraSamples front, CameraSamples back, MutableRadianceView equirectMap) {
    stitch(front, back, equirectMap, {});
}

void Stitcher::stitch(CameraSamples front, CameraSamples back, MutableRadianceView equirectMap, MutableRadianceView dual) {
    prepare(front, back);
#if GLINT_HAVE_AVX2_PATH
    if (simd::wide()) return Loops::wide(*this, front, back, equirectMap, dual);
#endif
    Loops::baseline(*this, front, back, equirectMap, dual);
}

Result<void> Stitcher::stitchDual(RadianceView front, RadianceView back, MutableRadianceView dual) {
    const int height = settings_.dualHeight;
    if (height == 0) return Error{"the stitcher is built without a dual map"};
    if (dual.width() != 2 * height || dual.height() != height) {
        return Error{"dual map is " + sizeText(dual.width(), dual.height()) + ", the stitcher is built for " +
                     sizeText(2 * height, height)};
    }
    if (Result<void> gathered = gather(front, back); !gathered) return gathered;
    stitchDual(front_.gathered.data(), settings_.back ? back_.gathered.data() : nullptr, dual);
    return {};
}

Result<void> Stitcher::stitchEquirect(RadianceView front, RadianceView back, MutableRadianceView equirectMap) {
    const int width = settings_.equirectWidth;
    if (equirectMap.width() != width || equirectMap.height() != width / 2) {
        return Error{"equirect map is " + sizeText(equirectMap.width(), equirectMap.height()) +
                     ", the stitcher is built for " + sizeText(width, width / 2)};
    }
    if (Result<void> gathered = gather(front, back); !gathered) return gathered;
    stitchEquirect(front_.gathered.data(), settings_.back ? back_.gathered.data() : nullptr, equirectMap);
    return {};
}

}  // namespace glint::camera
