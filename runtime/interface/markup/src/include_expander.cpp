#include "markup/include_expander.h"

#include "element_checks.h"
#include "markup/markup_parser.h"
#include "widgets/property_values.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint::markup {
namespace {

// Deeper than any sensible UI, shallow enough that a runaway chain of distinct files stops quickly.
constexpr std::size_t kMaxIncludeDepth = 32;
// A file may include another twice, and that one two more: the count, not the depth, bounds the work.
constexpr std::size_t kMaxIncludes = 1024;

struct ActiveFile {
    std::string identity;  // the canonical path, so that two spellings of one file are one file
    std::string name;      // as diagnostics name it
};

std::string identityOf(const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return error ? std::filesystem::path(path).lexically_normal().string() : canonical.string();
}

class IncludeExpander {
public:
    IncludeExpander(SourceSet& sources, DiagnosticSink& sink) : sources_(sources), sink_(sink) {}

    void expandFile(MarkupNode& node, const SourceFile& file) {
        active_.push_back({identityOf(file.text.fileName()), file.text.fileName()});
        expandChildren(node);
        active_.pop_back();
    }

private:
    void expandChildren(MarkupNode& node) {
        std::vector<MarkupNode> children;
        children.reserve(node.children.size());
        for (MarkupNode& child : node.children) {
            if (child.isElement() && child.name == "include") {
                for (MarkupNode& spliced : include(child)) children.push_back(std::move(spliced));
                continue;
            }
            expandChildren(child);
            children.push_back(std::move(child));
        }
        node.children = std::move(children);
    }

    std::vector<MarkupNode> include(const MarkupNode& element) {
        checkAttributes(element, sink_);
        const MarkupAttribute* src = element.attribute("src");
        for (const MarkupNode& child : element.children) {
            if (child.kind != MarkupNode::Kind::Comment) {
                sink_.error(child.site, "<include> has no content; the included file supplies it");
                break;
            }
        }
        if (!src) {
            sink_.error(element.site, "missing required attribute 'src' on <include>");
            return {};
        }
        if (src->value.empty()) {
            sink_.error(src->valueSite, "invalid value '' for 'src': expected the path of a markup file");
            return {};
        }
        const std::filesystem::path including(element.site.file->text.fileName());
        std::filesystem::path path(src->value);
        if (path.is_relative()) path = including.parent_path() / path;
        const std::string name = path.lexically_normal().string();
        const std::string identity = identityOf(name);

        for (const ActiveFile& active : active_) {
            if (active.identity != identity) continue;
            std::string cycle;
            bool inCycle = false;
            for (const ActiveFile& a : active_) {
                if (a.identity == identity) inCycle = true;
                if (inCycle) cycle += a.name + " -> ";
            }
            sink_.error(src->valueSite, "include cycle: " + cycle + name);
            return {};
        }
        if (active_.size() > kMaxIncludeDepth) {
            sink_.error(src->valueSite, "includes nest deeper than " + std::to_string(kMaxIncludeDepth) + " files");
            return {};
        }
        if (++includeCount_ > kMaxIncludes) {
            sink_.error(src->valueSite, "more than " + std::to_string(kMaxIncludes) + " includes in one UI");
            return {};
        }
        std::optional<std::string> text = sources_.read(name);
        if (!text) {
            sink_.error(src->valueSite, "cannot open included file '" + src->value + "'" + lookedFor(name));
            return {};
        }

        const SourceFile& includingFile = *element.site.file;
        std::vector<std::string> chain = includingFile.includeChain;
        chain.push_back(describeSite(element.site));
        std::vector<std::size_t> offsets = includingFile.includeOffsets;
        offsets.push_back(element.site.offset);
        const SourceFile& file = sources_.add(name, std::move(*text), std::move(chain), std::move(offsets));

        std::optional<MarkupDocument> document = parseMarkup(file, sink_);
        if (!document) return {};
        MarkupNode& root = document->root();
        if (root.name != "ui-fragment") {
            sink_.error(root.site, "the root element of an included file must be <ui-fragment>, not <" + root.name + ">");
            return {};
        }
        checkAttributes(root, sink_);
        active_.push_back({identity, name});
        expandChildren(root);
        active_.pop_back();
        return std::move(root.children);
    }

    SourceSet& sources_;
    DiagnosticSink& sink_;
    std::vector<ActiveFile> active_;
    std::size_t includeCount_ = 0;
};

}  // namespace

std::optional<std::string> readFileFromDisk(const std::string& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) return std::nullopt;
    std::ifstream file(path, std::ios::binary);
    if (!file) return std::nullopt;
    std::ostringstream text;
    text << file.rdbuf();
    return std::move(text).str();
}

const SourceFile& SourceSet::add(std::string fileName, std::string text, std::vector<std::string> includeChain,
                                 std::vector<std::size_t> includeOffsets) {
    files_.push_back(std::make_unique<SourceFile>(
        SourceFile{SourceText(std::move(fileName), std::move(text)), std::move(includeChain), std::move(includeOffsets)}));
    return *files_.back();
}

void expandIncludes(MarkupNode& node, const SourceFile& file, SourceSet& sources, DiagnosticSink& sink) {
    IncludeExpander(sources, sink).expandFile(node, file);
}

}  // namespace glint::markup
