// docs/markup.md's attribute tables against the element schema (runtime/interface/markup/src/schema.h) and the widget property table
// (runtime/interface/widgets/include/widgets/properties.h): every attribute a table names is one its elements take, with the range and default the
// tables give, and an element a table documents has every attribute it takes in one.
#include "markup_test_support.h"

#include "markup/src/schema.h"
#include "widgets/src/expression_functions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace glint::test {
namespace {

using markup::AttributeSchema;
using markup::findElement;

// The attribute tables of docs/markup.md, read as an author reads them: a table belongs to the elements its heading
// names (every widget under "Widgets"; those of them that take attributes, so `<materials>` and `<material>` is
// <material>'s), or to those its row's "element" or "on" cell names.
struct DocsRow {
    int line = 0;
    std::set<std::string> elements;
    std::vector<std::string> attributes;
    std::string value;
    std::optional<std::string> fallback;  // none when the table has no default column
};

std::vector<std::string> quotedNames(const std::string& cell, const std::regex& pattern) {
    std::vector<std::string> names;
    for (auto match = std::sregex_iterator(cell.begin(), cell.end(), pattern); match != std::sregex_iterator(); ++match) {
        names.push_back((*match)[1]);
    }
    return names;
}

bool takesAttributes(const std::string& element) {
    if (widgetKindFromElement(element)) return true;
    const markup::ElementSchema* schema = findElement(element);
    return schema && !schema->attributes.empty();
}

std::vector<DocsRow> docsAttributeRows() {
    const std::regex elementName("`<([a-z-]+)>`");
    const std::regex attributeName("`([a-z][a-z-]*)`");
    std::istringstream text(readFile(sourcePath("docs/markup.md")).value());
    std::vector<DocsRow> rows;
    std::set<std::string> headingElements;
    std::vector<std::string> columns;
    std::string line;
    for (int number = 1; std::getline(text, line); ++number) {
        if (line.starts_with("#")) {
            headingElements.clear();
            for (const std::string& name : quotedNames(line, elementName)) {
                if (takesAttributes(name)) headingElements.insert(name);
            }
            if (line == "## Widgets") {
                for (std::string_view widget : widgetElementNames()) headingElements.emplace(widget);
            }
            columns.clear();
            continue;
        }
        if (!line.starts_with("|")) {
            columns.clear();
            continue;
        }
        std::vector<std::string> cells;
        std::istringstream cellText(line.substr(1));
        for (std::string cell; std::getline(cellText, cell, '|');) {
            cell.erase(0, cell.find_first_not_of(' '));
            cell.erase(cell.find_last_not_of(' ') + 1);
            cells.push_back(cell);
        }
        if (columns.empty()) {
            columns = cells;
            continue;
        }
        const auto column = [&](const std::string& name) -> std::string {
            const auto at = std::find(columns.begin(), columns.end(), name);
            return at == columns.end() || static_cast<std::size_t>(at - columns.begin()) >= cells.size()
                       ? std::string()
                       : cells[static_cast<std::size_t>(at - columns.begin())];
        };
        if (std::find(columns.begin(), columns.end(), "attribute") == columns.end() || cells[0] == "---") continue;
        DocsRow row;
        row.line = number;
        row.attributes = quotedNames(column("attribute"), attributeName);
        row.value = column("value");
        if (std::find(columns.begin(), columns.end(), "default") != columns.end()) row.fallback = column("default");
        const std::vector<std::string> named = quotedNames(column("element"), elementName);
        const std::string on = column("on");
        if (!named.empty()) {
            row.elements.insert(named.begin(), named.end());
        } else if (on == "toggle" || on == "slider") {
            row.elements.insert(on);
        } else {
            row.elements = headingElements;
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

// "1..16384", "-10^6..10^6": the range a docs cell writes, if any.
std::optional<std::pair<float, float>> writtenRange(const std::string& cell) {
    const std::regex range(R"((-?[0-9.]+(?:\^[0-9]+)?)\.\.(-?[0-9.]+(?:\^[0-9]+)?))");
    std::smatch match;
    if (!std::regex_search(cell, match, range)) return std::nullopt;
    const auto value = [](const std::string& text) {
        const std::size_t power = text.find('^');
        if (power == std::string::npos) return std::stof(text);
        return (text.front() == '-' ? -1.0f : 1.0f) * std::pow(10.0f, std::stof(text.substr(power + 1)));
    };
    return std::pair{value(match[1]), value(match[2])};
}

// What the tables say of `attribute` on `element`: its range (when it has one) and its default (when it states
// one); nothing when the element does not take it.
struct TableEntry {
    std::optional<std::pair<float, float>> range;
    std::string fallback;
};
std::optional<TableEntry> tableEntry(const std::string& element, const std::string& attribute) {
    if (const std::optional<WidgetKind> kind = widgetKindFromElement(element)) {
        const PropertyDescriptor* property = findProperty(*kind, attribute);
        if (!property) return std::nullopt;
        if (property->type != PropertyType::Number) return TableEntry{};
        return TableEntry{std::pair{property->minimum, property->maximum}, {}};
    }
    const AttributeSchema* row = markup::findAttribute(*findElement(element), attribute);
    if (!row) return std::nullopt;
    const bool ranged = row->kind == markup::AttributeKind::Number || row->kind == markup::AttributeKind::Pixels ||
                        row->kind == markup::AttributeKind::WholePixels;
    return TableEntry{ranged ? std::optional(std::pair{row->minimum, row->maximum}) : std::nullopt,
                      std::string(row->fallback)};
}

TEST(DocsTables, TheDocsAttributeTablesNameWhatTheTablesSay) {
    const std::vector<DocsRow> rows = docsAttributeRows();
    ASSERT_GE(rows.size(), 40u);
    std::map<std::string, std::set<std::string>> documented;
    for (const DocsRow& row : rows) {
        // A row of a table for several elements may name what only some take (`columns`, on <grid>).
        for (const std::string& attribute : row.attributes) {
            const bool taken = std::any_of(row.elements.begin(), row.elements.end(),
                                           [&](const std::string& element) { return tableEntry(element, attribute); });
            EXPECT_TRUE(taken) << "docs/markup.md:" << row.line << ": no element of the table takes '" << attribute << "'";
        }
        for (const std::string& element : row.elements) {
            for (const std::string& attribute : row.attributes) {
                const std::optional<TableEntry> entry = tableEntry(element, attribute);
                if (!entry) continue;
                documented[element].insert(attribute);
                const std::optional<std::pair<float, float>> written = writtenRange(row.value);
                if (written && entry->range) {
                    EXPECT_EQ(*written, *entry->range) << "docs/markup.md:" << row.line << ": the range of '" << attribute
                                                       << "' on <" << element << ">";
                }
                std::string fallback = row.fallback.value_or("");
                std::erase(fallback, '`');
                if (row.fallback && row.attributes.size() == 1 && !entry->fallback.empty()) {
                    EXPECT_EQ(fallback, entry->fallback) << "docs/markup.md:" << row.line << ": the default of '"
                                                         << attribute << "' on <" << element << ">";
                }
            }
        }
    }
    // Each element a table documents has every attribute in one.
    for (const auto& [element, names] : documented) {
        std::vector<std::string_view> taken;
        if (const std::optional<WidgetKind> kind = widgetKindFromElement(element)) {
            taken = propertyNames(*kind);
        } else {
            for (const AttributeSchema& attribute : findElement(element)->attributes) taken.push_back(attribute.name);
        }
        for (std::string_view attribute : taken) {
            EXPECT_TRUE(names.count(std::string(attribute)))
                << "docs/markup.md documents <" << element << "> but not its '" << attribute << "'";
        }
    }
    for (std::string_view element : {"ui", "lighting", "material", "value", "transition", "button", "slider"}) {
        EXPECT_TRUE(documented.count(std::string(element))) << "docs/markup.md has no attribute table for <" << element << ">";
    }
}

// The function table of docs/markup.md's Expressions section names each overload of the expression functions
// (runtime/interface/widgets/src/expression_functions.h) with its count of arguments, and nothing else.
TEST(DocsTables, FunctionTableListsEveryExpressionFunction) {
    std::map<std::pair<std::string, int>, int> documented, defined;
    std::istringstream text(readFile(sourcePath("docs/markup.md")).value());
    const std::regex call("`([a-z]+)\\(([^)]*)\\)`");
    bool inTable = false;
    for (std::string line; std::getline(text, line);) {
        if (line == "| function | takes | gives |") {
            inTable = true;
            continue;
        }
        if (!inTable || line.starts_with("| ---")) continue;
        if (!line.starts_with("|")) break;
        const std::string cell = line.substr(1, line.find('|', 1) - 1);
        for (auto match = std::sregex_iterator(cell.begin(), cell.end(), call); match != std::sregex_iterator(); ++match) {
            const std::string arguments = (*match)[2];
            ++documented[{(*match)[1], arguments.empty() ? 0 : static_cast<int>(std::count(arguments.begin(), arguments.end(), ',')) + 1}];
        }
    }
    for (const expression::FunctionOverload& overload : expression::functionOverloads()) {
        ++defined[{std::string(overload.name), overload.arity}];
    }
    EXPECT_EQ(documented, defined);
}

}  // namespace
}  // namespace glint::test
