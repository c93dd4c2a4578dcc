// <text-field> on a loaded UI: typing and keys through the public input API, the two-way text binding both ways,
// on-change and on-submit, max-length, the password mask, read-only, the clipboard, the pointer's caret, selection
// and double-click, the scroll that keeps the caret in view and the blink that stops.
#include <glint/Ui.h>

#include "markup/ui_internals.h"
#include "markup_loading.h"
#include "widgets/frame_description.h"
#include "widgets/text_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace glint {
namespace {

const std::string kFamily = "\xF0\x9F\x91\xA9\xE2\x80\x8D\xF0\x9F\x91\xA9\xE2\x80\x8D\xF0\x9F\x91\xA7";  // one cluster
const std::string kBullet = "\xE2\x80\xA2";

constexpr const char* kForm = R"(<ui width="400" height="200">
  <data>
    <value name="form.user" type="text"/>
    <value name="form.password" type="text"/>
  </data>
  <column padding="20" spacing="10" width="fill">
    <text-field id="user" width="fill" text="{form.user}" placeholder="User name" max-length="8"
                on-change="edited" on-submit="submitted"/>
    <text-field id="password" width="fill" text="{form.password}" password="true" on-submit="submitted"/>
    <text-field id="motto" width="fill" text="read me" read-only="true"/>
    <button id="go" text="Go"/>
  </column>
</ui>)";

std::unique_ptr<Ui> loadForm() {
    auto ui = test::loadClean(kForm, "form.xml");
    if (ui) ui->layout({400, 200});
    return ui;
}

std::string text(const Ui& ui, const std::string& path) { return std::get<std::string>(ui.data(path).value()); }

Widget* find(Widget& root, const std::string& id) {
    if (root.id == id) return &root;
    for (const auto& child : root.children) {
        if (Widget* found = find(*child, id)) return found;
    }
    return nullptr;
}

Widget& widget(Ui& ui, const std::string& id) {
    Widget* found = find(UiInternals::tree(ui).root, id);
    if (!found) throw std::runtime_error("no widget " + id);
    return *found;
}

std::vector<TextRun> textRuns(Ui& ui) {
    FrameDescription frame;
    UiInternals::prepareFrame(ui, {400, 200}, 1.0f, frame);
    std::vector<TextRun> runs;
    for (const DrawCommand& command : frame.commands) {
        if (const TextRun* run = std::get_if<TextRun>(&command)) runs.push_back(*run);
    }
    return runs;
}

TEST(TextField, TypedTextReachesTheBoundDataAndOnChange) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    int changes = 0;
    ui->registerHandler("edited", [&](const UiEvent& event) {
        EXPECT_EQ(event.name, "change");
        EXPECT_EQ(event.widgetId, "user");
        ++changes;
    });
    EXPECT_FALSE(ui->wantsText());
    const Result<bool> typed = ui->type("user", "ada");
    ASSERT_TRUE(typed) << typed.error();
    EXPECT_TRUE(ui->wantsText());
    EXPECT_EQ(ui->focusedId(), "user");
    EXPECT_EQ(text(*ui, "form.user"), "ada");
    EXPECT_EQ(changes, 1) << "one insertion, one change";
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Backspace}));
    EXPECT_EQ(text(*ui, "form.user"), "ad");
    EXPECT_EQ(changes, 2);
    // A key that moves only the caret changes no text and calls no on-change.
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Home}));
    EXPECT_EQ(changes, 2);
    EXPECT_TRUE(ui->handleText("L"));
    EXPECT_EQ(text(*ui, "form.user"), "Lad");
}

TEST(TextField, DataSetFromCppShowsInTheFieldAndKeepsTheCaretInside) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->type("user", "abcdef"));
    EXPECT_EQ(widget(*ui, "user").textField.caret, 6u);
    ASSERT_TRUE(ui->setData("form.user", std::string("xy")));
    EXPECT_EQ(widget(*ui, "user").text, "xy");
    EXPECT_EQ(widget(*ui, "user").textField.caret, 2u) << "the caret past the new text's end goes to its end";
    // Offset 2 falls inside the family's 18 bytes: the caret snaps back to the family's start.
    ASSERT_TRUE(ui->setData("form.user", "a" + kFamily));
    EXPECT_EQ(widget(*ui, "user").textField.caret, 1u);
    ASSERT_TRUE(ui->handleKey(KeyEvent{Key::Right}));
    EXPECT_EQ(widget(*ui, "user").textField.caret, 19u) << "a ZWJ family set from data is one step too";
    EXPECT_TRUE(ui->handleText("b"));
    EXPECT_EQ(text(*ui, "form.user"), "a" + kFamily + "b");
}

TEST(TextField, EnterCallsOnSubmitAndTabLeaves) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    std::vector<std::string> submitted;
    ui->registerHandler("submitted", [&](const UiEvent& event) {
        EXPECT_EQ(event.name, "submit");
        submitted.push_back(event.widgetId);
    });
    ASSERT_TRUE(ui->type("user", "ada"));
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Enter}));
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Tab}));
    EXPECT_EQ(ui->focusedId(), "password");
    EXPECT_TRUE(ui->handleText("secret"));
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Enter}));
    EXPECT_EQ(submitted, (std::vector<std::string>{"user", "password"}));
    // Space in a field is text, not a click: the key alone does nothing there.
    EXPECT_FALSE(ui->handleKey(KeyEvent{Key::Space}));
}

TEST(TextField, MaxLengthHoldsTypingAndPasting) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->type("user", "abcdefghij"));
    EXPECT_EQ(text(*ui, "form.user"), "abcdefgh") << "max-length 8";
    ui->setClipboard(std::make_shared<MemoryClipboard>());
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::A, KeyModifiers::Control}));
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::X, KeyModifiers::Control}));
    EXPECT_EQ(text(*ui, "form.user"), "");
    EXPECT_TRUE(ui->handleText(kFamily + kFamily));
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::V, KeyModifiers::Control}));
    EXPECT_EQ(text(*ui, "form.user"), kFamily + kFamily + "abcdef") << "two families are two of the eight";
}

TEST(TextField, APasswordShowsABulletPerClusterAndGivesTheClipboardNothing) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    auto clipboard = std::make_shared<MemoryClipboard>();
    clipboard->setText("before");
    ui->setClipboard(clipboard);
    ASSERT_TRUE(ui->type("password", "p" + kFamily + "e\xCC\x81"));
    EXPECT_EQ(text(*ui, "form.password"), "p" + kFamily + "e\xCC\x81");
    bool masked = false;
    for (const TextRun& run : textRuns(*ui)) {
        EXPECT_EQ(run.text.find("p"), std::string::npos) << "the password shows nowhere: " << run.text;
        if (run.text == kBullet + kBullet + kBullet) masked = true;
    }
    EXPECT_TRUE(masked) << "three clusters, three bullets";
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::A, KeyModifiers::Control}));
    EXPECT_FALSE(ui->handleKey(KeyEvent{Key::C, KeyModifiers::Control}));
    EXPECT_FALSE(ui->handleKey(KeyEvent{Key::X, KeyModifiers::Control}));
    EXPECT_EQ(clipboard->text(), "before");
    EXPECT_EQ(text(*ui, "form.password"), "p" + kFamily + "e\xCC\x81") << "a cut that copies nothing erases nothing";
}

TEST(TextField, ReadOnlySelectsAndCopiesButTakesNoEdits) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    auto clipboard = std::make_shared<MemoryClipboard>();
    ui->setClipboard(clipboard);
    ASSERT_TRUE(ui->type("motto", "x"));
    EXPECT_EQ(widget(*ui, "motto").text, "read me") << "typing into it inserts nothing";
    EXPECT_FALSE(ui->wantsText());
    EXPECT_TRUE(ui->pressKey("motto", KeyEvent{Key::Home, KeyModifiers::Shift}).value());
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::C, KeyModifiers::Control}));
    EXPECT_EQ(clipboard->text(), "read me");
    EXPECT_FALSE(ui->handleKey(KeyEvent{Key::Backspace}));
    EXPECT_FALSE(ui->handleKey(KeyEvent{Key::V, KeyModifiers::Control}));
    EXPECT_EQ(widget(*ui, "motto").text, "read me");
}

TEST(TextField, TypeAndPressKeyNameWhatTheyCannotReach) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    const Result<bool> button = ui->type("go", "x");
    ASSERT_FALSE(button);
    EXPECT_EQ(button.error(), "'go' is a <button>, not a text field");
    const Result<bool> unknown = ui->type("usr", "x");
    ASSERT_FALSE(unknown);
    EXPECT_NE(unknown.error().find("did you mean 'user'?"), std::string::npos) << unknown.error();
}

// The pointer in UI units: the field's frame, and the caret x of a boundary from what the measurer says.
float caretXOf(Ui& ui, const std::string& id, std::size_t offset) {
    Widget& field = widget(ui, id);
    const std::vector<std::size_t> offsets{offset};
    return field.frame.x + field.padding - field.textField.scrollX +
           UiInternals::tree(ui).text->caretOffsets(field.text, paragraphStyle(field), offsets)[0];
}

TEST(TextField, APressPlacesTheCaretADragSelectsADoubleClickTakesAWord) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->setData("form.user", std::string("one two")));
    Widget& field = widget(*ui, "user");
    const float y = field.frame.y + 0.5f * field.frame.height;
    // Just right of the caret stop before "t" (offset 4) lands there, not one on.
    const float atT = caretXOf(*ui, "user", 4) + 1.0f;
    ASSERT_TRUE(ui->handlePointer({PointerEvent::Type::Press, atT, y}));
    EXPECT_EQ(ui->focusedId(), "user");
    EXPECT_EQ(field.textField.caret, 4u);
    ui->handlePointer({PointerEvent::Type::Move, caretXOf(*ui, "user", 7) + 30.0f, y});
    ui->handlePointer({PointerEvent::Type::Release, caretXOf(*ui, "user", 7) + 30.0f, y});
    EXPECT_EQ(field.textField.anchor, 4u);
    EXPECT_EQ(field.textField.caret, 7u) << "a drag past the end selects to the end";
    ui->update(1.0);  // long after: the next press is a single one
    const float inOne = caretXOf(*ui, "user", 1);
    ui->handlePointer({PointerEvent::Type::Press, inOne, y});
    ui->handlePointer({PointerEvent::Type::Release, inOne, y});
    ui->update(0.1);
    ui->handlePointer({PointerEvent::Type::Press, inOne, y});
    ui->handlePointer({PointerEvent::Type::Release, inOne, y});
    EXPECT_EQ(field.textField.anchor, 0u);
    EXPECT_EQ(field.textField.caret, 3u) << "the double-click selects 'one'";
    // The keyboard's edits apply to that selection.
    EXPECT_TRUE(ui->handleText("1"));
    EXPECT_EQ(text(*ui, "form.user"), "1 two");
}

TEST(TextField, TextLongerThanTheFieldScrollsToKeepTheCaretInView) {
    auto ui = test::loadClean(R"(<ui width="200" height="60">
  <text-field id="long" width="120"/>
</ui>)", "long.xml");
    ASSERT_TRUE(ui);
    ui->layout({200, 60});
    ASSERT_TRUE(ui->type("long", "the quick brown fox jumps over the lazy dog"));
    Widget& field = widget(*ui, "long");
    const float inner0 = field.frame.x + field.padding, inner1 = field.frame.x + field.frame.width - field.padding;
    const auto caretInside = [&] {
        const float x = caretXOf(*ui, "long", field.textField.caret);
        return x >= inner0 - 0.01f && x <= inner1 + 0.01f;
    };
    EXPECT_GT(field.textField.scrollX, 0.0f);
    EXPECT_TRUE(caretInside()) << "at the end";
    ASSERT_TRUE(ui->handleKey(KeyEvent{Key::Home}));
    EXPECT_EQ(field.textField.scrollX, 0.0f);
    EXPECT_TRUE(caretInside()) << "at the start";
    for (int i = 0; i < 20; ++i) ui->handleKey(KeyEvent{Key::Right});
    EXPECT_TRUE(caretInside()) << "twenty on";
    ASSERT_TRUE(ui->handleKey(KeyEvent{Key::A, KeyModifiers::Control}));
    ASSERT_TRUE(ui->handleKey(KeyEvent{Key::Backspace}));
    EXPECT_EQ(field.textField.scrollX, 0.0f) << "nothing left to scroll";
}

// text-align places a line that fits: the text, the caret and a selection move with it, and a press finds the
// letter under it there. A line longer than the field scrolls from its start whatever the alignment.
TEST(TextField, TextAlignPlacesTheLineTheCaretAndTheSelection) {
    auto ui = test::loadClean(R"(<ui width="400" height="200">
  <column padding="20" spacing="10">
    <text-field id="start" width="200" text="abc"/>
    <text-field id="center" width="200" text="abc" text-align="center"/>
    <text-field id="end" width="200" text="abc" text-align="end"/>
  </column>
</ui>)", "aligned.xml");
    ASSERT_TRUE(ui);
    ui->layout({400, 200});
    const std::vector<TextRun> runs = textRuns(*ui);
    ASSERT_EQ(runs.size(), 3u);
    const Widget& first = widget(*ui, "start");
    const std::vector<std::size_t> offsets{0, 1, 2, 3};
    const std::vector<float> carets =
        UiInternals::tree(*ui).text->caretOffsets("abc", paragraphStyle(first), offsets);
    const float inner = first.frame.x + first.padding;
    const float free = first.frame.width - 2.0f * first.padding - carets[3] - 2.0f;  // the caret's 2 pixels after it
    const std::vector<float> lefts{inner, std::round(inner + 0.5f * free), std::round(inner + free)};
    for (std::size_t i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(runs[i].box.x, lefts[i]) << "field " << i;
    std::printf("'abc' (%.1f wide) in 180 pixels: starts at %.0f, %.0f, %.0f\n", carets[3], runs[0].box.x,
                runs[1].box.x, runs[2].box.x);

    // A press just right of the stop before "b" in the end-aligned field places the caret there, and it is drawn
    // there; select-all's band spans the line where it is.
    Widget& end = widget(*ui, "end");
    const float y = end.frame.y + 0.5f * end.frame.height;
    ASSERT_TRUE(ui->handlePointer({PointerEvent::Type::Press, lefts[2] + carets[1] + 1.0f, y}));
    ui->handlePointer({PointerEvent::Type::Release, lefts[2] + carets[1] + 1.0f, y});
    EXPECT_EQ(end.textField.caret, 1u);
    const auto surfacesOfWidth = [&](auto&& wanted) {
        FrameDescription frame;
        UiInternals::prepareFrame(*ui, {400, 200}, 1.0f, frame);
        std::vector<Rect> found;
        for (const DrawCommand& command : frame.commands) {
            const LitSurface* surface = std::get_if<LitSurface>(&command);
            if (surface && surface->clip && wanted(surface->rect.width)) found.push_back(surface->rect);
        }
        return found;
    };
    const std::vector<Rect> caret = surfacesOfWidth([](float width) { return width == 2.0f; });
    ASSERT_EQ(caret.size(), 1u);
    EXPECT_FLOAT_EQ(caret[0].x + 1.0f, lefts[2] + carets[1]);
    ASSERT_TRUE(ui->handleKey(KeyEvent{Key::A, KeyModifiers::Control}));
    const std::vector<Rect> band = surfacesOfWidth([&](float width) { return std::abs(width - carets[3]) < 0.01f; });
    ASSERT_EQ(band.size(), 1u);
    EXPECT_FLOAT_EQ(band[0].x, lefts[2]);

    // Too long for the field, the end-aligned line starts at the left edge and scrolls to keep the caret in view.
    ASSERT_TRUE(ui->type("end", " and a great deal more text than fits"));
    EXPECT_GT(end.textField.scrollX, 0.0f);
    ASSERT_TRUE(ui->handleKey(KeyEvent{Key::Home}));
    EXPECT_EQ(end.textField.scrollX, 0.0f);
    EXPECT_FLOAT_EQ(textRuns(*ui)[2].box.x, inner);
}

// Counts the frames whose draw list differs from the frame before over `seconds` at 60 Hz.
int changedFrames(Ui& ui, double seconds) {
    FrameDescription last, next;
    UiInternals::prepareFrame(ui, {400, 200}, 1.0f, last);
    int changed = 0;
    for (int frame = 0; frame < static_cast<int>(seconds * 60.0); ++frame) {
        ui.update(1.0 / 60.0);
        UiInternals::prepareFrame(ui, {400, 200}, 1.0f, next);
        if (next.commands != last.commands) ++changed;
        std::swap(last, next);
    }
    return changed;
}

TEST(TextField, TheCaretBlinksAfterAnEditThenStaysAndTheFrameStopsChanging) {
    auto ui = loadForm();
    ASSERT_TRUE(ui);
    ASSERT_TRUE(ui->type("user", "ada"));
    // 0.53 s on, 0.53 s off: within the first 2.3 s the caret goes off and on twice (at 0.53, 1.06, 1.59, 2.12 s).
    EXPECT_EQ(changedFrames(*ui, 2.3), 4);
    changedFrames(*ui, kCaretBlinkSeconds);
    EXPECT_EQ(changedFrames(*ui, 5.0), 0) << "an idle field draws nothing new";
    EXPECT_TRUE(caretShown(UiInternals::tree(*ui), widget(*ui, "user"))) << "and its caret stays shown";
    // A key starts the blink again.
    ASSERT_TRUE(ui->handleKey(KeyEvent{Key::Left}));
    EXPECT_GT(changedFrames(*ui, 1.2), 0);
}

}  // namespace
}  // namespace glint
