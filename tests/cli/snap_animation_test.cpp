// glint snap --time T of animations that states and rows start: the frame at T is, to the byte, the frame of the
// same UI with no animation and the property at the value the animation has at T (linear from 0.25 to 0.75 over
// 1 s: 0.375 at 0.25 s, 0.5 at 0.5 s, the own 0.8 once it has ended or while nothing runs it).
#include <glint/ImageFile.h>

#include "snap_image.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace glint {
namespace {

using test::sameImage;
using test::snapImage;

std::string writeUi(const std::string& name, const std::string& markup) {
    const std::string ui = test::outputPath("cli/" + name + ".xml");
    std::ofstream(ui) << markup;
    return ui;
}

// A toggle whose checked state runs an animation of its opacity, and the same toggle at a fixed opacity.
std::string toggleUi(const std::string& name, const std::string& inside, const std::string& opacity) {
    return writeUi(name, "<ui width=\"160\" height=\"60\">\n  <toggle id=\"play\" opacity=\"" + opacity + "\">" + inside +
                             "</toggle>\n</ui>\n");
}

TEST(SnapAnimation, AStatesAnimationRunsFromWhenTheStateTurnsOn) {
    const std::string animated = toggleUi(
        "state-animation",
        "<state name=\"checked\"><animation property=\"opacity\" from=\"0.25\" to=\"0.75\" duration=\"1s\" "
        "easing=\"linear\"/></state>",
        "0.8");
    const auto still = [&](const std::string& opacity, bool checked) {
        const std::string name = "state-still-" + opacity + (checked ? "-on" : "-off");
        return snapImage(toggleUi(name, "", opacity), name, checked ? " --action set:play.checked=true" : "");
    };
    const std::string on = " --action set:play.checked=true";
    ASSERT_FALSE(sameImage(still("0.5", true), still("0.8", true))) << "the opacities compared show apart";
    EXPECT_TRUE(sameImage(snapImage(animated, "state-0.25s", on + " --time 0.25"), still("0.375", true)));
    EXPECT_TRUE(sameImage(snapImage(animated, "state-0.5s", on + " --time 0.5"), still("0.5", true)));
    EXPECT_TRUE(sameImage(snapImage(animated, "state-2s", on + " --time 2"), still("0.8", true)))
        << "its one iteration over, the toggle shows its own opacity though the state stays on";
    EXPECT_TRUE(sameImage(snapImage(animated, "state-off-0.5s", " --time 0.5"), still("0.8", false)))
        << "unchecked, nothing runs";
}

TEST(SnapAnimation, EachRowsAnimationFollowsItsOwnItem) {
    const std::string rows = writeUi("row-animation", R"(<ui width="160" height="100">
  <data><list name="rows"><field name="on" type="boolean"/><item on="true"/><item on="false"/></list></data>
  <column spacing="8">
    <repeat model="{rows}">
      <button width="80" height="30" opacity="0.8">
        <animation property="opacity" from="0.25" to="0.75" duration="1s" easing="linear" running="{item.on}"/>
      </button>
    </repeat>
  </column>
</ui>
)");
    const std::string still = writeUi("row-still", R"(<ui width="160" height="100">
  <column spacing="8">
    <button width="80" height="30" opacity="0.5"/>
    <button width="80" height="30" opacity="0.8"/>
  </column>
</ui>
)");
    EXPECT_TRUE(sameImage(snapImage(rows, "rows-0.5s", " --time 0.5"), snapImage(still, "rows-still", "")))
        << "the first row's animation runs, the second's does not";
}

}  // namespace
}  // namespace glint
