// A widget's own material values draw as a <material> with those values does, to the bit, and a state that lowers
// the roughness makes the surface glossier: the environment's detail shows sharper in its face.
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "io/png_image.h"
#include "pixel_stats.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace glint {
namespace {

constexpr const char* kHead = R"(<ui width="320" height="120" dither="false" bloom="0" background="#202428">)";

Rgba8Image render(const std::string& markup, const std::string& name) {
    HeadlessScene scene = test::openHeadlessScene(markup, name + ".xml");
    Rgba8Image image = test::drawOnce(scene);
    if (!image.empty()) writePng(image, test::outputPath("render/material-properties-" + name + ".png"));
    return image;
}

TEST(MaterialPropertiesRender, AWidgetsOwnValuesDrawAsAMaterialWithThoseValues) {
    const std::string values = R"(roughness="0.45" att-diffuse="0.7" att-reflection="0.6" anisotropy="0.9" )"
                               R"(brush-angle="30deg" specular="#e0b070")";
    const std::string glassValues = R"(frost="0.8" ior="1.3" thickness="18" dispersion="0.12")";
    const std::string body = R"(<row width="fill" height="fill" padding="20" spacing="20">
    <button text="Gold" width="fill" height="fill" material="%BUTTON%" %OWN%/>
    <glass-panel width="fill" height="fill" material="%GLASS%" %GLASSOWN%/>
  </row></ui>)";
    const auto fill = [&](std::string text, const std::string& button, const std::string& own, const std::string& glass,
                          const std::string& glassOwn) {
        for (const auto& [key, value] : {std::pair<std::string, std::string>{"%BUTTON%", button}, {"%OWN%", own},
                                         {"%GLASS%", glass}, {"%GLASSOWN%", glassOwn}}) {
            text.replace(text.find(key), key.size(), value);
        }
        return text;
    };
    const Rgba8Image own = render(kHead + fill(body, "gold", values, "frosted-glass", glassValues), "own");
    const Rgba8Image defined =
        render(kHead + std::string(R"(<materials><material name="satin-gold" extends="gold" )") + values +
                   R"(/><material name="misted" extends="frosted-glass" )" + glassValues + "/></materials>" +
                   fill(body, "satin-gold", "", "misted", ""),
               "defined");
    const Rgba8Image plain = render(kHead + fill(body, "gold", "", "frosted-glass", ""), "plain");
    ASSERT_FALSE(own.empty() || defined.empty() || plain.empty());
    const int difference = test::maxChannelDifference(own, defined);
    const int fromPlain = test::maxChannelDifference(own, plain);
    std::printf("widget values vs <material>: max channel difference %d; vs the plain materials: %d\n", difference,
                fromPlain);
    EXPECT_EQ(difference, 0);
    EXPECT_GT(fromPlain, 20);  // the values do change the picture
}

TEST(MaterialPropertiesRender, AHoverThatLowersTheRoughnessRendersGlossier) {
    HeadlessScene scene = test::openHeadlessScene(std::string(kHead) + R"(<stack width="fill" height="fill" align="center">
    <button id="b" width="240" height="80" material="chrome" roughness="0.6" curvature="0.5">
      <state name="hovered" roughness="0.05"/>
    </button></stack></ui>)",
                                                  "hover.xml");
    const Rgba8Image matte = test::drawOnce(scene);
    ASSERT_FALSE(matte.empty());
    ASSERT_TRUE(scene.ui->hover("b"));
    const Rgba8Image glossy = test::drawOnce(scene);
    ASSERT_FALSE(glossy.empty());
    writePng(matte, test::outputPath("render/material-properties-matte.png"));
    writePng(glossy, test::outputPath("render/material-properties-glossy.png"));
    // The face inside the bevel: a rough surface averages the environment over a wide lobe, a glossy one mirrors
    // its bright and dark parts, so the face's luma varies more.
    const test::RegionStats before = test::regionStats(matte, 60, 30, 260, 90);
    const test::RegionStats after = test::regionStats(glossy, 60, 30, 260, 90);
    std::printf("face luma standard deviation: %.2f at roughness 0.6, %.2f hovered at 0.05\n", before.lumaStdDev,
                after.lumaStdDev);
    EXPECT_GT(after.lumaStdDev, 1.5 * before.lumaStdDev);
}

}  // namespace
}  // namespace glint
