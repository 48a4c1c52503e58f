#!/usr/bin/env bash
# Retakes the README's pictures of the desktop app (under Xvfb, as a student sees the
# window) into docs/, and copies the browser test's pictures of the web page there:
#
#   bash scripts/readme-shots.sh [--web DIR]
#
# It runs target/debug/omnimod (build it first: cargo build -p omnimod) and, for the web
# pictures, takes them from the last browser test's DIR (default target/web-e2e; run
# node scripts/web-e2e.mjs first). Needs Xvfb and ImageMagick (scripts/check.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
web=target/web-e2e
if [ "${1:-}" = "--web" ] && [ $# -ge 2 ]; then
    web=$2
fi
bin=target/debug/omnimod
[ -x "$bin" ] || { echo "readme-shots.sh: no $bin; run cargo build -p omnimod first" >&2; exit 2; }
tmp=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$tmp/display" >"$tmp/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do [ -s "$tmp/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -n 1 "$tmp/display" | tr -dc '0-9')"
export XDG_RUNTIME_DIR="$tmp/xdg"
mkdir -m 0700 "$XDG_RUNTIME_DIR"

# shot NAME SECONDS ARGS...: opens the window with ARGS, waits, and keeps the screen.
shot() {
    local name=$1 wait=$2
    shift 2
    # A fresh home: no saved session changes what the picture shows.
    HOME="$tmp/home-$name" timeout 120 "$bin" "$@" >"$tmp/$name.log" 2>&1 &
    local app=$!
    for _ in $(seq 300); do
        xwininfo -name Omnimod >/dev/null 2>&1 && break
        sleep 0.2
    done
    sleep "$wait"
    # A window that has not drawn yet grabs as one flat colour: wait and grab again.
    for _ in 1 2 3 4 5; do
        import -window root "docs/$name.png"
        spread=$(convert "docs/$name.png" -format '%[fx:standard_deviation]' info:)
        awk -v s="$spread" 'BEGIN { exit !(s > 0.02) }' && break
        sleep 2
    done
    if ! awk -v s="$spread" 'BEGIN { exit !(s > 0.02) }'; then
        echo "readme-shots.sh: docs/$name.png is one flat colour (the window never drew)" >&2
        exit 1
    fi
    kill $app 2>/dev/null || true
    wait $app 2>/dev/null || true
    echo "docs/$name.png"
}

shot desktop-routine 6 --preset paper-2 --play
shot desktop-exercises 4 --student "Ana Lopez" --exercises tight-slot,fastest-way,lone-underactuated
shot desktop-compare 8 --preset paper-2 --compare
for pair in webgl2-after-w:web-webgl2 walk-3-docked:web-walkthrough-docked walk-6-solved:web-walkthrough-solved; do
    from="$web/${pair%%:*}.png"
    if [ -f "$from" ]; then
        cp "$from" "docs/${pair##*:}.png"
        echo "docs/${pair##*:}.png (from $from)"
    else
        echo "readme-shots.sh: no $from; run node scripts/web-e2e.mjs first" >&2
    fi
done
