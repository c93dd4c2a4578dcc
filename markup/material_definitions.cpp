#include "material_definitions.h"

#include "element_checks.h"
#include "schema.h"
#include "widgets/property_values.h"

#include <glint/Color.h>

#include <filesystem>
#include <unordered_map>

namespace glint::markup {
namespace {

struct Definition {
    const MarkupNode* element = nullptr;
    enum class State { Unresolved, Resolving, Resolved } state = State::Unresolved;
};

class MaterialResolver {
public:
    explicit MaterialResolver(DiagnosticSink& sink) : sink_(sink) {}

    void define(const MarkupNode& element) {
        checkAttributes(element, findElement("material")->attributes, sink_);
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
        std::optional<glm::vec3> tint;
        for (const MarkupAttribute& a : element.attributes) {
            const std::string_view name = a.name;
            if (name == "albedo") {
                if (auto color = readColor(a, sink_)) material.albedo = srgbToLinear(glm::vec3(*color));
            } else if (name == "specular") {
                if (auto color = readColor(a, sink_)) material.specularColor = srgbToLinear(glm::vec3(*color));
            } else if (name == "tint") {
                if (auto color = readColor(a, sink_)) tint = srgbToLinear(glm::vec3(*color));
            } else if (name == "roughness") {
                if (auto v = readNumber(a, 0.0f, 1.0f, sink_)) material.roughness = *v;
            } else if (name == "metallic") {
                if (auto v = readBoolean(a, sink_)) material.metallic = *v;
            } else if (name == "att-diffuse") {
                if (auto v = readNumber(a, 0.0f, 4.0f, sink_)) material.attDiffuse = *v;
            } else if (name == "att-reflection") {
                if (auto v = readNumber(a, 0.0f, 4.0f, sink_)) material.attReflection = *v;
            } else if (name == "bump-depth") {
                if (auto v = readNumber(a, 0.0f, 64.0f, sink_)) material.bumpDepth = *v;
            } else if (name == "parallax") {
                if (auto v = readBoolean(a, sink_)) material.parallax = *v;
            } else if (name == "ior") {
                if (auto v = readNumber(a, 1.0f, 3.0f, sink_)) material.indexOfRefraction = *v;
            } else if (name == "frost") {
                if (auto v = readNumber(a, 0.0f, 1.0f, sink_)) material.frost = *v;
            } else if (name == "transmission") {
                if (auto v = readNumber(a, 0.0f, 1.0f, sink_)) material.transmission = *v;
            } else if (name == "anisotropy") {
                if (auto v = readNumber(a, 0.0f, 1.0f, sink_)) material.anisotropy = *v;
            } else if (name == "brush-angle") {
                if (auto radians = parseAngle(a.value)) {
                    material.brushAngleDegrees = *radians * 180.0f / 3.14159265358979f;
                } else {
                    reportInvalidValue(a, "expected an angle with its unit (30deg or 0.5rad)", sink_);
                }
            } else if (name == "bump-map") {
                material.bumpMapPath = mapPath(element, a);
            } else if (name == "normal-map") {
                material.normalMapPath = mapPath(element, a);
            } else if (name == "gloss-map") {
                material.glossMapPath = mapPath(element, a);
            }
        }
        // The tint colours the result, whatever order the attributes were written in.
        if (tint) material = tinted(material, *tint);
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
            sink_.error(a.valueSite, "image '" + a.value + "' not found (looked for '" + path.string() + "')");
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
        checkAttributes(*materials, {}, sink);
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
