#pragma once
// The lens of liquid glass (a material with thickness > 0) in C++, the maths of shaders/glass_lens.glsl line for
// line: tests/render/glass_lens_test.cpp pins the shader to it.
//
// The glass is a slab lying on the screen, flat underneath, `thickness` pixels high in the middle, its edge rounded
// over a quarter circle of radius `thickness`: at `inset` pixels inside the rounded rectangle's edge its front face
// is sqrt(t^2 - (t - inset)^2) high, and its normal tilts outward by the circle's slope. A view ray refracts into
// the front face (Snell's law, index `ior`), crosses the glass down to the screen and reads what lies there; the
// shift of that point, against where a flat pane of the same height would show it, is the lens. The flat middle
// therefore shifts nothing, and the rim, tilted toward the edge, bends every ray inward: what is near the rim is
// seen magnified, spread toward the edge, as through the rounded edge of a real slab.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint {

// Height of the front face above the screen, pixels, at `inset` pixels inside the edge (<= 0 outside).
float lensHeight(float inset, float thickness);

// The front face's unit normal, world axes (x right, y up, z toward the viewer), at `inset` pixels inside the edge
// whose outward direction on the screen is `outwardScreen` (screen axes, y down).
glm::vec3 lensNormal(glm::vec2 outwardScreen, float inset, float thickness);

// GLSL's refract(): the direction of `incident` (unit) through a surface of unit `normal` facing it, for a ratio of
// indices `eta` (outside over inside); zero on total internal reflection.
glm::vec3 refractLikeGlsl(glm::vec3 incident, glm::vec3 normal, float eta);

// Where the lens moves the read of what is behind: window pixels (x right, y up) to add to the pixel's own
// position. `toViewer` is the unit direction to the eye (world axes).
glm::vec2 lensOffset(glm::vec3 toViewer, glm::vec2 outwardScreen, float inset, float thickness, float ior);

// The direction a ray leaves the slab's flat back face into the world behind the device (world axes), the
// direction the back hemisphere is read along where nothing is drawn behind the glass.
glm::vec3 lensExitDirection(glm::vec3 toViewer, glm::vec3 normal, float ior);

// The index of refraction of each colour channel for a material of index `ior` and `dispersion`: red
// ior - dispersion / 2, green ior, blue ior + dispersion / 2 (blue bends most, as in crown glass).
glm::vec3 dispersedIndices(float ior, float dispersion);

// The signed distance to a rounded rectangle (negative inside) of half size `halfSize` and corner `radius`, and
// its outward unit gradient (screen axes), at `p` relative to the centre: shape.glsl's roundedRectDistance.
float roundedRectDistance(glm::vec2 p, glm::vec2 halfSize, float radius, glm::vec2& outward);

}  // namespace glint
