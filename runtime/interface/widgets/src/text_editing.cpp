#include "widgets/text_editing.h"

#include "text/text_boundaries.h"

#include <algorithm>
#include <vector>

namespace glint {
namespace {

std::size_t clusterBefore(const std::vector<std::size_t>& boundaries, std::size_t at) {
    const auto found = std::lower_bound(boundaries.begin(), boundaries.end(), at);
    return found == boundaries.begin() ? 0 : *(found - 1);
}

std::size_t clusterAfter(const std::vector<std::size_t>& boundaries, std::size_t at) {
    const auto found = std::upper_bound(boundaries.begin(), boundaries.end(), at);
    return found == boundaries.end() ? boundaries.back() : *found;
}

// The start of the word that begins before `at` (the one the caret stands in or after); 0 when none does.
std::size_t wordStartBefore(std::string_view text, std::size_t at) {
    std::size_t start = 0;
    for (const WordSpan& word : wordSpans(text)) {
        if (word.begin >= at) break;
        start = word.begin;
    }
    return start;
}

// The end of the word that ends after `at`; the text's end when none does.
std::size_t wordEndAfter(std::string_view text, std::size_t at) {
    for (const WordSpan& word : wordSpans(text)) {
        if (word.end > at) return word.end;
    }
    return text.size();
}

TextEditState collapsed(const TextEditState& state, std::size_t at) {
    TextEditState moved = state;
    moved.caret = moved.anchor = at;
    return moved;
}

bool isControlCharacter(unsigned char byte) { return byte < 0x20 || byte == 0x7F; }

}  // namespace

TextEditState moveCaret(const TextEditState& state, CaretMove move, bool extend) {
    if (!extend && state.hasSelection() && (move == CaretMove::ClusterBack || move == CaretMove::ClusterOn)) {
        return collapsed(state, move == CaretMove::ClusterBack ? state.selectionBegin() : state.selectionEnd());
    }
    const std::vector<std::size_t> boundaries = graphemeBoundaries(state.text);
    std::size_t to = state.caret;
    switch (move) {
        case CaretMove::ClusterBack: to = clusterBefore(boundaries, state.caret); break;
        case CaretMove::ClusterOn: to = clusterAfter(boundaries, state.caret); break;
        case CaretMove::WordBack: to = wordStartBefore(state.text, state.caret); break;
        case CaretMove::WordOn: to = wordEndAfter(state.text, state.caret); break;
        case CaretMove::LineStart: to = 0; break;
        case CaretMove::LineEnd: to = state.text.size(); break;
    }
    TextEditState moved = state;
    moved.caret = to;
    if (!extend) moved.anchor = to;
    return moved;
}

TextEditState selectAll(const TextEditState& state) {
    TextEditState all = state;
    all.anchor = 0;
    all.caret = state.text.size();
    return all;
}

TextEditState selectWordAt(const TextEditState& state, std::size_t offset) {
    for (const WordSpan& word : wordSpans(state.text)) {
        if (offset >= word.begin && offset < word.end) {
            TextEditState selected = state;
            selected.anchor = word.begin;
            selected.caret = word.end;
            return selected;
        }
    }
    // Between words: the run of what is not a word there, as far as the words on either side.
    std::size_t begin = 0, end = state.text.size();
    for (const WordSpan& word : wordSpans(state.text)) {
        if (word.end <= offset) begin = word.end;
        if (word.begin > offset) {
            end = word.begin;
            break;
        }
    }
    TextEditState selected = state;
    selected.anchor = begin;
    selected.caret = end;
    return selected;
}

TextEditState insertText(const TextEditState& state, std::string_view utf8, std::size_t maxClusters) {
    std::string typed;
    typed.reserve(utf8.size());
    for (const char c : utf8) {
        if (!isControlCharacter(static_cast<unsigned char>(c))) typed += c;
    }
    const std::size_t begin = state.selectionBegin(), end = state.selectionEnd();
    const std::string before = state.text.substr(0, begin), after = state.text.substr(end);
    const auto joined = [&](std::size_t typedBytes) { return before + typed.substr(0, typedBytes) + after; };
    if (maxClusters > 0 && clusterCount(joined(typed.size())) > maxClusters) {
        // The most whole clusters of what is typed that fit; counted on the joined text, since a typed mark joins
        // the cluster before it and adds none. The count grows with what is kept, so a binary search finds it.
        const std::vector<std::size_t> typedBoundaries = graphemeBoundaries(typed);
        std::size_t fits = 0, fails = typedBoundaries.size() - 1;
        while (fails - fits > 1) {
            const std::size_t middle = (fits + fails) / 2;
            (clusterCount(joined(typedBoundaries[middle])) <= maxClusters ? fits : fails) = middle;
        }
        typed.resize(typedBoundaries[fits]);
    }
    TextEditState inserted;
    inserted.text = joined(typed.size());
    inserted.caret = inserted.anchor = begin + typed.size();
    return inserted;
}

TextEditState eraseText(const TextEditState& state, bool forward, bool word) {
    std::size_t begin = state.selectionBegin(), end = state.selectionEnd();
    if (!state.hasSelection()) {
        const std::vector<std::size_t> boundaries = graphemeBoundaries(state.text);
        if (forward) end = word ? wordEndAfter(state.text, state.caret) : clusterAfter(boundaries, state.caret);
        else begin = word ? wordStartBefore(state.text, state.caret) : clusterBefore(boundaries, state.caret);
    }
    TextEditState erased;
    erased.text = state.text.substr(0, begin) + state.text.substr(end);
    erased.caret = erased.anchor = begin;
    return erased;
}

TextEditState placeCaret(const TextEditState& state, std::size_t offset, bool extend) {
    const std::vector<std::size_t> boundaries = graphemeBoundaries(state.text);
    const auto found = std::upper_bound(boundaries.begin(), boundaries.end(), offset);
    TextEditState placed = state;
    placed.caret = *(found - 1);
    if (!extend) placed.anchor = placed.caret;
    return placed;
}

std::size_t clusterCount(std::string_view utf8) { return graphemeBoundaries(utf8).size() - 1; }

}  // namespace glint
