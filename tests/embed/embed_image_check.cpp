// embed_image_check IMAGE WIDTH HEIGHT: exit 0 when IMAGE is WIDTHxHEIGHT and not one flat colour, else says why.
// The embed package test runs it on the frame the out-of-tree sample wrote.
#include "io/png_image.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: embed_image_check IMAGE WIDTH HEIGHT\n");
        return 2;
    }
    const glint::Result<glint::Rgba8Image> image = glint::readImage8(argv[1]);
    if (!image) {
        std::fprintf(stderr, "%s\n", image.error().c_str());
        return 1;
    }
    const glint::Rgba8Image& pixels = image.value();
    const int width = std::atoi(argv[2]), height = std::atoi(argv[3]);
    if (pixels.width() != width || pixels.height() != height) {
        std::fprintf(stderr, "%s is %dx%d, expected %dx%d\n", argv[1], pixels.width(), pixels.height(), width, height);
        return 1;
    }
    int minimum = 255 * 3, maximum = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const glint::Rgba8 p = pixels.at(x, y);
            const int sum = p.r + p.g + p.b;
            minimum = sum < minimum ? sum : minimum;
            maximum = sum > maximum ? sum : maximum;
        }
    }
    // A lit UI spans dark background to specular highlights; a flat or nearly flat frame means nothing was drawn.
    const int spread = maximum - minimum, bound = 60;
    std::printf("%s: %dx%d, r+g+b spread %d (bound > %d)\n", argv[1], width, height, spread, bound);
    return spread > bound ? 0 : 1;
}
