#!/usr/bin/env bash
# A plugin rebuilt under a running viewer, for real: `glint view` of a UI that imports the swatch plugin (built red),
# a click that sets the data the plugin's widget shows, then the blue build of the same plugin moved into the
# library's place, as a rebuild writes it. The viewer reloads the plugin and rebuilds the UI keeping its data: the
# window is what `glint snap` draws with the blue library and the clicked data, and not the red one.
# Usage: plugin_reload_test.sh GLINT_BINARY RED_PLUGIN BLUE_PLUGIN WORK_DIR
set -euo pipefail
glint="$1"; red="$2"; blue="$3"; work="$4"
rm -rf "$work" && mkdir -p "$work"
ui="$work/swatch.xml"
cp "$red" "$work/swatch.so"
# The swatch at (16, 16), 240x40; the button below it at (16, 72), 120x48, its middle at (76, 96).
cat >"$ui" <<'UI'
<ui width="272" height="136">
  <import plugin="swatch"/>
  <data><value name="swatch.level" type="number" default="0.25"/></data>
  <column padding="16" spacing="16">
    <swatch id="bar" level="{swatch.level}"/>
    <button id="fill" text="Fill" width="120" height="48" on-click="set(swatch.level, 0.9)"/>
  </column>
</ui>
UI

source "$(dirname "$0")/viewer_driver.sh"
open_viewer "$ui" reload
send mousemove 76 96 click 1
send mousemove 4 4
sleep 1
shoot 1
snap_to "$work/red-clicked.png" "$ui" --data swatch.level=0.9
same "$shots-1.png" "$work/red-clicked.png" "clicking Fill with the red plugin"

# The rebuild: the new library written beside the old and renamed over it, so that the viewer never reads half
# of one.
cp "$blue" "$work/.swatch.so.new"
mv -f "$work/.swatch.so.new" "$work/swatch.so"
wait_for "swatch.so changed: reloaded"
sleep 1
shoot 2
snap_to "$work/blue-clicked.png" "$ui" --data swatch.level=0.9
snap_to "$work/blue-default.png" "$ui"
same "$shots-2.png" "$work/blue-clicked.png" "the blue plugin put in place of the red one, the click's data kept"
cmp -s "$shots-1.png" "$shots-2.png" && { echo "FAIL: the rebuilt plugin changed nothing on screen"; exit 1; }
cmp -s "$work/blue-clicked.png" "$work/blue-default.png" && { echo "FAIL: the data does not show"; exit 1; }
quit_viewer
cat "$log"
echo "plugin reload: the rebuilt plugin's drawing shows in the running viewer with the data the click set"
