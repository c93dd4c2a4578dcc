#pragma once
// The one place a name written in a binding is resolved, for a whole {path} and for every name inside an
// expression alike: a declared data path, with its type. A name nothing declares is an error with a "did you
// mean"; a path whose <value> was already reported as wrong is refused without a second message.
#include "widgets/data_model.h"
#include "widgets/expression.h"
#include "widgets/ui_behaviour.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace glint::markup {

class BindingNames {
public:
    BindingNames(const std::vector<DataDeclaration>& declared, const std::set<std::string, std::less<>>& misdeclared);

    ResolvedName resolve(std::string_view name) const;

private:
    std::map<std::string, DataType, std::less<>> dataTypes_;
    const std::set<std::string, std::less<>>& misdeclared_;
};

}  // namespace glint::markup
