// Reloading a UI (what live editing costs per save) beside its baseline in the same run: tinyxml2 parsing the
// same file alone, the least any XML markup loader could do. Ratio: divide Reload's time by the baseline's
// (docs/markup.md lists the measured numbers; the target is a reload within 50 ms).
#include <glint/Ui.h>

#include <benchmark/benchmark.h>
#include <tinyxml2.h>

#include <fstream>
#include <sstream>
#include <string>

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

BENCHMARK_CAPTURE(TinyXmlParseAlone, showcase, kShowcase)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Reload, showcase, kShowcase)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(TinyXmlParseAlone, settings, kSettings)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Reload, settings, kSettings)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
