#pragma once
// <include src="..."/>: the included file's root is <ui-fragment>, and its children take the include's place,
// so a fragment may hold whatever the including element may hold (widgets, materials, styles, components).
// Paths are relative to the including file. Every file of one compile lives in a SourceSet, which diagnostics
// point into.
#include "markup/diagnostic_sink.h"
#include "markup/markup_node.h"

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace glint::markup {

// Reads a file's bytes, or nothing when it cannot be read; the fuzzer and tests may supply their own.
using FileReader = std::function<std::optional<std::string>(const std::string& path)>;
std::optional<std::string> readFileFromDisk(const std::string& path);

class SourceSet {
public:
    explicit SourceSet(FileReader reader) : reader_(std::move(reader)) {}

    const SourceFile& add(std::string fileName, std::string text, std::vector<std::string> includeChain = {},
                          std::vector<std::size_t> includeOffsets = {});
    std::optional<std::string> read(const std::string& path) const { return reader_(path); }

private:
    FileReader reader_;
    std::deque<std::unique_ptr<SourceFile>> files_;  // stable addresses: Sites point at them
};

// Splices every <include> below `node` (the children of `node`, recursively), reporting missing files, include
// cycles and malformed fragments with the include chain. `file` is the file `node` was read from.
void expandIncludes(MarkupNode& node, const SourceFile& file, SourceSet& sources, DiagnosticSink& sink);

}  // namespace glint::markup
