#pragma once
// Collects the compiler's diagnostics: each is placed by a Site (file, line, column, include chain), duplicates
// (a component's body used twice reports its mistake once) are dropped, and the list comes out in the order
// the expanded document reads.
#include <glint/Diagnostic.h>

#include "markup/markup_node.h"

#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace glint::markup {

// A place that explains a diagnostic ("<button> opened here"), printed right after it.
struct DiagnosticNote {
    Site site;
    std::string message;
};

// A diagnostic at `site`: its file, line, column, source line and include chain.
Diagnostic placedDiagnostic(Severity severity, Site site, std::string message);

class DiagnosticSink {
public:
    void error(Site site, std::string message, std::vector<DiagnosticNote> notes = {}) {
        report(Severity::Error, site, std::move(message), std::move(notes));
    }
    void warning(Site site, std::string message) { report(Severity::Warning, site, std::move(message)); }
    // The notes follow the diagnostic wherever it sorts, and are dropped with it when it is a duplicate.
    void report(Severity severity, Site site, std::string message, std::vector<DiagnosticNote> notes = {});
    // A problem with a whole file (it cannot be read), reported without a position.
    void fileError(const std::string& file, std::string message);

    // A reference that the file including this one may settle: data a binding names, a material, a component, a
    // style's match. Reported as any other diagnostic, except while an include fragment is checked alone
    // (`glint lint` of a <ui-fragment>): then `reference` ("data 'player.volume'") is only named in the note
    // that noteWhatIsLeft() adds at the fragment's root, after every other diagnostic.
    void unresolved(Severity severity, Site site, std::string message, std::string reference);
    void checkFragmentAlone(Site root) { fragmentRoot_ = root; }
    // While a component instance is built: a diagnostic in the component's body (anywhere but the instance's own
    // tag) gets a note at the instance, "in the <Card> used here", so that the one report of a body's mistake
    // (duplicates are dropped) names an instance that shows it.
    void enterInstance(Site instance, std::string name) { instances_.push_back({instance, std::move(name)}); }
    void leaveInstance() { instances_.pop_back(); }
    void noteWhatIsLeft();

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
    std::optional<Site> fragmentRoot_;
    std::vector<std::pair<Site, std::string>> instances_;
    std::vector<std::string> leftToIncluder_;
};

// "FILE:LINE:COL" of a site, as include chains and messages name places.
std::string describeSite(Site site);

}  // namespace glint::markup
