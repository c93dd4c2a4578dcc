#pragma once
// The checks every markup element shares, each with the one wording docs/markup.md shows: unknown and missing
// attributes, values that do not parse, text and child elements where none belong.
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"
#include "schema.h"
#include "widgets/easing.h"

#include <glm/vec4.hpp>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace glint::markup {

// Reports each attribute not in `allowed` (with a "did you mean"); false when there was one.
bool checkAttributes(const MarkupNode& element, std::span<const std::string_view> allowed, DiagnosticSink& sink);
// Reports each attribute the schema of `element` does not list.
bool checkAttributes(const MarkupNode& element, DiagnosticSink& sink);
// The attribute, or nothing after reporting "missing required attribute 'NAME' on <ELEMENT>".
const MarkupAttribute* requireAttribute(const MarkupNode& element, std::string_view name, DiagnosticSink& sink);
// Text between tags would be silently lost: labels take theirs in an attribute.
void checkNoText(const MarkupNode& element, DiagnosticSink& sink);
void checkNoChildren(const MarkupNode& element, DiagnosticSink& sink);

// " (looked for '/the/resolved/path')": where a named file was looked for, as an absolute path, so that a relative
// name written in an included file is seen resolved.
std::string lookedFor(const std::filesystem::path& path);

// "invalid value 'VALUE' for 'NAME': EXPECTED" at the value.
void reportInvalidValue(const MarkupAttribute& attribute, std::string_view expected, DiagnosticSink& sink);

std::optional<float> readNumber(const MarkupAttribute& attribute, float low, float high, DiagnosticSink& sink);
std::optional<bool> readBoolean(const MarkupAttribute& attribute, DiagnosticSink& sink);
std::optional<glm::vec4> readColor(const MarkupAttribute& attribute, DiagnosticSink& sink);
std::optional<double> readDuration(const MarkupAttribute& attribute, float low, float high, DiagnosticSink& sink);
std::optional<Easing> readEasing(const MarkupAttribute& attribute, DiagnosticSink& sink);
// One of `names`, by index, with "did you mean" when misspelt.
std::optional<std::size_t> readEnum(const MarkupAttribute& attribute, std::span<const std::string_view> names,
                                    DiagnosticSink& sink);

// The value of `attribute` as `schema` reads it (schema.h AttributeValue), or nothing after reporting why. The
// kinds an element's reader resolves (a file, a material, data) come back as their text.
std::optional<AttributeValue> readAttribute(const AttributeSchema& schema, const MarkupAttribute& attribute,
                                            DiagnosticSink& sink);

std::string listOfNames(std::span<const std::string_view> names);

}  // namespace glint::markup
