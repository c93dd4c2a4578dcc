#include "bloom.h"

#include "rect_merge.h"

#include <algorithm>
#include <cmath>

namespace glint::gl {
namespace {

constexpr float kThreshold = 1.0f;  // radiance above which a pixel glows

using Parts = std::optional<std::vector<WindowRect>>;  // of a level's texels; none: all of them

// The texels of `target` that read any of `changed`'s texels of `source`, when each target texel reads taps
// up to `radius` source texels from its centre, (t + 1/2) * source / target in source texels. A bilinear tap
// at x touches the texels whose centres lie within one texel of it, so texel i is read by the targets whose
// centre c has c - radius - 1.5 < i < c + radius + 0.5. Exact in the mapping, so sizes that do not divide (a
// quarter of an odd width) are covered too; the rounding gives a texel of slack on each side. Clamped to the
// target.
WindowRect reached(WindowRect changed, PixelSize source, PixelSize target, double radius) {
    const auto first = [radius](int a, int sourceSize, int targetSize) {
        const double scale = static_cast<double>(sourceSize) / targetSize;
        return std::max(static_cast<int>(std::floor((a - radius - 0.5) / scale - 0.5)), 0);
    };
    const auto end = [radius](int b, int sourceSize, int targetSize) {
        const double scale = static_cast<double>(sourceSize) / targetSize;
        return std::min(static_cast<int>(std::ceil((b + radius + 0.5) / scale - 0.5)) + 1, targetSize);
    };
    const int x0 = first(changed.x, source.width, target.width), y0 = first(changed.y, source.height, target.height);
    const int x1 = end(changed.x + changed.width, source.width, target.width);
    const int y1 = end(changed.y + changed.height, source.height, target.height);
    return {x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
}

// Each part's reach, merged where they overlap; none for none.
Parts reachedAll(const Parts& parts, PixelSize source, PixelSize target, double radius) {
    if (!parts) return std::nullopt;
    std::vector<WindowRect> out;
    for (const WindowRect& part : *parts) out.push_back(reached(part, source, target, radius));
    mergeNearRects(out, 0);
    return out;
}

void setSourceAndTarget(const Program& p, const ColorTarget& source, const ColorTarget& target) {
    target.bind();
    bindPassSource(p, source);
    glUniform2f(p.uniform("uTargetSize"), static_cast<float>(target.size().width),
                static_cast<float>(target.size().height));
}

}  // namespace

Result<std::unique_ptr<Bloom>> Bloom::create() {
    auto bloom = std::unique_ptr<Bloom>(new Bloom());
    const std::pair<Program*, const char*> programs[] = {{&bloom->prefilter_, "bloom_prefilter.frag.glsl"},
                                                          {&bloom->down_, "bloom_downsample.frag.glsl"},
                                                          {&bloom->up_, "bloom_upsample.frag.glsl"}};
    for (const auto& [program, fragment] : programs) {
        Result<Program> built = buildProgram("fullscreen.vert.glsl", fragment);
        if (!built) return Error{built.error()};
        *program = std::move(built).value();
    }
    return bloom;
}

Result<std::optional<std::vector<WindowRect>>> Bloom::draw(const ColorTarget& scene, const Parts& changed) {
    const PixelSize frame = scene.size();
    Parts sceneChanged = changed;
    PixelSize level{(frame.width + 3) / 4, (frame.height + 3) / 4};  // quarter resolution
    for (int i = 0; i < kLevels; ++i) {
        // A level allocated anew holds nothing of the last draw: draw everything.
        if (!(levels_[i].size() == level)) sceneChanged.reset();
        if (!levels_[i].ensure(level) || (i < kLevels - 1 && !sums_[i].ensure(level))) {
            return Error{"the RGBA16F bloom targets are incomplete"};
        }
        level = {std::max(level.width / 2, 1), std::max(level.height / 2, 1)};
    }
    glDisable(GL_BLEND);
    // Where each level, and each sum, may differ from the last draw.
    std::array<Parts, kLevels> levelChanged, sumChanged;

    // Down: threshold straight into quarter resolution (four taps a texel either side of each texel's centre),
    // then halve three more times (the 13-tap filter reads two texels either side).
    glUseProgram(prefilter_.name());
    setSourceAndTarget(prefilter_, scene, levels_[0]);
    glUniform1f(prefilter_.uniform("uThreshold"), kThreshold);
    levelChanged[0] = reachedAll(sceneChanged, frame, levels_[0].size(), 1.0);
    drawFullscreenInside(levelChanged[0]);
    glUseProgram(down_.name());
    for (int i = 1; i < kLevels; ++i) {
        setSourceAndTarget(down_, levels_[i - 1], levels_[i]);
        levelChanged[i] = reachedAll(levelChanged[i - 1], levels_[i - 1].size(), levels_[i].size(), 2.0);
        drawFullscreenInside(levelChanged[i]);
    }
    // Up: each sum is its level plus the tent of the sum below it (the smallest level is its own sum).
    glUseProgram(up_.name());
    sumChanged[kLevels - 1] = levelChanged[kLevels - 1];
    for (int i = kLevels - 2; i >= 0; --i) {
        const ColorTarget& below = i + 1 == kLevels - 1 ? levels_[i + 1] : sums_[i + 1];
        setSourceAndTarget(up_, below, sums_[i]);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, levels_[i].texture());
        glUniform1i(up_.uniform("uLevel"), 1);
        glActiveTexture(GL_TEXTURE0);
        sumChanged[i] = reachedAll(sumChanged[i + 1], below.size(), sums_[i].size(), 0.5);
        if (sumChanged[i]) {
            sumChanged[i]->insert(sumChanged[i]->end(), levelChanged[i]->begin(), levelChanged[i]->end());
            mergeNearRects(*sumChanged[i], 0);
        }
        drawFullscreenInside(sumChanged[i]);
    }
    // The post pass reads the quarter-resolution sum with one bilinear tap per pixel.
    return reachedAll(sumChanged[0], sums_[0].size(), frame, 0.0);
}

}  // namespace glint::gl
