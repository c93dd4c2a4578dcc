#pragma once
// The camera response and the linearise stage: 8-bit codes -> linear light through the inverse response curve
// (seed section 4.4: "the images are converted ... to lighting data by applying the inverse camera curve").
#include <glint/Image.h>
#include <glint/Result.h>

#include <array>
#include <span>
#include <string>

namespace glint::camera {

inline constexpr int kCodes = 256;

// The inverse response per channel (R, G, B): code -> relative linear exposure, normalised so that code 255
// maps to 1 and non-decreasing. Built once per configuration; a lookup is one table read.
class InverseResponse {
public:
    // The sRGB transfer function (IEC 61966-2-1), the default when no calibration exists (CONVENTIONS.md).
    static InverseResponse srgb();
    // A pure power law code^gamma (gamma 2.2 is a common uncalibrated guess).
    static InverseResponse gamma(double exponent);
    // From a table of 256 values per channel, channel-major (R then G then B), or 256 values shared by all three.
    // Rejects NaN, negatives, a decreasing table or a zero top code; the table is rescaled so code 255 -> 1.
    static Result<InverseResponse> fromTable(std::span<const float> values, std::string name);

    float linear(int channel, int code) const { return tables_[static_cast<std::size_t>(channel)][static_cast<std::size_t>(code)]; }
    const std::array<float, kCodes>& channel(int channel) const { return tables_[static_cast<std::size_t>(channel)]; }
    // "srgb", "gamma 2.2" or the profile it came from.
    const std::string& name() const { return name_; }

private:
    std::array<std::array<float, kCodes>, 3> tables_{};
    std::string name_;
};

// "srgb", "gamma:2.2" or the path of a profile written by `glint calibrate` (saveResponseProfile).
Result<InverseResponse> responseFromSpec(const std::string& spec);

// A camera profile file (YAML as cv::FileStorage writes it, or JSON): the inverse response as a 256x3 float matrix
// "inverse_response" (columns R, G, B) plus how it was made. The error names the file and the field.
struct ResponseProfile {
    InverseResponse response;
    std::string camera;  // which camera of the rig it was recovered from
    std::string method;  // "debevec-malik"
};
Result<ResponseProfile> loadResponseProfile(const std::string& path);
// The same from the file's text, which is how loadResponseProfile reads it; `name` stands for the file in errors.
Result<ResponseProfile> parseResponseProfile(const std::string& text, const std::string& name);
// Writes YAML, or JSON when the path ends in .json; other extensions (.xml among them) are refused, since profiles
// are read as YAML only.
Result<bool> saveResponseProfile(const std::string& path, const ResponseProfile& profile);

// Linearise stage: relative linear exposure per pixel (alpha ignored). `out` must have the frame's size.
void linearise(ImageView<const Rgba8> frame, const InverseResponse& response, MutableRadianceView out);

}  // namespace glint::camera
