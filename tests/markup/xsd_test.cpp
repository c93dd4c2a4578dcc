// runtime/interface/markup/schema/glint.xsd against the tables it is written from and the files it should accept: it is what
// `glint schema` writes, and every sample and every test UI the compiler accepts is valid against it (xmllint).
#include "markup_test_support.h"

#include "markup/include_expander.h"
#include "markup/markup_formatter.h"
#include "markup/schema_xsd.h"
#include "markup/ui_compiler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace glint::test {
namespace {

TEST(Xsd, TheCheckedInXsdIsTheOneTheTablesWrite) {
    const std::optional<std::string> checkedIn = readFile(sourcePath("runtime/interface/markup/schema/glint.xsd"));
    ASSERT_TRUE(checkedIn);
    // Not EXPECT_EQ: a diff of two 40 kB strings helps nobody; the fix is one command.
    EXPECT_TRUE(*checkedIn == markup::schemaXsd())
        << "runtime/interface/markup/schema/glint.xsd differs from what the element schema and the property table write; "
           "regenerate it with `glint schema > runtime/interface/markup/schema/glint.xsd`";
}

std::vector<std::filesystem::path> markupFiles(const std::string& folder) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(sourcePath(folder))) {
        if (entry.is_regular_file() && entry.path().extension() == ".xml") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// xmllint's verdict on `file` against the checked-in XSD: empty when valid.
std::string xsdErrors(const std::filesystem::path& file) {
    const std::string report = outputPath("markup/xmllint.txt");
    const std::string command = std::string(GLINT_XMLLINT) + " --noout --schema '" + sourcePath("runtime/interface/markup/schema/glint.xsd") +
                                "' '" + file.string() + "' > '" + report + "' 2>&1";
    if (std::system(command.c_str()) == 0) return {};
    return readFile(report).value_or("xmllint gave no report");
}

// A test UI that the compiler refuses holds a deliberate mistake (the diagnostics cases of tests/fuzz/corpus,
// the fuzzers' regressions) and is exempt; one it accepts, with warnings or not, must be valid. A fragment is
// checked alone, as `glint lint` checks it.
bool compilerAccepts(const std::filesystem::path& file) {
    std::vector<Diagnostic> diagnostics;
    const std::optional<std::string> text = readFile(file.string());
    return text && markup::compileUi(file.string(), *text, markup::readFileFromDisk, {}, diagnostics,
                                     markup::Fragments::CheckAlone) != nullptr;
}

TEST(Xsd, EverySampleAndEveryTestUiTheCompilerAcceptsIsValidAgainstTheXsd) {
    if (std::string(GLINT_XMLLINT).empty()) GTEST_SKIP() << "xmllint not found (libxml2-utils)";
    // Every sample, even one that uses an application's widget types (samples/embed), which the XSD skips.
    const std::vector<std::filesystem::path> samples = markupFiles("samples");
    ASSERT_FALSE(samples.empty());
    for (const std::filesystem::path& file : samples) EXPECT_EQ(xsdErrors(file), "") << file;
    std::size_t validated = samples.size();
    std::vector<std::string> exempt;
    for (const std::filesystem::path& file : markupFiles("tests")) {
        if (!compilerAccepts(file)) {
            exempt.push_back(file.filename().string());
            continue;
        }
        EXPECT_EQ(xsdErrors(file), "") << file;
        ++validated;
    }
    std::printf("%zu files validated (%zu samples); exempt, as the compiler refuses them: %zu\n", validated,
                samples.size(), exempt.size());
    for (const std::string& name : exempt) std::printf("  %s\n", name.c_str());
    EXPECT_GT(validated, samples.size());
}

// `glint fmt` keeps a file valid: the formatter writes what the schema reads.
TEST(Xsd, EveryFormattedSampleIsValidAgainstTheXsd) {
    if (std::string(GLINT_XMLLINT).empty()) GTEST_SKIP() << "xmllint not found (libxml2-utils)";
    for (const std::filesystem::path& file : markupFiles("samples")) {
        std::vector<Diagnostic> diagnostics;
        const std::optional<std::string> formatted =
            markup::formatMarkupText(file.string(), readFile(file.string()).value(), diagnostics);
        ASSERT_TRUE(formatted) << printed(diagnostics);
        const std::filesystem::path copy = outputPath("markup/formatted/" + file.filename().string());
        writeText(copy, *formatted);
        EXPECT_EQ(xsdErrors(copy), "") << file;
    }
}

}  // namespace
}  // namespace glint::test
