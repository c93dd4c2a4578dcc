#include "xml_scanner.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>

namespace glint::markup {
namespace {

// A Latin-1 file has an invalid byte in every other word: the first few say what is wrong, the rest are counted.
constexpr std::size_t kMaxCharacterErrors = 10;

constexpr std::array<std::string_view, 5> kPredefinedEntities = {"amp", "lt", "gt", "quot", "apos"};

// XML 1.0's Char production: tab, newline, carriage return and everything from U+0020 except surrogates and
// U+FFFE/U+FFFF.
bool isXmlChar(std::uint32_t c) {
    return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
           (c >= 0x10000 && c <= 0x10FFFF);
}

std::string hexByte(unsigned char byte) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02X", byte);
    return text;
}

std::string codePointName(std::uint32_t c) {
    char text[16];
    std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(c));
    return text;
}

struct Decoded {
    std::uint32_t codePoint = 0;
    std::size_t length = 1;
    const char* error = nullptr;  // why the bytes at this place are not UTF-8
};

// One character of UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
Decoded decodeUtf8(std::string_view text, std::size_t at) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(at);
    if (lead < 0x80) return {lead, 1, nullptr};
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // the range the second byte may take
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0) low = 0xA0;   // shorter forms are overlong
        if (lead == 0xED) high = 0x9F;  // U+D800-U+DFFF are surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0) low = 0x90;
        if (lead == 0xF4) high = 0x8F;  // above U+10FFFF
    } else {
        return {0, 1, "does not begin a character"};
    }
    std::uint32_t codePoint = lead & (0xFF >> (length + 1));
    for (std::size_t i = 1; i < length; ++i) {
        const bool inRange = at + i < text.size() && byte(at + i) >= (i == 1 ? low : 0x80) &&
                             byte(at + i) <= (i == 1 ? high : 0xBF);
        if (!inRange) return {0, 1, "begins a character that the bytes after it do not complete"};
        codePoint = (codePoint << 6) | (byte(at + i) & 0x3F);
    }
    return {codePoint, length, nullptr};
}

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
bool isNameChar(char c) {
    return isNameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
}
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

struct OpenElement {
    std::string name;
    std::size_t offset;
};

class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    ScanResult run() {
        checkCharacters();
        while (!stopped_ && at_ < text_.size()) {
            if (text_[at_] != '<') {
                if (text_[at_] == '&') checkReference(at_);
                ++at_;
                continue;
            }
            if (startsWith("<!--")) {
                comment();
            } else if (startsWith("<![CDATA[")) {
                skipPast("]]>", "CDATA section is not closed with ']]>'");
            } else if (startsWith("<?")) {
                skipPast("?>", "processing instruction is not closed with '?>'");
            } else if (startsWith("<!")) {
                skipPast(">", "declaration is not closed with '>'");
            } else if (startsWith("</")) {
                endTag();
            } else {
                startTag();
            }
        }
        if (!stopped_ && !open_.empty()) {
            report(open_.back().offset, "element <" + open_.back().name + "> is never closed");
            std::string closing;
            for (auto open = open_.rbegin(); open != open_.rend(); ++open) closing += "</" + open->name + ">";
            result_.repairs.push_back({text_.size(), 0, std::move(closing)});
        }
        if (!stopped_ && result_.startTags.empty()) fail(0, "the file has no root element");
        std::stable_sort(result_.errors.begin(), result_.errors.end(),
                         [](const SyntaxError& a, const SyntaxError& b) { return a.offset < b.offset; });
        return std::move(result_);
    }

private:
    bool startsWith(std::string_view prefix) const { return text_.substr(at_, prefix.size()) == prefix; }

    // A broken structure: nothing after it can be paired with the right element, so the scan ends here, and the
    // message says how much of the file that leaves unread.
    void fail(std::size_t offset, std::string message) {
        if (stopped_) return;
        stopped_ = true;
        result_.complete = false;
        const auto lineAt = [this](std::size_t at) {
            return 1 + std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(std::min(at, text_.size())), '\n');
        };
        const long line = lineAt(offset), last = lineAt(text_.size() - (text_.ends_with('\n') ? 1 : 0));
        message += "; nothing else in the file is checked until this is fixed";
        if (last > line) message += " (lines " + std::to_string(line + 1) + "-" + std::to_string(last) + " are not read)";
        result_.errors.push_back({offset, std::move(message), {}});
    }

    // A bad character or reference, or tags that do not pair up: the structure around it is intact or repaired,
    // so the scan goes on.
    void report(std::size_t offset, std::string message, std::vector<SyntaxNote> notes = {}) {
        result_.errors.push_back({offset, std::move(message), std::move(notes)});
    }

    // Replaces [offset, at_) by `replacement`, keeping the newlines it held.
    void repair(std::size_t offset, std::string replacement) {
        const std::string_view replaced = text_.substr(offset, at_ - offset);
        replacement.append(static_cast<std::size_t>(std::count(replaced.begin(), replaced.end(), '\n')), '\n');
        result_.repairs.push_back({offset, replaced.size(), std::move(replacement)});
    }

    void checkCharacters() {
        std::size_t found = 0;
        for (std::size_t at = 0; at < text_.size();) {
            const Decoded decoded = decodeUtf8(text_, at);
            std::string problem;
            if (decoded.error) {
                problem = "invalid UTF-8: byte " + hexByte(static_cast<unsigned char>(text_[at])) + " " +
                          decoded.error + " (markup files are UTF-8)";
            } else if (!isXmlChar(decoded.codePoint)) {
                problem = "character " + codePointName(decoded.codePoint) + " is not allowed in XML";
            }
            if (!problem.empty() && ++found <= kMaxCharacterErrors) report(at, std::move(problem));
            if (!problem.empty() && found == kMaxCharacterErrors + 1) {
                report(at, "more invalid characters follow; is the file saved as UTF-8?");
            }
            at += decoded.length;
        }
    }

    // `at` is a '&' in text or an attribute value: it must begin &name; of a predefined entity or a character
    // reference &#N; / &#xH; naming a character XML allows.
    void checkReference(std::size_t at) {
        std::size_t end = at + 1;
        if (end < text_.size() && text_[end] == '#') {
            ++end;
            const bool hex = end < text_.size() && text_[end] == 'x';
            if (hex) ++end;
            const std::size_t digits = end;
            std::uint32_t codePoint = 0;
            while (end < text_.size() && (hex ? std::isxdigit(static_cast<unsigned char>(text_[end]))
                                              : std::isdigit(static_cast<unsigned char>(text_[end])))) {
                const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text_[end])));
                codePoint = std::min<std::uint32_t>(codePoint * (hex ? 16 : 10) + (c <= '9' ? c - '0' : c - 'a' + 10),
                                                    0x110000);
                ++end;
            }
            if (end == digits || end >= text_.size() || text_[end] != ';') {
                report(at, std::string("a character reference is written &#") + (hex ? "x" : "") +
                               (hex ? "HEX" : "DIGITS") + "; (write &amp; for the character '&')");
            } else if (!isXmlChar(codePoint)) {
                report(at, "'" + std::string(text_.substr(at, end + 1 - at)) + "' names no character XML allows");
            }
            return;
        }
        while (end < text_.size() && isNameChar(text_[end])) ++end;
        const std::string_view name = text_.substr(at + 1, end - at - 1);
        if (name.empty() || !isNameStart(name.front()) || end >= text_.size() || text_[end] != ';') {
            report(at, "'&' begins no reference; write &amp; for the character '&'");
        } else if (std::find(kPredefinedEntities.begin(), kPredefinedEntities.end(), name) == kPredefinedEntities.end()) {
            report(at, "unknown entity '&" + std::string(name) +
                           ";': XML knows &amp; &lt; &gt; &quot; &apos; and character references such as &#160;");
        }
    }

    // XML forbids '--' inside a comment, so that '-->' is the only way one ends (and '--->' does not end one).
    void comment() {
        const std::size_t start = at_;
        const std::size_t dashes = text_.find("--", at_ + 4);
        if (dashes == std::string_view::npos) {
            fail(start, "comment is not closed with '-->'");
            at_ = text_.size();
            return;
        }
        if (dashes + 2 < text_.size() && text_[dashes + 2] == '>') {
            at_ = dashes + 3;
            return;
        }
        report(dashes, "'--' is not allowed inside a comment; a comment ends at the first '--', which must be '-->'");
        const std::size_t end = text_.find("-->", dashes + 1);
        if (end == std::string_view::npos) {
            fail(start, "comment is not closed with '-->'");
            at_ = text_.size();
            return;
        }
        at_ = end + 3;
    }

    void skipPast(std::string_view terminator, const char* message) {
        const std::size_t start = at_;
        const std::size_t end = text_.find(terminator, at_ + 2);
        if (end == std::string_view::npos) {
            fail(start, message);
            at_ = text_.size();
            return;
        }
        at_ = end + terminator.size();
    }

    std::string readName() {
        const std::size_t start = at_;
        while (at_ < text_.size() && isNameChar(text_[at_])) ++at_;
        return std::string(text_.substr(start, at_ - start));
    }

    void skipSpace() {
        while (at_ < text_.size() && isSpace(text_[at_])) ++at_;
    }

    void endTag() {
        const std::size_t start = at_;
        at_ += 2;
        const std::string name = readName();
        skipSpace();
        if (at_ >= text_.size() || text_[at_] != '>') {
            fail(at_, "expected '>' to end the closing tag </" + name + ">");
            return;
        }
        ++at_;
        if (open_.empty()) {
            report(start, "closing tag </" + name + "> has no matching opening tag");
            repair(start, "");
            return;
        }
        if (open_.back().name == name) {
            open_.pop_back();
            return;
        }
        // The element open here was not closed. When the tag closes one further out, the elements inside that
        // are closed with it; when it closes nothing open, it is taken as this element's misspelt closing tag.
        const OpenElement unclosed = open_.back();
        report(start, "closing tag </" + name + "> does not match <" + unclosed.name + ">",
               {{unclosed.offset, "<" + unclosed.name + "> is opened here"}});
        const auto outer = std::find_if(open_.rbegin(), open_.rend(), [&](const OpenElement& e) { return e.name == name; });
        const std::size_t closed = outer == open_.rend() ? 1 : static_cast<std::size_t>(outer - open_.rbegin()) + 1;
        std::string closing;
        for (std::size_t i = 0; i < closed; ++i) {
            closing += "</" + open_.back().name + ">";
            open_.pop_back();
        }
        repair(start, std::move(closing));
    }

    void startTag() {
        ScannedTag tag;
        tag.offset = at_;
        ++at_;
        if (at_ >= text_.size() || !isNameStart(text_[at_])) {
            fail(at_ < text_.size() ? at_ : tag.offset, "expected an element name after '<'");
            return;
        }
        if (open_.empty() && !result_.startTags.empty()) {
            fail(tag.offset, "only one root element is allowed");
            return;
        }
        tag.name = readName();
        while (true) {
            const bool hadSpace = at_ < text_.size() && isSpace(text_[at_]);
            skipSpace();
            if (at_ >= text_.size()) {
                fail(tag.offset, "tag <" + tag.name + "> is not closed with '>'");
                return;
            }
            if (text_[at_] == '>') {
                ++at_;
                open_.push_back({tag.name, tag.offset});
                break;
            }
            if (startsWith("/>")) {
                at_ += 2;
                break;
            }
            if (!isNameStart(text_[at_])) {
                fail(at_, std::string("unexpected '") + text_[at_] + "' in tag <" + tag.name + ">");
                return;
            }
            if (!hadSpace) {
                fail(at_, "attributes must be separated by white space");
                return;
            }
            if (!attribute(tag)) return;
        }
        result_.startTags.push_back(std::move(tag));
    }

    bool attribute(ScannedTag& tag) {
        ScannedAttribute attribute;
        attribute.nameOffset = at_;
        attribute.name = readName();
        for (const ScannedAttribute& earlier : tag.attributes) {
            if (earlier.name == attribute.name) {
                fail(attribute.nameOffset, "attribute '" + attribute.name + "' is given twice");
                return false;
            }
        }
        skipSpace();
        if (at_ >= text_.size() || text_[at_] != '=') {
            fail(at_ < text_.size() ? at_ : attribute.nameOffset,
                 "expected '=' after attribute '" + attribute.name + "'");
            return false;
        }
        ++at_;
        skipSpace();
        if (at_ >= text_.size() || (text_[at_] != '"' && text_[at_] != '\'')) {
            fail(at_ < text_.size() ? at_ : attribute.nameOffset,
                 "the value of attribute '" + attribute.name + "' must be in quotes");
            return false;
        }
        const char quote = text_[at_++];
        attribute.valueOffset = at_;
        const std::size_t end = text_.find(quote, at_);
        const std::size_t lessThan = text_.find('<', at_);
        if (end == std::string_view::npos || lessThan < end) {
            fail(attribute.valueOffset - 1, "the value of attribute '" + attribute.name + "' is not closed");
            return false;
        }
        for (std::size_t i = attribute.valueOffset; i < end; ++i) {
            if (text_[i] == '&') checkReference(i);
        }
        at_ = end + 1;
        tag.attributes.push_back(std::move(attribute));
        return true;
    }

    std::string_view text_;
    std::size_t at_ = 0;
    std::vector<OpenElement> open_;
    ScanResult result_;
    bool stopped_ = false;
};

}  // namespace

const ScannedAttribute* ScannedTag::attribute(std::string_view attributeName) const {
    for (const ScannedAttribute& a : attributes) {
        if (a.name == attributeName) return &a;
    }
    return nullptr;
}

ScanResult scanXml(std::string_view text) { return Scanner(text).run(); }

std::string repairedText(std::string_view text, const std::vector<TextRepair>& repairs) {
    std::string out;
    std::size_t copied = 0;
    for (const TextRepair& repair : repairs) {
        out.append(text.substr(copied, repair.offset - copied));
        out.append(repair.replacement);
        copied = repair.offset + repair.length;
    }
    out.append(text.substr(copied));
    return out;
}

}  // namespace glint::markup
