#pragma once
// <data>: the values a UI binds to, declared with a type and a default, and the lists <repeat> shows, declared
// with typed fields and default rows, so that a binding to a name nobody declared is a load-time error at the
// binding, not a widget that silently never changes.
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "widgets/ui_behaviour.h"

#include <set>
#include <span>
#include <string>
#include <vector>

namespace glint::markup {

// A path is names joined by dots: "player.volume".
bool isDataPath(std::string_view path);

struct DataDeclarations {
    std::vector<DataDeclaration> declared;
    std::vector<ListDeclaration> lists;
    // Paths a <value> or <list> names whose declaration is wrong: reported there, so a binding to one is not reported
    // again as a binding to undeclared data.
    std::set<std::string, std::less<>> misdeclared;
};

DataDeclarations readData(std::span<const MarkupNode* const> dataElements, DiagnosticSink& sink);

}  // namespace glint::markup
