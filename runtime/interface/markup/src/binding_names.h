#pragma once
// The one place a name written in a binding is resolved, for a whole {path} and for every name inside an
// expression alike: a declared data path, with its type, or, inside a <repeat>'s template, the row the copy
// shows: item.FIELD (a field of the innermost repeat's list, which shadows an outer repeat's row) and item.index
// (the row's number from 0), returned with the name itself as their path. A name nothing declares is an error
// with a "did you mean"; a path whose <value> or <list> was already reported as wrong is refused without a second
// message. A component's parameters never reach here: an instance's arguments replace them first (components.h).
#include "widgets/data_list.h"
#include "widgets/data_model.h"
#include "widgets/expression.h"
#include "widgets/ui_behaviour.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace glint::markup {

// What item.NAME reads in a row: field `field` of the list, or the row's index when none.
std::optional<std::optional<std::size_t>> rowInput(std::string_view path, const std::vector<ListField>& fields);
// Whether a resolved path is one of the row's (item.FIELD, item.index) rather than data.
bool isRowPath(std::string_view path);

class BindingNames {
public:
    BindingNames(const std::vector<DataDeclaration>& declared, const std::set<std::string, std::less<>>& misdeclared);

    ResolvedName resolve(std::string_view name) const;

    // Inside a <repeat>'s template, whose list has `fields` (null: a list that could not be read, whose item
    // names are refused without a message), until leaveRow.
    void enterRow(const std::vector<ListField>* fields);
    void leaveRow();

private:
    ResolvedName resolveInRow(std::string_view name) const;

    std::map<std::string, DataType, std::less<>> dataTypes_;
    const std::set<std::string, std::less<>>& misdeclared_;
    std::vector<const std::vector<ListField>*> rows_;  // innermost last
};

}  // namespace glint::markup
