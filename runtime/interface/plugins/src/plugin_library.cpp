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

// Loads `opened` as the plugin at `path`.
Result<std::shared_ptr<const Plugin::Contents>> loadLibrary(const std::string& path, const std::string& opened) {
    const std::string where = "plugin '" + pluginName(path) + "' (" + path + ")";
    ::dlerror();
    void* library = ::dlopen(opened.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) return Error{"cannot load the library", Error{loaderMessage()}}.in(where);
    auto* entry = reinterpret_cast<GlintPluginEntry*>(::dlsym(library, GLINT_PLUGIN_ENTRY_NAME));
    if (!entry) {
        ::dlclose(library);
        return Error{"not a Glint plugin: it has no " GLINT_PLUGIN_ENTRY_NAME " entry point"}.in(where);
    }
    int pluginAbi = 0;
    Result<Plugin::Contents> contents = collectRegistration(
        [&](PluginRegistrar& registrar) { pluginAbi = entry(GLINT_ABI_VERSION, &registrar); }, where);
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
    contents.value().modified = fs::last_write_time(path, error);
    contents.value().size = fs::file_size(path, error);
    const fs::path resolved = fs::canonical(path, error);
    if (!error) {
        warnOfOthersWriting(where, resolved, "the library", contents.value().warnings);
        warnOfOthersWriting(where, resolved.parent_path(), "its folder", contents.value().warnings);
    }
    return std::make_shared<const Plugin::Contents>(std::move(contents).value());
}

}  // namespace

Result<Plugin> Plugin::load(const std::string& path) {
    // Without a '/', dlopen would search the system's library path instead of taking the file named.
    Result<std::shared_ptr<const Contents>> loaded =
        loadLibrary(path, fs::path(path).has_parent_path() ? path : "./" + path);
    if (!loaded) return loaded.failure();
    return Plugin(std::move(loaded).value());
}

Result<Plugin> Plugin::reloaded() const {
    if (path().empty()) return *this;
    // A fresh folder for the copy, removed once it is loaded: the mapping outlives the file.
    std::string folder = (fs::temp_directory_path() / "glint-plugin-XXXXXX").string();
    if (!::mkdtemp(folder.data())) return Error{"cannot make a folder for a fresh copy"}.in("plugin '" + name() + "'");
    const fs::path copy = fs::path(folder) / fs::path(path()).filename();
    std::error_code error;
    fs::copy_file(path(), copy, error);
    Result<std::shared_ptr<const Contents>> loaded =
        error ? Result<std::shared_ptr<const Contents>>(Error{"cannot copy the library: " + error.message()})
              : loadLibrary(path(), copy.string());
    fs::remove_all(folder, error);
    if (!loaded) return loaded.failure();
    return Plugin(std::move(loaded).value());
}

}  // namespace glint
