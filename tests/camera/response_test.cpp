#include "camera/response.h"
#include "camera/response_calibration.h"

#include "camera_test_support.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <opencv2/photo.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

namespace glint {
namespace {

using camera::InverseResponse;

TEST(Response, SrgbTableIsTheIecCurve) {
    const InverseResponse srgb = InverseResponse::srgb();
    double worst = 0.0;
    for (int code = 0; code < 256; ++code) {
        worst = std::max(worst, std::abs(srgb.linear(1, code) - testing::srgbDecode(code / 255.0)));
    }
    // Reached: 2.9e-8, the table's float rounding.
    std::printf("sRGB inverse table vs formula: max |error| %.2g (bound 1e-7)\n", worst);
    EXPECT_LT(worst, 1e-7);
    EXPECT_FLOAT_EQ(srgb.linear(0, 255), 1.0f);
}

TEST(Response, ProfileRoundTripsThroughFileStorage) {
    std::vector<float> table(768);
    for (int c = 0; c < 3; ++c)
        for (int z = 0; z < 256; ++z) table[static_cast<std::size_t>(c * 256 + z)] = static_cast<float>(std::pow(z / 255.0, 2.0 + 0.1 * c));
    Result<InverseResponse> response = InverseResponse::fromTable(table, "test");
    ASSERT_TRUE(response.ok()) << response.error();
    const std::string path = test::outputPath("camera/profile_round_trip.yml");
    ASSERT_TRUE(camera::saveResponseProfile(path, {response.value(), "front", "test"}).ok());
    Result<camera::ResponseProfile> loaded = camera::loadResponseProfile(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    EXPECT_EQ(loaded.value().camera, "front");
    for (int c = 0; c < 3; ++c)
        for (int z = 0; z < 256; z += 17) EXPECT_FLOAT_EQ(loaded.value().response.linear(c, z), response.value().linear(c, z));
    Result<InverseResponse> viaSpec = camera::responseFromSpec(path);
    EXPECT_TRUE(viaSpec.ok());
    // JSON is written and read back too; XML, which the YAML reader cannot read, is refused when writing.
    const std::string json = test::outputPath("camera/profile_round_trip.json");
    ASSERT_TRUE(camera::saveResponseProfile(json, {response.value(), "back", "test"}).ok());
    Result<camera::ResponseProfile> fromJson = camera::loadResponseProfile(json);
    ASSERT_TRUE(fromJson.ok()) << fromJson.error();
    EXPECT_EQ(fromJson.value().camera, "back");
    EXPECT_FLOAT_EQ(fromJson.value().response.linear(1, 100), response.value().linear(1, 100));
    Result<bool> xml = camera::saveResponseProfile(test::outputPath("camera/profile.xml"), {response.value(), "front", "test"});
    ASSERT_FALSE(xml.ok());
    std::printf("%s\n", xml.error().c_str());
}

TEST(Response, MissingCorruptOrBadProfilesAreErrors) {
    Result<camera::ResponseProfile> missing = camera::loadResponseProfile(test::outputPath("camera/no_such_profile.yml"));
    ASSERT_FALSE(missing.ok());
    std::printf("missing: %s\n", missing.error().c_str());
    const std::string garbage = test::outputPath("camera/garbage_profile.yml");
    std::ofstream(garbage) << "%YAML:1.0\n---\ninverse_response: [1, 2, \n\x01\x02 not yaml {{{";
    Result<camera::ResponseProfile> corrupt = camera::loadResponseProfile(garbage);
    ASSERT_FALSE(corrupt.ok());
    std::printf("corrupt: %s\n", corrupt.error().c_str());
    std::vector<float> decreasing(256);
    for (int z = 0; z < 256; ++z) decreasing[static_cast<std::size_t>(z)] = 1.0f - static_cast<float>(z) / 255.0f;
    EXPECT_FALSE(InverseResponse::fromTable(decreasing, "decreasing").ok());
    std::vector<float> withNan(256, 0.5f);
    withNan[10] = std::nanf("");
    EXPECT_FALSE(InverseResponse::fromTable(withNan, "nan").ok());
    EXPECT_FALSE(camera::responseFromSpec("gamma:abc").ok());
    EXPECT_TRUE(camera::responseFromSpec("gamma:2.2").ok());
}

// A static scene's bracket through the film curve; both calibrations must recover that curve.
TEST(ResponseCalibration, RecoversFilmCurveLikeOpenCvCalibrateDebevec) {
    constexpr int kWidth = 160, kHeight = 120;
    RadianceImage scene(kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const double t = (x + 0.5) / kWidth, s = (y + 0.5) / kHeight;
            scene.at(x, y) = glm::vec3(static_cast<float>(0.01 * std::pow(300.0, t) * (0.6 + 0.4 * s)),
                                       static_cast<float>(0.01 * std::pow(300.0, t * 0.9 + 0.05 * s)),
                                       static_cast<float>(0.02 * std::pow(150.0, 1.0 - 0.5 * t - 0.3 * s)));
        }
    testing::SensorModel sensor;
    sensor.encode = testing::filmEncode;
    sensor.readNoise = 0.0005;
    std::mt19937 random(11);
    const std::vector<double> seconds = {1.0 / 64, 1.0 / 16, 1.0 / 4, 1.0, 4.0};
    std::vector<Rgba8Image> frames;
    std::vector<camera::CalibrationExposure> bracket;
    std::vector<cv::Mat> mats;
    for (double t : seconds) frames.push_back(testing::expose(scene.view(), t, sensor, random));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        bracket.push_back({frames[i].view(), seconds[i]});
        cv::Mat bgr(kHeight, kWidth, CV_8UC3);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const Rgba8 p = frames[i].at(x, y);
                bgr.at<cv::Vec3b>(y, x) = {p.b, p.g, p.r};
            }
        mats.push_back(bgr);
    }
    Result<InverseResponse> ours = camera::calibrateResponse(bracket);
    ASSERT_TRUE(ours.ok()) << ours.error();

    cv::Mat opencv;
    std::vector<float> times(seconds.begin(), seconds.end());
    cv::createCalibrateDebevec()->process(mats, opencv, times);
    ASSERT_EQ(opencv.rows, 256);

    // Compare in log space after removing each curve's free scale (the mean log difference over the range).
    // Below code 32 the film curve's toe puts the read noise above 10% of the signal and both solvers bend there
    // (measured: 25% at code 15); above 240 the hat weight leaves almost no data.
    constexpr int kLow = 32, kHigh = 240;
    // Truth: f^-1(z) with f = filmEncode, found by bisection.
    const auto truth = [](int z) {
        double low = 0.0, high = 1.0;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (low + high);
            (testing::filmEncode(mid) < z / 255.0 ? low : high) = mid;
        }
        return 0.5 * (low + high);
    };
    const auto compare = [&](auto curveOf) {
        double shift = 0.0;
        int n = 0;
        for (int z = kLow; z <= kHigh; ++z, ++n) shift += std::log(curveOf(z)) - std::log(truth(z));
        shift /= n;
        double worst = 0.0;
        for (int z = kLow; z <= kHigh; ++z) worst = std::max(worst, std::abs(std::log(curveOf(z)) - shift - std::log(truth(z))));
        return worst;
    };
    double worstOurs = 0.0, worstOpenCv = 0.0;
    for (int c = 0; c < 3; ++c) {
        worstOurs = std::max(worstOurs, compare([&](int z) { return static_cast<double>(ours.value().linear(c, z)); }));
        const int bgr = 2 - c;
        worstOpenCv = std::max(worstOpenCv, compare([&](int z) { return static_cast<double>(opencv.at<cv::Vec3f>(z, 0)[bgr]); }));
    }
    std::printf("film curve, codes 32..240, max |ln error| after removing the scale: ours %.3f, cv::CalibrateDebevec %.3f "
                "(bound for ours: 0.05, i.e. 5%%, and no worse than 1.5x OpenCV's + 0.01)\n", worstOurs, worstOpenCv);
    EXPECT_LT(worstOurs, 0.05);
    EXPECT_LT(worstOurs, 1.5 * worstOpenCv + 0.01);
}

TEST(ResponseCalibration, BadBracketsAreErrors) {
    Rgba8Image a(8, 8), b(4, 4);
    const camera::CalibrationExposure one[] = {{a.view(), 1.0}};
    EXPECT_FALSE(camera::calibrateResponse(one).ok());
    const camera::CalibrationExposure same[] = {{a.view(), 1.0}, {a.view(), 1.0}};
    EXPECT_FALSE(camera::calibrateResponse(same).ok());
    const camera::CalibrationExposure sizes[] = {{a.view(), 1.0}, {b.view(), 2.0}};
    EXPECT_FALSE(camera::calibrateResponse(sizes).ok());
}

}  // namespace
}  // namespace glint
