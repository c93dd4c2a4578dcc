#pragma once
// Plugins: shared libraries that add widget types, materials and, for previews, sample data and handlers. Markup
// imports one by name (<import plugin="meters"/>), glint's commands take one with --plugin, and an application may
// load one itself. docs/embedding.md writes one from an empty folder.
//
//     #include <glint/Plugin.h>
//
//     GLINT_PLUGIN(registrar) {
//         registrar.widgetType(glint::WidgetType::Builder("level-meter").number("value", 0, 0, 1).draw(...).build());
//         registrar.sampleData("player.volume", "0.6");
//     }
//
// Loading a plugin runs its code with the program's rights: markup that imports one is code, to be trusted as the
// program is. PluginImports says which imports a UI may load; a library in a folder that others may write loads
// with a warning.
#include <glint/Export.h>
#include <glint/Result.h>
#include <glint/Version.h>
#include <glint/WidgetType.h>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace glint {

struct UiEvent;  // glint/Ui.h

// What a plugin's entry point registers into. A mistake (a type whose build failed, an element registered twice)
// is the plugin's registration error: the loader refuses the plugin, naming it and the mistake.
class GLINT_API PluginRegistrar {
public:
    virtual ~PluginRegistrar() = default;
    virtual void widgetType(Result<WidgetType> type) = 0;
    // <material> elements as <materials> holds them: <material name="meter-pad" extends="plastic" roughness="0.3"/>.
    // A UI that imports the plugin may name them; image paths are relative to the library's folder.
    virtual void materials(std::string markup) = 0;
    // For previews (glint view, snap, bench, test): the value a declared data path of a UI that imports the plugin
    // takes before the command's own --data, as --data PATH=VALUE would give it. An application's data is never
    // touched.
    virtual void sampleData(std::string path, std::string value) = 0;
    // For previews of a UI that imports the plugin: what glint's commands run for on-click="NAME" or on-change="NAME".
    virtual void handler(std::string name, std::function<void(const UiEvent&)> handler) = 0;
};

// A loaded plugin: what its entry point registered. Copies share it. The library stays loaded for the rest of the
// process, since its widget types' draw functions live in it and a Ui, a registry or a copy may hold them anywhere.
class GLINT_API Plugin {
public:
    using Handler = std::function<void(const UiEvent&)>;

    // Loads the shared library at `path` and runs its entry point. Fails, naming the library, when it cannot be
    // loaded (the loader's own message), has no glint_plugin_v1 entry point, was built against another ABI
    // version (both named) or registered something wrong.
    static Result<Plugin> load(const std::string& path);
    // A plugin whose registration is a function of this program: what tests, the fuzzer and an application that
    // links its widgets in use to stand for a library. `name` is what <import plugin> names it by.
    static Result<Plugin> define(std::string name, const std::function<void(PluginRegistrar&)>& registration);

    // The name markup imports it by: the library's file name less "lib" and ".so" (meters.so and libmeters.so
    // are both "meters").
    const std::string& name() const;
    const std::string& path() const;  // the library's path; empty for a defined plugin
    const std::vector<WidgetType>& widgetTypes() const;
    const std::vector<std::string>& materials() const;
    const std::vector<std::pair<std::string, std::string>>& sampleData() const;
    const std::vector<std::pair<std::string, Handler>>& handlers() const;
    // What loading it warned of: a folder that every user, or another user, may write.
    const std::vector<std::string>& warnings() const;
    // Whether the library file at path() is no longer the one loaded (rebuilt since; a defined plugin never is).
    bool changedOnDisk() const;
    // Loads the library at path() again, as it is now, from a fresh copy: the loader would give the library
    // already loaded from a path back, old code and all. What Ui::reload does for a plugin rebuilt since.
    Result<Plugin> reloaded() const;

    struct Contents;

private:
    explicit Plugin(std::shared_ptr<const Contents> contents) : contents_(std::move(contents)) {}
    std::shared_ptr<const Contents> contents_;
};

// Which <import plugin> elements a UI may load (Ui::loadFile, Ui::loadString). A refused import is an error at
// the import, so a UI folder received from elsewhere cannot make the program load a library it ships.
struct PluginImports {
    bool allowed = true;  // false: every import is refused
    // When not empty, only libraries inside these folders load (resolved through symbolic links).
    std::vector<std::string> folders = {};
    // Plugins the program loaded itself (glint --plugin): an import of one of their names takes it, unsearched.
    std::vector<Plugin> loaded = {};
};

}  // namespace glint

// The entry point the loader looks up, by this name, with C linkage. It is called with the loading Glint's
// GLINT_ABI_VERSION and returns the one the plugin was built against; it registers only when the two are equal,
// so a mismatched plugin runs none of its code against types whose layout it does not know.
extern "C" {
using GlintPluginEntry = int(int hostAbi, glint::PluginRegistrar* registrar);
}
#define GLINT_PLUGIN_ENTRY_NAME "glint_plugin_v1"

// Defines the entry point around the body that follows, which registers into `registrar`.
#define GLINT_PLUGIN(registrar)                                                                        \
    static void glintRegisterPlugin(glint::PluginRegistrar& registrar);                                \
    extern "C" GLINT_API int glint_plugin_v1(int hostAbi, glint::PluginRegistrar* glintRegistrar) {   \
        if (hostAbi == GLINT_ABI_VERSION) glintRegisterPlugin(*glintRegistrar);                        \
        return GLINT_ABI_VERSION;                                                                      \
    }                                                                                                  \
    static void glintRegisterPlugin(glint::PluginRegistrar& registrar)
