#include "gl_context.h"

// Object labels and reset status are ES 3.2 entry points; each is called only once the context says it has them.
#include <GLES3/gl32.h>

#include <atomic>
#include <cstring>

namespace glint::gl {
namespace {

thread_local bool abandoning = false;
std::atomic<unsigned long long> marksMade{0};

const char* resetKind(GLenum status) {
    switch (status) {
        case GL_GUILTY_CONTEXT_RESET: return "caused by its own commands";
        case GL_INNOCENT_CONTEXT_RESET: return "caused elsewhere";
        default: return "cause unknown";
    }
}

}  // namespace

bool hasExtension(const char* name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* extension = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (extension != nullptr && std::strcmp(extension, name) == 0) return true;
    }
    return false;
}

bool versionAtLeast(int major, int minor) {
    GLint actualMajor = 0, actualMinor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &actualMajor);
    glGetIntegerv(GL_MINOR_VERSION, &actualMinor);
    return actualMajor > major || (actualMajor == major && actualMinor >= minor);
}

ContextMark::ContextMark()
    : label_("glint context mark " + std::to_string(marksMade.fetch_add(1, std::memory_order_relaxed) + 1)),
      labelled_(versionAtLeast(3, 2) || hasExtension("GL_KHR_debug")),
      reportsResets_(versionAtLeast(3, 2) || hasExtension("GL_KHR_robustness") || hasExtension("GL_EXT_robustness")) {
    glGenVertexArrays(1, &vertexArray_);
    glBindVertexArray(vertexArray_);  // a vertex array exists from its first binding
    glBindVertexArray(0);
    if (labelled_) glObjectLabel(GL_VERTEX_ARRAY, vertexArray_, -1, label_.c_str());
}

ContextMark::~ContextMark() {
    if (!objectsAbandoned()) glDeleteVertexArrays(1, &vertexArray_);
}

std::optional<ContextMark::Problem> ContextMark::problem() const {
    if (reportsResets_) {
        if (const GLenum status = glGetGraphicsResetStatus(); status != GL_NO_ERROR) {
            return Problem{std::string("was reset by the driver (") + resetKind(status) + ")", true};
        }
    }
    bool same = glIsVertexArray(vertexArray_) == GL_TRUE;
    if (same && labelled_) {
        char label[64] = {};
        GLsizei length = 0;
        glGetObjectLabel(GL_VERTEX_ARRAY, vertexArray_, sizeof label, &length, label);
        same = label_ == std::string(label, static_cast<std::size_t>(length));
    }
    if (!same) return Problem{"is not current: it was destroyed, or another context is current", false};
    return std::nullopt;
}

AbandonObjects::AbandonObjects(bool abandon) : previous_(abandoning) { abandoning = abandoning || abandon; }
AbandonObjects::~AbandonObjects() { abandoning = previous_; }

bool objectsAbandoned() { return abandoning; }

}  // namespace glint::gl
