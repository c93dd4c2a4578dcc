// glint snap --orientation-source: the orientation comes from a source sampled at --time (docs/lighting.md,
// "Orientation sources").
#include "run_glint.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

namespace glint {
namespace {

using test::ProgramRun;
using test::runGlint;

std::string readBytes(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

TEST(CliSnapOrientation, ScriptSampledAtTimeMatchesTheKey) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    const std::string script = test::outputPath("cli/snap-orientation/turn.txt");
    std::ofstream(script) << "# time yaw pitch roll\n0 0 0 0\n2 40 -10 0\n";
    const std::string fromScript = test::outputPath("cli/snap-orientation/from-script.png");
    const std::string fromAngles = test::outputPath("cli/snap-orientation/from-angles.png");
    const std::string atRest = test::outputPath("cli/snap-orientation/at-rest.png");
    const ProgramRun scripted = runGlint("snap " + ui + " -o " + fromScript +
                                         " --size 160x90 --orientation-source script:" + script + " --time 5");
    ASSERT_EQ(scripted.exitCode, 0) << scripted.output;
    ASSERT_EQ(runGlint("snap " + ui + " -o " + fromAngles + " --size 160x90 --orientation 40,-10,0").exitCode, 0);
    ASSERT_EQ(runGlint("snap " + ui + " -o " + atRest + " --size 160x90 --orientation-source fixed:0,0,0").exitCode, 0);
    // After the last key the script clamps to it: the same frame as the key's angles given directly.
    EXPECT_EQ(readBytes(fromScript), readBytes(fromAngles)) << "compare " << fromScript << " with " << fromAngles;
    EXPECT_NE(readBytes(fromScript), readBytes(atRest)) << "the orientation changed nothing in " << fromScript;
}

TEST(CliSnapOrientation, BadSourcesAreNamed) {
    const std::string ui = test::sourcePath("samples/first-button/first-button.xml");
    const std::string out = test::outputPath("cli/snap-orientation/never.png");
    const std::string script = test::outputPath("cli/snap-orientation/bad.txt");
    std::ofstream(script) << "0 0 0 0\n1 0 zero 0\n";
    const ProgramRun bad = runGlint("snap " + ui + " -o " + out + " --orientation-source script:" + script);
    std::printf("%s", bad.output.c_str());
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find(script + ":2:"), std::string::npos);
    EXPECT_EQ(runGlint("snap " + ui + " -o " + out + " --orientation-source compass").exitCode, 1);
    EXPECT_EQ(runGlint("snap " + ui + " -o " + out + " --orientation 1,2,3 --orientation-source fixed:1,2,3").exitCode,
              2);
}

}  // namespace
}  // namespace glint
