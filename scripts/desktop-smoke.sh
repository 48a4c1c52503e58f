#!/usr/bin/env bash
# Starts the desktop app in a real X window (Xvfb, lavapipe), takes a screenshot
# while it runs, checks the picture is not blank and that the app quits by itself.
set -euo pipefail
cd "$(dirname "$0")/.."

out="${SMOKE_OUT:-target/smoke}"
mkdir -p "$out"
bin="target/debug/omnimod"
cargo build -p omnimod --locked

# Xvfb picks a free display itself and writes its number to fd 3: no clash with another X
# server (or a stale lock) on a guessed number.
rm -f "$out/display"
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$out/display" >"$out/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
for _ in $(seq 100); do
    [ -s "$out/display" ] && break
    kill -0 $xvfb 2>/dev/null || { echo "Xvfb did not start"; cat "$out/xvfb.log"; exit 1; }
    sleep 0.1
done
display=":$(head -n 1 "$out/display" | tr -dc '0-9')"
for _ in $(seq 100); do
    DISPLAY=$display xdpyinfo >/dev/null 2>&1 && break
    kill -0 $xvfb 2>/dev/null || { echo "Xvfb did not start"; cat "$out/xvfb.log"; exit 1; }
    sleep 0.1
done
DISPLAY=$display xdpyinfo >/dev/null 2>&1 || { echo "Xvfb is not answering on $display"; exit 1; }
# The server that answered must be ours.
kill -0 $xvfb 2>/dev/null || { echo "Xvfb exited"; cat "$out/xvfb.log"; exit 1; }

export DISPLAY=$display
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
# A throw-away persistence directory, so a developer's saved state is not used or changed.
export HOME="$(mktemp -d)"
shot="$out/desktop.png"
# One run of the app: it opens its window, draws 240 frames and quits; the screenshot is
# taken while it runs.
run_app() {
    timeout 300 "$bin" --frames 240 >"$out/app.log" 2>&1 &
    app=$!
    for _ in $(seq 300); do
        if xwininfo -name Omnimod >/dev/null 2>&1; then break; fi
        kill -0 $app 2>/dev/null || break
        sleep 0.2
    done
    sleep 3
    import -window root "$shot"
    status=0
    wait $app || status=$?
}
run_app
if [ $status -ne 0 ] && grep -q "could not open the window" "$out/app.log"; then
    # Seen once on a loaded machine (the X connection refused while Xvfb answered):
    # say so, and try once more on the same server; a second failure fails.
    echo "the app could not reach the X server on $display (Xvfb alive: $(kill -0 $xvfb 2>/dev/null && echo yes || echo no)); once more"
    cat "$out/app.log"
    run_app
fi
if [ $status -ne 0 ]; then
    echo "the app exited with $status"; cat "$out/app.log"; cat "$out/xvfb.log"; exit 1
fi
# A rendered UI has text, panels and a scene: far from one flat colour.
spread=$(convert "$shot" -colorspace Gray -format '%[fx:standard_deviation]' info:)
echo "screenshot $shot, grey standard deviation $spread"
awk -v s="$spread" 'BEGIN { exit !(s > 0.05) }' || { echo "the window looks blank"; exit 1; }
echo "desktop app rendered and quit by itself"
