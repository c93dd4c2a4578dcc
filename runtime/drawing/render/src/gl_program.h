#pragma once
// Compiling and linking the embedded GLSL programs, with errors that name the shader file and line.
#include <glint/Result.h>

#include "gl/gl.h"

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

namespace glint::gl {

// A linked program; deletes itself. Move-only.
class Program {
public:
    Program() = default;
    explicit Program(GLuint name) : name_(name) {}
    Program(Program&& other) noexcept : name_(other.name_), locations_(std::move(other.locations_)) { other.name_ = 0; }
    Program& operator=(Program&& other) noexcept;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    ~Program();

    GLuint name() const { return name_; }
    // The uniform's location, looked up once per name.
    GLint uniform(const std::string& uniformName) const;

private:
    GLuint name_ = 0;
    mutable std::unordered_map<std::string, GLint> locations_;
};

// Finds a shader file's text by name; the default is the set embedded from shaders/ at build time.
using ShaderLookup = std::function<std::optional<std::string_view>(std::string_view fileName)>;
ShaderLookup embeddedShaders();

// Expands `#include "file"` lines, prefixes the GLSL ES 3.00 header and a `#define` for each of `defines`, and
// marks each part with `#line` so that compiler messages map back to the file and line they came from
// ("widget.frag.glsl:42: error: ..."). Defines select the variant of a shader with optional features.
Result<std::string> expandShaderSource(std::string_view fileName, const ShaderLookup& lookup = embeddedShaders(),
                                       std::span<const std::string_view> defines = {});

Result<Program> buildProgram(std::string_view vertexFile, std::string_view fragmentFile,
                             const ShaderLookup& lookup = embeddedShaders(),
                             std::span<const std::string_view> defines = {});

}  // namespace glint::gl
