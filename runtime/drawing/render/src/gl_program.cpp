#include "gl_program.h"

#include "gl_context.h"

#include "embedded_shaders.h"

#include <sstream>
#include <vector>

namespace glint::gl {
namespace {

constexpr std::string_view kHeader = "#version 300 es\nprecision highp float;\nprecision highp int;\n";

// Expanded sources carry `#line N S` directives; S indexes this list so that compiler logs can be mapped back.
struct SourceFiles {
    std::vector<std::string> names;
    int indexOf(std::string_view name) {
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (names[i] == name) return static_cast<int>(i);
        }
        names.emplace_back(name);
        return static_cast<int>(names.size() - 1);
    }
};

Result<bool> expandInto(std::string_view fileName, const ShaderLookup& lookup, SourceFiles& files, std::string& out,
                        int depth) {
    if (depth > 8) return Error{"shader include depth exceeds 8 at '" + std::string(fileName) + "'"};
    const std::optional<std::string_view> text = lookup(fileName);
    if (!text) return Error{"no embedded shader named '" + std::string(fileName) + "'"};
    const int fileIndex = files.indexOf(fileName);
    std::istringstream lines{std::string(*text)};
    std::string line;
    int lineNumber = 0;
    out += "#line 1 " + std::to_string(fileIndex) + "\n";
    while (std::getline(lines, line)) {
        ++lineNumber;
        constexpr std::string_view kInclude = "#include \"";
        if (line.rfind(kInclude, 0) == 0) {
            const std::size_t end = line.find('"', kInclude.size());
            if (end == std::string::npos) {
                return Error{std::string(fileName) + ":" + std::to_string(lineNumber) + ": malformed #include"};
            }
            Result<bool> included =
                expandInto(std::string_view(line).substr(kInclude.size(), end - kInclude.size()), lookup, files,
                           out, depth + 1);
            if (!included) return included;
            out += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileIndex) + "\n";
            continue;
        }
        out += line;
        out += '\n';
    }
    return true;
}

// Mesa writes "S:L(C): error: ..." with S the #line source number; other drivers "ERROR: S:L: ...".
std::string mapLog(const std::string& log, const SourceFiles& files) {
    std::istringstream lines(log);
    std::string line, mapped;
    while (std::getline(lines, line)) {
        std::size_t start = line.rfind("ERROR: ", 0) == 0 ? 7 : 0;
        int source = -1, lineNumber = -1;
        if (std::sscanf(line.c_str() + start, "%d:%d", &source, &lineNumber) == 2 && source >= 0 &&
            static_cast<std::size_t>(source) < files.names.size()) {
            const std::size_t afterLocation = line.find(": ", start);
            const std::string message = afterLocation == std::string::npos ? line : line.substr(afterLocation + 2);
            mapped += files.names[source] + ":" + std::to_string(lineNumber) + ": " + message + "\n";
        } else if (!line.empty()) {
            mapped += line + "\n";
        }
    }
    return mapped;
}

Result<std::string> expandWithHeader(std::string_view fileName, const ShaderLookup& lookup, SourceFiles& files,
                                     std::span<const std::string_view> defines) {
    std::string source(kHeader);
    for (std::string_view define : defines) source += "#define " + std::string(define) + "\n";
    if (Result<bool> expanded = expandInto(fileName, lookup, files, source, 0); !expanded) {
        return Error{expanded.error()};
    }
    return source;
}

Result<GLuint> compile(GLenum stage, std::string_view fileName, const ShaderLookup& lookup,
                       std::span<const std::string_view> defines) {
    SourceFiles files;
    Result<std::string> source = expandWithHeader(fileName, lookup, files, defines);
    if (!source) return Error{source.error()};
    const GLuint shader = glCreateShader(stage);
    const char* text = source.value().c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (compiled == GL_TRUE) return shader;
    GLint logLength = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &logLength);
    std::string log(static_cast<std::size_t>(logLength > 0 ? logLength : 1), '\0');
    glGetShaderInfoLog(shader, logLength, nullptr, log.data());
    glDeleteShader(shader);
    return Error{"shader " + std::string(fileName) + " does not compile:\n" + mapLog(log.c_str(), files)};
}

}  // namespace

Program& Program::operator=(Program&& other) noexcept {
    if (this != &other) {
        if (name_ != 0) glDeleteProgram(name_);
        name_ = other.name_;
        locations_ = std::move(other.locations_);
        other.name_ = 0;
    }
    return *this;
}

GLint Program::uniform(const std::string& uniformName) const {
    const auto found = locations_.find(uniformName);
    if (found != locations_.end()) return found->second;
    const GLint location = glGetUniformLocation(name_, uniformName.c_str());
    locations_.emplace(uniformName, location);
    return location;
}

Program::~Program() {
    if (name_ != 0 && !objectsAbandoned()) glDeleteProgram(name_);
}

ShaderLookup embeddedShaders() { return [](std::string_view fileName) { return shaders::find(fileName); }; }

Result<std::string> expandShaderSource(std::string_view fileName, const ShaderLookup& lookup,
                                       std::span<const std::string_view> defines) {
    SourceFiles files;
    return expandWithHeader(fileName, lookup, files, defines);
}

Result<Program> buildProgram(std::string_view vertexFile, std::string_view fragmentFile, const ShaderLookup& lookup,
                             std::span<const std::string_view> defines) {
    Result<GLuint> vertex = compile(GL_VERTEX_SHADER, vertexFile, lookup, defines);
    if (!vertex) return Error{vertex.error()};
    Result<GLuint> fragment = compile(GL_FRAGMENT_SHADER, fragmentFile, lookup, defines);
    if (!fragment) {
        glDeleteShader(vertex.value());
        return Error{fragment.error()};
    }
    Program program(glCreateProgram());
    glAttachShader(program.name(), vertex.value());
    glAttachShader(program.name(), fragment.value());
    glLinkProgram(program.name());
    glDeleteShader(vertex.value());
    glDeleteShader(fragment.value());
    GLint linked = GL_FALSE;
    glGetProgramiv(program.name(), GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
        char log[2048] = {};
        glGetProgramInfoLog(program.name(), sizeof log, nullptr, log);
        return Error{"program " + std::string(vertexFile) + " + " + std::string(fragmentFile) +
                     " does not link: " + log};
    }
    return program;
}

}  // namespace glint::gl
