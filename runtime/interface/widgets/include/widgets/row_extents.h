#pragma once
// Where each row of a <list-view> lies along its content, for any number of rows, without a widget per row.
// Rows of a fixed height are arithmetic. Rows of their own heights are measured as they are laid out; a row not
// measured yet counts as the estimate, the mean of the heights measured so far (kFirstRowEstimate before any), so
// that the content's extent is the measured heights plus the estimate times the rows not measured, and it
// corrects itself as rows are seen. Two Fenwick trees, over the measured heights and over which rows are
// measured, give a row's top and the row at an offset in O(log n).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace glint {

// What a row not measured counts as before any row is.
inline constexpr float kFirstRowEstimate = 48.0f;

class RowExtents {
public:
    // `rows` rows, each `fixedHeight` tall, or, with 0, each measured; `spacing` pixels between rows.
    void reset(std::size_t rows, float fixedHeight, float spacing);

    std::size_t size() const { return rows_; }
    bool fixed() const { return fixed_ > 0.0f; }
    // The content's extent: every row and the spacing between them.
    double extent() const;
    // The offset of row `row`'s top from the content's top (row == size(): the extent plus one spacing).
    double top(std::size_t row) const;
    // The row's height: fixed, measured, or the estimate.
    float height(std::size_t row) const;
    // The row whose extent (height and the spacing after it) holds `offset`; the last row past the end. Needs a row.
    std::size_t rowAt(double offset) const;
    // The height a row not measured counts as.
    float estimate() const;

    // Records a row's measured height (ignored for fixed rows); true when it changed what the row counts as.
    bool measure(std::size_t row, float height);
    // Forgets a row's measured height (its content changed while it was not laid out): it counts as the estimate
    // until it is measured again.
    void forget(std::size_t row);
    // Edits that follow the list's: inserted rows are not measured yet.
    void insert(std::size_t at, std::size_t count);
    void remove(std::size_t at, std::size_t count);
    void move(std::size_t from, std::size_t to);

private:
    void rebuild();
    void add(std::size_t row, double height, int measured);

    std::size_t rows_ = 0;
    float fixed_ = 0.0f;
    float spacing_ = 0.0f;
    // Measured rows only: each row's height, 0 for a row not measured; the Fenwick trees over them (1-based).
    std::vector<float> heights_;
    std::vector<double> heightSums_;
    std::vector<std::uint32_t> measuredCounts_;
    double measuredTotal_ = 0.0;
    std::size_t measuredRows_ = 0;
};

}  // namespace glint
