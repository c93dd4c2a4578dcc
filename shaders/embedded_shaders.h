#pragma once
// Shader sources from shaders/*.glsl, embedded at build time.
#include <optional>
#include <string_view>

namespace glint::shaders {
// The text of the shader file `name` (for example "widget.frag.glsl"), or nothing when no such file was embedded.
std::optional<std::string_view> find(std::string_view name);
}  // namespace glint::shaders
