#include "plugin_options.h"

#include <cstdio>

namespace glint::cli {

std::vector<std::string_view> withPluginOptions(std::vector<std::string_view> options,
                                                std::span<const std::string_view> added) {
    options.insert(options.end(), added.begin(), added.end());
    return options;
}

Result<PluginImports> readPluginOptions(std::string_view command, const ParsedArguments& args) {
    PluginImports imports;
    for (const auto& [option, value] : args.options) {
        if (option == "--no-plugins") imports.allowed = false;
        if (option == "--plugin-dir-allow") imports.folders.push_back(value);
        if (option != "--plugin") continue;
        Result<Plugin> plugin = Plugin::load(value);
        if (!plugin) return Error{"--plugin", plugin.failure()};
        for (const std::string& warning : plugin.value().warnings()) {
            std::fprintf(stderr, "glint %.*s: warning: %s\n", static_cast<int>(command.size()), command.data(),
                         warning.c_str());
        }
        imports.loaded.push_back(std::move(plugin).value());
    }
    return imports;
}

}  // namespace glint::cli
