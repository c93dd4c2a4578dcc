#include <glint/RenderBackend.h>

#include "render/gl_program.h"

#include <gtest/gtest.h>

#include <map>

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

TEST(ShaderProgram, MissingIncludeIsAnError) {
    const std::map<std::string, std::string, std::less<>> files = {{"a.glsl", "#include \"missing.glsl\"\n"}};
    Result<std::string> source = gl::expandShaderSource("a.glsl", lookupFrom(files));
    ASSERT_FALSE(source);
    EXPECT_EQ(source.error(), "no embedded shader named 'missing.glsl'");
}

}  // namespace
}  // namespace glint
