// glint snap's scroll and drag actions: a wheel and a flick at a scroll view's centre move its content before
// the frame, and an action that is not written as they are is named with its form.
#include <glint/ImageFile.h>

#include "run_glint.h"
#include "snap_image.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace glint {
namespace {

using test::runGlint;
using test::sameImage;
using test::snapImage;

std::string scrollUi() {
    const std::string ui = test::outputPath("cli/scroll.xml");
    std::ofstream(ui) << "<ui width=\"120\" height=\"100\">\n  <scroll-view id=\"tracks\" height=\"100\" spacing=\"4\">\n"
                         "    <button text=\"1\" width=\"fill\"/><button text=\"2\" width=\"fill\"/>\n"
                         "    <button text=\"3\" width=\"fill\"/><button text=\"4\" width=\"fill\"/>\n"
                         "    <label id=\"last\" text=\"end\"/>\n  </scroll-view>\n</ui>\n";
    return ui;
}

TEST(SnapScroll, AWheelAndAFlickMoveTheContentBeforeTheFrame) {
    const std::string ui = scrollUi();
    const Rgba8Image still = snapImage(ui, "scroll-still", "");
    const Rgba8Image wheeled = snapImage(ui, "scroll-wheel", " --action scroll:tracks=0,-60");
    const Rgba8Image flicked = snapImage(ui, "scroll-flick", " --action drag:tracks=0,-40,0.05");
    const Rgba8Image toTheEnd = snapImage(ui, "scroll-end", " --action scroll:tracks=0,-1000");
    EXPECT_FALSE(sameImage(still, wheeled));
    EXPECT_FALSE(sameImage(wheeled, flicked)) << "a flick at 800 px/s coasts 260 pixels past its drag";
    EXPECT_TRUE(sameImage(flicked, toTheEnd)) << "... to the end, where the spring settles it";
    EXPECT_TRUE(sameImage(still, snapImage(ui, "scroll-up", " --action scroll:tracks=0,60"))) << "the start is an end";
}

TEST(SnapScroll, MalformedActionsAreNamedWithTheirForm) {
    const std::string ui = scrollUi(), out = " -o " + test::outputPath("cli/never.png");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action scroll:tracks=0").output,
              "glint snap: action 'scroll:tracks=0' is not scroll:ID=DX,DY\n");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action drag:tracks=0,-40").output,
              "glint snap: action 'drag:tracks=0,-40' is not drag:ID=DX,DY,SECONDS (SECONDS above 0)\n");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action scroll:last=0,-10").output,
              "glint snap: 'last' is a <label>, not a scroll view\n");
    EXPECT_EQ(runGlint("snap " + ui + out + " --action scroll:trakcs=0,-10").output,
              "glint snap: no widget with id 'trakcs'; did you mean 'tracks'?\n");
}

}  // namespace
}  // namespace glint
