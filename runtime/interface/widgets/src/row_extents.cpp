#include "widgets/row_extents.h"

#include <algorithm>
#include <bit>

namespace glint {

void RowExtents::reset(std::size_t rows, float fixedHeight, float spacing) {
    rows_ = rows;
    fixed_ = fixedHeight;
    spacing_ = spacing;
    heights_.assign(fixed() ? 0 : rows, 0.0f);
    rebuild();
}

float RowExtents::estimate() const {
    if (fixed()) return fixed_;
    return measuredRows_ ? static_cast<float>(measuredTotal_ / static_cast<double>(measuredRows_)) : kFirstRowEstimate;
}

double RowExtents::extent() const {
    if (rows_ == 0) return 0.0;
    return top(rows_) - spacing_;
}

double RowExtents::top(std::size_t row) const {
    if (fixed()) return static_cast<double>(row) * (fixed_ + spacing_);
    double sum = 0.0;
    std::size_t counted = 0;
    for (std::size_t i = row; i > 0; i &= i - 1) {
        sum += heightSums_[i];
        counted += measuredCounts_[i];
    }
    return sum + static_cast<double>(row - counted) * estimate() + static_cast<double>(row) * spacing_;
}

float RowExtents::height(std::size_t row) const {
    if (fixed()) return fixed_;
    return heights_[row] > 0.0f ? heights_[row] : estimate();
}

std::size_t RowExtents::rowAt(double offset) const {
    if (fixed()) {
        const double row = offset / static_cast<double>(fixed_ + spacing_);
        return row <= 0.0 ? 0 : std::min(static_cast<std::size_t>(row), rows_ - 1);
    }
    // Down the Fenwick tree: each node at `at + step` covers the `step` rows after `at`.
    const double guess = estimate();
    std::size_t at = 0;
    double left = offset;
    for (std::size_t step = std::bit_floor(rows_); step > 0; step >>= 1) {
        const std::size_t node = at + step;
        if (node > rows_) continue;
        const double covered = heightSums_[node] + static_cast<double>(step - measuredCounts_[node]) * guess +
                               static_cast<double>(step) * spacing_;
        if (covered <= left) {
            at = node;
            left -= covered;
        }
    }
    return std::min(at, rows_ - 1);
}

void RowExtents::add(std::size_t row, double height, int measured) {
    for (std::size_t i = row + 1; i <= rows_; i += i & (~i + 1)) {
        heightSums_[i] += height;
        measuredCounts_[i] = static_cast<std::uint32_t>(static_cast<int>(measuredCounts_[i]) + measured);
    }
}

bool RowExtents::measure(std::size_t row, float height) {
    if (fixed() || row >= rows_ || height <= 0.0f || heights_[row] == height) return false;
    const bool first = heights_[row] <= 0.0f;
    add(row, static_cast<double>(height) - heights_[row], first ? 1 : 0);
    measuredTotal_ += static_cast<double>(height) - heights_[row];
    measuredRows_ += first ? 1 : 0;
    heights_[row] = height;
    return true;
}

void RowExtents::forget(std::size_t row) {
    if (fixed() || row >= rows_ || heights_[row] <= 0.0f) return;
    add(row, -static_cast<double>(heights_[row]), -1);
    measuredTotal_ -= heights_[row];
    --measuredRows_;
    heights_[row] = 0.0f;
}

void RowExtents::insert(std::size_t at, std::size_t count) {
    rows_ += count;
    if (fixed()) return;
    heights_.insert(heights_.begin() + static_cast<std::ptrdiff_t>(at), count, 0.0f);
    rebuild();
}

void RowExtents::remove(std::size_t at, std::size_t count) {
    rows_ -= count;
    if (fixed()) return;
    const auto first = heights_.begin() + static_cast<std::ptrdiff_t>(at);
    heights_.erase(first, first + static_cast<std::ptrdiff_t>(count));
    rebuild();
}

void RowExtents::move(std::size_t from, std::size_t to) {
    if (fixed() || from == to) return;
    const auto begin = heights_.begin();
    if (from < to) {
        std::rotate(begin + static_cast<std::ptrdiff_t>(from), begin + static_cast<std::ptrdiff_t>(from + 1),
                    begin + static_cast<std::ptrdiff_t>(to + 1));
    } else {
        std::rotate(begin + static_cast<std::ptrdiff_t>(to), begin + static_cast<std::ptrdiff_t>(from),
                    begin + static_cast<std::ptrdiff_t>(from + 1));
    }
    rebuild();
}

// The trees in O(n): each node takes its own row, then passes its sum to the node that covers it.
void RowExtents::rebuild() {
    heightSums_.assign(fixed() ? 0 : rows_ + 1, 0.0);
    measuredCounts_.assign(fixed() ? 0 : rows_ + 1, 0);
    measuredTotal_ = 0.0;
    measuredRows_ = 0;
    if (fixed()) return;
    for (std::size_t i = 1; i <= rows_; ++i) {
        const float h = heights_[i - 1];
        heightSums_[i] += h;
        measuredCounts_[i] += h > 0.0f ? 1 : 0;
        measuredTotal_ += h;
        measuredRows_ += h > 0.0f ? 1 : 0;
        const std::size_t parent = i + (i & (~i + 1));
        if (parent <= rows_) {
            heightSums_[parent] += heightSums_[i];
            measuredCounts_[parent] += measuredCounts_[i];
        }
    }
}

}  // namespace glint
