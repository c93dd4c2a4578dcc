#include <glint/Lighting.h>
#include <glint/Result.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace glint {
namespace {

TEST(Result, AnErrorPassedOnKeepsEachLayersContextAndReadsAsOneMessage) {
    const Error origin{"no such file"};
    const Error read{"cannot read image 'a.png'", origin};
    const Error placed = read.in("panel.xml:3:7");
    EXPECT_EQ(placed.message(), "panel.xml:3:7: cannot read image 'a.png': no such file");
    EXPECT_EQ(placed.where(), "panel.xml:3:7");
    EXPECT_EQ(placed.what(), "cannot read image 'a.png'");
    ASSERT_NE(placed.cause(), nullptr);
    EXPECT_EQ(placed.cause()->message(), "no such file");
    EXPECT_EQ(placed.cause()->cause(), nullptr);
    // A second place wraps the first instead of replacing it.
    const Error twice = placed.in("theme");
    EXPECT_EQ(twice.message(), "theme: panel.xml:3:7: cannot read image 'a.png': no such file");
    EXPECT_EQ(twice.where(), "theme");
    EXPECT_EQ(twice.what(), "");
    ASSERT_NE(twice.cause(), nullptr);
    EXPECT_EQ(twice.cause()->where(), "panel.xml:3:7");
}

TEST(Result, VoidSucceedsWithNothingAndFailsWithTheError) {
    const Result<void> done = {};
    EXPECT_TRUE(done.ok());
    const Result<void> failed = Error{"the disk is full"}.in("write 'a.hdr'");
    EXPECT_FALSE(failed);
    EXPECT_EQ(failed.error(), "write 'a.hdr': the disk is full");
    EXPECT_EQ(failed.failure().where(), "write 'a.hdr'");
}

TEST(Result, TheLibrarysErrorsSayWhatFailedAndKeepTheCause) {
    const std::string missing = (std::filesystem::temp_directory_path() / "glint-no-such-probe.hdr").string();
    const Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().source(missing).reflectionWidth(64).build();
    ASSERT_FALSE(lighting);
    EXPECT_EQ(lighting.error(), "cannot read environment image '" + missing + "': no such file");
    EXPECT_EQ(lighting.failure().what(), "cannot read environment image '" + missing + "'");
    ASSERT_NE(lighting.failure().cause(), nullptr);
    EXPECT_EQ(lighting.failure().cause()->message(), "no such file");
}

}  // namespace
}  // namespace glint
