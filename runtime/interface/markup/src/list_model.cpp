// glint::ListModel, the application's handle on a list of the data model, and Ui::list, which gives one. The
// list itself, its checks and its notifications are the widgets' DataList (widgets/data_list.h).
#include <glint/ListModel.h>
#include <glint/Ui.h>

#include "widgets/data_list.h"
#include "widgets/property_values.h"
#include "widgets/ui_tree.h"

namespace glint {

ListModel::ListModel(std::shared_ptr<DataModel> model, DataList& list) : model_(std::move(model)), list_(&list) {}

const std::string& ListModel::path() const { return list_->path(); }
std::size_t ListModel::size() const { return list_->size(); }
const std::vector<ListField>& ListModel::fields() const { return list_->fields(); }

Result<UiDataValue> ListModel::value(std::size_t row, std::string_view field) const { return list_->read(row, field); }

Result<void> ListModel::append(const ListRow& row) { return list_->insert(list_->size(), row); }
Result<void> ListModel::insert(std::size_t at, const ListRow& row) { return list_->insert(at, row); }
Result<void> ListModel::remove(std::size_t at, std::size_t count) { return list_->remove(at, count); }
Result<void> ListModel::move(std::size_t from, std::size_t to) { return list_->move(from, to); }
Result<void> ListModel::set(std::size_t row, std::string_view field, UiDataValue value) {
    return list_->set(row, field, std::move(value));
}
Result<void> ListModel::reset(std::span<const ListRow> rows) { return list_->reset(rows); }

ListModel::ObserverId ListModel::observe(std::function<void(const ListChange&)> observer) {
    if (!observer) return 0;
    return list_->observe(std::move(observer));
}

void ListModel::unobserve(ObserverId id) { list_->unobserve(id); }

Result<ListModel> Ui::list(const std::string& path) {
    const std::shared_ptr<DataModel>& model = tree_->behaviour.model;
    if (DataList* list = model->findList(path)) return ListModel(model, *list);
    if (model->has(path)) return Error{"data '" + path + "' is a value, not a list; read it with Ui::data"};
    const std::vector<std::string> paths = model->listPaths();
    const std::vector<std::string_view> candidates(paths.begin(), paths.end());
    const std::string hint = didYouMean(path, candidates);
    return Error{"no list '" + path + "' is declared" +
                 (hint.empty() ? "; markup declares it in <data> with <list name=\"" + path + "\">" : hint)};
}

}  // namespace glint
