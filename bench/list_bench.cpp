// A data list of 100,000 rows (widgets/data_list.h: each row one array of its values) beside the other way to
// store rows, in the same run: every value of every row in one array, row after row. Both hold the same four
// fields per row (a 22-character title, past the short-string buffer; a short artist; a length; a cover path),
// built from the same ListRows and read by the same index. Counters: bytes and allocations the load makes.
#include "allocation_count.h"
#include "widgets/data_list.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

using glint::DataValue;

constexpr std::size_t kRows = 100000;

const std::vector<glint::ListField> kFields = {{"title", glint::ListFieldType::Text},
                                               {"artist", glint::ListFieldType::Text},
                                               {"length", glint::ListFieldType::Number},
                                               {"cover", glint::ListFieldType::Image}};

std::vector<glint::ListRow> generatedRows() {
    std::vector<glint::ListRow> rows;
    rows.reserve(kRows);
    char title[32];
    for (std::size_t i = 0; i < kRows; ++i) {
        std::snprintf(title, sizeof title, "Generated track %06zu", i);
        rows.push_back({{"title", title},
                        {"artist", "Artist " + std::to_string(i % 97)},
                        {"length", 120 + static_cast<double>(i % 300)},
                        {"cover", "covers/" + std::to_string(i % 50) + ".png"}});
    }
    return rows;
}

const std::vector<glint::ListRow>& rows() {
    static const std::vector<glint::ListRow> generated = generatedRows();
    return generated;
}

// The baseline: one array, row r's field f at r * 4 + f; a row's place is a multiplication away.
struct OneArray {
    std::vector<DataValue> cells;
    void reset(const std::vector<glint::ListRow>& given) {
        cells.assign(given.size() * kFields.size(), DataValue());
        for (std::size_t row = 0; row < given.size(); ++row) {
            DataValue* out = cells.data() + row * kFields.size();
            for (std::size_t f = 0; f < kFields.size(); ++f) out[f] = glint::defaultValue(kFields[f].type);
            for (const glint::ListFieldValue& value : given[row]) {
                for (std::size_t f = 0; f < kFields.size(); ++f) {
                    if (kFields[f].name == value.field) out[f] = value.value;
                }
            }
        }
    }
    const DataValue& value(std::size_t row, std::size_t field) const { return cells[row * kFields.size() + field]; }
};

void countLoad(benchmark::State& state, const glint::bench::AllocationCount& before) {
    const glint::bench::AllocationCount after = glint::bench::allocationsSoFar();
    state.counters["bytes"] = static_cast<double>(after.bytes - before.bytes);
    state.counters["allocations"] = static_cast<double>(after.calls - before.calls);
}

void LoadDataList(benchmark::State& state) {
    for (auto _ : state) {
        const glint::bench::AllocationCount before = glint::bench::allocationsSoFar();
        glint::DataList list("library.tracks", kFields);
        if (!list.reset(rows())) state.SkipWithError("reset failed");
        countLoad(state, before);
        benchmark::DoNotOptimize(list.size());
    }
}

void LoadOneArray(benchmark::State& state) {
    for (auto _ : state) {
        const glint::bench::AllocationCount before = glint::bench::allocationsSoFar();
        OneArray list;
        list.reset(rows());
        countLoad(state, before);
        benchmark::DoNotOptimize(list.cells.size());
    }
}

// What a list view does per row it shows: read its fields by index.
template <typename List>
void readEveryRow(benchmark::State& state, const List& list) {
    for (auto _ : state) {
        double total = 0.0;
        for (std::size_t row = 0; row < kRows; ++row) {
            total += std::get<double>(list.value(row, 2)) + static_cast<double>(std::get<std::string>(list.value(row, 0)).size());
        }
        benchmark::DoNotOptimize(total);
    }
}

void ReadDataList(benchmark::State& state) {
    glint::DataList list("library.tracks", kFields);
    (void)list.reset(rows());
    readEveryRow(state, list);
}

void ReadOneArray(benchmark::State& state) {
    OneArray list;
    list.reset(rows());
    readEveryRow(state, list);
}

// Inserting a row in the middle and removing it again: the data list moves half of its row pointers twice, the
// baseline half of its values.
void InsertMiddleDataList(benchmark::State& state) {
    glint::DataList list("library.tracks", kFields);
    (void)list.reset(rows());
    const glint::ListRow row = rows()[7];
    for (auto _ : state) {
        (void)list.insert(kRows / 2, row);
        (void)list.remove(kRows / 2, 1);
    }
}

void InsertMiddleOneArray(benchmark::State& state) {
    OneArray list;
    list.reset(rows());
    for (auto _ : state) {
        const auto middle = list.cells.begin() + static_cast<std::ptrdiff_t>(kRows / 2 * kFields.size());
        const std::vector<DataValue> row(list.cells.begin() + 28, list.cells.begin() + 32);
        list.cells.insert(middle, row.begin(), row.end());
        list.cells.erase(list.cells.begin() + static_cast<std::ptrdiff_t>(kRows / 2 * kFields.size()),
                         list.cells.begin() + static_cast<std::ptrdiff_t>((kRows / 2 + 1) * kFields.size()));
    }
}

BENCHMARK(LoadDataList)->Unit(benchmark::kMillisecond);
BENCHMARK(LoadOneArray)->Unit(benchmark::kMillisecond);
BENCHMARK(ReadDataList)->Unit(benchmark::kMicrosecond);
BENCHMARK(ReadOneArray)->Unit(benchmark::kMicrosecond);
BENCHMARK(InsertMiddleDataList)->Unit(benchmark::kMicrosecond);
BENCHMARK(InsertMiddleOneArray)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
