#include "lighting/diffuse_map.h"

#include "lighting/equirect.h"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

struct Angles {
    std::vector<double> cosine;
    std::vector<double> sine;
};

// Longitudes phi = 2 pi (u - 0.5) of the column centres of a map `width` wide (CONVENTIONS.md).
Angles columnLongitudes(int width) {
    Angles angles;
    for (int x = 0; x < width; ++x) {
        const double phi = 2.0 * kPi * ((x + 0.5) / width - 0.5);
        angles.cosine.push_back(std::cos(phi));
        angles.sine.push_back(std::sin(phi));
    }
    return angles;
}

// Colatitudes theta = pi v of the row centres of a map `height` tall.
Angles rowColatitudes(int height) {
    Angles angles;
    for (int y = 0; y < height; ++y) {
        const double theta = kPi * (y + 0.5) / height;
        angles.cosine.push_back(std::cos(theta));
        angles.sine.push_back(std::sin(theta));
    }
    return angles;
}

// Running sums over one source row of L, L cos(phi) and L sin(phi), so that the sum over any run of columns
// costs two lookups.
struct RowPrefixSums {
    std::vector<glm::dvec3> radiance;
    std::vector<glm::dvec3> radianceCos;
    std::vector<glm::dvec3> radianceSin;

    void build(const glm::vec3* row, int width, const Angles& longitudes) {
        radiance.assign(static_cast<std::size_t>(width) + 1, glm::dvec3(0.0));
        radianceCos.assign(static_cast<std::size_t>(width) + 1, glm::dvec3(0.0));
        radianceSin.assign(static_cast<std::size_t>(width) + 1, glm::dvec3(0.0));
        for (std::size_t x = 0; x < static_cast<std::size_t>(width); ++x) {
            const glm::dvec3 value(row[x]);
            radiance[x + 1] = radiance[x] + value;
            radianceCos[x + 1] = radianceCos[x] + value * longitudes.cosine[x];
            radianceSin[x + 1] = radianceSin[x] + value * longitudes.sine[x];
        }
    }

    // Sum over the `count` columns starting at `first` (any integer; the row wraps), count in [0, width].
    static glm::dvec3 window(const std::vector<glm::dvec3>& prefix, int first, int count) {
        const int width = static_cast<int>(prefix.size()) - 1;
        int start = first % width;
        if (start < 0) start += width;
        if (start + count <= width) return prefix[static_cast<std::size_t>(start + count)] - prefix[static_cast<std::size_t>(start)];
        return (prefix[static_cast<std::size_t>(width)] - prefix[static_cast<std::size_t>(start)]) +
               prefix[static_cast<std::size_t>(start + count - width)];
    }
};

}  // namespace

// For output texel n = (theta_o, phi_o) and a source texel l = (theta_s, phi_s),
//   n.l = a cos(phi_o - phi_s) + b,  a = sin(theta_o) sin(theta_s),  b = cos(theta_o) cos(theta_s),
// and n.l > 0 exactly on the run of columns |phi_o - phi_s| < acos(-b / a). On that run the clamped cosine is
// linear in (1, cos phi_s, sin phi_s):
//   sum L max(0, n.l) = a (cos phi_o * S[L cos phi] + sin phi_o * S[L sin phi]) + b * S[L],
// so with running sums per source row every (output texel, source row) pair costs O(1). The result equals the
// brute-force texel sum (same texel-centre directions, same solid angles), in O(H_s W_s + H_o H_s W_o) instead
// of O(H_o W_o H_s W_s).
void convolveDiffuse(RadianceView source, MutableRadianceView diffuse) {
    if (diffuse.empty()) return;
    const int outWidth = diffuse.width();
    const int outHeight = diffuse.height();
    std::vector<glm::dvec3> irradianceOverPi(static_cast<std::size_t>(outWidth) * static_cast<std::size_t>(outHeight),
                                             glm::dvec3(0.0));
    if (!source.empty()) {
        const int sourceWidth = source.width();
        const Angles sourceLongitudes = columnLongitudes(sourceWidth);
        const Angles sourceColatitudes = rowColatitudes(source.height());
        const Angles outLongitudes = columnLongitudes(outWidth);
        const Angles outColatitudes = rowColatitudes(outHeight);
        // Output column centres in source column units, for the run bounds.
        std::vector<double> outCentreInSourceColumns;
        for (int x = 0; x < outWidth; ++x) {
            outCentreInSourceColumns.push_back((x + 0.5) * sourceWidth / outWidth - 0.5);
        }

        RowPrefixSums sums;
        for (int sy = 0; sy < source.height(); ++sy) {
            sums.build(source.row(sy), sourceWidth, sourceLongitudes);
            const glm::dvec3 rowRadiance = sums.radiance.back();
            const glm::dvec3 rowRadianceCos = sums.radianceCos.back();
            const glm::dvec3 rowRadianceSin = sums.radianceSin.back();
            const double weight = equirect::texelSolidAngle(sy, sourceWidth, source.height()) / kPi;
            const double sinThetaS = sourceColatitudes.sine[static_cast<std::size_t>(sy)];
            const double cosThetaS = sourceColatitudes.cosine[static_cast<std::size_t>(sy)];

            for (int oy = 0; oy < outHeight; ++oy) {
                const double a = outColatitudes.sine[static_cast<std::size_t>(oy)] * sinThetaS;
                const double b = outColatitudes.cosine[static_cast<std::size_t>(oy)] * cosThetaS;
                glm::dvec3* out = irradianceOverPi.data() + static_cast<std::ptrdiff_t>(oy) * outWidth;
                if (b >= a) {  // n.l >= 0 on the whole row: no clamp, whole-row sums
                    for (int x = 0; x < outWidth; ++x) {
                        const double cosPhiO = outLongitudes.cosine[static_cast<std::size_t>(x)];
                        const double sinPhiO = outLongitudes.sine[static_cast<std::size_t>(x)];
                        out[x] += weight * (a * (cosPhiO * rowRadianceCos + sinPhiO * rowRadianceSin) + b * rowRadiance);
                    }
                    continue;
                }
                if (-b >= a) continue;  // n.l <= 0 on the whole row
                const double halfRunColumns = std::acos(-b / a) * sourceWidth / (2.0 * kPi);
                for (int x = 0; x < outWidth; ++x) {
                    const double centre = outCentreInSourceColumns[static_cast<std::size_t>(x)];
                    // Columns s with |centre - s| < halfRunColumns.
                    const int first = static_cast<int>(std::floor(centre - halfRunColumns)) + 1;
                    const int last = static_cast<int>(std::ceil(centre + halfRunColumns)) - 1;
                    const int count = std::min(last - first + 1, sourceWidth);
                    if (count <= 0) continue;
                    const double cosPhiO = outLongitudes.cosine[static_cast<std::size_t>(x)];
                    const double sinPhiO = outLongitudes.sine[static_cast<std::size_t>(x)];
                    const glm::dvec3 s0 = RowPrefixSums::window(sums.radiance, first, count);
                    const glm::dvec3 sc = RowPrefixSums::window(sums.radianceCos, first, count);
                    const glm::dvec3 ss = RowPrefixSums::window(sums.radianceSin, first, count);
                    out[x] += weight * (a * (cosPhiO * sc + sinPhiO * ss) + b * s0);
                }
            }
        }
    }
    for (int y = 0; y < outHeight; ++y) {
        glm::vec3* row = diffuse.row(y);
        const glm::dvec3* sum = irradianceOverPi.data() + static_cast<std::ptrdiff_t>(y) * outWidth;
        // Rounding can leave -1e-17 where every term is zero; radiance is never negative.
        for (int x = 0; x < outWidth; ++x) row[x] = glm::max(glm::vec3(sum[x]), glm::vec3(0.0f));
    }
}

void diffuseFromSh9(const SphericalHarmonics9& sh9, MutableRadianceView diffuse) {
    const equirect::Tables tables = equirect::Tables::build(diffuse.width(), diffuse.height());
    const float inversePi = static_cast<float>(1.0 / kPi);
    for (int y = 0; y < diffuse.height(); ++y) {
        glm::vec3* row = diffuse.row(y);
        const glm::vec3* directions = tables.texelDirections.data() + static_cast<std::ptrdiff_t>(y) * diffuse.width();
        for (int x = 0; x < diffuse.width(); ++x) {
            row[x] = glm::max(sh9.irradiance(directions[x]) * inversePi, glm::vec3(0.0f));
        }
    }
}

// Thesis section 4.2. The 8x8 resize uses the solid-angle box filter (CONVENTIONS.md: no plain texel counts);
// the 2x2 box covers texels (x-1 .. x, y-1 .. y) as OpenCV's blur with its default anchor does, which shifts the
// result by half a coarse texel, as in the seed. The stretch back is bilinear in the equirect layout.
void seedApproxDiffuse(RadianceView source, MutableRadianceView diffuse) {
    constexpr int kCoarse = 8;
    RadianceImage coarse(kCoarse, kCoarse);
    equirect::resample(source, coarse.view());
    RadianceImage blurred(kCoarse, kCoarse);
    for (int y = 0; y < kCoarse; ++y) {
        const int above = std::max(y - 1, 0);
        for (int x = 0; x < kCoarse; ++x) {
            const int left = (x + kCoarse - 1) % kCoarse;
            blurred.at(x, y) = 0.25f * (coarse.at(x, y) + coarse.at(left, y) + coarse.at(x, above) + coarse.at(left, above));
        }
    }
    const equirect::Tables tables = equirect::Tables::build(diffuse.width(), diffuse.height());
    for (int y = 0; y < diffuse.height(); ++y) {
        glm::vec3* row = diffuse.row(y);
        const glm::vec3* directions = tables.texelDirections.data() + static_cast<std::ptrdiff_t>(y) * diffuse.width();
        for (int x = 0; x < diffuse.width(); ++x) row[x] = equirect::sampleBilinear(blurred.view(), directions[x]);
    }
}

}  // namespace glint
