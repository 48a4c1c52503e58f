#!/usr/bin/env bash
# The project's test command (README) and the body of CI (.ci/run).
# On a fresh Debian 12 machine it installs what the tests need, then runs every
# check. Safe to run again on the same machine. Each stage prints its time.
set -euo pipefail
cd "$(dirname "$0")/.."

stage_start=$SECONDS
total_start=$SECONDS
declare -a timings=()
stage() {
    local now=$SECONDS
    if [ -n "${current:-}" ]; then
        timings+=("$(printf '%-28s %4ds' "$current" $((now - stage_start)))")
    fi
    current="$1"
    stage_start=$now
    [ -n "$1" ] && printf '\n=== %s\n' "$1"
    return 0
}
report() {
    stage ""
    printf '\n=== stage times\n'
    printf '%s\n' "${timings[@]}"
    printf '%-28s %4ds\n' "total" $((SECONDS - total_start))
}
trap report EXIT

# Debian packages: a C toolchain for the build scripts (and C++ for the wasm-opt crate, which builds binaryen), lavapipe (Vulkan on the CPU) and EGL for headless wgpu, Xvfb and
# ImageMagick for the desktop window, the X11 client libraries winit loads at run time; Chromium and python3 (the
# page's server) for the browser test.
APT_PACKAGES=(
    gcc g++ libc6-dev pkg-config
    mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri
    xvfb xauth imagemagick x11-apps x11-utils
    libx11-6 libx11-xcb1 libxcursor1 libxrandr2 libxi6 libxkbcommon0 libxkbcommon-x11-0
    chromium python3 tesseract-ocr tesseract-ocr-eng
)
# Node.js and npm drive Chromium (playwright-core). Debian's only where the machine has no node of its own: a
# NodeSource nodejs, for one, bundles npm and conflicts with Debian's npm package.
command -v node >/dev/null && command -v npm >/dev/null || APT_PACKAGES+=(nodejs npm)

stage "install: apt packages"
missing=()
for p in "${APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
    echo "all ${#APT_PACKAGES[@]} present"
fi

stage "install: rust components"
# The toolchain itself comes with the machine (Rust 1.95, rustup); Cargo.toml's
# rust-version refuses an older one.
rustc --version
installed=$(rustup component list --installed)
for c in rustfmt clippy; do
    grep -q "^$c" <<<"$installed" || rustup component add "$c"
done
rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown

stage "fmt"
cargo fmt --all --check

stage "clippy (native)"
cargo clippy --workspace --all-targets --locked -- -D warnings

stage "clippy (wasm32)"
# The crates that ship in the web page: the model's library, the scene renderer and the app.
cargo clippy -p omnimod-sim --lib --no-default-features --target wasm32-unknown-unknown --locked -- -D warnings
cargo clippy -p omnimod-scene --lib --target wasm32-unknown-unknown --locked -- -D warnings
cargo clippy -p omnimod --bins --target wasm32-unknown-unknown --locked -- -D warnings

stage "one egui, one wgpu"
for crate in egui wgpu; do
    n=$(grep -c "^name = \"$crate\"$" Cargo.lock || true)
    if [ "$n" -ne 1 ]; then
        echo "Cargo.lock holds $n versions of $crate; exactly one is allowed"
        exit 1
    fi
    echo "$crate: $(grep -A1 "^name = \"$crate\"$" Cargo.lock | sed -n 's/version = //p')"
done

stage "build (tests)"
cargo test --workspace --locked --no-run

stage "test"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 0700 "$XDG_RUNTIME_DIR"
# The UI fuzz test's event count (issue 7: at least 10 000; a local `cargo test` runs 1000).
export OMNIMOD_UI_FUZZ_EVENTS=10000
cargo test --workspace --locked

stage "screenshots of the paper's routines"
# The teachers' command, as they run it; the images are there to look at after a run.
mkdir -p target/screenshots
for preset in paper-1 paper-2 paper-3 paper-4; do
    target/debug/omnimod screenshot --preset "$preset" --t 3.0 --out "target/screenshots/$preset.png"
done

stage "desktop app under Xvfb"
bash scripts/desktop-smoke.sh

stage "web build"
# Its own target dir (target/wasm); installs the wasm-bindgen CLI of Cargo.lock's version and the pinned
# wasm-opt crate (binaryen 116) if missing, then runs wasm-opt -Oz after wasm-bindgen.
# Over its download budget (exit 3) the page is still built: test it, and fail at the end.
over_budget=false
web_rc=0
bash scripts/web-build.sh || web_rc=$?
if [ "$web_rc" -eq 3 ]; then
    over_budget=true
elif [ "$web_rc" -ne 0 ]; then
    exit "$web_rc"
fi

stage "browser test"
# playwright-core from package-lock.json; Chromium is Debian's. Reinstalled when the lock is newer than the install.
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ] ||
    [ package.json -nt node_modules/.package-lock.json ]; then
    npm ci --no-audit --no-fund
fi
echo "node $(node --version), $(chromium --version 2>/dev/null | head -n 1)"
# Serves dist/ on 127.0.0.1 itself (a free port) and stops the server when done.
node scripts/web-e2e.mjs

if $over_budget; then
    echo "check.sh: every test ran, but the page's gzipped wasm is over its 3 MB budget (web-build.sh above)" >&2
    exit 1
fi
