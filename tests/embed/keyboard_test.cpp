// The public keyboard input: key names and chords, named keys that navigate when no text field takes them, and
// the clipboard an application supplies.
#include <glint/Clipboard.h>
#include <glint/Input.h>
#include <glint/Ui.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace glint {
namespace {

TEST(KeyNames, EveryKeyReadsBackFromItsName) {
    for (int i = static_cast<int>(Key::Tab); i <= static_cast<int>(Key::Z); ++i) {
        const KeyEvent event{static_cast<Key>(i), KeyModifiers::None};
        const Result<KeyEvent> read = parseKeyEvent(keyEventName(event));
        ASSERT_TRUE(read) << keyEventName(event) << ": " << read.error();
        EXPECT_EQ(read.value(), event) << keyEventName(event);
    }
}

TEST(KeyNames, ChordsNameTheirModifiersFirst) {
    const Result<KeyEvent> shiftLeft = parseKeyEvent("Shift+Left");
    ASSERT_TRUE(shiftLeft) << shiftLeft.error();
    EXPECT_EQ(shiftLeft.value(), (KeyEvent{Key::Left, KeyModifiers::Shift}));
    const Result<KeyEvent> copy = parseKeyEvent("Ctrl+Shift+C");
    ASSERT_TRUE(copy) << copy.error();
    EXPECT_EQ(copy.value(), (KeyEvent{Key::C, KeyModifiers::Control | KeyModifiers::Shift}));
    EXPECT_EQ(keyEventName(copy.value()), "Shift+Control+C");
}

TEST(KeyNames, AMisspeltKeySaysWhatItMeant) {
    const Result<KeyEvent> read = parseKeyEvent("Shift+Lfet");
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().find("'Lfet' is not a key"), std::string::npos) << read.error();
    EXPECT_NE(read.error().find("did you mean 'Left'?"), std::string::npos) << read.error();
    const Result<KeyEvent> backspace = parseKeyEvent("Backspac");
    ASSERT_FALSE(backspace);
    EXPECT_NE(backspace.error().find("did you mean 'Backspace'?"), std::string::npos) << backspace.error();
}

TEST(KeyNames, ChordsWithoutExactlyOneKeyLastAreErrors) {
    for (const char* bad : {"Shift", "Shift+", "Left+Shift", "Shift+Shift+Left", "", "+Left", "Left+Right"}) {
        const Result<KeyEvent> read = parseKeyEvent(bad);
        EXPECT_FALSE(read) << bad;
    }
}

constexpr const char* kControls = R"(<ui width="200" height="100">
  <row padding="10" spacing="10">
    <button id="first" width="60" height="40" on-click="first"/>
    <button id="second" width="60" height="40" on-click="second"/>
  </row>
</ui>)";

std::unique_ptr<Ui> loadControls() {
    UiLoadResult loaded = Ui::loadString(kControls, "keys.xml");
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    return std::move(loaded.ui);
}

TEST(KeyEvents, NamedKeysNavigateAsTheirNavigationKeys) {
    std::unique_ptr<Ui> ui = loadControls();
    ASSERT_TRUE(ui);
    std::string clicked;
    ui->registerHandler("second", [&](const UiEvent& event) { clicked = event.widgetId; });
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Tab}));
    EXPECT_EQ(ui->focusedId(), "first");
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Tab}));
    EXPECT_EQ(ui->focusedId(), "second");
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Tab, KeyModifiers::Shift}));
    EXPECT_EQ(ui->focusedId(), "first");
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Tab}));
    EXPECT_TRUE(ui->handleKey(KeyEvent{Key::Enter}));
    EXPECT_EQ(clicked, "second");
    // A chord no widget takes does nothing, and says so; so does text with no text field to type into.
    EXPECT_FALSE(ui->handleKey(KeyEvent{Key::Tab, KeyModifiers::Control}));
    EXPECT_FALSE(ui->handleKey(KeyEvent{Key::A, KeyModifiers::Control}));
    EXPECT_EQ(ui->focusedId(), "second");
    EXPECT_FALSE(ui->wantsText());
    EXPECT_FALSE(ui->handleText("typed"));
}

TEST(KeyEvents, PressKeyFocusesTheWidgetFirst) {
    std::unique_ptr<Ui> ui = loadControls();
    ASSERT_TRUE(ui);
    int clicks = 0;
    ui->registerHandler("second", [&](const UiEvent&) { ++clicks; });
    const Result<bool> pressed = ui->pressKey("second", KeyEvent{Key::Space});
    ASSERT_TRUE(pressed) << pressed.error();
    EXPECT_EQ(ui->focusedId(), "second");
    EXPECT_EQ(clicks, 1);
    const Result<bool> unknown = ui->pressKey("secnd", KeyEvent{Key::Space});
    ASSERT_FALSE(unknown);
    EXPECT_NE(unknown.error().find("second"), std::string::npos) << unknown.error();
}

TEST(Clipboards, AMemoryClipboardHoldsTheLastTextSet) {
    MemoryClipboard clipboard;
    EXPECT_EQ(clipboard.text(), "");
    clipboard.setText("sh\xC3\xA9ll");
    EXPECT_EQ(clipboard.text(), "sh\xC3\xA9ll");
}

}  // namespace
}  // namespace glint
