#include "binding_names.h"

#include "element_checks.h"
#include "widgets/property_values.h"

namespace glint::markup {
namespace {

constexpr std::string_view kItem = "item.";

}  // namespace

bool isRowPath(std::string_view path) { return path.starts_with(kItem); }

std::optional<std::optional<std::size_t>> rowInput(std::string_view path, const std::vector<ListField>& fields) {
    if (!isRowPath(path)) return std::nullopt;
    const std::string_view name = path.substr(kItem.size());
    if (name == "index") return std::optional<std::size_t>();
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].name == name) return std::optional<std::size_t>(i);
    }
    return std::nullopt;
}

BindingNames::BindingNames(const std::vector<DataDeclaration>& declared,
                           const std::set<std::string, std::less<>>& misdeclared)
    : misdeclared_(misdeclared) {
    for (const DataDeclaration& declaration : declared) dataTypes_.emplace(declaration.path, typeOf(declaration.initial));
}

void BindingNames::enterRow(const std::vector<ListField>* fields) { rows_.push_back(fields); }
void BindingNames::leaveRow() { rows_.pop_back(); }

ResolvedName BindingNames::resolveInRow(std::string_view name) const {
    const std::string path(name);
    const std::string_view field = name.substr(kItem.size());
    if (field == "index") return {DataType::Number, path, {}};
    const std::vector<ListField>* fields = rows_.back();
    if (!fields) return {};  // the repeat's list was reported
    std::vector<std::string_view> names = {"index"};
    for (const ListField& declared : *fields) {
        if (declared.name == field) return {storedType(declared.type), path, {}};
        names.push_back(declared.name);
    }
    const std::string hint = didYouMean(field, names);
    return {std::nullopt, {}, "the row has no field '" + std::string(field) + "'" + (hint.empty() ? "; it has " + listOfNames(names) : hint)};
}

ResolvedName BindingNames::resolve(std::string_view name) const {
    if (isRowPath(name) && !rows_.empty()) return resolveInRow(name);
    if (const auto declared = dataTypes_.find(name); declared != dataTypes_.end()) {
        return {declared->second, std::string(name), {}};
    }
    if (misdeclared_.count(name)) return {};  // reported at its <value>
    if (isRowPath(name)) {
        return {std::nullopt, {}, "'" + std::string(name) + "' names a row's field, which only a <repeat>'s template can"};
    }
    std::vector<std::string_view> paths;
    for (const auto& entry : dataTypes_) paths.push_back(entry.first);
    const std::string hint = didYouMean(name, paths);
    const std::string path(name);
    return {std::nullopt, {},
            "binding to undeclared data '" + path + "'" +
                (hint.empty() ? "; declare it in <data> with <value name=\"" + path + "\" type=\"...\"/>" : hint)};
}

}  // namespace glint::markup
