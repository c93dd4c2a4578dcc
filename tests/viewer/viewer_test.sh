#!/usr/bin/env bash
# The viewer for real: a window under Xvfb, driven with xdotool as a person would drive it. It clicks the play
# button, tabs the focus, takes screenshots, breaks and mends the UI file while it runs (the last good UI keeps
# running, the diagnostics show, the mended UI replaces them), edits a file the UI includes (the edit shows, as
# `glint snap` draws it), resizes the window under scale="fit" (the UI scales as `glint snap --scale 2` draws it), and
# quits with Escape. Then it types into the sign-in sample (a user name, a password, the submit button the
# expression enables and disables) and switches the pages sample's pages by clicks, and compares each window with
# the frame `glint snap` draws for the same input.
# Usage: viewer_test.sh GLINT_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
glint="$1"; source_dir="$2"; work="$3"
rm -rf "$work" && mkdir -p "$work"
ui="$work/showcase.xml"
cp "$source_dir/samples/showcase/showcase.xml" "$ui"
# The UI names its assets relative to its own folder; the showcase has none, so a copy renders the same. Its title
# moves into an included file, which the viewer must watch as it watches the UI file.
mkdir -p "$work/parts"
printf '<ui-fragment>\n%s\n</ui-fragment>\n' "$(grep '<label id="title"' "$ui")" >"$work/parts/title.xml"
sed -i 's|<label id="title".*|<include src="parts/title.xml"/>|' "$ui"

source "$(dirname "$0")/viewer_driver.sh"
open_viewer "$ui" shot

# Draws the UI's files as they are now with `glint snap`, to snap-N.png.
snap() {
  "$glint" snap "$ui" -o "$work/snap-$1.png" >"$work/snap.log" 2>&1 || { echo "FAIL: glint snap"; cat "$work/snap.log"; exit 1; }
}

# The play button sits at (360, 177) in the 720x420 showcase.
send mousemove 360 177 click 1
sleep 1
shoot 1
send key Tab Tab i
sleep 1
shoot 2

# A bad edit: the viewer keeps the last good UI and reports the error with its position.
sed -i 's|<label text="Shuffle"|<labl text="Shuffle"|' "$ui"
wait_for "error: unknown element <labl>; did you mean <label>?"
wait_for "showcase.xml changed: kept the last good UI"
shoot 3
# Mended, it reloads and the diagnostics go. The inspector goes off and the pointer to a bare corner, so that the
# window shows what the files say and nothing else: what `glint snap` draws from them, byte for byte.
sed -i 's|<labl text="Shuffle"|<label text="Shuffle"|' "$ui"
wait_for "showcase.xml changed: reloaded"
send key i
send mousemove 4 4
sleep 1
shoot 4
snap 4
# An edit of the included file alone reloads too, and the new title shows.
sed -i 's|Night Drive|Daybreak Drive|' "$work/parts/title.xml"
wait_for "parts/title.xml changed: reloaded"
sleep 1
shoot 5
snap 5
# Under scale="fit" a resized window scales the UI: at 1440x840 it is the frame `glint snap --scale 2` draws.
sed -i 's|<ui |<ui scale="fit" |' "$ui"
wait_for "showcase.xml changed: reloaded"
xdotool windowsize "$window" 1440 840
sleep 2
shoot 6
"$glint" snap "$ui" --scale 2 -o "$work/snap-6.png" >"$work/snap.log" 2>&1 || { echo "FAIL: glint snap"; cat "$work/snap.log"; exit 1; }
quit_viewer

for n in 1 2 3 4 5 6; do
  shot="$work/shot-$n.png"
  [ -s "$shot" ] || { echo "FAIL: screenshot $shot missing"; cat "$log"; exit 1; }
  # A real frame compresses to tens of kilobytes; a black or flat one to a few hundred bytes.
  size=$(stat -c %s "$shot")
  [ "$size" -gt 20000 ] || { echo "FAIL: screenshot $shot is only $size bytes (flat?)"; exit 1; }
done
cmp -s "$work/shot-1.png" "$work/shot-2.png" && { echo "FAIL: focus and the inspector changed nothing on screen"; exit 1; }
cmp -s "$work/shot-4.png" "$work/snap-4.png" || { echo "FAIL: the window after the mended edit is not the mended UI"; exit 1; }
cmp -s "$work/shot-4.png" "$work/shot-5.png" && { echo "FAIL: the edit of the included file did not show"; exit 1; }
cmp -s "$work/shot-5.png" "$work/snap-5.png" || { echo "FAIL: the window after the included file's edit is not the edited UI"; exit 1; }
cmp -s "$work/shot-6.png" "$work/snap-6.png" || { echo "FAIL: the fitted window at 1440x840 is not the UI at 2x"; exit 1; }
cat "$log"

# The sign-in form, typed into: a click puts the caret in the user name field (at (210, 124) in the 420x336
# form) and the keyboard types into it through the window's text events; a click on the bare corner takes the
# focus away, and the window is the form glint snap draws with that text in the field's data. A click moves to
# the password field (at (210, 208)); Tab then reaches the submit button only because its expression enabled it
# once both fields held text, and the window is what glint snap draws for the same typing with the focus on the
# button: the letters typed, the password a bullet per letter, the button lit and focused. Backspace empties the
# password again, the expression disables the button, and the form is the first one again.
cp -r "$source_dir/samples/sign-in" "$work/sign-in"
open_viewer "$work/sign-in/sign-in.xml" sign-in
send mousemove 210 124 click 1
send type --delay 20 "ada@example.org"
send mousemove 4 4 click 1
sleep 1
shoot 1
snap_to "$work/sign-in-snap-1.png" "$work/sign-in/sign-in.xml" --data form.user=ada@example.org
same "$shots-1.png" "$work/sign-in-snap-1.png" "typing a user name"
send mousemove 210 208 click 1
send type --delay 20 "hunter2"
send key Tab
send mousemove 4 4
sleep 1
shoot 2
snap_to "$work/sign-in-snap-2.png" "$work/sign-in/sign-in.xml" --action type:user=ada@example.org \
  --action type:password=hunter2 --action focus:submit
same "$shots-2.png" "$work/sign-in-snap-2.png" "typing a password and tabbing to the submit button it enables"
send mousemove 210 208 click 1
send key --delay 30 End BackSpace BackSpace BackSpace BackSpace BackSpace BackSpace BackSpace
send mousemove 4 4 click 1
sleep 1
shoot 3
same "$shots-3.png" "$work/sign-in-snap-1.png" "erasing the password with Backspace"
quit_viewer

# The pages sample switched by clicks: Settings (at (356, 234) in the 480x320 UI) slides the settings page in,
# Back (at the same place on its page) slides the player page back. Nothing may move by itself for the window to
# equal a snapshot, so the copy starts paused with the library loaded (no glow, no spinner shown).
cp -r "$source_dir/samples/pages" "$work/pages"
sed -i -e 's|name="player.playing" type="boolean" default="true"|name="player.playing" type="boolean" default="false"|' \
  -e 's|name="library.loading" type="boolean" default="true"|name="library.loading" type="boolean" default="false"|' \
  "$work/pages/pages.xml"
open_viewer "$work/pages/pages.xml" pages
send mousemove 356 234 click 1
sleep 1.5
send mousemove 4 4
sleep 1
shoot 1
snap_to "$work/pages-snap-1.png" "$work/pages/pages.xml" --data nav.page=settings
same "$shots-1.png" "$work/pages-snap-1.png" "clicking Settings"
send mousemove 356 234 click 1
sleep 1.5
send mousemove 4 4
sleep 1
shoot 2
snap_to "$work/pages-snap-2.png" "$work/pages/pages.xml"
same "$shots-2.png" "$work/pages-snap-2.png" "clicking Back"
cmp -s "$shots-1.png" "$shots-2.png" && { echo "FAIL: the two pages look the same"; exit 1; }
quit_viewer

echo "viewer: window, click, focus, inspector, screenshots, live reload of the UI and its include with diagnostics, a resize under scale=\"fit\", typing into the sign-in form (text, password, the submit button an expression enables), switching pages by clicks and Escape all work"
