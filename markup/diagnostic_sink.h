#pragma once
// Collects the compiler's diagnostics: each is placed by a Site (file, line, column, include chain), duplicates
// (a component's body used twice reports its mistake once) are dropped, and the list comes out in the order
// the expanded document reads.
#include <glint/Diagnostic.h>

#include "markup_node.h"

#include <set>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace glint::markup {

class DiagnosticSink {
public:
    void error(Site site, std::string message) { report(Severity::Error, site, std::move(message)); }
    void warning(Site site, std::string message) { report(Severity::Warning, site, std::move(message)); }
    void report(Severity severity, Site site, std::string message);
    // A problem with a whole file (it cannot be read), reported without a position.
    void fileError(const std::string& file, std::string message);

    bool hasErrors() const { return errorCount_ > 0; }
    std::size_t count() const { return entries_.size(); }
    std::vector<Diagnostic> take();

private:
    struct Entry {
        std::vector<std::size_t> order;
        std::size_t sequence;
        Diagnostic diagnostic;
    };
    std::vector<Entry> entries_;
    std::set<std::tuple<std::string, int, int, std::string>> seen_;
    std::size_t errorCount_ = 0;
};

// "FILE:LINE:COL" of a site, as include chains and messages name places.
std::string describeSite(Site site);

}  // namespace glint::markup
