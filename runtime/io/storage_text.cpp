#include "io/storage_text.h"

#include <tinyxml2.h>

#include <string_view>

namespace glint {

Result<bool> checkStorageText(const std::string& text) {
    if (text.empty()) return Error{"the file is empty"};
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        return Error{"a NUL byte at offset " + std::to_string(nul) + ": not a text file"};
    }
    // FileStorage recognises XML by "<?xml" right at the start, after a UTF-8 byte order mark if there is one.
    std::string_view start(text);
    if (start.starts_with("\xEF\xBB\xBF")) start.remove_prefix(3);
    if (!start.starts_with("<?xml")) return true;
    tinyxml2::XMLDocument document;
    if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
        return Error{"not well-formed XML: " + std::string(document.ErrorStr())};
    }
    return true;
}

}  // namespace glint
