#pragma once
// A forward camera model for the pipeline tests, written independently of the stages it checks: scene radiance
// -> exposure -> noise -> clipping -> response curve -> 8-bit code.
#include <glint/Image.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace glint::testing {

inline double srgbEncode(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}
inline double srgbDecode(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}
// A film-like S-curve that no power law fits: what a calibration has to recover.
inline double filmEncode(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    const double toe = std::pow(linear, 0.45);
    return std::clamp(toe + 0.08 * std::sin(2.0 * 3.14159265358979 * toe) * (1.0 - toe), 0.0, 1.0);
}

struct SensorModel {
    std::function<double(double)> encode = srgbEncode;  // linear signal in [0, 1] -> encoded [0, 1]
    double readNoise = 0.0;                             // standard deviation, in full-scale units
    double fullWellElectrons = 0.0;                     // shot noise; 0 turns it off
};

inline unsigned char quantise(double encoded) {
    return static_cast<unsigned char>(std::clamp(std::lround(encoded * 255.0), 0L, 255L));
}

inline Rgba8Image expose(RadianceView scene, double seconds, const SensorModel& sensor, std::mt19937& random) {
    Rgba8Image frame(scene.width(), scene.height());
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int y = 0; y < scene.height(); ++y) {
        for (int x = 0; x < scene.width(); ++x) {
            unsigned char codes[3];
            for (int c = 0; c < 3; ++c) {
                double signal = static_cast<double>(scene.at(x, y)[c]) * seconds;
                double variance = sensor.readNoise * sensor.readNoise;
                if (sensor.fullWellElectrons > 0.0) variance += std::max(signal, 0.0) / sensor.fullWellElectrons;
                if (variance > 0.0) signal += std::sqrt(variance) * gauss(random);
                codes[c] = quantise(sensor.encode(std::clamp(signal, 0.0, 1.0)));
            }
            frame.at(x, y) = {codes[0], codes[1], codes[2], 255};
        }
    }
    return frame;
}

}  // namespace glint::testing
