#include "material_definitions.h"

#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"

#include <glint/Color.h>

#include <filesystem>
#include <map>
#include <unordered_map>

namespace glint::markup {
namespace {

// A material as its attributes change it; the tint applies last, whatever order the attributes were written in.
struct MaterialEdit {
    Material& material;
    std::optional<glm::vec3> tint;
};

glm::vec3 linear(const AttributeValue& color) { return srgbToLinear(glm::vec3(std::get<glm::vec4>(color))); }

template <float Material::*Field>
void setNumber(MaterialEdit& edit, const AttributeValue& value) {
    edit.material.*Field = std::get<float>(value);
}
template <bool Material::*Field>
void setBoolean(MaterialEdit& edit, const AttributeValue& value) {
    edit.material.*Field = std::get<bool>(value);
}
template <std::string Material::*Field>
void setPath(MaterialEdit& edit, const AttributeValue& value) {
    edit.material.*Field = std::get<std::string>(value);
}

// What each attribute of <material> sets; its schema row (schema.cpp) says how the value reads. The name and the
// base are read when the material is defined and resolved.
const std::map<std::string_view, void (*)(MaterialEdit&, const AttributeValue&)> kMaterialSetters = {
    {"name", [](MaterialEdit&, const AttributeValue&) {}},
    {"extends", [](MaterialEdit&, const AttributeValue&) {}},
    {"albedo", [](MaterialEdit& e, const AttributeValue& v) { e.material.albedo = linear(v); }},
    {"specular", [](MaterialEdit& e, const AttributeValue& v) { e.material.specularColor = linear(v); }},
    {"tint", [](MaterialEdit& e, const AttributeValue& v) { e.tint = linear(v); }},
    {"roughness", setNumber<&Material::roughness>},
    {"metallic", setBoolean<&Material::metallic>},
    {"att-diffuse", setNumber<&Material::attDiffuse>},
    {"att-reflection", setNumber<&Material::attReflection>},
    {"bump-depth", setNumber<&Material::bumpDepth>},
    {"parallax", setBoolean<&Material::parallax>},
    {"ior", setNumber<&Material::indexOfRefraction>},
    {"frost", setNumber<&Material::frost>},
    {"thickness", setNumber<&Material::thickness>},
    {"dispersion", setNumber<&Material::dispersion>},
    {"transmission", setNumber<&Material::transmission>},
    {"anisotropy", setNumber<&Material::anisotropy>},
    {"brush-angle",
     [](MaterialEdit& e, const AttributeValue& v) {
         e.material.brushAngleDegrees = brushAngleDegrees(std::get<float>(v));
     }},
    {"bump-map", setPath<&Material::bumpMapPath>},
    {"normal-map", setPath<&Material::normalMapPath>},
    {"gloss-map", setPath<&Material::glossMapPath>},
};

struct Definition {
    const MarkupNode* element = nullptr;
    enum class State { Unresolved, Resolving, Resolved } state = State::Unresolved;
};

class MaterialResolver {
public:
    explicit MaterialResolver(DiagnosticSink& sink) : sink_(sink) {}

    void define(const MarkupNode& element) {
        checkAttributes(element, sink_);
        checkNoText(element, sink_);
        checkNoChildren(element, sink_);
        const MarkupAttribute* name = requireAttribute(element, "name", sink_);
        if (name && claim(*name, element)) {
            order_.push_back(name->value);
            return;
        }
        // Not defined under its name, but its other attributes are still checked, so that one error does not
        // hide the next.
        unnamed_.push_back(&element);
    }

    MaterialTable resolveAll() {
        for (const std::string& name : order_) resolve(name);
        for (const MarkupNode* element : unnamed_) {
            Material scratch;
            if (const MarkupAttribute* extends = element->attribute("extends")) scratch = base(*extends);
            apply(*element, scratch);
        }
        return std::move(resolved_);
    }

private:
    bool claim(const MarkupAttribute& name, const MarkupNode& element) {
        if (!isName(name.value)) {
            reportInvalidValue(name, "expected a name (a letter or '_', then letters, digits, '_', '-' or '.')", sink_);
            return false;
        }
        if (builtinMaterial(name.value)) {
            sink_.error(name.valueSite, "material '" + name.value + "' is built in; give yours another name and "
                                                                    "extend it");
            return false;
        }
        if (!definitions_.emplace(name.value, Definition{&element}).second) {
            sink_.error(name.valueSite, "material '" + name.value + "' is defined twice");
            return false;
        }
        return true;
    }

    Material resolve(const std::string& name) {
        Definition& definition = definitions_.at(name);
        if (definition.state == Definition::State::Resolved) return resolved_.at(name);
        definition.state = Definition::State::Resolving;
        chain_.push_back(name);
        Material material;
        if (const MarkupAttribute* extends = definition.element->attribute("extends")) material = base(*extends);
        apply(*definition.element, material);
        chain_.pop_back();
        definition.state = Definition::State::Resolved;
        resolved_[name] = material;
        return material;
    }

    Material base(const MarkupAttribute& extends) {
        if (const std::optional<Material> builtin = builtinMaterial(extends.value)) return *builtin;
        const auto found = definitions_.find(extends.value);
        if (found == definitions_.end()) {
            std::vector<std::string_view> names = builtinMaterialNames();
            for (const std::string& defined : order_) names.push_back(defined);
            sink_.unresolved(Severity::Error, extends.valueSite,
                             "unknown material '" + extends.value + "'" + didYouMean(extends.value, names),
                             "material '" + extends.value + "'");
            return {};
        }
        if (found->second.state == Definition::State::Resolving) {
            std::string cycle;
            bool inCycle = false;
            for (const std::string& link : chain_) {
                if (link == extends.value) inCycle = true;
                if (inCycle) cycle += link + " -> ";
            }
            sink_.error(extends.valueSite, "materials extend each other in a cycle: " + cycle + extends.value);
            return {};
        }
        return resolve(extends.value);
    }

    void apply(const MarkupNode& element, Material& material) {
        MaterialEdit edit{material, std::nullopt};
        const ElementSchema& schema = *findElement("material");
        for (const MarkupAttribute& a : element.attributes) {
            const AttributeSchema* row = findAttribute(schema, a.name);
            if (!row) continue;  // reported by checkAttributes
            std::optional<AttributeValue> value =
                row->kind == AttributeKind::Path ? AttributeValue(mapPath(element, a)) : readAttribute(*row, a, sink_);
            if (value) kMaterialSetters.at(row->name)(edit, *value);
        }
        if (edit.tint) material = tinted(material, *edit.tint);
        // Parallax displaces by the bump map's relief; a bump map that failed to resolve is reported already.
        const MarkupAttribute* parallax = element.attribute("parallax");
        if (parallax && material.parallax && material.bumpMapPath.empty() && !element.attribute("bump-map")) {
            sink_.error(parallax->valueSite, "parallax needs a bump-map: its heights are what the view ray meets");
        }
    }

    // Maps are resolved against the defining file and must exist, so that a typo is reported at the attribute.
    std::string mapPath(const MarkupNode& element, const MarkupAttribute& a) {
        std::filesystem::path path(a.value);
        if (path.is_relative()) path = std::filesystem::path(element.site.file->text.fileName()).parent_path() / path;
        std::error_code error;
        if (a.value.empty() || !std::filesystem::is_regular_file(path, error)) {
            sink_.error(a.valueSite, "image '" + a.value + "' not found" + lookedFor(path));
            return {};
        }
        return path.lexically_normal().string();
    }

    DiagnosticSink& sink_;
    std::unordered_map<std::string, Definition> definitions_;
    std::vector<std::string> order_;
    std::vector<const MarkupNode*> unnamed_;  // definitions with a missing, invalid or taken name
    std::vector<std::string> chain_;
    MaterialTable resolved_;
};

}  // namespace

MaterialTable readMaterials(std::span<const MarkupNode* const> materialsElements, DiagnosticSink& sink) {
    MaterialResolver resolver(sink);
    for (const MarkupNode* materials : materialsElements) {
        checkAttributes(*materials, sink);
        checkNoText(*materials, sink);
        for (const MarkupNode& child : materials->children) {
            if (!child.isElement()) continue;
            if (child.name == "material") {
                resolver.define(child);
            } else {
                sink.error(child.site, "<" + child.name + "> is not allowed in <materials>; it holds <material> elements");
            }
        }
    }
    return resolver.resolveAll();
}

}  // namespace glint::markup
