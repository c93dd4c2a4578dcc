#pragma once
// Where cut, copy and paste in a text field put and take text. A window backend gives the system's
// (WindowBackend::clipboard, GLFW's in a GLFW window); an application that owns its window supplies its own
// (Ui::setClipboard); a Ui without one keeps an in-memory clipboard of its own, as headless frames do.
#include <glint/Export.h>

#include <string>
#include <string_view>

namespace glint {

class GLINT_API Clipboard {
public:
    virtual ~Clipboard() = default;
    // The text on the clipboard as UTF-8; empty when it holds none (or holds something that is not text).
    virtual std::string text() const = 0;
    virtual void setText(std::string_view utf8) = 0;
};

// A clipboard that is a string: what a Ui uses until it is given another.
class GLINT_API MemoryClipboard final : public Clipboard {
public:
    std::string text() const override { return text_; }
    void setText(std::string_view utf8) override { text_ = std::string(utf8); }

private:
    std::string text_;
};

}  // namespace glint
