// Plugin::load: the shared library side of a plugin (dlopen, the entry point, the ABI check).
#include "plugins/plugin_contents.h"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string pluginName(const fs::path& path) {
    std::string name = path.filename().string();
    if (name.ends_with(".so")) name.resize(name.size() - 3);
    if (name.starts_with("lib") && name.size() > 3) name.erase(0, 3);
    return name;
}

// Another user who may write the library or its folder may replace the code this program runs.
void warnOfOthersWriting(const std::string& where, const fs::path& path, const std::string& what,
                         std::vector<std::string>& warnings) {
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0) return;
    if (status.st_mode & S_IWOTH) {
        warnings.push_back(where + ": " + what + " '" + path.string() +
                           "' may be written by every user, who could replace the code it runs");
    } else if (status.st_uid != ::geteuid() && status.st_uid != 0) {
        warnings.push_back(where + ": " + what + " '" + path.string() + "' belongs to another user (uid " +
                           std::to_string(status.st_uid) + "), who could replace the code it runs");
    }
}

std::string loaderMessage() {
    const char* message = ::dlerror();
    return message ? message : "unknown dlopen failure";
}

}  // namespace

Result<Plugin> Plugin::load(const std::string& path) {
    const std::string where = "plugin '" + pluginName(path) + "' (" + path + ")";
    // Without a '/', dlopen would search the system's library path instead of taking the file named.
    const std::string opened = fs::path(path).has_parent_path() ? path : "./" + path;
    ::dlerror();
    void* library = ::dlopen(opened.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) return Error{"cannot load the library", Error{loaderMessage()}}.in(where);
    auto* entry = reinterpret_cast<GlintPluginEntry*>(::dlsym(library, GLINT_PLUGIN_ENTRY_NAME));
    if (!entry) {
        ::dlclose(library);
        return Error{"not a Glint plugin: it has no " GLINT_PLUGIN_ENTRY_NAME " entry point"}.in(where);
    }
    int pluginAbi = 0;
    Result<Contents> contents = collectRegistration([&](PluginRegistrar& registrar) { pluginAbi = entry(GLINT_ABI_VERSION, &registrar); }, where);
    if (pluginAbi != GLINT_ABI_VERSION) {
        ::dlclose(library);
        return Error{"built against Glint ABI " + abiVersionName(pluginAbi) + ", but this is Glint " GLINT_VERSION_STRING
                     " (ABI " + abiVersionName(GLINT_ABI_VERSION) + "): rebuild it against this Glint"}.in(where);
    }
    if (!contents) {
        ::dlclose(library);
        return contents.failure();
    }
    // Registered, it stays loaded for good: its widget types' draw functions are its code.
    ::dlopen(opened.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
    ::dlclose(library);

    contents.value().name = pluginName(path);
    contents.value().path = path;
    std::error_code error;
    const fs::path resolved = fs::canonical(path, error);
    if (!error) {
        warnOfOthersWriting(where, resolved, "the library", contents.value().warnings);
        warnOfOthersWriting(where, resolved.parent_path(), "its folder", contents.value().warnings);
    }
    return Plugin(std::make_shared<const Contents>(std::move(contents).value()));
}

}  // namespace glint
