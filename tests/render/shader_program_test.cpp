#include <glint/RenderBackend.h>

#include "render/src/gl_program.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace glint {
namespace {

gl::ShaderLookup lookupFrom(const std::map<std::string, std::string, std::less<>>& files) {
    return [&files](std::string_view name) -> std::optional<std::string_view> {
        const auto found = files.find(name);
        if (found == files.end()) return std::nullopt;
        return std::string_view(found->second);
    };
}

TEST(ShaderProgram, EmbeddedShadersCompileAndLink) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    for (auto [vertex, fragment] : {std::pair{"surface.vert.glsl", "widget.frag.glsl"},
                                    std::pair{"fullscreen.vert.glsl", "tonemap.frag.glsl"}}) {
        Result<gl::Program> program = gl::buildProgram(vertex, fragment);
        EXPECT_TRUE(program) << program.error();
    }
}

TEST(ShaderProgram, CompileErrorNamesTheIncludedFileAndLine) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    const std::map<std::string, std::string, std::less<>> files = {
        {"ok.vert.glsl", "void main() { gl_Position = vec4(0.0); }\n"},
        {"broken.frag.glsl", "out vec4 color;\n#include \"helper.glsl\"\nvoid main() { color = helper(); }\n"},
        {"helper.glsl", "vec4 helper() {\n    return vec4(1.0);\n    this is not glsl;\n}\n"},
    };
    Result<gl::Program> program = gl::buildProgram("ok.vert.glsl", "broken.frag.glsl", lookupFrom(files));
    ASSERT_FALSE(program);
    std::printf("%s\n", program.error().c_str());
    EXPECT_NE(program.error().find("shader broken.frag.glsl does not compile"), std::string::npos);
    EXPECT_NE(program.error().find("helper.glsl:3: "), std::string::npos);
}

// Every surface variant compiles (a feature compiled in alone, and all of them with the bump map), and an error in
// code that only a variant compiles still names its file and line.
TEST(ShaderProgram, EverySurfaceVariantCompilesAndVariantErrorsNameTheirLine) {
    Result<std::unique_ptr<RenderBackend>> backend = createHeadlessBackend({8, 8});
    ASSERT_TRUE(backend) << backend.error();
    const std::vector<std::vector<std::string_view>> variants = {
        {"GLINT_GLASS"}, {"GLINT_ANISOTROPIC"}, {"GLINT_BUMP_MAP"}, {"GLINT_NORMAL_MAP"}, {"GLINT_GLOSS_MAP"},
        {"GLINT_TEXT_RELIEF"},
        {"GLINT_ANISOTROPIC", "GLINT_BUMP_MAP", "GLINT_PARALLAX", "GLINT_NORMAL_MAP", "GLINT_GLOSS_MAP", "GLINT_TEXT_RELIEF"}};
    for (const std::vector<std::string_view>& defines : variants) {
        Result<gl::Program> program = gl::buildProgram("surface.vert.glsl", "widget.frag.glsl", gl::embeddedShaders(), defines);
        EXPECT_TRUE(program) << defines.front() << ": " << program.error();
    }
    const std::map<std::string, std::string, std::less<>> files = {
        {"ok.vert.glsl", "void main() { gl_Position = vec4(0.0); }\n"},
        {"variant.frag.glsl", "out vec4 color;\nvoid main() {\n    color = vec4(1.0);\n#ifdef FEATURE\n    this is not glsl;\n#endif\n}\n"},
    };
    EXPECT_TRUE(gl::buildProgram("ok.vert.glsl", "variant.frag.glsl", lookupFrom(files)));
    const std::string_view feature[] = {"FEATURE"};
    Result<gl::Program> broken = gl::buildProgram("ok.vert.glsl", "variant.frag.glsl", lookupFrom(files), feature);
    ASSERT_FALSE(broken);
    std::printf("%s\n", broken.error().c_str());
    EXPECT_NE(broken.error().find("variant.frag.glsl:5: "), std::string::npos);
}

TEST(ShaderProgram, MissingIncludeIsAnError) {
    const std::map<std::string, std::string, std::less<>> files = {{"a.glsl", "#include \"missing.glsl\"\n"}};
    Result<std::string> source = gl::expandShaderSource("a.glsl", lookupFrom(files));
    ASSERT_FALSE(source);
    EXPECT_EQ(source.error(), "no embedded shader named 'missing.glsl'");
}

}  // namespace
}  // namespace glint
