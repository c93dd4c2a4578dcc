#include "markup/diagnostic_sink.h"

#include <algorithm>
#include <limits>

namespace glint::markup {

Diagnostic placedDiagnostic(Severity severity, Site site, std::string message) {
    Diagnostic d;
    d.severity = severity;
    d.message = std::move(message);
    if (site.file) {
        const SourcePosition position = site.file->text.positionOf(site.offset);
        d.file = site.file->text.fileName();
        d.line = position.line;
        d.column = position.column;
        d.sourceLine = std::string(site.file->text.lineText(position.line));
        d.includeChain = site.file->includeChain;
    }
    return d;
}

namespace {

// Whether `site` lies inside the start tag that begins at `tag` (its attributes, quoted values with '>' included).
bool withinTag(Site tag, Site site) {
    if (!tag.file || site.file != tag.file || site.offset < tag.offset) return false;
    const std::string& text = tag.file->text.text();
    char quote = 0;
    for (std::size_t at = tag.offset; at < text.size() && at <= site.offset; ++at) {
        if (quote) {
            if (text[at] == quote) quote = 0;
        } else if (text[at] == '"' || text[at] == '\'') {
            quote = text[at];
        } else if (text[at] == '>') {
            return at >= site.offset;
        }
    }
    return true;
}

}  // namespace

void DiagnosticSink::report(Severity severity, Site site, std::string message, std::vector<DiagnosticNote> notes) {
    Diagnostic d = placedDiagnostic(severity, site, std::move(message));
    std::vector<std::size_t> order;
    if (site.file) {
        order = site.file->includeOffsets;
        order.push_back(site.offset);
    }
    if (!seen_.emplace(d.file, d.line, d.column, d.message).second) return;
    if (severity == Severity::Error) ++errorCount_;
    entries_.push_back({order, entries_.size(), std::move(d)});
    for (auto instance = instances_.rbegin(); instance != instances_.rend(); ++instance) {
        if (!withinTag(instance->first, site)) notes.push_back({instance->first, "in the <" + instance->second + "> used here"});
    }
    for (DiagnosticNote& note : notes) {
        entries_.push_back({order, entries_.size(), placedDiagnostic(Severity::Note, note.site, std::move(note.message))});
    }
}

void DiagnosticSink::fileError(const std::string& file, std::string message) {
    Diagnostic d;
    d.file = file;
    d.message = std::move(message);
    if (!seen_.emplace(d.file, 0, 0, d.message).second) return;
    ++errorCount_;
    entries_.push_back({{}, entries_.size(), std::move(d)});
}

void DiagnosticSink::unresolved(Severity severity, Site site, std::string message, std::string reference) {
    if (!fragmentRoot_) {
        report(severity, site, std::move(message));
        return;
    }
    if (std::find(leftToIncluder_.begin(), leftToIncluder_.end(), reference) == leftToIncluder_.end()) {
        leftToIncluder_.push_back(std::move(reference));
    }
}

void DiagnosticSink::noteWhatIsLeft() {
    if (!fragmentRoot_ || leftToIncluder_.empty()) return;
    std::string list;
    for (const std::string& reference : leftToIncluder_) list += (list.empty() ? "" : ", ") + reference;
    report(Severity::Note, *fragmentRoot_, "checked alone; left to the file that includes it: " + list);
    entries_.back().order = {std::numeric_limits<std::size_t>::max()};  // read after the whole document
}

std::vector<Diagnostic> DiagnosticSink::take() {
    std::stable_sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
        return std::tie(a.order, a.sequence) < std::tie(b.order, b.sequence);
    });
    fragmentRoot_.reset();
    leftToIncluder_.clear();
    std::vector<Diagnostic> out;
    out.reserve(entries_.size());
    for (Entry& entry : entries_) out.push_back(std::move(entry.diagnostic));
    entries_.clear();
    seen_.clear();
    errorCount_ = 0;
    return out;
}

std::string describeSite(Site site) {
    if (!site.file) return "?";
    const SourcePosition position = site.file->text.positionOf(site.offset);
    return site.file->text.fileName() + ":" + std::to_string(position.line) + ":" + std::to_string(position.column);
}

}  // namespace glint::markup
