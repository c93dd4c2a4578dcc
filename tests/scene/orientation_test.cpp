// Orientation sources (docs/lighting.md, "Orientation sources"): scripts, the complementary filter and the IIO
// sensor source against a fake sysfs tree.
#include "scene/src/complementary_filter.h"
#include "scene/src/iio_orientation.h"
#include "scene/src/orientation_script.h"
#include "scene/orientation_source.h"

#include "test_paths.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace glint {
namespace {

namespace fs = std::filesystem;

// The angle of the rotation between two orientations, degrees; atan2 keeps it accurate near zero, where acos of a
// dot product loses half the digits.
double angleBetweenDegrees(glm::dquat a, glm::dquat b) {
    const glm::dquat difference = glm::inverse(glm::normalize(a)) * glm::normalize(b);
    const double sine = glm::length(glm::dvec3(difference.x, difference.y, difference.z));
    return glm::degrees(2.0 * std::atan2(sine, std::abs(difference.w)));
}
double angleBetweenDegrees(const Orientation& a, const Orientation& b) {
    return angleBetweenDegrees(glm::dquat(a.deviceToWorld()), glm::dquat(b.deviceToWorld()));
}

// R = Ry(yaw) Rx(pitch) Rz(roll) in double precision (Orientation holds floats: 1e-5 degrees).
glm::dquat fromYawPitchRoll(double yaw, double pitch, double roll) {
    return glm::angleAxis(glm::radians(yaw), glm::dvec3(0, 1, 0)) *
           glm::angleAxis(glm::radians(pitch), glm::dvec3(1, 0, 0)) *
           glm::angleAxis(glm::radians(roll), glm::dvec3(0, 0, 1));
}

// The angle between the up directions two orientations put in the device frame: the tilt part of their difference.
double tiltErrorDegrees(glm::dquat estimate, glm::dquat truth) {
    const glm::dvec3 up(0.0, 1.0, 0.0);
    const glm::dvec3 estimated = glm::normalize(glm::inverse(glm::normalize(estimate)) * up);
    const glm::dvec3 actual = glm::normalize(glm::inverse(glm::normalize(truth)) * up);
    return glm::degrees(std::atan2(glm::length(glm::cross(estimated, actual)), glm::dot(estimated, actual)));
}

// The specific force an accelerometer at rest reads at orientation R: world up (+g) in the device frame.
glm::dvec3 restingAccel(glm::dquat deviceToWorld) {
    return glm::inverse(deviceToWorld) * glm::dvec3(0.0, 9.80665, 0.0);
}

std::string writeFile(const std::string& relative, const std::string& text) {
    const std::string path = test::outputPath(relative);
    std::ofstream(path) << text;
    return path;
}

// Float quaternions are exact to about 1e-5 degrees; what the slerp and round-trip tests reach is at that level (at
// most 6.5e-6 degrees), and they bound it at 3e-5.
constexpr double kFloatRotationBoundDegrees = 3e-5;

TEST(OrientationScript, SlerpsBetweenKeysAndClampsAtTheEnds) {
    const std::string path = writeFile("scene/turn.txt",
                                       "# time yaw pitch roll\n"
                                       "1.0   0 0 0\n"
                                       "\n"
                                       "3.0  90 0 0   # a quarter turn about +y\n"
                                       "4.0  90 30 0\n");
    Result<OrientationScript> script = OrientationScript::load(path);
    ASSERT_TRUE(script) << script.error();
    ASSERT_EQ(script.value().keys().size(), 3u);

    const Orientation midpoint = script.value().sample(2.0).value();
    const double midError = angleBetweenDegrees(midpoint, Orientation::fromYawPitchRoll({45, 0, 0}));
    std::printf("slerp midpoint of yaw 0..90 vs yaw 45: %.2g deg (bound %.2g)\n", midError, kFloatRotationBoundDegrees);
    EXPECT_LT(midError, kFloatRotationBoundDegrees);
    // A quarter of the way is a quarter of the angle, not a quarter of the chord (what lerp would give).
    const double quarterError =
        angleBetweenDegrees(script.value().sample(1.5).value(), Orientation::fromYawPitchRoll({22.5f, 0, 0}));
    std::printf("slerp at 1/4 vs yaw 22.5: %.2g deg (bound %.2g)\n", quarterError, kFloatRotationBoundDegrees);
    EXPECT_LT(quarterError, kFloatRotationBoundDegrees);

    const double beforeError = angleBetweenDegrees(script.value().sample(-5.0).value(), Orientation{});
    const double afterError =
        angleBetweenDegrees(script.value().sample(100.0).value(), Orientation::fromYawPitchRoll({90, 30, 0}));
    std::printf("clamped before first key: %.2g deg, after last key: %.2g deg (bound %.2g)\n", beforeError, afterError,
                kFloatRotationBoundDegrees);
    EXPECT_LT(beforeError, kFloatRotationBoundDegrees);
    EXPECT_LT(afterError, kFloatRotationBoundDegrees);
}

TEST(OrientationScript, SlerpTakesTheShorterArc) {
    // Yaw 170 to -170 is a 20 degree turn through 180, not 340 degrees back through 0.
    Result<OrientationScript> script = OrientationScript::parse("0 170 0 0\n1 -170 0 0\n", "wrap.txt");
    ASSERT_TRUE(script) << script.error();
    const double error =
        angleBetweenDegrees(script.value().sample(0.5).value(), Orientation::fromYawPitchRoll({180, 0, 0}));
    std::printf("midpoint of yaw 170..-170 vs yaw 180: %.2g deg (bound %.2g)\n", error, kFloatRotationBoundDegrees);
    EXPECT_LT(error, kFloatRotationBoundDegrees);
}

TEST(OrientationScript, ParseErrorsNameFileAndLine) {
    struct Case {
        const char* text;
        const char* expected;
    };
    const Case cases[] = {
        {"0 0 0 0\n# fine\n1 2 3\n", "bad.txt:3: expected TIME_SECONDS YAW PITCH ROLL, found 3 numbers"},
        {"0 0 0 0\n1 2 x 4\n", "bad.txt:2: 'x' is not a number"},
        {"0 0 0 0\n\n\n2 0 0 0\n1 0 0 0\n", "bad.txt:5: time 1.000000 does not increase"},
        {"0 0 0 0 9\n", "bad.txt:1: unexpected '9'"},
        {"# nothing\n", "bad.txt:1: no orientation keys"},
    };
    for (const Case& c : cases) {
        Result<OrientationScript> script = OrientationScript::parse(c.text, "bad.txt");
        ASSERT_FALSE(script) << c.text;
        std::printf("%s\n", script.error().c_str());
        EXPECT_EQ(script.error().rfind(c.expected, 0), 0u) << script.error();
    }
    Result<std::unique_ptr<OrientationSource>> missing = openOrientationSource("script:/no/such/turn.txt");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().find("/no/such/turn.txt"), std::string::npos) << missing.error();
}

TEST(OrientationSource, FixedAndUnknownSpecs) {
    Result<std::unique_ptr<OrientationSource>> fixed = openOrientationSource("fixed:10,-20,5");
    ASSERT_TRUE(fixed) << fixed.error();
    const double error =
        angleBetweenDegrees(fixed.value()->sample(3.0).value(), Orientation::fromYawPitchRoll({10, -20, 5}));
    EXPECT_LT(error, 1e-4);
    EXPECT_FALSE(openOrientationSource("fixed:10,20"));
    Result<std::unique_ptr<OrientationSource>> unknown = openOrientationSource("compass");
    ASSERT_FALSE(unknown);
    EXPECT_NE(unknown.error().find("compass"), std::string::npos);
}

TEST(OrientationSource, YawPitchRollRoundTrips) {
    double worst = 0.0;
    for (const YawPitchRollDegrees angles :
         {YawPitchRollDegrees{10, -20, 5}, YawPitchRollDegrees{-170, 80, 120}, YawPitchRollDegrees{0, 90, 0},
          YawPitchRollDegrees{45, -90, 0}, YawPitchRollDegrees{0, 0, -179}}) {
        const Orientation original = Orientation::fromYawPitchRoll(angles);
        const Orientation back = Orientation::fromYawPitchRoll(yawPitchRollFromOrientation(original));
        worst = std::max(worst, angleBetweenDegrees(original, back));
    }
    std::printf("yaw/pitch/roll round trip: worst %.2g deg (bound %.2g)\n", worst, kFloatRotationBoundDegrees);
    EXPECT_LT(worst, kFloatRotationBoundDegrees);
}

TEST(ComplementaryFilter, ConvergesToGravityTiltFromBiasedStart) {
    // The device is at rest, pitched 25 degrees and rolled -10; the filter starts 30 degrees of roll away. Only the
    // tilt (where the filter thinks up is, in the device frame) is observable by the accelerometer, so that is what
    // must converge; the rest of the start error is a turn about the vertical, which stays (next test).
    const glm::dquat truth = fromYawPitchRoll(0, 25, -10);
    ComplementaryFilterSettings settings;
    settings.tiltTimeConstantSeconds = 0.5;
    ComplementaryFilter filter(settings, fromYawPitchRoll(0, 25, 20));
    const auto tiltError = [&] { return tiltErrorDegrees(filter.deviceToWorld(), truth); };
    const double start = tiltError();
    const double dt = 0.01;
    double afterOneTau = 0.0;
    for (int i = 1; i <= 1000; ++i) {
        filter.update(glm::dvec3(0.0), restingAccel(truth), dt);
        if (i == 50) afterOneTau = tiltError();
    }
    const double end = tiltError();
    // Each step removes the fraction 1 - alpha of the tilt error, alpha = tau / (tau + dt): after one tau (50 steps)
    // the error is start * alpha^50 = start * 0.3715.
    const double alpha = settings.tiltTimeConstantSeconds / (settings.tiltTimeConstantSeconds + dt);
    const double expectedAfterTau = start * std::pow(alpha, 50);
    std::printf(
        "tilt error: start %.4f deg, after 0.5 s %.6f deg (expected %.6f, bound +-1e-4), after 10 s %.2e deg "
        "(expected %.2e, bound 2e-7)\n",
        start, afterOneTau, expectedAfterTau, end, start * std::pow(alpha, 1000));
    EXPECT_GT(start, 25.0);
    // Reached: both as expected to the digits printed.
    EXPECT_NEAR(afterOneTau, expectedAfterTau, 1e-4);
    EXPECT_LT(end, 2e-7);
}

TEST(ComplementaryFilter, TiltCorrectionLeavesYawAlone) {
    // The filter starts with the right tilt but 40 degrees of yaw: the accelerometer cannot see yaw.
    const glm::dquat truth = fromYawPitchRoll(0, 15, 5);
    ComplementaryFilter filter({}, fromYawPitchRoll(40, 15, 5));
    for (int i = 0; i < 300; ++i) filter.update(glm::dvec3(0.0), restingAccel(truth), 0.01);
    const YawPitchRollDegrees angles = yawPitchRollFromOrientation(filter.orientation());
    std::printf("yaw after 3 s of tilt correction: %.5f deg (expected 40 +- 0.01)\n", static_cast<double>(angles.yaw));
    EXPECT_NEAR(angles.yaw, 40.0, 0.01);
}

TEST(ComplementaryFilter, IntegratesConstantGyroRate) {
    // 1. A yaw turn at 45 deg/s for 4 s about world (and device) y, with the accelerometer consistent throughout:
    //    180 degrees of yaw, and the tilt correction stays idle because the tilt is right.
    {
        ComplementaryFilter filter;
        const double rate = glm::radians(45.0);
        const double dt = 0.005;
        glm::dquat truth(1.0, 0.0, 0.0, 0.0);
        for (int i = 1; i <= 800; ++i) {
            truth = glm::angleAxis(rate * dt * i, glm::dvec3(0, 1, 0));
            filter.update(glm::dvec3(0.0, rate, 0.0), restingAccel(truth), dt);
        }
        const double error = angleBetweenDegrees(filter.deviceToWorld(), fromYawPitchRoll(180, 0, 0));
        std::printf("45 deg/s yaw for 4 s vs yaw 180: %.2e deg (bound 1e-12, double rounding)\n", error);
        EXPECT_LT(error, 1e-12);
    }
    // 2. Body rates turn about device axes: pitched 30 degrees, a roll rate of 30 deg/s for 3 s rolls the device
    //    90 degrees about its own z, R = R0 * Rz(90). No accelerometer reading, so no correction.
    {
        const glm::dquat start = fromYawPitchRoll(0, 30, 0);
        ComplementaryFilter filter({}, start);
        const double dt = 0.01;
        for (int i = 0; i < 300; ++i) filter.update(glm::dvec3(0.0, 0.0, glm::radians(30.0)), glm::dvec3(0.0), dt);
        const glm::dquat expected = start * glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 0, 1));
        const double error = angleBetweenDegrees(filter.deviceToWorld(), expected);
        std::printf("30 deg/s body roll for 3 s from pitch 30 vs R0 * Rz(90): %.2e deg (bound 1e-12, double rounding)\n",
                    error);
        EXPECT_LT(error, 1e-12);
    }
}

// A fake /sys/bus/iio/devices: iio:device0 is a light sensor, iio:device1 an accelerometer + gyroscope.
struct FakeIio {
    fs::path root;
    fs::path device;

    explicit FakeIio(const std::string& name) {
        root = fs::path(test::outputPath("scene/" + name + "/x")).parent_path();
        fs::remove_all(root);
        fs::create_directories(root / "iio:device0");
        std::ofstream(root / "iio:device0" / "in_illuminance_raw") << "120\n";
        device = root / "iio:device1";
        fs::create_directories(device);
        std::ofstream(device / "name") << "fake-imu\n";
        std::ofstream(device / "in_accel_scale") << "0.000598550\n";    // m/s^2 per count
        std::ofstream(device / "in_anglvel_scale") << "0.000152716\n";  // rad/s per count
        setAccel(glm::dvec3(0.0, 9.80665, 0.0));
        setGyro(glm::dvec3(0.0));
    }
    void write(const std::string& channel, glm::dvec3 value, double scale) const {
        const char* axes[3] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
            std::ofstream(device / ("in_" + channel + "_" + axes[i] + "_raw")) << std::lround(value[i] / scale) << "\n";
        }
    }
    void setAccel(glm::dvec3 metresPerSecond2) const { write("accel", metresPerSecond2, 0.000598550); }
    void setGyro(glm::dvec3 radiansPerSecond) const { write("anglvel", radiansPerSecond, 0.000152716); }
};

TEST(IioOrientation, ReadsAFakeSysfsTree) {
    const FakeIio fake("iio-fake");
    // At rest, pitched 20 degrees (the top of the screen tilted away from the user).
    const glm::dquat tilted = fromYawPitchRoll(0, 20, 0);
    fake.setAccel(restingAccel(tilted));

    Result<IioDevices> found = findIioDevices(fake.root);
    ASSERT_TRUE(found) << found.error();
    EXPECT_EQ(found.value().accelerometer, fake.device);
    ASSERT_TRUE(found.value().gyroscope.has_value());

    OrientationSourceOptions options;
    options.iioRoot = fake.root.string();
    Result<std::unique_ptr<OrientationSource>> source = openOrientationSource("iio", options);
    ASSERT_TRUE(source) << source.error();
    std::printf("%s\n", source.value()->describe().c_str());

    // The first sample takes the accelerometer's tilt.
    const double tiltError = angleBetweenDegrees(source.value()->sample(0.0).value(), Orientation(glm::quat(tilted)));
    // Reached: 0.001 degrees, what the raw counts' quantisation leaves.
    std::printf("first sample vs pitch 20: %.2g deg (bound 0.003)\n", tiltError);
    EXPECT_LT(tiltError, 0.003);

    // Then a yaw rate of 90 deg/s over 10 samples 0.1 s apart: 90 degrees of yaw on top of the tilt, about world y.
    fake.setGyro(glm::inverse(tilted) * glm::dvec3(0.0, glm::radians(90.0), 0.0));
    Orientation last;
    for (int i = 1; i <= 10; ++i) last = source.value()->sample(0.1 * i).value();
    const YawPitchRollDegrees angles = yawPitchRollFromOrientation(last);
    std::printf("after 1 s at 90 deg/s: yaw %.3f pitch %.3f roll %.3f (expected 90, 20, 0 +- 0.1)\n",
                static_cast<double>(angles.yaw), static_cast<double>(angles.pitch), static_cast<double>(angles.roll));
    EXPECT_NEAR(angles.yaw, 90.0, 0.1);
    EXPECT_NEAR(angles.pitch, 20.0, 0.1);
    EXPECT_NEAR(angles.roll, 0.0, 0.1);

    // A named device directory works too; a broken channel file is named.
    Result<std::unique_ptr<OrientationSource>> named = openOrientationSource("iio:" + fake.device.string());
    ASSERT_TRUE(named) << named.error();
    std::ofstream(fake.device / "in_accel_y_raw") << "garbage\n";
    Result<Orientation> broken = named.value()->sample(0.0);
    ASSERT_FALSE(broken);
    std::printf("%s\n", broken.error().c_str());
    EXPECT_NE(broken.error().find("in_accel_y_raw"), std::string::npos);
}

TEST(IioOrientation, NoDeviceGivesAClearError) {
    OrientationSourceOptions options;
    options.iioRoot = (fs::path(test::outputPath("scene/iio-missing/x")).parent_path() / "no-such-root").string();
    Result<std::unique_ptr<OrientationSource>> missingRoot = openOrientationSource("iio", options);
    ASSERT_FALSE(missingRoot);
    std::printf("%s\n", missingRoot.error().c_str());
    EXPECT_NE(missingRoot.error().find("no IIO devices"), std::string::npos);
    EXPECT_NE(missingRoot.error().find(options.iioRoot), std::string::npos);

    // A tree with only a light sensor: no accelerometer.
    const fs::path root = fs::path(test::outputPath("scene/iio-light-only/x")).parent_path();
    fs::remove_all(root);
    fs::create_directories(root / "iio:device0");
    std::ofstream(root / "iio:device0" / "in_illuminance_raw") << "5\n";
    options.iioRoot = root.string();
    Result<std::unique_ptr<OrientationSource>> lightOnly = openOrientationSource("iio", options);
    ASSERT_FALSE(lightOnly);
    std::printf("%s\n", lightOnly.error().c_str());
    EXPECT_NE(lightOnly.error().find("no IIO accelerometer"), std::string::npos);

    Result<std::unique_ptr<OrientationSource>> badDevice =
        openOrientationSource("iio:" + (root / "iio:device0").string());
    ASSERT_FALSE(badDevice);
    std::printf("%s\n", badDevice.error().c_str());
    EXPECT_NE(badDevice.error().find("has no accelerometer"), std::string::npos);
}

}  // namespace
}  // namespace glint
