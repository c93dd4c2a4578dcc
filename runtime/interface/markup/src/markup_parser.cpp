#include "markup/markup_parser.h"

#include "xml_scanner.h"

#include <tinyxml2.h>

#include <algorithm>
#include <unordered_map>

namespace glint::markup {
namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

bool isBlank(std::string_view text) { return text.find_first_not_of(" \t\r\n") == std::string_view::npos; }

class NodeReader {
public:
    NodeReader(const SourceFile& file, const std::vector<ScannedTag>& tags) : file_(file), tags_(tags) {}

    // tinyxml2 and the scanner both see elements depth-first in document order: pair them up.
    void pairTags(const XMLElement* root) {
        std::size_t next = 0;
        auto visit = [&](auto&& self, const XMLElement* element) -> void {
            if (next < tags_.size() && tags_[next].name == element->Name()) paired_[element] = &tags_[next];
            ++next;
            for (const XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
                self(self, child);
            }
        };
        visit(visit, root);
    }

    MarkupNode read(const XMLNode& node) {
        MarkupNode out;
        if (const tinyxml2::XMLComment* comment = node.ToComment()) {
            out.kind = MarkupNode::Kind::Comment;
            out.name = comment->Value();
            out.site = lineSite(comment->GetLineNum());
            return out;
        }
        if (const tinyxml2::XMLText* text = node.ToText()) {
            out.kind = MarkupNode::Kind::Text;
            out.name = text->Value();
            out.site = lineSite(text->GetLineNum());
            return out;
        }
        const XMLElement& element = *node.ToElement();
        out.name = element.Name();
        const auto found = paired_.find(&element);
        const ScannedTag* tag = found != paired_.end() ? found->second : nullptr;
        out.site = tag ? Site{&file_, tag->offset} : lineSite(element.GetLineNum());
        for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
            const ScannedAttribute* scanned = tag ? tag->attribute(a->Name()) : nullptr;
            out.attributes.push_back({a->Name(), a->Value(), scanned ? Site{&file_, scanned->nameOffset} : out.site,
                                      scanned ? Site{&file_, scanned->valueOffset} : out.site});
        }
        for (const XMLNode* child = element.FirstChild(); child; child = child->NextSibling()) {
            if (!wanted(*child)) continue;
            out.children.push_back(read(*child));
        }
        return out;
    }

    static bool wanted(const XMLNode& node) {
        if (node.ToElement() || node.ToComment()) return true;
        const tinyxml2::XMLText* text = node.ToText();
        return text && !isBlank(text->Value());
    }

private:
    Site lineSite(int line) const { return {&file_, file_.text.offsetOfLine(line)}; }

    const SourceFile& file_;
    const std::vector<ScannedTag>& tags_;
    std::unordered_map<const XMLElement*, const ScannedTag*> paired_;
};

}  // namespace

const MarkupNode& MarkupDocument::root() const {
    return *std::find_if(nodes.begin(), nodes.end(), [](const MarkupNode& n) { return n.isElement(); });
}

MarkupNode& MarkupDocument::root() {
    return *std::find_if(nodes.begin(), nodes.end(), [](const MarkupNode& n) { return n.isElement(); });
}

std::optional<MarkupDocument> parseMarkup(const SourceFile& file, DiagnosticSink& sink) {
    const std::string& text = file.text.text();
    // tinyxml2 stops at a NUL byte where the scanner would not: neither belongs in a markup file.
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        sink.error({&file, nul}, "the file contains a NUL byte");
        return std::nullopt;
    }
    const ScanResult scan = scanXml(text);
    for (const SyntaxError& error : scan.errors) {
        std::vector<DiagnosticNote> notes;
        for (const SyntaxNote& note : error.notes) notes.push_back({{&file, note.offset}, note.message});
        sink.error({&file, error.offset}, error.message, std::move(notes));
    }
    if (!scan.complete) return std::nullopt;
    // Tags that did not pair up were repaired: the document is built from the repaired text, which has the same
    // lines, so that the rest of the file is checked too (its errors already make the load fail).
    const std::string repaired = repairedText(text, scan.repairs);
    tinyxml2::XMLDocument document;
    if (document.Parse(repaired.c_str(), repaired.size()) != tinyxml2::XML_SUCCESS || !document.RootElement()) {
        if (!scan.errors.empty()) return std::nullopt;  // reported above
        // The scanner accepted what tinyxml2 rejects: tinyxml2 knows only the line.
        const int line = std::max(document.ErrorLineNum(), 1);
        sink.error({&file, file.text.offsetOfLine(line)}, document.ErrorStr() ? document.ErrorStr() : "malformed XML");
        return std::nullopt;
    }
    NodeReader reader(file, scan.startTags);
    reader.pairTags(document.RootElement());
    MarkupDocument out;
    for (const XMLNode* node = document.FirstChild(); node; node = node->NextSibling()) {
        if (node->ToElement() || node->ToComment()) out.nodes.push_back(reader.read(*node));
    }
    return out;
}

}  // namespace glint::markup
