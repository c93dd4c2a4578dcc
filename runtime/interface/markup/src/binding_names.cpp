#include "binding_names.h"

#include "widgets/property_values.h"

namespace glint::markup {

BindingNames::BindingNames(const std::vector<DataDeclaration>& declared,
                           const std::set<std::string, std::less<>>& misdeclared)
    : misdeclared_(misdeclared) {
    for (const DataDeclaration& declaration : declared) dataTypes_.emplace(declaration.path, typeOf(declaration.initial));
}

ResolvedName BindingNames::resolve(std::string_view name) const {
    if (const auto declared = dataTypes_.find(name); declared != dataTypes_.end()) {
        return {declared->second, std::string(name), {}};
    }
    if (misdeclared_.count(name)) return {};  // reported at its <value>
    std::vector<std::string_view> paths;
    for (const auto& entry : dataTypes_) paths.push_back(entry.first);
    const std::string hint = didYouMean(name, paths);
    const std::string path(name);
    return {std::nullopt, {},
            "binding to undeclared data '" + path + "'" +
                (hint.empty() ? "; declare it in <data> with <value name=\"" + path + "\" type=\"...\"/>" : hint)};
}

}  // namespace glint::markup
