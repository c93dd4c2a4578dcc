#pragma once
// <materials>: named materials that extend a built-in or another definition (in any order) and override its
// fields. Colours are written in sRGB and held linear, as runtime/interface/widgets/include/widgets/material.h keeps them.
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "widgets/material.h"

#include <map>
#include <span>
#include <string>

namespace glint::markup {

using MaterialTable = std::map<std::string, Material, std::less<>>;

// Reads the <material> children of every <materials> element. A material that cannot be resolved (an unknown
// base, a cycle) is still defined, from the neutral Material, so that its uses report nothing more.
MaterialTable readMaterials(std::span<const MarkupNode* const> materialsElements, DiagnosticSink& sink);

}  // namespace glint::markup
