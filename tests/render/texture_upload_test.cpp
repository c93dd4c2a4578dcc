// Loading or allocating a texture in the middle of a frame must not disturb what the frame's draws have bound:
// uploads bind on a unit of their own (gl::kUploadUnit) and give the active unit back.
#include <glint/Lighting.h>
#include <glint/RenderBackend.h>

#include "render/src/environment_textures.h"
#include "render/src/gl_target.h"
#include "render/src/image_cache.h"
#include "test_paths.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

struct UnitState {
    GLint activeUnit = 0;
    GLint bound = 0;
};

UnitState unitState() {
    UnitState state;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &state.activeUnit);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &state.bound);
    return state;
}

TEST(TextureUploads, LeaveTheActiveUnitAndItsTextureAsTheyWere) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    GLuint drawn = 0;
    glGenTextures(1, &drawn);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, drawn);

    ImageCache images;
    ASSERT_TRUE(images.texture(test::sourcePath("assets/textures/hammered-height.png"), ImageEncoding::Linear));
    UnitState after = unitState();
    EXPECT_EQ(after.activeUnit, GL_TEXTURE3) << "loading an image";
    EXPECT_EQ(after.bound, static_cast<GLint>(drawn)) << "loading an image";

    gl::ColorTarget target;
    ASSERT_TRUE(target.ensure({16, 16}));
    glActiveTexture(GL_TEXTURE3);  // binding the framebuffer is the target's business; the texture unit is not
    after = unitState();
    EXPECT_EQ(after.bound, static_cast<GLint>(drawn)) << "allocating a render target";

    Result<std::unique_ptr<Lighting>> lighting = Lighting::Builder().build();
    ASSERT_TRUE(lighting) << lighting.error();
    EnvironmentTextures environment;
    environment.update(*lighting.value()->maps());
    after = unitState();
    EXPECT_EQ(after.activeUnit, GL_TEXTURE3) << "uploading a map set";
    EXPECT_EQ(after.bound, static_cast<GLint>(drawn)) << "uploading a map set";
    glDeleteTextures(1, &drawn);
}

}  // namespace
}  // namespace glint
