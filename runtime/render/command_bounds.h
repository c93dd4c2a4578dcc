#pragma once
// Where each draw command may write and what it reads, in UI pixels: the geometry the renderer draws with, the
// bounds that let text wait for one shared backdrop capture, and the part of the scene a change of the draw list
// reaches (Renderer::renderIfChanged draws only that part again).
#include "widgets/draw_list.h"

#include <functional>
#include <optional>
#include <vector>

namespace glint {

inline constexpr float kFrostBlurPixels = 24.0f;  // Gaussian sigma of the blur behind glass at frost 1
inline constexpr float kGlassThicknessPixels = 10.0f;
inline constexpr float kBackingPadding = 6.0f;
// Relief text: the Gaussian that rounds the letters' walls, as a fraction of the font size (a bold stem is about
// 0.15 of it, so each wall, about 3 sigma across, takes half a stem), and never so narrow that it aliases.
inline constexpr float kReliefWallPerFontPixel = 0.025f;
inline constexpr float kReliefMinimumWallSigma = 0.6f;

Rect unite(Rect a, Rect b);
bool overlaps(Rect a, Rect b);
bool contains(Rect outer, Rect inner);

// What a command may touch when drawn, in UI pixels; glass includes what its blur and refraction read.
Rect boundsOf(const DrawCommand& command);

// The pixels a command may write, with their antialiased edges: boundsOf, and for text its legibility
// backing, the walls of relief letters and glyphs taller than their box.
Rect redrawReach(const DrawCommand& command);

// Text that nothing drawn after it touches can wait until the end of the frame and share one backdrop capture
// with the other such text. A capture reads the frame being drawn, which makes the driver finish everything
// drawn so far; one per label costs a tile-based or software rasteriser a flush each. `textReach` says where a
// run writes (its shaped glyphs and backing, which the renderer measures: a run's box does not hold glyphs
// taller than it); every other command reaches as redrawReach says.
std::vector<bool> deferrableText(const std::vector<DrawCommand>& commands,
                                 const std::function<Rect(const TextRun&)>& textReach);

// The parts of the frame that differ when the draw list goes from `before` to `now` and nothing else changed:
// where changed commands were and are, each grown until it holds the whole of what each command inside it reads
// (glass, and text measured for legibility when `legibilityGuard`), and parts that meet merged, so that they are
// apart by more than a pixel. Drawn again in order inside each part, over the scene of the frame before, the
// frame is what a whole redraw gives. None when nothing in the list changed, or when the lists differ in length
// (a widget came or went).
std::optional<std::vector<Rect>> changedRegions(const std::vector<DrawCommand>& before,
                                                const std::vector<DrawCommand>& now, bool legibilityGuard);

}  // namespace glint
