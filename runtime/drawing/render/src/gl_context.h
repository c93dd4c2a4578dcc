#pragma once
// A renderer's tie to the GL context its objects live in. An application may destroy or replace its context, or
// the driver may reset it; the renderer then must not touch the current context with its names, which either
// name nothing or name someone else's objects.
#include "gl/gl.h"

#include <optional>
#include <string>

namespace glint::gl {

// What the current context offers.
bool hasExtension(const char* name);
bool versionAtLeast(int major, int minor);

// Marks the context current at construction with a vertex array object of its own, labelled uniquely where the
// driver has object labels (GL_KHR_debug, ES 3.2). Vertex arrays are never shared between contexts, so only that
// context holds a vertex array of that name with that label.
class ContextMark {
public:
    ContextMark();
    ~ContextMark();
    ContextMark(const ContextMark&) = delete;
    ContextMark& operator=(const ContextMark&) = delete;

    struct Problem {
        std::string what;
        bool permanent = false;  // a reset: the marked context and its objects are gone for good
    };
    // Why the current context cannot draw with the objects made in the marked one: the driver reports a reset
    // (GL_KHR_robustness, ES 3.2), or another context (or none) is current. Nothing when it can.
    std::optional<Problem> problem() const;

private:
    GLuint vertexArray_ = 0;
    std::string label_;
    bool labelled_ = false;
    bool reportsResets_ = false;
};

// While one is alive on a thread, the destructors of Glint's GL objects forget their names instead of deleting
// them: the objects died with their context, and the same names may belong to the context current now.
class AbandonObjects {
public:
    explicit AbandonObjects(bool abandon);
    ~AbandonObjects();
    AbandonObjects(const AbandonObjects&) = delete;
    AbandonObjects& operator=(const AbandonObjects&) = delete;

private:
    bool previous_;
};

// True inside an AbandonObjects(true) on this thread: skip glDelete*.
bool objectsAbandoned();

}  // namespace glint::gl
