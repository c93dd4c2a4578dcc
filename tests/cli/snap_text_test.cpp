// glint snap's type and key actions: text typed into a field and keys pressed there reach the frame as the same
// edits made through the API would, and a key that is no key is named with the nearest one.
#include <glint/ImageFile.h>

#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

namespace glint {
namespace {

using test::ProgramRun;
using test::runGlint;

std::string fieldUi() {
    const std::string ui = test::outputPath("cli/field.xml");
    std::ofstream(ui) << "<ui width=\"200\" height=\"60\">\n  <text-field id=\"name\" width=\"180\"/>\n"
                         "  <button id=\"go\" width=\"10\" height=\"10\"/>\n</ui>\n";
    return ui;
}

Rgba8Image snap(const std::string& ui, const std::string& name, const std::string& actions) {
    const std::string out = test::outputPath("cli/" + name + ".png");
    const ProgramRun run = runGlint("snap " + ui + " -o " + out + actions);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    Result<Rgba8Image> image = readImage8(out);
    EXPECT_TRUE(image) << image.error();
    return image ? std::move(image).value() : Rgba8Image{};
}

bool same(const Rgba8Image& a, const Rgba8Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), sizeof(Rgba8) * static_cast<std::size_t>(a.width()) * a.height()) == 0;
}

TEST(SnapText, TypedTextAndKeysMakeTheEditTheyName) {
    const std::string ui = fieldUi();
    const Rgba8Image typed = snap(ui, "field-typed", " --action type:name=abc");
    const Rgba8Image inTwoParts = snap(ui, "field-two", " --action type:name=ab --action type:name=c");
    const Rgba8Image corrected =
        snap(ui, "field-corrected", " --action type:name=abx --action key:name=Backspace --action type:name=c");
    const Rgba8Image reordered =
        snap(ui, "field-reordered", " --action type:name=bc --action key:name=Home --action type:name=a --action key:name=End");
    const Rgba8Image selected = snap(ui, "field-selected", " --action type:name=abc --action key:name=Shift+Left");
    EXPECT_FALSE(same(snap(ui, "field-empty", ""), typed));
    EXPECT_TRUE(same(typed, inTwoParts));
    EXPECT_TRUE(same(typed, corrected)) << "Backspace took the x";
    EXPECT_TRUE(same(typed, reordered)) << "Home and End moved the caret";
    EXPECT_FALSE(same(typed, selected)) << "the selection shows";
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
