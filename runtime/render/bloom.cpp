#include "render/bloom.h"

#include <algorithm>
#include <cmath>

namespace glint::gl {
namespace {

constexpr float kThreshold = 1.0f;  // radiance above which a pixel glows

// A rectangle of texels as its two corners, the second exclusive, for the reach arithmetic below.
struct Span {
    int x0, y0, x1, y1;
    static Span of(WindowRect r) { return {r.x, r.y, r.x + r.width, r.y + r.height}; }
    WindowRect clampedTo(PixelSize size) const {
        const int cx0 = std::clamp(x0, 0, size.width), cy0 = std::clamp(y0, 0, size.height);
        const int cx1 = std::clamp(x1, 0, size.width), cy1 = std::clamp(y1, 0, size.height);
        return {cx0, cy0, std::max(cx1 - cx0, 0), std::max(cy1 - cy0, 0)};
    }
};

// The texels of `target` that read any of `changed`'s texels of `source`, when each target texel reads taps
// up to `radius` source texels from its centre, (t + 1/2) * source / target in source texels. A bilinear tap
// at x touches the texels whose centres lie within one texel of it, so texel i is read by the targets whose
// centre c has c - radius - 1.5 < i < c + radius + 0.5. Exact in the mapping, so sizes that do not divide (a
// quarter of an odd width) are covered too; the rounding gives a texel of slack on each side.
Span reached(Span changed, PixelSize source, PixelSize target, double radius) {
    const auto first = [&](int a, int sourceSize, int targetSize) {
        const double scale = static_cast<double>(sourceSize) / targetSize;
        return static_cast<int>(std::floor((a - radius - 0.5) / scale - 0.5));
    };
    const auto end = [&](int b, int sourceSize, int targetSize) {
        const double scale = static_cast<double>(sourceSize) / targetSize;
        return static_cast<int>(std::ceil((b + radius + 0.5) / scale - 0.5)) + 1;
    };
    return {first(changed.x0, source.width, target.width), first(changed.y0, source.height, target.height),
            end(changed.x1, source.width, target.width), end(changed.y1, source.height, target.height)};
}

Span unite(Span a, Span b) { return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)}; }

void setSourceAndTarget(const Program& p, const ColorTarget& source, const ColorTarget& target) {
    target.bind();
    bindPassSource(p, source);
    glUniform2f(p.uniform("uTargetSize"), static_cast<float>(target.size().width),
                static_cast<float>(target.size().height));
}

// Limits the pass into `target` to `region` of its texels, or lets it cover the target (no region).
WindowRect scissor(const std::optional<Span>& region, const ColorTarget& target) {
    const WindowRect r = region ? region->clampedTo(target.size()) : WindowRect{0, 0, target.size().width, target.size().height};
    glScissor(r.x, r.y, r.width, r.height);
    return r;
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

Result<std::optional<WindowRect>> Bloom::draw(const ColorTarget& scene, std::optional<WindowRect> changed) {
    const PixelSize frame = scene.size();
    PixelSize level{(frame.width + 3) / 4, (frame.height + 3) / 4};  // quarter resolution
    for (int i = 0; i < kLevels; ++i) {
        // A level allocated anew holds nothing of the last draw: draw everything.
        if (!(levels_[i].size() == level)) changed.reset();
        if (!levels_[i].ensure(level) || (i < kLevels - 1 && !sums_[i].ensure(level))) {
            return Error{"the RGBA16F bloom targets are incomplete"};
        }
        level = {std::max(level.width / 2, 1), std::max(level.height / 2, 1)};
    }
    glDisable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    // Where each level, and each sum, may differ from the last draw (none: everywhere).
    std::array<std::optional<Span>, kLevels> levelChanged, sumChanged;

    // Down: threshold straight into quarter resolution (four taps a texel either side of each texel's centre),
    // then halve three more times (the 13-tap filter reads two texels either side).
    glUseProgram(prefilter_.name());
    setSourceAndTarget(prefilter_, scene, levels_[0]);
    glUniform1f(prefilter_.uniform("uThreshold"), kThreshold);
    if (changed) levelChanged[0] = reached(Span::of(*changed), frame, levels_[0].size(), 1.0);
    scissor(levelChanged[0], levels_[0]);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glUseProgram(down_.name());
    for (int i = 1; i < kLevels; ++i) {
        setSourceAndTarget(down_, levels_[i - 1], levels_[i]);
        if (levelChanged[i - 1]) levelChanged[i] = reached(*levelChanged[i - 1], levels_[i - 1].size(), levels_[i].size(), 2.0);
        scissor(levelChanged[i], levels_[i]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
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
        if (levelChanged[i] && sumChanged[i + 1]) {
            sumChanged[i] = unite(*levelChanged[i], reached(*sumChanged[i + 1], below.size(), sums_[i].size(), 0.5));
        }
        scissor(sumChanged[i], sums_[i]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisable(GL_SCISSOR_TEST);
    if (!sumChanged[0]) return std::optional<WindowRect>{};
    // The post pass reads the quarter-resolution sum with one bilinear tap per pixel.
    return std::optional<WindowRect>{reached(*sumChanged[0], sums_[0].size(), frame, 0.0).clampedTo(frame)};
}

}  // namespace glint::gl
