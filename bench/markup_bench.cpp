// Reloading a UI (what live editing costs per save) beside its baseline in the same run: tinyxml2 parsing the
// same file alone, the least any XML markup loader could do. Ratio: divide Reload's time by the baseline's
// (docs/markup.md lists the measured numbers; the target is a reload within 50 ms).
// And Ui::setData of a value ten bindings follow, each an expression, beside ten plain {path} bindings of the
// same property: the ratio is what computing an expression adds to a change of data.
#include <glint/Ui.h>

#include <benchmark/benchmark.h>
#include <tinyxml2.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kShowcase = std::string(GLINT_SOURCE_DIR) + "/samples/showcase/showcase.xml";
const std::string kSettings = std::string(GLINT_SOURCE_DIR) + "/samples/settings/settings.xml";

std::string fileText(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

// The baseline: read the file and build tinyxml2's DOM, nothing else.
void TinyXmlParseAlone(benchmark::State& state, const std::string& path) {
    for (auto _ : state) {
        const std::string text = fileText(path);
        tinyxml2::XMLDocument document;
        document.Parse(text.c_str(), text.size());
        benchmark::DoNotOptimize(document.RootElement());
    }
}

// Read, scan, parse, expand includes and components, apply styles, build and settle the tree, connect bindings.
void Reload(benchmark::State& state, const std::string& path) {
    glint::UiLoadResult loaded = glint::Ui::loadFile(path);
    if (!loaded.ui) {
        state.SkipWithError("the sample does not load");
        return;
    }
    for (auto _ : state) {
        const std::vector<glint::Diagnostic> diagnostics = loaded.ui->reload();
        benchmark::DoNotOptimize(diagnostics.data());
    }
}

// Ten labels whose opacity follows `level`, plainly or through an expression; or whose text shows it, from a text
// path set to the same words the expression's format makes.
std::string boundLabels(const std::string& binding) {
    std::string markup = "<ui><data><value name=\"level\" type=\"number\"/><value name=\"caption\" type=\"text\"/>"
                         "</data><column>";
    for (int i = 0; i < 10; ++i) markup += "<label " + binding + "/>";
    return markup + "</column></ui>";
}

// Each iteration sets one of 100 values (0, 0.01, ... 0.99) in turn, so that every binding follows each time.
void SetData(benchmark::State& state, const std::string& binding, bool asCaption) {
    glint::UiLoadResult loaded = glint::Ui::loadString(boundLabels(binding), "bench.xml");
    if (!loaded.ui || !loaded.diagnostics.empty()) {
        state.SkipWithError("the markup does not load cleanly");
        return;
    }
    std::vector<std::string> captions;
    for (int i = 0; i < 100; ++i) captions.push_back(std::to_string(i) + " %");
    int step = 0;
    for (auto _ : state) {
        step = (step + 1) % 100;
        if (asCaption) {
            (void)loaded.ui->setData("caption", captions[step]);
        } else {
            (void)loaded.ui->setData("level", step * 0.01);
        }
    }
}

BENCHMARK_CAPTURE(SetData, opacity_plain_path, "opacity=\"{level}\"", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SetData, opacity_expression, "opacity=\"{clamp(level * 2 - 0.5, 0, 1)}\"", false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SetData, text_plain_path, "text=\"{caption}\"", true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SetData, text_formatted_expression, "text=\"{level * 100:1} %\"", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(TinyXmlParseAlone, showcase, kShowcase)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Reload, showcase, kShowcase)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(TinyXmlParseAlone, settings, kSettings)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Reload, settings, kSettings)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
