#include "binding_compiler.h"

#include "widgets/bindings.h"

namespace glint::markup {

bool holdsBinding(const MarkupAttribute& a, const PropertyDescriptor& property) {
    return property.type == PropertyType::Text ? glint::holdsBinding(a.value) : a.value.find('{') != std::string::npos;
}

std::optional<Expression> compileBinding(const MarkupAttribute& a, const PropertyDescriptor& property,
                                         std::string_view element, bool twoWay, const BindingNames& names,
                                         DiagnosticSink& sink) {
    std::variant<Expression, ExpressionProblem> compiled =
        compileBindingValue(a.value, property.type == PropertyType::Text,
                            [&](std::string_view name) { return names.resolve(name); });
    if (const ExpressionProblem* problem = std::get_if<ExpressionProblem>(&compiled)) {
        if (problem->message.empty()) return std::nullopt;
        const Site site = siteInValue(a, problem->offset);
        if (problem->name.empty()) {
            sink.error(site, problem->message);
        } else {  // a fragment's data may be declared by the file that includes it
            sink.unresolved(Severity::Error, site, problem->message, "data '" + problem->name + "'");
        }
        return std::nullopt;
    }
    Expression& value = std::get<Expression>(compiled);
    const std::optional<std::string> path = value.plainPath();
    if (twoWay && !path) {
        sink.error(a.valueSite, "'" + a.name + "' of <" + std::string(element) +
                                    "> is edited by the user and written back to the data, so it binds one plain "
                                    "path such as {player.volume}, not an expression");
        return std::nullopt;
    }
    if (!canBind(property, value.type())) {
        sink.error(a.valueSite, "cannot bind '" + a.name + "' (" + bindableDescription(property) + ") to '" +
                                    (path ? *path : a.value) + "' (" + describeType(value.type()) + ")");
        return std::nullopt;
    }
    return std::move(value);
}

Site siteInValue(const MarkupAttribute& a, std::size_t offset) {
    Site site = a.valueSite;
    if (!site.file || site.offset == 0) return site;
    const std::string& raw = site.file->text.text();
    const char quote = raw[site.offset - 1];
    // Walk the written text one character of the value at a time: an entity (&amp;) is one character.
    for (std::size_t i = 0; i < offset && site.offset < raw.size() && raw[site.offset] != quote; ++i) {
        if (raw[site.offset] == '&') {
            const std::size_t end = raw.find(';', site.offset);
            site.offset = end == std::string::npos ? raw.size() : end + 1;
        } else {
            ++site.offset;
        }
    }
    return site;
}

}  // namespace glint::markup
