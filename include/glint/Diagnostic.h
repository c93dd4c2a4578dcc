#pragma once
// What the markup compiler (and every loader) reports: values, never exceptions.
#include <glint/Export.h>

#include <string>
#include <vector>

namespace glint {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string file;
    int line = 0;    // 1-based; 0 when the problem has no place in a file (a missing file)
    int column = 0;  // 1-based, counted in bytes of the line
    std::string message;
    std::string sourceLine;                // the text of `line`, for the caret display
    std::vector<std::string> includeChain; // "FILE:LINE:COL" of each <include> that led here, outermost first
};

// GCC style: "FILE:LINE:COL: error: MESSAGE", then the source line and a caret under the column,
// then "FILE:LINE:COL: note: included from here" for each include, innermost first. Ends with a newline.
GLINT_API std::string formatDiagnostic(const Diagnostic& diagnostic);

GLINT_API bool hasErrors(const std::vector<Diagnostic>& diagnostics);

}  // namespace glint
