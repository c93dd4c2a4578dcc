# The viewer driven for real, for the viewer tests (sourced, after setting $glint and $work): Xvfb on a display of
# its own, `glint view` opened on a UI, input sent to its window with xdotool, screenshots, and frames of the same
# files drawn by `glint snap` to compare them with.

# Xvfb picks a free display itself and writes its number once it accepts connections, so neither a display
# another program holds nor a slow start under a loaded machine can make the viewer connect to nothing.
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb=$!
viewer=""
trap 'kill $xvfb 2>/dev/null || true; [ -z "$viewer" ] || kill $viewer 2>/dev/null || true' EXIT
for _ in $(seq 300); do
  [ -s "$work/display" ] && break
  kill -0 $xvfb 2>/dev/null || { echo "FAIL: Xvfb exited"; cat "$work/xvfb.log"; exit 1; }
  sleep 0.1
done
[ -s "$work/display" ] || { echo "FAIL: Xvfb did not start in 30 s"; cat "$work/xvfb.log"; exit 1; }
export DISPLAY=":$(head -n 1 "$work/display")"
# Whatever step fails, say which and show what the viewer printed.
trap 'echo "FAIL at line $LINENO (viewer $(kill -0 $viewer 2>/dev/null && echo running || echo gone))"; cat "$log"' ERR

# Opens UI in the viewer, its log and screenshots under NAME (NAME.log, NAME-N.png), and waits for its window.
open_viewer() {
  log="$work/$2.log"; shots="$work/$2"
  "$glint" view "$1" --screenshot-prefix "$shots" >"$log" 2>&1 &
  viewer=$!
  window=""
  for _ in $(seq 300); do
    window=$(xdotool search --all --onlyvisible --pid "$viewer" --name "Glint" 2>/dev/null | head -n 1 || true)
    [ -n "$window" ] && break
    sleep 0.2
  done
  [ -n "$window" ] || { echo "FAIL: the viewer window never appeared"; cat "$log"; exit 1; }
  sleep 2
}
# Quits the viewer with Escape and checks that it exits cleanly. The window may be gone before xdotool sends the
# key's release, which xdotool reports as a BadWindow: whether the viewer quit is what counts.
quit_viewer() {
  xdotool key --window "$window" Escape 2>/dev/null || true
  for _ in $(seq 150); do kill -0 $viewer 2>/dev/null || break; sleep 0.2; done
  if kill -0 $viewer 2>/dev/null; then echo "FAIL: the viewer did not quit on Escape"; exit 1; fi
  wait $viewer || { echo "FAIL: the viewer exited with an error"; cat "$log"; exit 1; }
}
# Sends input to the viewer's window (send mousemove X Y click 1, send key K...). Once, under load, the X server
# answered BadWindow for the id found a moment before: then the window is looked up again and the input sent
# once more, saying so; a viewer that is gone fails the step.
send() {
  xdotool "$1" --window "$window" "${@:2}" 2>"$work/xdotool.err" && return 0
  cat "$work/xdotool.err"
  window=$(xdotool search --all --onlyvisible --pid "$viewer" --name "Glint" 2>/dev/null | head -n 1 || true)
  echo "note: input to the viewer failed; its window found again: ${window:-none}"
  xdotool "$1" --window "$window" "${@:2}"
}

# Waits up to 30 s until the viewer has printed TEXT (a fixed string).
wait_for() {
  for _ in $(seq 150); do
    grep -qF -- "$1" "$log" && return 0
    sleep 0.2
  done
  echo "FAIL: the viewer did not print '$1'"; cat "$log"; exit 1
}
# Takes screenshot N and waits until it is written.
shoot() { send key s; wait_for "wrote $shots-$1.png"; }
# Draws UI with `glint snap` and the options after it, to FILE (the first argument).
snap_to() {
  local out="$1"; shift
  "$glint" snap "$@" -o "$out" >"$work/snap.log" 2>&1 || { echo "FAIL: glint snap $*"; cat "$work/snap.log"; exit 1; }
}
# Fails unless screenshot A and the snapped frame B are the same file, byte for byte: WHAT says what was done.
same() { cmp -s "$1" "$2" || { echo "FAIL: $3: the window ($1) is not the frame glint snap draws ($2)"; cat "$log"; exit 1; }; }

