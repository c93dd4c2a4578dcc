#include "lighting/equirect.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>

namespace glint::equirect {
namespace {

constexpr double kPi = std::numbers::pi;

// One output sample of a separable 1D filter: a run of consecutive source indices (before wrapping) and their
// weights, normalised to sum to one.
struct FilterTap {
    int firstSource = 0;
    std::vector<float> weights;
};

int wrapIndex(int index, int size) {
    const int wrapped = index % size;
    return wrapped < 0 ? wrapped + size : wrapped;
}

// Columns span equal longitude, so a shrinking column filter weights each source column by its overlap in u.
std::vector<FilterTap> columnTaps(int sourceWidth, int destinationWidth) {
    std::vector<FilterTap> taps(static_cast<std::size_t>(destinationWidth));
    const double scale = static_cast<double>(sourceWidth) / destinationWidth;
    for (int x = 0; x < destinationWidth; ++x) {
        FilterTap& tap = taps[static_cast<std::size_t>(x)];
        if (destinationWidth < sourceWidth) {
            const double begin = x * scale;
            const double end = (x + 1) * scale;
            tap.firstSource = static_cast<int>(std::floor(begin));
            const int last = std::min(sourceWidth - 1, static_cast<int>(std::ceil(end)) - 1);
            for (int s = tap.firstSource; s <= last; ++s) {
                const double overlap = std::min(end, s + 1.0) - std::max(begin, static_cast<double>(s));
                tap.weights.push_back(static_cast<float>(std::max(0.0, overlap) / scale));
            }
        } else {
            // Bilinear where it grows; u wraps around.
            const double position = (x + 0.5) * scale - 0.5;
            const double first = std::floor(position);
            const auto fraction = static_cast<float>(position - first);
            tap.firstSource = static_cast<int>(first);
            tap.weights = {1.0f - fraction, fraction};
        }
    }
    return taps;
}

// Rows span equal latitude but not equal solid angle: a shrinking row filter weights the overlap of two rows by
// its solid angle, proportional to cos(theta_top) - cos(theta_bottom) of the overlapping band.
std::vector<FilterTap> rowTaps(int sourceHeight, int destinationHeight) {
    std::vector<FilterTap> taps(static_cast<std::size_t>(destinationHeight));
    const double scale = static_cast<double>(sourceHeight) / destinationHeight;
    for (int y = 0; y < destinationHeight; ++y) {
        FilterTap& tap = taps[static_cast<std::size_t>(y)];
        if (destinationHeight < sourceHeight) {
            const double begin = y * scale;
            const double end = (y + 1) * scale;
            tap.firstSource = static_cast<int>(std::floor(begin));
            const int last = std::min(sourceHeight - 1, static_cast<int>(std::ceil(end)) - 1);
            std::vector<double> solidAngles;
            double total = 0.0;
            for (int s = tap.firstSource; s <= last; ++s) {
                const double top = std::max(begin, static_cast<double>(s)) * kPi / sourceHeight;
                const double bottom = std::min(end, s + 1.0) * kPi / sourceHeight;
                const double solidAngle = std::max(0.0, std::cos(top) - std::cos(bottom));
                solidAngles.push_back(solidAngle);
                total += solidAngle;
            }
            for (double solidAngle : solidAngles) {
                tap.weights.push_back(static_cast<float>(total > 0.0 ? solidAngle / total : 0.0));
            }
        } else {
            // Bilinear where it grows; v clamps at the poles.
            const double position = std::clamp((y + 0.5) * scale - 0.5, 0.0, sourceHeight - 1.0);
            const double first = std::min(std::floor(position), sourceHeight - 2.0);
            const auto fraction = static_cast<float>(position - std::max(first, 0.0));
            tap.firstSource = static_cast<int>(std::max(first, 0.0));
            tap.weights = {1.0f - fraction, fraction};
            if (sourceHeight == 1) tap.weights = {1.0f};
        }
    }
    return taps;
}

}  // namespace

glm::vec3 directionFromUv(glm::vec2 uv) {
    const float theta = static_cast<float>(kPi) * uv.y;
    const float phi = 2.0f * static_cast<float>(kPi) * (uv.x - 0.5f);
    const float sinTheta = std::sin(theta);
    return {sinTheta * std::sin(phi), std::cos(theta), -sinTheta * std::cos(phi)};
}

glm::vec2 uvFromDirection(glm::vec3 direction) {
    const float theta = std::acos(std::clamp(direction.y, -1.0f, 1.0f));
    const float phi = std::atan2(direction.x, -direction.z);  // 0 at -z, +pi/2 at +x (CONVENTIONS.md)
    float u = phi / (2.0f * static_cast<float>(kPi)) + 0.5f;
    if (u >= 1.0f) u -= 1.0f;
    if (u < 0.0f) u += 1.0f;
    return {u, theta / static_cast<float>(kPi)};
}

double texelSolidAngle(int y, int width, int height) {
    const double thetaTop = kPi * y / height;
    const double thetaBottom = kPi * (y + 1) / height;
    return (2.0 * kPi / width) * (std::cos(thetaTop) - std::cos(thetaBottom));
}

Tables Tables::build(int width, int height) {
    Tables tables;
    tables.width = width;
    tables.height = height;
    tables.texelDirections.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    tables.rowSolidAngles.resize(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
        tables.rowSolidAngles[static_cast<std::size_t>(y)] = static_cast<float>(texelSolidAngle(y, width, height));
        const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
        for (int x = 0; x < width; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
            tables.texelDirections[static_cast<std::size_t>(y) * width + x] = directionFromUv({u, v});
        }
    }
    return tables;
}

glm::vec3 sampleBilinear(RadianceView map, glm::vec3 direction) {
    if (map.empty()) return glm::vec3(0.0f);
    const glm::vec2 uv = uvFromDirection(glm::normalize(direction));
    const float x = uv.x * static_cast<float>(map.width()) - 0.5f;
    const float y = std::clamp(uv.y * static_cast<float>(map.height()) - 0.5f, 0.0f,
                               static_cast<float>(map.height() - 1));
    const float x0f = std::floor(x);
    const float y0f = std::floor(y);
    const float fx = x - x0f;
    const float fy = y - y0f;
    const int x0 = wrapIndex(static_cast<int>(x0f), map.width());
    const int x1 = wrapIndex(x0 + 1, map.width());
    const int y0 = static_cast<int>(y0f);
    const int y1 = std::min(y0 + 1, map.height() - 1);
    const glm::vec3 top = map.at(x0, y0) * (1.0f - fx) + map.at(x1, y0) * fx;
    const glm::vec3 bottom = map.at(x0, y1) * (1.0f - fx) + map.at(x1, y1) * fx;
    return top * (1.0f - fy) + bottom * fy;
}

void resample(RadianceView source, MutableRadianceView destination) {
    if (destination.empty()) return;
    if (source.empty()) {
        for (int y = 0; y < destination.height(); ++y) std::fill_n(destination.row(y), destination.width(), glm::vec3(0.0f));
        return;
    }
    if (source.width() == destination.width() && source.height() == destination.height()) {
        // The same grid: every overlap is the texel itself (the camera pipeline's map is the mirror's size).
        for (int y = 0; y < destination.height(); ++y) std::copy_n(source.row(y), source.width(), destination.row(y));
        return;
    }
    // Separable: the solid-angle weight of a texel overlap is (overlap in phi) * (overlap in cos theta), so the
    // 2D box filter is a column pass followed by a row pass.
    const std::vector<FilterTap> columns = columnTaps(source.width(), destination.width());
    const std::vector<FilterTap> rows = rowTaps(source.height(), destination.height());

    const int width = destination.width();
    std::vector<glm::vec3> columnPass(static_cast<std::size_t>(width) * static_cast<std::size_t>(source.height()));
    for (int y = 0; y < source.height(); ++y) {
        const glm::vec3* sourceRow = source.row(y);
        glm::vec3* passRow = columnPass.data() + static_cast<std::ptrdiff_t>(y) * width;
        for (int x = 0; x < width; ++x) {
            const FilterTap& tap = columns[static_cast<std::size_t>(x)];
            glm::vec3 sum(0.0f);
            for (std::size_t i = 0; i < tap.weights.size(); ++i) {
                const int s = wrapIndex(tap.firstSource + static_cast<int>(i), source.width());
                sum += sourceRow[s] * tap.weights[i];
            }
            passRow[x] = sum;
        }
    }
    for (int y = 0; y < destination.height(); ++y) {
        const FilterTap& tap = rows[static_cast<std::size_t>(y)];
        glm::vec3* destinationRow = destination.row(y);
        std::fill_n(destinationRow, width, glm::vec3(0.0f));
        for (std::size_t i = 0; i < tap.weights.size(); ++i) {
            const int s = std::min(tap.firstSource + static_cast<int>(i), source.height() - 1);
            const glm::vec3* passRow = columnPass.data() + static_cast<std::ptrdiff_t>(s) * width;
            const float weight = tap.weights[i];
            for (int x = 0; x < width; ++x) destinationRow[x] += passRow[x] * weight;
        }
    }
}

void resampleWithout(RadianceView source, std::span<const glm::ivec2> excluded, MutableRadianceView destination) {
    if (excluded.empty() || destination.empty() || source.empty()) return;
    if (source.width() == destination.width() && source.height() == destination.height()) {
        for (const glm::ivec2 texel : excluded) destination.at(texel.x, texel.y) = glm::vec3(0.0f);
        return;
    }
    const std::vector<FilterTap> columns = columnTaps(source.width(), destination.width());
    const std::vector<FilterTap> rows = rowTaps(source.height(), destination.height());
    // Which destination columns and rows read each source column and row (wrapped and clamped as resample does).
    std::vector<std::vector<int>> columnReaders(static_cast<std::size_t>(source.width()));
    std::vector<std::vector<int>> rowReaders(static_cast<std::size_t>(source.height()));
    for (int x = 0; x < destination.width(); ++x) {
        const FilterTap& tap = columns[static_cast<std::size_t>(x)];
        for (std::size_t i = 0; i < tap.weights.size(); ++i) {
            columnReaders[static_cast<std::size_t>(wrapIndex(tap.firstSource + static_cast<int>(i), source.width()))].push_back(x);
        }
    }
    for (int y = 0; y < destination.height(); ++y) {
        const FilterTap& tap = rows[static_cast<std::size_t>(y)];
        for (std::size_t i = 0; i < tap.weights.size(); ++i) {
            rowReaders[static_cast<std::size_t>(std::min(tap.firstSource + static_cast<int>(i), source.height() - 1))].push_back(y);
        }
    }
    const auto index = [](glm::ivec2 texel, int width) { return static_cast<std::int64_t>(texel.y) * width + texel.x; };
    std::vector<std::int64_t> skipped, touched;
    for (const glm::ivec2 texel : excluded) {
        skipped.push_back(index(texel, source.width()));
        for (int y : rowReaders[static_cast<std::size_t>(texel.y)]) {
            for (int x : columnReaders[static_cast<std::size_t>(texel.x)]) touched.push_back(index({x, y}, destination.width()));
        }
    }
    std::sort(skipped.begin(), skipped.end());
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    // Each touched texel summed as resample sums it (the column pass, then the row pass), the skipped texels left out.
    for (const std::int64_t at : touched) {
        const int x = static_cast<int>(at % destination.width()), y = static_cast<int>(at / destination.width());
        const FilterTap& column = columns[static_cast<std::size_t>(x)];
        const FilterTap& row = rows[static_cast<std::size_t>(y)];
        glm::vec3 sum(0.0f);
        for (std::size_t i = 0; i < row.weights.size(); ++i) {
            const int sy = std::min(row.firstSource + static_cast<int>(i), source.height() - 1);
            glm::vec3 columnSum(0.0f);
            for (std::size_t j = 0; j < column.weights.size(); ++j) {
                const int sx = wrapIndex(column.firstSource + static_cast<int>(j), source.width());
                if (std::binary_search(skipped.begin(), skipped.end(), index({sx, sy}, source.width()))) continue;
                columnSum += source.at(sx, sy) * column.weights[j];
            }
            sum += columnSum * row.weights[i];
        }
        destination.at(x, y) = sum;
    }
}

}  // namespace glint::equirect
