#include "camera/stitch.h"

#include "camera/dual_hemisphere.h"
#include "lighting/equirect.h"
#include "lighting/simd.h"
#include "reached_error.h"
#include "stitch_reference.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

namespace glint {
namespace {

using camera::CameraFacing;
using camera::CameraModel;
using camera::FillMethod;

CameraModel model(CameraFacing facing, int width, int height, double fov) {
    Result<CameraModel> built = CameraModel::fromHorizontalFov(facing, width, height, fov);
    EXPECT_TRUE(built.ok());
    return built.value();
}

// A smooth, colourful, asymmetric pattern so that a mirror or an offset shows up as an error.
RadianceImage pattern(int width, int height, float phase) {
    RadianceImage image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
            image.at(x, y) = {0.2f + 0.8f * u * u, 0.5f + 0.4f * std::sin(6.0f * v + phase), 0.3f + 0.6f * u * v};
        }
    }
    return image;
}

RadianceImage spotImage(int width, int height, int spotX, int spotY) {
    RadianceImage image(width, height, glm::vec3(0.05f));
    for (int y = spotY - 2; y <= spotY + 2; ++y)
        for (int x = spotX - 2; x <= spotX + 2; ++x) image.at(x, y) = glm::vec3(1.0f);
    return image;
}

glm::vec3 brightestDirectionEquirect(const RadianceImage& map) {
    int bestX = 0, bestY = 0;
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x)
            if (map.at(x, y).x > map.at(bestX, bestY).x) bestX = x, bestY = y;
    return equirect::directionFromUv({(static_cast<float>(bestX) + 0.5f) / static_cast<float>(map.width()),
                                      (static_cast<float>(bestY) + 0.5f) / static_cast<float>(map.height())});
}

TEST(Stitch, BrightSpotAtFrontImageRightAppearsAtWorldMinusX) {
    // CONVENTIONS.md: the front camera faces the user, so its image-right is world -x; the back camera's is +x.
    // The spot sits at 7/8 of the image width on the centre row. Each check reads the stitched equirect map in the
    // direction the definitions give, and in that direction mirrored in x, which must stay dark.
    for (FillMethod fill : {FillMethod::Mirror, FillMethod::Blur, FillMethod::Stretch}) {
        camera::StitchSettings settings;
        settings.front = model(CameraFacing::Front, 160, 120, 56.0);
        settings.back = model(CameraFacing::Back, 160, 120, 75.0);
        settings.fill = fill;
        Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
        ASSERT_TRUE(stitcher.ok()) << stitcher.error();
        const RadianceImage spot = spotImage(160, 120, 140, 60), dark(160, 120, glm::vec3(0.05f));
        RadianceImage frontMap(256, 128), backMap(256, 128), dualMap(256, 128);
        ASSERT_TRUE(stitcher.value().stitchEquirect(spot.view(), dark.view(), frontMap.view()).ok());
        ASSERT_TRUE(stitcher.value().stitchDual(spot.view(), dark.view(), dualMap.view()).ok());
        ASSERT_TRUE(stitcher.value().stitchEquirect(dark.view(), spot.view(), backMap.view()).ok());

        // Where the spot should be: the pinhole ray for exact fills; the stretched image's half-uv for stretch.
        const auto spotDirection = [&](const CameraModel& camera) {
            if (fill != FillMethod::Stretch) return camera.ray({140.5f, 60.5f});
            const glm::vec2 uv(140.5f / 160.0f, 60.5f / 120.0f);
            return camera::facingToDevice(camera.facing(), dual::facingDirectionFromHalfUv(uv));
        };
        const glm::vec3 front = spotDirection(settings.front), back = spotDirection(*settings.back);
        const auto mirrored = [](glm::vec3 d) { return glm::vec3(-d.x, d.y, d.z); };
        const float frontHere = equirect::sampleBilinear(frontMap.view(), front).x;
        const float frontMirror = equirect::sampleBilinear(frontMap.view(), mirrored(front)).x;
        const float backHere = equirect::sampleBilinear(backMap.view(), back).x;
        const float backMirror = equirect::sampleBilinear(backMap.view(), mirrored(back)).x;
        // Dual map: the front spot is in the left half, right of its centre (the half reads like the image).
        int bestX = 0;
        for (int x = 0; x < 256; ++x)
            if (dualMap.at(x, 64).x > dualMap.at(bestX, 64).x) bestX = x;
        std::printf("%s: front spot -> world (%.2f, %.2f, %.2f): %.2f there, %.2f mirrored; back spot -> (%.2f, %.2f, %.2f): "
                    "%.2f there, %.2f mirrored; dual column %d of 256\n", std::string(camera::fillMethodName(fill)).c_str(),
                    double(front.x), double(front.y), double(front.z), double(frontHere), double(frontMirror), double(back.x),
                    double(back.y), double(back.z), double(backHere), double(backMirror), bestX);
        EXPECT_LT(front.x, -0.2f) << "front camera image-right must be world -x";
        EXPECT_GT(front.z, 0.3f);
        EXPECT_GT(back.x, 0.2f) << "back camera image-right must be world +x";
        EXPECT_LT(back.z, -0.3f);
        EXPECT_GT(frontHere, 0.5f);
        EXPECT_LT(frontMirror, 0.1f);
        EXPECT_GT(backHere, 0.5f);
        EXPECT_LT(backMirror, 0.1f);
        EXPECT_GT(bestX, 64);
        EXPECT_LT(bestX, 128);
    }
}

TEST(Stitch, ExactFillsPutTheSpotWherePinholeProjectionSays) {
    const CameraModel front = model(CameraFacing::Front, 160, 120, 56.0);
    camera::StitchSettings settings;
    settings.front = front;
    settings.back = model(CameraFacing::Back, 160, 120, 75.0);
    settings.fill = FillMethod::Blur;  // exact inside, and no mirrored copies of the spot outside
    Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
    ASSERT_TRUE(stitcher.ok());
    const RadianceImage frontSpot = spotImage(160, 120, 130, 40), dark(160, 120, glm::vec3(0.0f));
    RadianceImage map(256, 128);
    ASSERT_TRUE(stitcher.value().stitchEquirect(frontSpot.view(), dark.view(), map.view()).ok());
    const glm::vec3 found = brightestDirectionEquirect(map);
    const glm::vec3 expected = front.ray({130.5f, 40.5f});
    const double angle = std::acos(std::clamp(static_cast<double>(glm::dot(found, expected)), -1.0, 1.0)) * 180.0 / std::numbers::pi;
    std::printf("spot at pixel (130, 40): equirect peak %.2f degrees from the pinhole ray (bound: one texel, 1.41 deg)\n", angle);
    EXPECT_LT(angle, 1.41 * 1.01);
}

TEST(Stitch, BlendsFrontAndBackInsideBand) {
    // Uniform red front and blue back; with an exact fill a uniform image stays uniform, so each equirect texel is
    // the eq. 4.2 mix of the two and the dual map's halves are pure.
    camera::StitchSettings settings;
    settings.front = model(CameraFacing::Front, 80, 60, 56.0);
    settings.back = model(CameraFacing::Back, 80, 60, 75.0);
    Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
    ASSERT_TRUE(stitcher.ok());
    const RadianceImage red(80, 60, glm::vec3(1, 0, 0)), blue(80, 60, glm::vec3(0, 0, 1));
    RadianceImage map(256, 128);
    ASSERT_TRUE(stitcher.value().stitchEquirect(red.view(), blue.view(), map.view()).ok());
    double worst = 0.0;
    int inBand = 0;
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 256; ++x) {
            const reference::D3 d = reference::equirectDirection(x, y, 256, 128);
            const double w = reference::frontWeight(d);
            if (w > 0.0 && w < 1.0) ++inBand;
            worst = std::max({worst, std::abs(map.at(x, y).x - w), std::abs(map.at(x, y).z - (1.0 - w))});
        }
    }
    // Reached: 7.9e-7.
    std::printf("band blend: %d texels inside -0.1 < z < 0.1, largest difference from (z + 0.1) / 0.2 = %.2g (bound 2.4e-6)\n",
                inBand, worst);
    EXPECT_GT(inBand, 0);
    EXPECT_LT(worst, 2.4e-6);
    // Just above and below the band: one camera alone.
    RadianceImage dualMap(256, 128);
    ASSERT_TRUE(stitcher.value().stitchDual(red.view(), blue.view(), dualMap.view()).ok());
    EXPECT_FLOAT_EQ(dual::sample(dualMap.view(), glm::normalize(glm::vec3(1, 0, 0.15f))).x, 1.0f);
    EXPECT_FLOAT_EQ(dual::sample(dualMap.view(), glm::normalize(glm::vec3(1, 0, -0.15f))).z, 1.0f);
    const glm::vec3 mid = dual::sample(dualMap.view(), glm::vec3(1, 0, 0));
    EXPECT_NEAR(mid.x, 0.5f, 1e-5f);
    EXPECT_NEAR(mid.z, 0.5f, 1e-5f);
}

TEST(Stitch, MatchesBruteForceReferenceForEveryFill) {
    const CameraModel front = model(CameraFacing::Front, 96, 72, 56.0);
    Result<CameraModel> back = CameraModel::fromIntrinsics(CameraFacing::Back, 80, 60, {55.0, 57.0, 43.0, 28.0});
    ASSERT_TRUE(back.ok());
    const RadianceImage frontImage = pattern(96, 72, 0.0f), backImage = pattern(80, 60, 1.3f);
    const reference::Summary frontSummary = reference::summarise(frontImage.view());
    const reference::Summary backSummary = reference::summarise(backImage.view());
    for (FillMethod fill : {FillMethod::Stretch, FillMethod::Mirror, FillMethod::Blur}) {
        camera::StitchSettings settings;
        settings.front = front;
        settings.back = back.value();
        settings.fill = fill;
        settings.equirectWidth = 128;
        settings.dualHeight = 48;
        Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
        ASSERT_TRUE(stitcher.ok());
        RadianceImage map(128, 64), dualMap(96, 48);
        ASSERT_TRUE(stitcher.value().stitchEquirect(frontImage.view(), backImage.view(), map.view()).ok());
        ASSERT_TRUE(stitcher.value().stitchDual(frontImage.view(), backImage.view(), dualMap.view()).ok());
        double worstEquirect = 0.0, worstDual = 0.0;
        for (int y = 0; y < 64; ++y) {
            for (int x = 0; x < 128; ++x) {
                const reference::D3 d = reference::equirectDirection(x, y, 128, 64);
                const double w = reference::frontWeight(d);
                glm::dvec3 expected(0.0);
                if (w > 0) expected += w * reference::cameraValue(front, fill, frontImage.view(), frontSummary, d);
                if (w < 1) expected += (1 - w) * reference::cameraValue(back.value(), fill, backImage.view(), backSummary, d);
                worstEquirect = std::max(worstEquirect, glm::length(glm::dvec3(map.at(x, y)) - expected));
            }
        }
        for (int y = 0; y < 48; ++y) {
            for (int x = 0; x < 96; ++x) {
                const reference::D3 d = reference::dualDirection(x, y, 96, 48);
                const glm::dvec3 expected = x < 48 ? reference::cameraValue(front, fill, frontImage.view(), frontSummary, d)
                                                   : reference::cameraValue(back.value(), fill, backImage.view(), backSummary, d);
                worstDual = std::max(worstDual, glm::length(glm::dvec3(dualMap.at(x, y)) - expected));
            }
        }
        // Reached (equirect / dual): stretch 5.4e-7 / 2.8e-7, mirror and blur 2.3e-6 / 1.5e-6.
        const bool stretch = fill == FillMethod::Stretch;
        const double equirectBound = test::boundForReached(stretch ? 5.4e-7 : 2.3e-6);
        const double dualBound = test::boundForReached(stretch ? 2.8e-7 : 1.5e-6);
        std::printf("%s fill vs brute force: equirect 128x64 max |error| %.2g (bound %.2g), dual 96x48 max |error| %.2g "
                    "(bound %.2g; values ~1)\n", std::string(camera::fillMethodName(fill)).c_str(), worstEquirect,
                    equirectBound, worstDual, dualBound);
        EXPECT_LT(worstEquirect, equirectBound);
        EXPECT_LT(worstDual, dualBound);
    }
}

TEST(Stitch, WithoutBackCameraTheBackHemisphereTakesTheFrontMean) {
    camera::StitchSettings settings;
    settings.front = model(CameraFacing::Front, 40, 30, 56.0);
    Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
    ASSERT_TRUE(stitcher.ok());
    const RadianceImage front = pattern(40, 30, 0.5f);
    RadianceImage map(256, 128);
    ASSERT_TRUE(stitcher.value().stitchEquirect(front.view(), {}, map.view()).ok());
    const glm::dvec3 mean = reference::summarise(front.view()).mean;
    const glm::vec3 behind = map.at(128, 64);
    EXPECT_NEAR(behind.x, mean.x, 1e-5);
    EXPECT_NEAR(behind.y, mean.y, 1e-5);
}

TEST(Stitch, WrongSizesAreErrorsThatNameTheCamera) {
    camera::StitchSettings settings;
    settings.front = model(CameraFacing::Front, 40, 30, 56.0);
    settings.back = model(CameraFacing::Back, 40, 30, 75.0);
    Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
    ASSERT_TRUE(stitcher.ok());
    const RadianceImage right(40, 30), wrong(20, 30);
    RadianceImage map(256, 128), small(64, 32);
    Result<void> result = stitcher.value().stitchEquirect(right.view(), wrong.view(), map.view());
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().find("back"), std::string::npos) << result.error();
    EXPECT_FALSE(stitcher.value().stitchEquirect(right.view(), right.view(), small.view()).ok());
    EXPECT_FALSE(camera::parseFillMethod("smear").ok());
}

// The live update makes only the equirect map (capture/camera_environment.h): a stitcher built without a dual map
// writes the same equirect map, refuses a dual one with a reason, and lets the cameras' grids be as coarse as the
// equirect map alone allows.
TEST(Stitch, WithoutADualMapTheEquirectIsTheSameAndTheGridsMayBeCoarser) {
    camera::StitchSettings both;
    both.front = model(CameraFacing::Front, 640, 480, 56.0);
    both.back = model(CameraFacing::Back, 640, 480, 75.0);
    camera::StitchSettings equirectOnly = both;
    equirectOnly.dualHeight = 0;
    Result<camera::Stitcher> withDual = camera::Stitcher::build(both);
    Result<camera::Stitcher> withoutDual = camera::Stitcher::build(equirectOnly);
    ASSERT_TRUE(withDual.ok()) << withDual.error();
    ASSERT_TRUE(withoutDual.ok()) << withoutDual.error();
    const RadianceImage front = pattern(640, 480, 0.0f), back = pattern(640, 480, 1.5f);
    RadianceImage a(256, 128), b(256, 128), dual(256, 128);
    ASSERT_TRUE(withDual.value().stitchEquirect(front.view(), back.view(), a.view()).ok());
    ASSERT_TRUE(withoutDual.value().stitchEquirect(front.view(), back.view(), b.view()).ok());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(glm::vec3) * 256 * 128), 0);
    const Result<void> refused = withoutDual.value().stitchDual(front.view(), back.view(), dual.view());
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().find("without a dual map"), std::string::npos) << refused.error();

    for (const CameraModel& camera : {*both.back, both.front}) {
        const int withDualStride = camera::samplingStride(camera, 256, 128);
        const int equirectStride = camera::samplingStride(camera, 256, 0);
        std::printf("%s camera: grid stride %d with the dual map, %d without\n",
                    camera.facing() == CameraFacing::Front ? "front" : "back", withDualStride, equirectStride);
        EXPECT_GE(equirectStride, withDualStride);
    }
    EXPECT_GT(camera::samplingStride(*both.back, 256, 0), camera::samplingStride(*both.back, 256, 128))
        << "at 75 degrees the dual map's centre texel is what limits the back camera's grid";
}

TEST(DualHemisphere, TexelsRoundTripAndShareOneSolidAngle) {
    constexpr int kWidth = 128, kHeight = 64;
    double worstUv = 0.0, hemisphereTexels = 0.0, worstReference = 0.0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec3 d = dual::texelDirection(x, y, kWidth, kHeight);
            const bool front = x < kHeight;
            const glm::vec2 uv = dual::halfUvFromFacingDirection(camera::deviceToFacing(front ? CameraFacing::Front : CameraFacing::Back, d));
            const double u = ((front ? x : x - kHeight) + 0.5) / kHeight, v = (y + 0.5) / kHeight;
            worstUv = std::max({worstUv, std::abs(uv.x - u), std::abs(uv.y - v)});
            if (front && d.z > 0.0f) hemisphereTexels += 1.0;
            const reference::D3 r = reference::dualDirection(x, y, kWidth, kHeight);
            worstReference = std::max(worstReference, std::hypot(d.x - r.x, d.y - r.y, d.z - r.z));
        }
    }
    // Equal area: the texels of a half inside its disc (z > 0) cover the hemisphere, 2 pi.
    const double hemisphere = hemisphereTexels * dual::texelSolidAngle(kWidth, kHeight);
    // Reached: 1.2e-7, 3.7e-7 and 0.34%.
    std::printf("dual texel -> direction -> uv: max error %.2g (bound 4e-7); vs bisection reference %.2g (bound 1.1e-6); "
                "front texels with z > 0 cover %.4f sr (2 pi = %.4f, bound 1%%)\n", worstUv, worstReference, hemisphere,
                2.0 * std::numbers::pi);
    EXPECT_LT(worstUv, 4e-7);
    EXPECT_LT(worstReference, 1.1e-6);
    EXPECT_NEAR(hemisphere, 2.0 * std::numbers::pi, 0.01 * 2.0 * std::numbers::pi);
    // Eq. 4.5 (m = 2 sqrt(...)) is this mapping with offsets from the centre shrunk by sqrt(2).
    const glm::vec3 c = glm::normalize(glm::vec3(0.3f, -0.2f, 0.5f));
    const float m45 = 2.0f * std::sqrt(c.x * c.x + c.y * c.y + (c.z + 1.0f) * (c.z + 1.0f));
    const glm::vec2 uv = dual::halfUvFromFacingDirection(c);
    EXPECT_NEAR(uv.x - 0.5f, std::sqrt(2.0f) * c.x / m45, 1e-6f);
    EXPECT_NEAR(uv.y - 0.5f, std::sqrt(2.0f) * c.y / m45, 1e-6f);
}

TEST(DualHemisphere, ResamplingToEquirectAgreesWithDirectStitch) {
    camera::StitchSettings settings;
    settings.front = model(CameraFacing::Front, 160, 120, 56.0);
    settings.back = model(CameraFacing::Back, 160, 120, 75.0);
    settings.dualHeight = 256;
    Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
    ASSERT_TRUE(stitcher.ok());
    const RadianceImage front = pattern(160, 120, 0.0f), back = pattern(160, 120, 2.0f);
    RadianceImage direct(256, 128), dualMap(512, 256), viaDual(256, 128);
    ASSERT_TRUE(stitcher.value().stitchEquirect(front.view(), back.view(), direct.view()).ok());
    ASSERT_TRUE(stitcher.value().stitchDual(front.view(), back.view(), dualMap.view()).ok());
    dual::toEquirect(dualMap.view(), viaDual.view());
    double sum = 0.0, worst = 0.0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 256; ++x) {
            const double e = glm::length(glm::dvec3(direct.at(x, y) - viaDual.at(x, y)));
            sum += e;
            worst = std::max(worst, e);
        }
    // Reached: mean 0.0017, max 0.040.
    std::printf("equirect direct vs through a 512x256 dual map: mean |diff| %.3g (bound 0.005), max %.3g (bound 0.1)\n",
                sum / (256.0 * 128.0), worst);
    EXPECT_LT(sum / (256.0 * 128.0), 0.005);
    EXPECT_LT(worst, 0.1);
}

// The stitch's wide (AVX2) and baseline texel loops (lighting/simd.h) give the same bits, for every fill, with
// and without a back camera.
TEST(Stitch, WideAndBaselineLoopsGiveTheSameBits) {
    const CameraModel front = model(CameraFacing::Front, 96, 72, 56.0);
    Result<CameraModel> back = CameraModel::fromIntrinsics(CameraFacing::Back, 80, 60, {55.0, 57.0, 43.0, 28.0});
    ASSERT_TRUE(back.ok());
    const RadianceImage frontImage = pattern(96, 72, 0.0f), backImage = pattern(80, 60, 1.3f);
    for (bool withBack : {true, false}) {
        for (FillMethod fill : {FillMethod::Stretch, FillMethod::Mirror, FillMethod::Blur}) {
            camera::StitchSettings settings;
            settings.front = front;
            if (withBack) settings.back = back.value();
            settings.fill = fill;
            settings.equirectWidth = 128;
            settings.dualHeight = 48;
            settings.frontStride = 2;
            Result<camera::Stitcher> stitcher = camera::Stitcher::build(settings);
            ASSERT_TRUE(stitcher.ok());
            RadianceImage maps[2][2] = {{RadianceImage(128, 64), RadianceImage(96, 48)}, {RadianceImage(128, 64), RadianceImage(96, 48)}};
            for (int baseline = 0; baseline < 2; ++baseline) {
                simd::forceBaseline(baseline == 1);
                const RadianceView backView = withBack ? backImage.view() : RadianceView();
                ASSERT_TRUE(stitcher.value().stitchEquirect(frontImage.view(), backView, maps[baseline][0].view()).ok());
                ASSERT_TRUE(stitcher.value().stitchDual(frontImage.view(), backView, maps[baseline][1].view()).ok());
            }
            simd::forceBaseline(false);
            for (int k = 0; k < 2; ++k) {
                const RadianceImage& a = maps[0][k];
                const RadianceImage& b = maps[1][k];
                EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(glm::vec3) * static_cast<std::size_t>(a.width()) * a.height()), 0)
                    << camera::fillMethodName(fill) << (withBack ? " with" : " without") << " back camera, " << (k == 0 ? "equirect" : "dual");
            }
        }
    }
}

}  // namespace
}  // namespace glint
