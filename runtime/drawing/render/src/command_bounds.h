#pragma once
// Where each draw command may write and what it reads, in framebuffer pixels: the geometry the renderer draws with, the
// bounds that let text wait for one shared backdrop capture, and the part of the scene a change of the draw list
// reaches (Renderer::renderIfChanged draws only that part again).
#include "widgets/draw_list.h"

#include <functional>
#include <optional>
#include <vector>

namespace glint {

inline constexpr float kFrostBlurPixels = 24.0f;  // Gaussian sigma of the blur behind glass at frost 1
inline constexpr float kGlassThicknessPixels = 10.0f;
// The legibility guard's backing is the glyphs' coverage blurred by a Gaussian of this fraction of the font size:
// a soft shadow about half a stem wide beside each stroke (legibility.frag.glsl).
inline constexpr float kLegibilityHaloPerFontPixel = 0.08f;
inline constexpr float kFocusRingMargin = 8.0f;  // holds the ring's band (focus_ring.frag.glsl) outside the widget
// Relief text: the Gaussian that rounds the letters' walls, as a fraction of the font size (a bold stem is about
// 0.15 of it, so each wall, about 3 sigma across, takes half a stem), and never so narrow that it aliases.
inline constexpr float kReliefWallPerFontPixel = 0.025f;
inline constexpr float kReliefMinimumWallSigma = 0.6f;

// Whether the legibility guard measures and may tone or back the run: the frame's guard is on, the run's widget
// has not opted out, and the letters are not cut into their surface (relief text is the surface, not paint on it).
inline bool isGuarded(const TextRun& run, bool frameGuard) { return frameGuard && run.legibilityGuard && !run.relief; }

// How far the guard's backing reaches past the run's text box: three sigma of its blur, and the blur's edge.
inline float legibilityHaloReach(const TextRun& run) { return 3.0f * kLegibilityHaloPerFontPixel * run.fontSize + 2.0f; }

// How far beyond its rectangle glass reads what is behind it, in framebuffer pixels: three sigma of its blur, and
// how far refraction moves the read (the bevel's kGlassThicknessPixels, or a lens's offset, which stays under its
// thickness from the rim's tilt plus as much again from an oblique view; glass_lens.h).
float glassReadMargin(const Material& material, float scale);

Rect unite(Rect a, Rect b);
bool overlaps(Rect a, Rect b);
bool contains(Rect outer, Rect inner);

// What a command may touch when drawn, in framebuffer pixels; glass includes what its blur and refraction read.
// `scale` is FrameSettings::scale, by which the renderer's own sizes (glass blur and thickness, the focus ring) grow.
Rect boundsOf(const DrawCommand& command, float scale);

// Where a text run writes, with its antialiased edges: the renderer measures it from the shaped text (its
// glyphs as drawn, which can pass the run's box, and the backing the legibility guard may add, or the walls of
// relief letters).
using TextReach = std::function<Rect(const TextRun&)>;

// The pixels each command of a list may write, in order, with their antialiased edges: boundsOf, and for text
// what `textReach` says. Measured once per frame (text is shaped to measure it) and read by everything below.
std::vector<Rect> redrawReaches(const std::vector<DrawCommand>& commands, const TextReach& textReach, float scale);

// What of `reach` (a command's redrawReach) the command writes: the part inside its clip. A reach itself stays
// whole, since what a command reads (glass behind it, the text a guard measures) does not stop at its clip.
Rect writtenPart(const DrawCommand& command, Rect reach);

// Text that nothing drawn after it touches can wait until the end of the frame and share one backdrop capture
// with the other such text. A capture reads the frame being drawn, which makes the driver finish everything
// drawn so far; one per label costs a tile-based or software rasteriser a flush each. `reaches` are the
// commands' redrawReaches.
std::vector<bool> deferrableText(const std::vector<DrawCommand>& commands, const std::vector<Rect>& reaches);

// The parts of the frame that differ when the draw list goes from `before` to `now` and nothing else changed:
// where changed commands were and are, each grown until it holds the whole of what each command inside it reads
// (glass, and text measured for legibility when `legibilityGuard`), and parts that meet merged, so that they are
// apart by more than a pixel. Drawn again in order inside each part, over the scene of the frame before, the
// frame is what a whole redraw gives. A focus ring that comes or goes is a change where it is; when a widget
// comes or goes, every command between the ones both lists begin and end with is. None when nothing in the list
// changed. Each list comes with its redrawReaches.
std::optional<std::vector<Rect>> changedRegions(const std::vector<DrawCommand>& before,
                                                const std::vector<Rect>& beforeReaches,
                                                const std::vector<DrawCommand>& now,
                                                const std::vector<Rect>& nowReaches, bool legibilityGuard);

}  // namespace glint
