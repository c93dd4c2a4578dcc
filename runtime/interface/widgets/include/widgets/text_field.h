#pragma once
// <text-field>: one line of text to edit. The editing itself is text_editing.h's; here it meets the widget: keys,
// text and the pointer turned into edits, the clipboard, the two-way `text`, on-change and on-submit, the caret
// kept in view, its blink, and what the field draws.
#include <glint/Input.h>

#include "widgets/draw_list.h"
#include "widgets/widget.h"

#include <string_view>
#include <vector>

namespace glint {

struct UiTree;

// The caret blinks (on and off for kCaretBlinkHalfPeriodSeconds each) for kCaretBlinkSeconds after it last moved,
// then stays on: a field left alone stops changing its frame, so an idle UI draws nothing, as it does without one.
inline constexpr double kCaretBlinkHalfPeriodSeconds = 0.53;
inline constexpr double kCaretBlinkSeconds = 10.0;
// A second press within this long, and this near the first, selects the word under it.
inline constexpr double kDoubleClickSeconds = 0.5;

bool isTextField(const Widget& widget);
// A text field that takes typing: enabled and not read-only.
bool takesTyping(const Widget& widget);

// The focused field's key; false when the field does nothing with it (Tab, Escape: they navigate or are the
// application's).
bool textFieldKey(UiTree& tree, Widget& field, const KeyEvent& key);
// Text typed into the field at its caret; false when it is read-only or nothing was inserted.
bool textFieldText(UiTree& tree, Widget& field, std::string_view utf8);
// A pointer press at (x, y) in UI units: places the caret at the nearest cluster boundary; a second press soon
// after, nearby, selects the word there.
bool pressTextField(UiTree& tree, Widget& field, float x);
// The pointer, still pressed, moved to x: the selection runs from the press to the boundary nearest it.
bool dragTextField(UiTree& tree, Widget& field, float x);
// The field got the keyboard's focus (Tab, Ui::type): the caret goes to the end of what it holds.
void focusTextField(UiTree& tree, Widget& field);

// Whether the caret shows at the tree's clock (it blinks, then stays).
bool caretShown(const UiTree& tree, const Widget& field);
// The backplate, the selection, the text (or the placeholder), the caret while focused.
void addTextField(const UiTree& tree, const Widget& field, float opacity, std::vector<DrawCommand>& out);

}  // namespace glint
