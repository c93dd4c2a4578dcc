#include "lighting/map_preview.h"

#include <glint/Color.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace glint {
namespace {

constexpr int kGap = 2;
constexpr Rgba8 kBacking{12, 12, 14, 255};

std::uint8_t encode(float linear) {
    const float mapped = linear / (1.0f + linear);  // Reinhard: every level's highlights stay visible
    return static_cast<std::uint8_t>(std::lround(std::clamp(linearToSrgb(mapped), 0.0f, 1.0f) * 255.0f));
}

// Box-filters `map` down (or repeats texels up) into the thumbnail at (left, top).
void drawThumbnail(const RadianceImage& map, int left, int top, int width, int height, Rgba8Image& out) {
    for (int y = 0; y < height; ++y) {
        const int y0 = y * map.height() / height, y1 = std::max(y0 + 1, (y + 1) * map.height() / height);
        for (int x = 0; x < width; ++x) {
            const int x0 = x * map.width() / width, x1 = std::max(x0 + 1, (x + 1) * map.width() / width);
            glm::vec3 sum(0.0f);
            for (int sy = y0; sy < y1; ++sy) {
                for (int sx = x0; sx < x1; ++sx) sum += map.at(sx, sy);
            }
            const glm::vec3 mean = sum / static_cast<float>((y1 - y0) * (x1 - x0));
            out.at(left + x, top + y) = Rgba8{encode(mean.r), encode(mean.g), encode(mean.b), 255};
        }
    }
}

std::vector<const RadianceImage*> shownMaps(const EnvironmentMaps& maps) {
    std::vector<const RadianceImage*> shown;
    for (const RadianceImage& level : maps.specular) shown.push_back(&level);
    shown.push_back(&maps.diffuse);
    return shown;
}

// Point-samples an 8-bit frame into the thumbnail at (left, top).
void drawFrame(const Rgba8Image& frame, int left, int top, int width, int height, Rgba8Image& out) {
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            Rgba8 p = frame.at(x * frame.width() / width, y * frame.height() / height);
            p.a = 255;
            out.at(left + x, top + y) = p;
        }
    }
}

}  // namespace

Rgba8Image previewMaps(const EnvironmentMaps& maps, int thumbnailHeight) {
    const std::vector<const RadianceImage*> shown = shownMaps(maps);
    const int thumbnailWidth = 2 * thumbnailHeight;
    const int count = static_cast<int>(shown.size());
    const int frameHeight = 2 * thumbnailHeight;
    std::vector<int> frameWidths;
    int framesWidth = kGap;
    for (const Rgba8Image& frame : maps.cameraInputs) {
        frameWidths.push_back(frame.empty() ? 0 : std::max(1, frame.width() * frameHeight / frame.height()));
        framesWidth += frameWidths.back() + kGap;
    }
    const int framesRow = maps.cameraInputs.empty() ? 0 : frameHeight + kGap;
    Rgba8Image out(std::max(kGap + count * (thumbnailWidth + kGap), framesWidth), framesRow + thumbnailHeight + 2 * kGap);
    std::fill(out.data(), out.data() + static_cast<std::size_t>(out.width()) * static_cast<std::size_t>(out.height()),
              kBacking);
    int left = kGap;
    for (std::size_t i = 0; i < maps.cameraInputs.size(); ++i) {
        if (frameWidths[i] > 0) drawFrame(maps.cameraInputs[i], left, kGap, frameWidths[i], frameHeight, out);
        left += frameWidths[i] + kGap;
    }
    for (int i = 0; i < count; ++i) {
        if (shown[static_cast<std::size_t>(i)]->empty()) continue;
        drawThumbnail(*shown[static_cast<std::size_t>(i)], kGap + i * (thumbnailWidth + kGap), framesRow + kGap,
                      thumbnailWidth, thumbnailHeight, out);
    }
    return out;
}

std::string previewCaption(const EnvironmentMaps& maps) {
    std::string caption = "maps: reflection " + std::to_string(maps.reflection().width()) + "x" +
                          std::to_string(maps.reflection().height());
    if (maps.specular.size() > 1) caption += " | specular 1.." + std::to_string(maps.specular.size() - 1);
    caption += " | diffuse " + std::to_string(maps.diffuse.width()) + "x" + std::to_string(maps.diffuse.height());
    if (!maps.cameraInputs.empty()) {
        caption += " | above: " + std::to_string(maps.cameraInputs.size()) + " exposures, front, back";
    }
    return caption;
}

}  // namespace glint
