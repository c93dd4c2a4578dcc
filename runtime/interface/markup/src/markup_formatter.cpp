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

class Formatter {
public:
    std::string run(const MarkupDocument& document) {
        out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
        for (const MarkupNode& node : document.nodes) write(node, 0);
        return std::move(out_);
    }

private:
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
        for (const MarkupNode& child : node.children) write(child, indent + kIndent);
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
    std::vector<Diagnostic> reported = sink.take();
    diagnostics.insert(diagnostics.end(), reported.begin(), reported.end());
    if (!document) return std::nullopt;
    return formatMarkup(*document);
}

}  // namespace glint::markup
