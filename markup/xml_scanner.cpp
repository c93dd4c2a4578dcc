#include "xml_scanner.h"

#include <cctype>

namespace glint::markup {
namespace {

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
        while (!result_.error && at_ < text_.size()) {
            if (text_[at_] != '<') {
                ++at_;
                continue;
            }
            if (startsWith("<!--")) {
                skipPast("-->", "comment is not closed with '-->'");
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
        if (!result_.error && !open_.empty()) {
            fail(open_.back().offset, "element <" + open_.back().name + "> is never closed");
        }
        if (!result_.error && result_.startTags.empty()) fail(0, "the file has no root element");
        return std::move(result_);
    }

private:
    bool startsWith(std::string_view prefix) const { return text_.substr(at_, prefix.size()) == prefix; }

    void fail(std::size_t offset, std::string message) {
        if (!result_.error) result_.error = SyntaxError{offset, std::move(message)};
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
            fail(start, "closing tag </" + name + "> has no matching opening tag");
        } else if (open_.back().name != name) {
            fail(start, "closing tag </" + name + "> does not match <" + open_.back().name + ">");
        } else {
            open_.pop_back();
        }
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
        at_ = end + 1;
        tag.attributes.push_back(std::move(attribute));
        return true;
    }

    std::string_view text_;
    std::size_t at_ = 0;
    std::vector<OpenElement> open_;
    ScanResult result_;
};

}  // namespace

const ScannedAttribute* ScannedTag::attribute(std::string_view attributeName) const {
    for (const ScannedAttribute& a : attributes) {
        if (a.name == attributeName) return &a;
    }
    return nullptr;
}

ScanResult scanXml(std::string_view text) { return Scanner(text).run(); }

}  // namespace glint::markup
