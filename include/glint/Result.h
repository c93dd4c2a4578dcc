#pragma once
// A value or the reason there is none. Glint reports failures as values; no exception leaves the library.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace glint {

// Why something failed: what went wrong, where (a file, a source, a parameter; may be empty) and the failure
// that caused it (may be none). A layer that passes a failure on says what it was doing with
// Error{what, cause} or where with cause.in(where), rather than prefixing the cause's text, so that each part
// stays readable on its own. The message joins the parts with ": ", outermost first:
// "environment source 'a.hdr': cannot read image 'a.hdr': not a PNG, JPEG, OpenEXR or Radiance HDR file".
class Error {
public:
    explicit Error(std::string what) : what_(std::move(what)) { compose(); }
    Error(std::string what, Error cause)
        : what_(std::move(what)), cause_(std::make_shared<const Error>(std::move(cause))) {
        compose();
    }

    // This failure as seen from `where`: "where: <this message>".
    Error in(std::string where) const {
        Error placed = where_.empty() ? *this : Error(std::string(), *this);
        placed.where_ = std::move(where);
        placed.compose();
        return placed;
    }

    const std::string& what() const { return what_; }
    const std::string& where() const { return where_; }
    const Error* cause() const { return cause_.get(); }
    const std::string& message() const { return message_; }

private:
    void compose() {
        message_.clear();
        append(where_);
        append(what_);
        if (cause_) append(cause_->message_);
    }
    void append(const std::string& part) {
        if (part.empty()) return;
        if (!message_.empty()) message_ += ": ";
        message_ += part;
    }

    std::string what_;
    std::string where_;
    std::shared_ptr<const Error> cause_;
    std::string message_;
};

template <typename T>
class Result {
public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(state_); }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<T>(state_); }
    const T& value() const& { return std::get<T>(state_); }
    T&& value() && { return std::get<T>(std::move(state_)); }
    // Only when !ok(). failure() is the error with its parts; error() its message.
    const Error& failure() const { return std::get<Error>(state_); }
    const std::string& error() const { return failure().message(); }

private:
    std::variant<T, Error> state_;
};

// Success that carries no value, or the reason for failure: `return {};` succeeds.
template <>
class Result<void> {
public:
    Result() = default;
    Result(Error error) : error_(std::move(error)) {}

    bool ok() const { return !error_; }
    explicit operator bool() const { return ok(); }

    const Error& failure() const { return *error_; }
    const std::string& error() const { return failure().message(); }

private:
    std::optional<Error> error_;
};

}  // namespace glint
