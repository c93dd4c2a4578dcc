#pragma once
// The plugin options every command that reads markup takes: --plugin PATH loads a plugin up front (its name then
// satisfies <import plugin="NAME"/>), --no-plugins refuses every import, --plugin-dir-allow DIR loads imports only
// from DIR (each repeatable). Markup that imports a plugin is code (docs/embedding.md, Plugins).
#include <glint/Plugin.h>
#include <glint/Result.h>

#include "command_line.h"

#include <string_view>

namespace glint::cli {

inline constexpr std::string_view kPluginValued[] = {"--plugin", "--plugin-dir-allow"};
inline constexpr std::string_view kPluginFlags[] = {"--no-plugins"};
inline constexpr std::string_view kPluginUsage =
    "  --plugin PATH              load the plugin library PATH first; an <import plugin> of its name\n"
    "                             takes it (repeatable)\n"
    "  --no-plugins               refuse every <import plugin> (the UI loads no library)\n"
    "  --plugin-dir-allow DIR     load imported plugins only from DIR (repeatable)\n";

// `valued` or `flags` with the plugin options added.
std::vector<std::string_view> withPluginOptions(std::vector<std::string_view> options,
                                                std::span<const std::string_view> added);

// Loads every --plugin (printing what each warned of to stderr as "glint NAME: warning: ...") and reads the
// policy; fails naming the plugin that did not load.
Result<PluginImports> readPluginOptions(std::string_view command, const ParsedArguments& args);

}  // namespace glint::cli
