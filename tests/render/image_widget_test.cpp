// Pictures are sRGB-encoded colour: the image widget decodes each texel before filtering, so a picture drawn
// smaller than its size averages light, not code values, and a flat picture comes out with the codes it went in
// with (decode, then the post pass's encode).
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "pixel_stats.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace glint {
namespace {

std::string writePicture(const std::string& name, int size, Rgba8 (*texel)(int x, int y)) {
    Rgba8Image picture(size, size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) picture.at(x, y) = texel(x, y);
    }
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    const Result<bool> written = writePng(picture, path);
    EXPECT_TRUE(written) << written.error();
    return path;
}

Rgba8Image draw(const std::string& markup, int width, int height) {
    HeadlessScene scene = test::openHeadlessScene(markup, "image_widget.xml", PixelSize{width, height});
    return test::drawOnce(scene);
}

TEST(ImageWidget, APictureDrawnAtHalfSizeAveragesLightNotCodes) {
    // Black and white columns one texel wide, drawn at half size: the mip level the sampler reads averages each
    // pair. In light that is 0.5, sRGB code 188; averaging the codes would give 128.
    const std::string stripes = writePicture("glint-image-stripes.png", 64, [](int x, int) {
        const std::uint8_t v = x % 2 == 0 ? 0 : 255;
        return Rgba8{v, v, v, 255};
    });
    const Rgba8Image frame = draw(R"(<ui width="32" height="32" bloom="0" dither="false" legibility-guard="false">
  <image src=")" + stripes + R"(" width="32" height="32"/>
</ui>)", 32, 32);
    ASSERT_EQ(frame.width(), 32);
    const test::RegionStats inside = test::regionStats(frame, 4, 4, 28, 28);
    std::printf("half-size stripes: mean code %.2f (light-linear average 188, code average 128)\n", inside.meanLuma);
    EXPECT_NEAR(inside.meanLuma, 188.0, 2.0);
    EXPECT_LT(inside.lumaStdDev, 1.5) << "the stripes should be averaged away";
}

TEST(ImageWidget, AFlatPictureKeepsItsCodes) {
    const std::string flat = writePicture("glint-image-flat.png", 16, [](int, int) { return Rgba8{200, 128, 40, 255}; });
    const Rgba8Image frame = draw(R"(<ui width="16" height="16" bloom="0" dither="false" legibility-guard="false">
  <image src=")" + flat + R"(" width="16" height="16"/>
</ui>)", 16, 16);
    ASSERT_EQ(frame.width(), 16);
    int worst = 0;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            const Rgba8& p = frame.at(x, y);
            worst = std::max({worst, std::abs(p.r - 200), std::abs(p.g - 128), std::abs(p.b - 40)});
        }
    }
    std::printf("flat picture (200, 128, 40): largest difference %d/255\n", worst);
    EXPECT_LE(worst, 1);
}

// The renderer reads a picture once; a live editor that saw the file change calls reloadFiles, and the next
// frame shows the new picture.
TEST(ImageWidget, AnEditedPictureShowsAfterReloadFiles) {
    const auto red = [](int, int) { return Rgba8{220, 30, 30, 255}; };
    const auto blue = [](int, int) { return Rgba8{30, 30, 220, 255}; };
    const std::string path = writePicture("glint-image-edited.png", 16, red);
    HeadlessScene scene = test::openHeadlessScene(R"(<ui width="16" height="16" bloom="0" dither="false" legibility-guard="false">
  <image src=")" + path + R"(" width="16" height="16"/>
</ui>)", "image_widget.xml");
    ASSERT_TRUE(scene.ready());
    EXPECT_NEAR(test::drawOnce(scene).at(8, 8).r, 220, 1);

    writePicture("glint-image-edited.png", 16, blue);
    Result<bool> drawn = scene.renderer->renderIfChanged(*scene.ui, *scene.lighting);
    ASSERT_TRUE(drawn) << drawn.error();
    EXPECT_FALSE(drawn.value()) << "nothing the renderer can see changed";
    scene.renderer->reloadFiles();
    drawn = scene.renderer->renderIfChanged(*scene.ui, *scene.lighting);
    ASSERT_TRUE(drawn) << drawn.error();
    EXPECT_TRUE(drawn.value());
    const Rgba8 centre = scene.renderer->readPixels().at(8, 8);
    std::printf("after the edit and reloadFiles: (%d, %d, %d), the new picture is (30, 30, 220)\n", centre.r, centre.g, centre.b);
    EXPECT_NEAR(centre.b, 220, 1);  // a flat picture keeps its codes within 1 (above)
    EXPECT_NEAR(centre.r, 30, 1);
}

}  // namespace
}  // namespace glint
