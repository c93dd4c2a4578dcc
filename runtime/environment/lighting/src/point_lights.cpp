#include "lighting/point_lights.h"

#include "lighting/equirect.h"
#include "lighting/float_lanes.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glint {
namespace {

constexpr double kPi = std::numbers::pi;

float luminance(glm::vec3 rgb) { return 0.2126f * rgb.r + 0.7152f * rgb.g + 0.0722f * rgb.b; }

struct BrightTexel {
    float luminance;
    int x, y;
};

struct MapSums {
    double luminance = 0.0;  // integral over the sphere
    float peakChannel = 0.0f;
};

// The loop runs over a row's floats in runs of eight texels, six vectors of four floats with their own sums and
// maxima (lane j of vector k holds channel (4 k + j) % 3), so that one pass of a 256x128 map costs a few
// microseconds; left to the vectoriser, the loop stayed scalar and took ten times as long. `rowPeaks` gets the
// largest channel of each row.
MapSums sumsOf(RadianceView map, std::vector<float>& rowPeaks) {
    constexpr int kVectors = 6, kRun = 4 * kVectors;
    rowPeaks.clear();
    MapSums sums;
    const int floatsPerRow = 3 * map.width();
    for (int y = 0; y < map.height(); ++y) {
        const float* values = &map.row(y)->x;
        Lanes4 runSums[kVectors] = {}, runPeaks[kVectors] = {};
        int i = 0;
        for (; i + kRun <= floatsPerRow; i += kRun) {
#pragma GCC unroll 6
            for (int k = 0; k < kVectors; ++k) {
                const Lanes4 v = loadFloats<Lanes4>(values + i + 4 * k);
                runSums[k] += v;
                runPeaks[k] = runPeaks[k] > v ? runPeaks[k] : v;
            }
        }
        glm::dvec3 channels(0.0);
        float peak = 0.0f;
        for (int k = 0; k < kVectors; ++k) {
            for (int j = 0; j < 4; ++j) {
                channels[(4 * k + j) % 3] += runSums[k][j];
                peak = std::max(peak, runPeaks[k][j]);
            }
        }
        for (; i < floatsPerRow; ++i) {
            channels[i % 3] += values[i];
            peak = std::max(peak, values[i]);
        }
        rowPeaks.push_back(peak);
        sums.peakChannel = std::max(sums.peakChannel, peak);
        sums.luminance += (0.2126 * channels.r + 0.7152 * channels.g + 0.0722 * channels.b) *
                          equirect::texelSolidAngle(y, map.width(), map.height());
    }
    return sums;
}

// Assigns each texel, brightest first, to the first cluster whose first member lies within `radius`, or starts a
// cluster; false when that takes more than kMaxLights.
bool clusterWithin(const std::vector<glm::dvec3>& directions, double radius, std::vector<int>& clusterOf,
                   std::vector<glm::dvec3>& seeds) {
    seeds.clear();
    const double cosRadius = std::cos(radius);
    for (std::size_t i = 0; i < directions.size(); ++i) {
        std::size_t home = 0;
        while (home < seeds.size() && glm::dot(seeds[home], directions[i]) < cosRadius) ++home;
        if (home == seeds.size()) {
            if (seeds.size() == static_cast<std::size_t>(kMaxLights)) return false;
            seeds.push_back(directions[i]);
        }
        clusterOf[i] = static_cast<int>(home);
    }
    return true;
}

}  // namespace

PointLights takePointLights(RadianceView map) {
    PointLights lights;
    if (map.empty()) return lights;
    thread_local std::vector<float> rowPeaks;  // per thread, so that a bake of a camera map allocates nothing here
    const MapSums sums = sumsOf(map, rowPeaks);
    const double threshold = kLightBrightness * sums.luminance / (4.0 * kPi);
    // A texel's luminance is at most its largest channel: most maps (every camera map, whose radiance is
    // clipped) end here.
    if (!(threshold > 0.0) || sums.peakChannel <= threshold) return lights;

    std::vector<BrightTexel> bright;
    for (int y = 0; y < map.height(); ++y) {
        if (rowPeaks[static_cast<std::size_t>(y)] <= threshold) continue;
        const glm::vec3* row = map.row(y);
        for (int x = 0; x < map.width(); ++x) {
            const float value = luminance(row[x]);
            if (value > threshold) bright.push_back({value, x, y});
        }
    }
    // Brightest first, ties in texel order, so that the clusters do not depend on the sort's implementation.
    const auto brighter = [](const BrightTexel& a, const BrightTexel& b) {
        return a.luminance != b.luminance ? a.luminance > b.luminance : (a.y != b.y ? a.y < b.y : a.x < b.x);
    };
    if (bright.size() > static_cast<std::size_t>(kMaxBrightTexels)) {
        std::nth_element(bright.begin(), bright.begin() + kMaxBrightTexels, bright.end(), brighter);
        bright.resize(kMaxBrightTexels);
    }
    std::sort(bright.begin(), bright.end(), brighter);
    std::vector<glm::dvec3> directions, powers;
    for (const BrightTexel& texel : bright) {
        // The texel centre (CONVENTIONS.md), in double.
        const double theta = kPi * (texel.y + 0.5) / map.height();
        const double phi = 2.0 * kPi * ((texel.x + 0.5) / map.width() - 0.5);
        directions.emplace_back(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
        powers.push_back(glm::dvec3(map.at(texel.x, texel.y)) * equirect::texelSolidAngle(texel.y, map.width(), map.height()));
    }

    // Every texel its own light where they fit (radius 0 merges only equal directions); else the smallest radius,
    // doubling from a quarter of a degree, at which they fit.
    std::vector<int> clusterOf(bright.size());
    std::vector<glm::dvec3> seeds;
    bool fits = clusterWithin(directions, 0.0, clusterOf, seeds);
    for (double radius = 0.25 * kPi / 180.0; !fits && radius <= kMaxClusterRadius; radius *= 2.0) {
        fits = clusterWithin(directions, radius, clusterOf, seeds);
    }
    if (!fits) return lights;  // a bright area too wide for kMaxLights lights: the filters sum it with the rest

    // The members of each cluster stored together, and the cluster's sums.
    std::vector<std::vector<std::size_t>> members(seeds.size());
    for (std::size_t i = 0; i < bright.size(); ++i) members[static_cast<std::size_t>(clusterOf[i])].push_back(i);
    for (const std::vector<std::size_t>& cluster : members) {
        PointLight light;
        light.firstMember = static_cast<int>(lights.memberDirections.size());
        light.memberCount = static_cast<int>(cluster.size());
        glm::dvec3 weighted(0.0), power(0.0);
        std::array<glm::dvec3, 3> moment{};
        for (std::size_t i : cluster) {
            weighted += static_cast<double>(luminance(glm::vec3(powers[i]))) * directions[i];
            power += powers[i];
            for (int c = 0; c < 3; ++c) moment[static_cast<std::size_t>(c)] += powers[i][c] * directions[i];
            lights.memberDirections.push_back(glm::vec3(directions[i]));
            lights.memberPower.push_back(glm::vec3(powers[i]));
        }
        const glm::dvec3 direction = glm::normalize(weighted);
        double cosRadius = 1.0;
        for (std::size_t i : cluster) cosRadius = std::min(cosRadius, glm::dot(direction, directions[i]));
        light.direction = glm::vec3(direction);
        light.power = glm::vec3(power);
        for (std::size_t c = 0; c < 3; ++c) light.moment[c] = glm::vec3(moment[c]);
        // Rounded up by a little, so that a member exactly on the edge counts as inside.
        light.sinRadius = static_cast<float>(std::sqrt(std::max(0.0, 1.0 - cosRadius * cosRadius)) + 1e-6);
        lights.lights.push_back(light);
    }

    for (const BrightTexel& texel : bright) lights.texels.emplace_back(texel.x, texel.y);
    return lights;
}

void resampleWithoutLights(RadianceView map, const PointLights& lights, MutableRadianceView destination) {
    equirect::resample(map, destination);
    if (!lights.empty()) equirect::resampleWithout(map, lights.texels, destination);
}

RadianceView withoutLights(RadianceView map, const PointLights& lights, RadianceImage& storage) {
    if (lights.empty()) return map;
    storage = RadianceImage(map.width(), map.height());
    resampleWithoutLights(map, lights, storage.view());
    return storage.view();
}

}  // namespace glint
