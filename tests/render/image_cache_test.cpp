// The picture cache is bounded: past kMaxCachedImages files (or its texel bound) the least recently used goes and
// is read again when next asked for, while pictures in use stay; an unreadable file is read once, and drawn in
// every row of a list view for many frames it is named once.
#include <glint/ImageFile.h>
#include <glint/Lighting.h>
#include <glint/Renderer.h>
#include <glint/Ui.h>

#include "headless_scene.h"
#include "render/src/image_cache.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace glint {
namespace {

std::filesystem::path pictures() {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "glint_image_cache_test";
    std::filesystem::create_directories(folder);
    return folder;
}

std::string picture(int index) {
    const std::filesystem::path path = pictures() / ("cover" + std::to_string(index) + ".png");
    if (!std::filesystem::exists(path)) {
        Rgba8Image image(4, 4);
        EXPECT_TRUE(writePng(image, path.string()));
    }
    return path.string();
}

TEST(ImageCache, HoldsAtMostItsBoundAndEvictsTheLeastRecentlyUsed) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    ImageCache images;
    const int files = static_cast<int>(kMaxCachedImages) + 44;
    for (int i = 0; i < files; ++i) {
        ASSERT_TRUE(images.texture(picture(i), ImageEncoding::Srgb));
        ASSERT_TRUE(images.texture(picture(0), ImageEncoding::Srgb)) << "the picture in use on every frame";
    }
    EXPECT_EQ(images.entries(), kMaxCachedImages);
    EXPECT_EQ(images.filesRead(), static_cast<std::size_t>(files)) << "each read once, picture 0 kept";
    // 4 x 4 texels and their mip levels of 2 x 2 and 1 x 1, four bytes each.
    EXPECT_EQ(images.texelBytes(), kMaxCachedImages * (16 + 4 + 1) * 4);
    ASSERT_TRUE(images.texture(picture(files - 1), ImageEncoding::Srgb));
    EXPECT_EQ(images.filesRead(), static_cast<std::size_t>(files)) << "a recent one is still there";
    ASSERT_TRUE(images.texture(picture(1), ImageEncoding::Srgb));
    EXPECT_EQ(images.filesRead(), static_cast<std::size_t>(files) + 1) << "the oldest was evicted and is read again";
    EXPECT_EQ(images.entries(), kMaxCachedImages);
}

TEST(ImageCache, AnUnreadableFileIsReadOnceAndGivesTheSameErrorEachTime) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    ImageCache images;
    const std::string missing = (pictures() / "no-such-cover.png").string();
    const Result<GLuint> first = images.texture(missing, ImageEncoding::Srgb);
    const Result<GLuint> again = images.texture(missing, ImageEncoding::Srgb);
    ASSERT_FALSE(first);
    ASSERT_FALSE(again);
    EXPECT_EQ(first.error(), again.error());
    EXPECT_EQ(images.filesRead(), 1u);
    EXPECT_EQ(images.texelBytes(), 0u);
}

TEST(ImageCache, TheTexelBoundEvictsToo) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    ImageCache images(100, 3 * (16 + 4 + 1) * 4);
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(images.texture(picture(i), ImageEncoding::Srgb));
    EXPECT_EQ(images.entries(), 3u);
    EXPECT_EQ(images.texelBytes(), 3u * (16 + 4 + 1) * 4);
}

TEST(ImageCache, AMissingCoverInEveryRowOfAListViewIsNamedOnce) {
    HeadlessScene scene = test::openHeadlessScene(R"(<ui width="120" height="200" bloom="0">
  <data>
    <list name="tracks">
      <field name="cover" type="image"/>
      <item cover="no-such-cover.png"/><item cover="no-such-cover.png"/><item cover="no-such-cover.png"/>
      <item cover="no-such-cover.png"/><item cover="no-such-cover.png"/><item cover="no-such-cover.png"/>
    </list>
  </data>
  <list-view id="tracks" model="{tracks}" row-height="40" height="fill" width="fill">
    <image src="{item.cover}" material="chrome" width="40"/>
  </list-view>
</ui>)", "covers.xml", PixelSize{120, 200});
    ASSERT_TRUE(scene.ready());
    testing::internal::CaptureStderr();
    for (int frame = 0; frame < 10; ++frame) {
        ASSERT_TRUE(scene.renderer->render(*scene.ui, *scene.lighting));
        ASSERT_TRUE(scene.ui->scroll("tracks", 0.0f, frame % 2 ? 20.0f : -20.0f));
    }
    const std::string printed = testing::internal::GetCapturedStderr();
    std::size_t named = 0;
    for (std::size_t at = printed.find("cannot read image"); at != std::string::npos;
         at = printed.find("cannot read image", at + 1)) {
        ++named;
    }
    EXPECT_EQ(named, 1u) << printed;
    EXPECT_NE(printed.find("covers.xml:10:17: cannot read image 'no-such-cover.png'"), std::string::npos) << printed;
}

}  // namespace
}  // namespace glint
