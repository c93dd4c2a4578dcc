// Glint's Radiance decoder against OpenCV's on the same files (the reference: the floats must be identical),
// the EXPOSURE header OpenCV ignores, malformed files as errors, and no file descriptor left open.
#include "io/image_decode.h"
#include "io/src/radiance_decode.h"
#include "fuzz_inputs.h"
#include "test_paths.h"

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>

namespace glint {
namespace {

std::span<const std::uint8_t> bytesOf(const std::string& text) {
    return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// The largest absolute difference between two CV_32FC3 images of one size.
double largestDifference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

cv::Mat openCvDecode(const std::string& bytes) {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    return cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
}

void expectSameAsOpenCv(const std::string& name, const std::string& bytes) {
    SCOPED_TRACE(name);
    const Result<cv::Mat> ours = decodeRadianceHdr(bytesOf(bytes));
    ASSERT_TRUE(ours.ok()) << ours.error();
    const cv::Mat reference = openCvDecode(bytes);
    ASSERT_EQ(reference.type(), CV_32FC3);
    ASSERT_EQ(ours.value().size(), reference.size());
    const double difference = largestDifference(ours.value(), reference);
    std::printf("%-32s %4dx%-4d largest difference from OpenCV %g\n", name.c_str(), reference.cols, reference.rows, difference);
    EXPECT_EQ(difference, 0.0);
}

TEST(RadianceDecode, ShippedProbesAndSeedsDecodeExactlyAsOpenCvDecodesThem) {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("assets/probes"))) {
        if (entry.path().extension() != ".hdr") continue;
        expectSameAsOpenCv(entry.path().filename().string(), readBytes(entry.path()));
        ++files;
    }
    for (const test::FuzzInput& seed : test::fuzzInputs("tests/fuzz/corpus/image")) {
        if (!isRadianceHdr(bytesOf(seed.bytes))) continue;
        expectSameAsOpenCv(seed.name, seed.bytes);
        ++files;
    }
    EXPECT_GE(files, 5);
}

// OpenCV's encoder run-length encodes scanlines of 8 to 32767 pixels and writes narrower ones flat; random
// radiance over a wide range covers every exponent the images hold, and a constant row covers long runs.
TEST(RadianceDecode, FilesOpenCvWritesDecodeExactlyAsOpenCvDecodesThem) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> exponent(-12.0f, 12.0f);
    for (const cv::Size size : {cv::Size(5, 3), cv::Size(8, 2), cv::Size(300, 17)}) {
        cv::Mat image(size, CV_32FC3);
        for (int y = 0; y < image.rows; ++y) {
            for (int x = 0; x < image.cols; ++x) {
                const float base = y == 1 ? 0.75f : std::exp2(exponent(random));
                image.at<cv::Vec3f>(y, x) = {base, y == 1 ? base : base * 0.5f, y == 1 ? base : std::exp2(exponent(random))};
            }
        }
        std::vector<std::uint8_t> encoded;
        ASSERT_TRUE(cv::imencode(".hdr", image, encoded));
        expectSameAsOpenCv("written " + std::to_string(size.width) + "x" + std::to_string(size.height),
                           std::string(encoded.begin(), encoded.end()));
    }
}

TEST(RadianceDecode, ExposureHeadersDivideTheValues) {
    std::string bytes = readBytes(test::sourcePath("tests/fuzz/corpus/image/radiance-rle-8x4.hdr"));
    const cv::Mat plain = decodeRadianceHdr(bytesOf(bytes)).value();
    const std::size_t format = bytes.find("FORMAT=");
    ASSERT_NE(format, std::string::npos);
    bytes.insert(format, "EXPOSURE=2\nEXPOSURE=4.0\n");
    const Result<cv::Mat> exposed = decodeRadianceHdr(bytesOf(bytes));
    ASSERT_TRUE(exposed.ok()) << exposed.error();
    const double difference = largestDifference(exposed.value() * 8.0, plain);
    std::printf("EXPOSURE=2 and 4: values x 8 differ from the plain file's by %g\n", difference);
    EXPECT_EQ(difference, 0.0);
}

TEST(RadianceDecode, MalformedFilesAreErrorsThatSayWhatIsWrong) {
    const std::string good = readBytes(test::sourcePath("tests/fuzz/corpus/image/radiance-rle-8x4.hdr"));
    const auto expectError = [](const std::string& bytes, const std::string& reason) {
        SCOPED_TRACE(reason);
        const Result<cv::Mat> decoded = decodeRadianceHdr(bytesOf(bytes));
        ASSERT_FALSE(decoded.ok());
        std::printf("%s\n", decoded.error().c_str());
        EXPECT_NE(decoded.error().find(reason), std::string::npos);
    };
    expectError(good.substr(0, good.size() - 5), "ends early");
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n\1\1\1\1", "not 32-bit_rle_rgbe");
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 1 +X 1\n\1\1\1\1", "other orientations are not read");
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 60000 +X 60000\n\2\2\0\0", "too short for its 60000x60000");
    expectError("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", "has no end");
    expectError("#?RADIANCE\nEXPOSURE=-1\n\n-Y 1 +X 1\n\1\1\1\1", "not a positive number");
    std::string wrongWidth = good;
    const std::size_t pixels = wrongWidth.find("+X 8\n") + 5;
    wrongWidth[pixels + 3] = 9;
    expectError(wrongWidth, "claims 9 pixels, expected 8");
}

int openFileDescriptors() {
    int count = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) ++count;
    return count;
}

// OpenCV's decoder leaked a descriptor on each of these (found by fuzzing); Glint's reads them from memory.
TEST(RadianceDecode, MalformedFilesLeaveNoFileOpen) {
    const std::vector<std::string> names = {"radiance-header-malformed.hdr", "radiance-run-length-malformed.hdr"};
    const int before = openFileDescriptors();
    for (const std::string& name : names) {
        const std::string bytes = readBytes(test::sourcePath("tests/fuzz/regressions/image/" + name));
        for (int i = 0; i < 50; ++i) EXPECT_FALSE(decodeImageBytes(bytesOf(bytes), cv::IMREAD_UNCHANGED).ok()) << name;
    }
    EXPECT_EQ(openFileDescriptors(), before);
}

// OpenCV hands bytes it does not recognise to every decoder it has; GDCM took seconds to refuse this DICOM file.
TEST(RadianceDecode, FormatsGlintDoesNotReadAreRefusedBeforeOpenCvSeesThem) {
    const std::string dicom = readBytes(test::sourcePath("tests/fuzz/regressions/image/dicom-slow-to-refuse.dcm"));
    const auto start = std::chrono::steady_clock::now();
    const Result<cv::Mat> decoded = decodeImageBytes(bytesOf(dicom), cv::IMREAD_UNCHANGED);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(decoded.ok());
    std::printf("%s (after %.6f s)\n", decoded.error().c_str(), seconds);
    EXPECT_NE(decoded.error().find("not a PNG, JPEG, OpenEXR or Radiance HDR file"), std::string::npos);
    EXPECT_FALSE(decodeImageBytes(bytesOf(std::string("BM\x36\0\0\0", 6)), cv::IMREAD_UNCHANGED).ok());
    // An OpenEXR signature with "DICM" at byte 128: OpenCV would give it to GDCM, which aborts (found by fuzzing).
    const std::string exr = readBytes(test::sourcePath("tests/fuzz/regressions/image/exr-with-a-dicom-signature.exr"));
    const Result<cv::Mat> claimed = decodeImageBytes(bytesOf(exr), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(claimed.ok());
    std::printf("%s\n", claimed.error().c_str());
    EXPECT_NE(claimed.error().find("DICOM or DTED signature"), std::string::npos);
}

}  // namespace
}  // namespace glint
