#pragma once
// The equirect (latitude-longitude) layout of CONVENTIONS.md: row 0 is +y, the centre column (u = 0.5) is -z,
// u grows toward +x. theta = pi * v, phi = 2 * pi * (u - 0.5),
// d = (sin(theta) sin(phi), cos(theta), -sin(theta) cos(phi)). Pixel centres sit at (i + 0.5, j + 0.5).
#include <glint/Image.h>

#include <glm/vec2.hpp>
#include <glm/ext/vector_int2.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace glint::equirect {

glm::vec3 directionFromUv(glm::vec2 uv);
// u in [0, 1), v in [0, 1]; the inverse of directionFromUv for unit directions.
glm::vec2 uvFromDirection(glm::vec3 direction);

// Solid angle of one texel of row `y` in a width x height map; the sum over all texels is 4 pi.
double texelSolidAngle(int y, int width, int height);

// Per-configuration tables, built once and reused by every stage that walks the texels of one map size.
struct Tables {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> texelDirections;  // width * height, row-major
    std::vector<float> rowSolidAngles;       // height: every texel of a row has the same solid angle

    static Tables build(int width, int height);
};

// Bilinear lookup with wrap-around in u and clamping in v.
glm::vec3 sampleBilinear(RadianceView map, glm::vec3 direction);

// Resizes an equirect map: solid-angle weighted box filtering where it shrinks, bilinear where it grows.
void resample(RadianceView source, MutableRadianceView destination);
// For `destination` holding resample(source, destination): makes it the resample of `source` with the texels
// `excluded` (x, y) taken as zero, summing again only the destination texels they reach.
void resampleWithout(RadianceView source, std::span<const glm::ivec2> excluded, MutableRadianceView destination);

}  // namespace glint::equirect
