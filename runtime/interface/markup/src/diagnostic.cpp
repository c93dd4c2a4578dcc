#include <glint/Diagnostic.h>

#include <algorithm>

namespace glint {
namespace {

const char* severityName(Severity severity) {
    switch (severity) {
        case Severity::Error: return "error";
        case Severity::Warning: return "warning";
        case Severity::Note: return "note";
    }
    return "error";
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& d) {
    std::string out = d.file;
    if (d.line > 0) out += ":" + std::to_string(d.line) + ":" + std::to_string(std::max(d.column, 1));
    out += std::string(": ") + severityName(d.severity) + ": " + d.message + "\n";
    if (d.line > 0 && !d.sourceLine.empty()) {
        out += " " + d.sourceLine + "\n ";
        // Keep tabs under tabs so that the caret lines up in a terminal.
        for (int i = 0; i + 1 < d.column && i < static_cast<int>(d.sourceLine.size()); ++i) {
            out += d.sourceLine[static_cast<std::size_t>(i)] == '\t' ? '\t' : ' ';
        }
        out += "^\n";
    }
    for (auto it = d.includeChain.rbegin(); it != d.includeChain.rend(); ++it) {
        out += *it + ": note: included from here\n";
    }
    return out;
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace glint
