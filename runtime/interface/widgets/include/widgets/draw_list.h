#pragma once
// What a laid-out widget tree draws, back to front: the list a frame description carries to the renderer
// (frame_description.h). Widgets decide what they look like here (a toggle is a track and a knob); the renderer
// only knows how to draw each command. Commands compare equal when they draw the same pixels, so that a frame
// whose list is unchanged need not be drawn again. A command inside a scroll view carries the view's viewport as
// its clip (the intersection of every scroll view it lies in): it writes nothing outside it, so content scrolled
// out of view adds nothing to the frame, its glass blur and its glow included.
#include "widgets/widget.h"

#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace glint {

// What a glass variant adds to the light through the glass (docs/widgets.md, Glass variants): the tinted variant's
// layer of its tint, then the least veil toward black or white that brings the glass, as drawn over the measured
// backdrop, to 4.5:1 against the text it carries.
struct GlassAdaptation {
    glm::vec3 tintColor{0.0f};  // linear
    float tintAmount = 0.0f;    // 0 none ... 1 the tint alone
    // linear: the first text on the glass, of any variant; the reduced plate (makeGlassOpaque) is chosen against it
    std::optional<glm::vec3> legibleText{};
    bool veilsForText = false;  // regular and tinted glass veil themselves for legibleText
    bool operator==(const GlassAdaptation&) const = default;
};

// A lit shape. A material with transmission > 0 is glass: it shows the blurred content behind it and, where
// there is none, the environment behind the device.
struct LitSurface {
    Rect rect;
    Shape shape;
    Material material;
    float opacity = 1.0f;
    glm::vec3 emission{0.0f};  // linear radiance added to the shaded colour
    std::optional<Rect> clip{};  // set inside a scroll view: the command draws only within it
    GlassAdaptation glass{};     // of a glass variant
    bool operator==(const LitSurface&) const = default;
};

// The soft shadow a lifted widget casts on what is beneath it.
struct LiftShadow {
    Rect rect;
    float cornerRadius = 0.0f;
    float lift = 0.0f;  // pixels; the shadow falls lift/2 below and blurs over `lift`
    float opacity = 1.0f;
    std::optional<Rect> clip{};  // set inside a scroll view: the command draws only within it
    bool operator==(const LiftShadow&) const = default;
};

// Engraved or embossed text is the surface beneath it drawn again over the letters, its normal tilted by the slope
// of their blurred coverage, so the letters take the environment's light through that surface's material.
struct TextReliefDraw {
    TextRelief relief = TextRelief::None;
    float depth = 0.0f;   // pixels into (engraved) or out of (embossed) the surface
    LitSurface surface;   // the surface the letters are cut into
    bool operator==(const TextReliefDraw&) const = default;
};

struct TextRun {
    // The label's frame; the lines are centred vertically as a block and each is placed across by `alignment`
    // (already resolved for the text's direction: Start is the left edge).
    Rect box;
    std::string text;       // UTF-8
    float fontSize = 16.0f;
    glm::vec4 color{1.0f};  // sRGB with alpha; unused by relief text, which has its surface's material
    Alignment alignment = Alignment::Start;
    float opacity = 1.0f;
    // Set when the text is engraved or embossed into an opaque lit surface beneath it; else it is drawn flat.
    std::optional<TextReliefDraw> relief{};
    std::optional<Rect> clip{};  // set inside a scroll view: the command draws only within it
    FontWeight weight = FontWeight::Bold;
    // 1: one line, cut with an ellipsis to the box's width; else the lines break to it (text/paragraph.h), at
    // most this many (0: no limit), and the run is clipped to the box.
    int maxLines = 1;
    float lineHeight = 1.0f;  // baseline to baseline, in the font's line heights
    // False: drawn in its colour whatever lies behind, never toned or backed by the legibility guard (the widget's
    // legibility-guard="false").
    bool legibilityGuard = true;
    bool operator==(const TextRun&) const = default;
};

struct ImageQuad {
    Rect rect;
    std::string source;
    float opacity = 1.0f;
    std::string sourcePlace;  // where the markup names the picture ("FILE:LINE:COL"), for the message when it cannot be read
    std::optional<Rect> clip{};  // set inside a scroll view: the command draws only within it
    bool operator==(const ImageQuad&) const = default;
};

struct ModelDraw {
    Rect rect;
    std::string source;
    Material material;
    float yawDegrees = 0.0f;
    float pitchDegrees = 0.0f;
    float opacity = 1.0f;
    std::optional<Rect> clip{};  // set inside a scroll view: the command draws only within it
    bool operator==(const ModelDraw&) const = default;
};

// The keyboard focus indicator around a widget.
struct FocusRing {
    Rect rect;
    float cornerRadius = 0.0f;
    float opacity = 1.0f;
    std::optional<Rect> clip{};  // set inside a scroll view: the command draws only within it
    bool operator==(const FocusRing&) const = default;
};

// A container's plain `background`: a flat colour over its rounded frame, unlit, in linear light as text is.
struct FlatFill {
    Rect rect;
    float cornerRadius = 0.0f;
    glm::vec4 color{0.0f};  // sRGB with alpha
    float opacity = 1.0f;
    std::optional<Rect> clip{};  // set inside a scroll view: the command draws only within it
    bool operator==(const FlatFill&) const = default;
};

// The glass of a <glass-group>: its members' shapes drawn as one glass whose signed distance is the smooth minimum
// of theirs (docs/widgets.md, "Glass groups"), so that shapes nearer than `spacing` fuse like drops. It is lensed,
// lit and frosted as one surface of the first member's material; each member keeps its own rounded rectangle,
// bevel, dome, opacity and emission, blended across the seams with the same weights as the distance.
struct GlassGroupDraw {
    std::vector<LitSurface> members;  // in the order their widgets are drawn; their clips are unused
    float spacing = 0.0f;             // pixels: members whose gap is under it fuse
    std::optional<Rect> clip{};       // set inside a scroll view: the command draws only within it
    bool operator==(const GlassGroupDraw&) const = default;
};

// The smooth minimum's radius for a group's spacing: with k = 2 * spacing, two shapes `gap` apart are joined by a
// bridge exactly when gap < spacing (at the middle both distances are gap / 2 and the blend takes k / 4 off).
inline float glassMergeRadius(float spacing) { return 2.0f * spacing; }

// What a group's merged shape may cover: its members' rectangles grown by the spacing. Two members' blend reaches
// at most a quarter of the merge radius (spacing / 2) beyond the nearer; the margin leaves as much again for the
// folds of further members.
Rect glassGroupBounds(const GlassGroupDraw& group);

using DrawCommand = std::variant<LitSurface, LiftShadow, TextRun, ImageQuad, ModelDraw, FocusRing, FlatFill, GlassGroupDraw>;

// text-align as drawn: start and end are the edges a paragraph's direction begins and ends at, in right-to-left
// text the right and the left.
Alignment alongDirection(Alignment alignment, bool rightToLeft);

// The overlap of two rectangles; zero-sized where they do not meet.
Rect intersection(Rect a, Rect b);
// The rectangle a command is clipped to, if any.
const std::optional<Rect>& clipOf(const DrawCommand& command);
// Narrows a command's clip to `viewport` (a scroll view it lies in).
void clipTo(DrawCommand& command, Rect viewport);

struct UiTree;
// Replaces `commands` with the laid-out tree's, keeping the storage it holds (a frame's list reuses the last
// one's); the focused widget gets a focus ring drawn over it.
void collectDrawList(const UiTree& tree, std::vector<DrawCommand>& commands);

// Reduced transparency: every glass surface of `commands` becomes the opaque plate of its material (opaquePlate),
// chosen against the text it carries.
void makeGlassOpaque(std::vector<DrawCommand>& commands);

}  // namespace glint
