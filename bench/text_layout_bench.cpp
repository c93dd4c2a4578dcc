// Laying out wrapped text beside one-line text in the same run: a 320-pixel column of 40 labels, each a sentence of
// 12 words at 16 pixels, laid out whole (every label measured and placed, as Ui::layout does on a resize). The
// baseline sets each sentence as one line (a label that does not wrap: one shaping of its text); the wrapped cases
// break it at the column's width (ICU's line breaks, a shaping per line tried), and with max-lines="2" cut it after
// two lines with an ellipsis. Ratio: divide a wrapped case's time by the one-line baseline's.
#include "widgets/layout.h"
#include "widgets/text_measurer.h"
#include "widgets/widget_defaults.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

constexpr int kLabels = 40;
const char* const kWords[] = {"quick", "brown", "fox", "jumps", "over", "the", "lazy", "dog", "while", "five",
                              "boxing", "wizards", "jump", "quickly", "past", "seven", "zebras"};

// Sentence i: 12 words from the list, starting at a different word each time, so no two labels set the same text.
std::string sentence(int i) {
    std::string text = "Label " + std::to_string(i);
    for (int w = 0; w < 12; ++w) text += std::string(" ") + kWords[(i + 3 * w) % std::size(kWords)];
    return text;
}

glint::Widget column(bool wrap, float maxLines) {
    glint::Widget root;
    root.kind = glint::WidgetKind::Column;
    root.width = {glint::Length::Unit::Pixels, 320.0f};
    root.spacing = 4.0f;
    for (int i = 0; i < kLabels; ++i) {
        std::unique_ptr<glint::Widget> label = glint::makeWidget(glint::WidgetKind::Label);
        label->text = sentence(i);
        label->wrap = wrap;
        label->maxLines = maxLines;
        root.children.push_back(std::move(label));
    }
    return root;
}

void LayOut(benchmark::State& state, bool wrap, float maxLines) {
    glint::Widget root = column(wrap, maxLines);
    const std::shared_ptr<const glint::TextMeasurer> text = glint::bundledTextMeasurer();
    for (auto _ : state) {
        glint::layout(root, {0.0f, 0.0f, 320.0f, 4000.0f}, *text);
        benchmark::DoNotOptimize(root.children.back()->frame);
    }
    state.counters["height"] = root.frame.height;  // that the cases differ: the lines they set
}

BENCHMARK_CAPTURE(LayOut, one_line_baseline, false, 0.0f)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(LayOut, wrapped, true, 0.0f)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(LayOut, wrapped_max_lines_2, true, 2.0f)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
