#pragma once
// The markup as the compiler sees it: elements with their attributes, each carrying the place in its source
// file where it was written. Includes splice files into one tree and components copy their bodies, but every
// node keeps pointing at the text its author typed, so a diagnostic lands there whatever the expansion did.
#include "markup/source_text.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace glint::markup {

struct SourceFile {
    SourceText text;
    std::vector<std::string> includeChain;  // "FILE:LINE:COL" of each <include> that led here, outermost first
    // The offset of each <include> that led here in the file that holds it, outermost first, then nothing: with
    // an offset in this file appended, the key orders diagnostics as the expanded document reads.
    std::vector<std::size_t> includeOffsets;
};

// A place in a source file.
struct Site {
    const SourceFile* file = nullptr;
    std::size_t offset = 0;
};

struct MarkupAttribute {
    std::string name;
    std::string value;  // entities already replaced
    Site nameSite;
    Site valueSite;     // the first byte inside the quotes
    bool fromArgument = false;  // a component body's whole-value {parameter}, now the instance's argument
};

struct MarkupNode {
    enum class Kind { Element, Comment, Text };
    Kind kind = Kind::Element;
    std::string name;  // an element's name; a comment's or a text's content
    Site site;         // an element's '<'
    std::vector<MarkupAttribute> attributes;
    std::vector<MarkupNode> children;
    // Set on the copies a component instance makes: the component's name and the instance element's place.
    std::string fromComponent;
    Site instanceSite;

    bool isElement() const { return kind == Kind::Element; }
    const MarkupAttribute* attribute(std::string_view attributeName) const {
        for (const MarkupAttribute& a : attributes) {
            if (a.name == attributeName) return &a;
        }
        return nullptr;
    }
};

}  // namespace glint::markup
