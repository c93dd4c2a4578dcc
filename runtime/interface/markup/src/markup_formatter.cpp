#include "markup/markup_formatter.h"

#include "markup/include_expander.h"

namespace glint::markup {
namespace {

constexpr std::size_t kLineWidth = 120;
constexpr std::size_t kIndent = 2;

std::string escaped(std::string_view text, bool inAttribute) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += inAttribute ? "&quot;" : "\""; break;
            // White space inside a value is kept as character references, which attribute normalisation
            // would otherwise turn into spaces.
            case '\n': out += inAttribute ? "&#10;" : "\n"; break;
            case '\t': out += inAttribute ? "&#9;" : "\t"; break;
            case '\r': out += "&#13;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string_view trimmed(std::string_view text) {
    const std::size_t start = text.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos) return {};
    return text.substr(start, text.find_last_not_of(" \t\r\n") - start + 1);
}

// Whether the author left a blank line before `node`: the white space just before its line holds two line breaks.
// Blank lines group elements, so one is kept; several read as one.
bool blankLineBefore(const MarkupNode& node) {
    if (!node.site.file) return false;
    const std::string& text = node.site.file->text.text();
    int breaks = 0;
    for (std::size_t at = std::min(node.site.offset, text.size()); at > 0; --at) {
        const char c = text[at - 1];
        if (c == '\n') {
            ++breaks;
        } else if (c != ' ' && c != '\t' && c != '\r') {
            break;
        }
    }
    return breaks >= 2;
}

class Formatter {
public:
    std::string run(const MarkupDocument& document) {
        out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
        writeAll(document.nodes, 0);
        return std::move(out_);
    }

private:
    // The first of a list follows its parent's opening tag (or the declaration) directly.
    void writeAll(const std::vector<MarkupNode>& nodes, std::size_t indent) {
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            if (i > 0 && blankLineBefore(nodes[i])) out_ += "\n";
            write(nodes[i], indent);
        }
    }

    void write(const MarkupNode& node, std::size_t indent) {
        const std::string pad(indent, ' ');
        switch (node.kind) {
            case MarkupNode::Kind::Comment: out_ += pad + "<!--" + node.name + "-->\n"; return;
            case MarkupNode::Kind::Text: out_ += pad + escaped(trimmed(node.name), false) + "\n"; return;
            case MarkupNode::Kind::Element: break;
        }
        std::string line = pad + "<" + node.name;
        const std::string continuation(indent + node.name.size() + 2, ' ');
        bool first = true;
        for (const MarkupAttribute& a : node.attributes) {
            const std::string piece = a.name + "=\"" + escaped(a.value, true) + "\"";
            if (!first && line.size() + 1 + piece.size() > kLineWidth) {
                out_ += line + "\n";
                line = continuation + piece;
            } else {
                line += " " + piece;
            }
            first = false;
        }
        if (node.children.empty()) {
            out_ += line + "/>\n";
            return;
        }
        out_ += line + ">\n";
        writeAll(node.children, indent + kIndent);
        out_ += pad + "</" + node.name + ">\n";
    }

    std::string out_;
};

}  // namespace

std::string formatMarkup(const MarkupDocument& document) { return Formatter().run(document); }

std::optional<std::string> formatMarkupText(const std::string& fileName, std::string text,
                                            std::vector<Diagnostic>& diagnostics) {
    SourceSet sources([](const std::string&) { return std::nullopt; });
    const SourceFile& file = sources.add(fileName, std::move(text));
    DiagnosticSink sink;
    std::optional<MarkupDocument> document = parseMarkup(file, sink);
    const bool broken = sink.hasErrors();  // a repaired document is no canonical form of the file
    std::vector<Diagnostic> reported = sink.take();
    diagnostics.insert(diagnostics.end(), reported.begin(), reported.end());
    if (!document || broken) return std::nullopt;
    return formatMarkup(*document);
}

}  // namespace glint::markup
