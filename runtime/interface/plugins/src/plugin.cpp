#include "plugins/plugin_contents.h"

#include <algorithm>

namespace glint {
namespace {

// Collects what an entry point registers, keeping the first mistake: the plugin is refused as a whole.
class CollectingRegistrar final : public PluginRegistrar {
public:
    void widgetType(Result<WidgetType> type) override {
        if (!type) return fail(type.failure());
        const std::string& element = type.value().element();
        const bool twice =
            std::ranges::any_of(contents.widgetTypes, [&](const WidgetType& t) { return t.element() == element; });
        if (twice) return fail(Error{"registers <" + element + "> twice"});
        contents.widgetTypes.push_back(std::move(type).value());
    }
    void materials(std::string markup) override { contents.materials.push_back(std::move(markup)); }
    void sampleData(std::string path, std::string value) override {
        contents.sampleData.emplace_back(std::move(path), std::move(value));
    }
    void handler(std::string name, std::function<void(const UiEvent&)> handler) override {
        if (!handler) return fail(Error{"handler '" + name + "' is an empty function"});
        contents.handlers.emplace_back(std::move(name), std::move(handler));
    }

    Plugin::Contents contents;
    std::optional<Error> mistake;

private:
    void fail(Error error) {
        if (!mistake) mistake = std::move(error);
    }
};

}  // namespace

std::string abiVersionName(int abi) { return std::to_string(abi / 100) + "." + std::to_string(abi % 100); }

Result<Plugin::Contents> collectRegistration(const std::function<void(PluginRegistrar&)>& registration,
                                             const std::string& where) {
    CollectingRegistrar registrar;
    registration(registrar);
    if (registrar.mistake) return registrar.mistake->in(where);
    return std::move(registrar.contents);
}

Result<Plugin> Plugin::define(std::string name, const std::function<void(PluginRegistrar&)>& registration) {
    Result<Contents> contents = collectRegistration(registration, "plugin '" + name + "'");
    if (!contents) return contents.failure();
    contents.value().name = std::move(name);
    return Plugin(std::make_shared<const Contents>(std::move(contents).value()));
}

const std::string& Plugin::name() const { return contents_->name; }
const std::string& Plugin::path() const { return contents_->path; }
const std::vector<WidgetType>& Plugin::widgetTypes() const { return contents_->widgetTypes; }
const std::vector<std::string>& Plugin::materials() const { return contents_->materials; }
const std::vector<std::pair<std::string, std::string>>& Plugin::sampleData() const { return contents_->sampleData; }
const std::vector<std::pair<std::string, Plugin::Handler>>& Plugin::handlers() const { return contents_->handlers; }
const std::vector<std::string>& Plugin::warnings() const { return contents_->warnings; }

bool Plugin::changedOnDisk() const {
    if (contents_->path.empty()) return false;
    std::error_code error;
    const auto modified = std::filesystem::last_write_time(contents_->path, error);
    if (error) return false;  // gone: the loaded copy stays what it is
    return modified != contents_->modified || std::filesystem::file_size(contents_->path, error) != contents_->size;
}

}  // namespace glint
