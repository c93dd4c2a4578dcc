// glint snap's type and key actions: text typed into a field and keys pressed there reach the frame as the same
// edits made through the API would, and a key that is no key is named with the nearest one.
#include <glint/ImageFile.h>

#include "run_glint.h"
#include "snap_image.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace glint {
namespace {

using test::ProgramRun;
using test::runGlint;
using test::sameImage;
using test::snapImage;

std::string fieldUi() {
    const std::string ui = test::outputPath("cli/field.xml");
    std::ofstream(ui) << "<ui width=\"200\" height=\"60\">\n  <text-field id=\"name\" width=\"180\"/>\n"
                         "  <button id=\"go\" width=\"10\" height=\"10\"/>\n</ui>\n";
    return ui;
}

TEST(SnapText, TypedTextAndKeysMakeTheEditTheyName) {
    const std::string ui = fieldUi();
    const Rgba8Image typed = snapImage(ui, "field-typed", " --action type:name=abc");
    const Rgba8Image inTwoParts = snapImage(ui, "field-two", " --action type:name=ab --action type:name=c");
    const Rgba8Image corrected =
        snapImage(ui, "field-corrected", " --action type:name=abx --action key:name=Backspace --action type:name=c");
    const Rgba8Image reordered =
        snapImage(ui, "field-reordered", " --action type:name=bc --action key:name=Home --action type:name=a --action key:name=End");
    const Rgba8Image selected = snapImage(ui, "field-selected", " --action type:name=abc --action key:name=Shift+Left");
    EXPECT_FALSE(sameImage(snapImage(ui, "field-empty", ""), typed));
    EXPECT_TRUE(sameImage(typed, inTwoParts));
    EXPECT_TRUE(sameImage(typed, corrected)) << "Backspace took the x";
    EXPECT_TRUE(sameImage(typed, reordered)) << "Home and End moved the caret";
    EXPECT_FALSE(sameImage(typed, selected)) << "the selection shows";
}

TEST(SnapText, AMisspeltKeyOrAWidgetThatIsNoFieldIsNamed) {
    const std::string ui = fieldUi();
    const std::string out = " -o " + test::outputPath("cli/field-bad.png");
    const ProgramRun misspelt = runGlint("snap " + ui + out + " --action key:name=Shift+Lfet");
    EXPECT_NE(misspelt.exitCode, 0);
    EXPECT_NE(misspelt.output.find("'Lfet' is not a key"), std::string::npos) << misspelt.output;
    EXPECT_NE(misspelt.output.find("did you mean 'Left'?"), std::string::npos) << misspelt.output;
    const ProgramRun button = runGlint("snap " + ui + out + " --action type:go=x");
    EXPECT_NE(button.exitCode, 0);
    EXPECT_NE(button.output.find("'go' is a <button>, not a text field"), std::string::npos) << button.output;
    const ProgramRun shapeless = runGlint("snap " + ui + out + " --action key:name");
    EXPECT_NE(shapeless.exitCode, 0);
    EXPECT_NE(shapeless.output.find("is not key:ID=NAME"), std::string::npos) << shapeless.output;
}

}  // namespace
}  // namespace glint
