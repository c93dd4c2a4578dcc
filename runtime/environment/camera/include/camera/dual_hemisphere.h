#pragma once
// The seed's dual-hemisphere layout (CONVENTIONS.md, seed section 4.1, Figure 4.1): a W x H map, W = 2H, whose
// left half is the front hemisphere (z > 0) and right half the back hemisphere (z < 0).
//
// Within a half, a direction maps by the seed's sphere mapping (eq. 4.5) taken in that half's camera frame
// (camera_model.h: x image-right, y image-down, z the optical axis), so each half reads like its camera's picture:
//     u = 1/2 + c_x / m,  v = 1/2 + c_y / m,  m = sqrt(2) sqrt(c_x^2 + c_y^2 + (c_z + 1)^2).
// Eq. 4.5 has m = 2 sqrt(...), which puts the hemisphere into a disc of radius 0.35 of the half; dividing m by
// sqrt(2) makes the hemisphere fill the half's inscribed disc (radius 1/2) and the corners reach toward the
// opposite pole. That mapping is Lambert's azimuthal equal-area projection: every texel of a half covers the
// same solid angle, 8 / H^2 steradians, so each half covers 8 sr (the hemisphere, 2 pi, and the corners).
//
// Lookup (seed eq. 4.2): z > 0.1 reads the left half, z < -0.1 the right half, and the band in between blends
// the two linearly in z; each half holds data into the band (its disc's rim lies at z = 0).
#include <glint/Image.h>

#include "camera/camera_model.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint::dual {

inline constexpr float kBlendHalfWidth = 0.1f;  // seed eq. 4.2

// uv in [0, 1]^2 of one half <-> direction in that half's camera frame (equal-area sphere mapping above).
glm::vec2 halfUvFromFacingDirection(glm::vec3 cameraDirection);
glm::vec3 facingDirectionFromHalfUv(glm::vec2 uv);

// Device-frame direction of a texel centre of a W x H dual map.
glm::vec3 texelDirection(int x, int y, int width, int height);
// Solid angle of any texel of a W x H dual map (equal-area).
double texelSolidAngle(int width, int height);

// The weight of the front (left) half at a direction: 1 above the band, 0 below, linear in z inside (eq. 4.2).
float frontWeight(glm::vec3 direction, float blendHalfWidth = kBlendHalfWidth);

// Bilinear lookup of a dual map with the band blend; each half clamps at its own edges, so the halves never bleed
// into each other.
glm::vec3 sample(RadianceView dualMap, glm::vec3 direction, float blendHalfWidth = kBlendHalfWidth);

// Equirect map from a dual map, one lookup per equirect texel (the seed's renderer lookup, used to compare).
void toEquirect(RadianceView dualMap, MutableRadianceView equirect);

}  // namespace glint::dual
