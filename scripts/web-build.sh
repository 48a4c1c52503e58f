#!/usr/bin/env bash
# Builds the web version into dist/:
#   dist/index.html, dist/web/{loader.js,style.css,icon.svg}, dist/sw.js (the service worker,
#   beside index.html so it covers the page, its cache named after a hash of the build),
#   dist/pkg/omnimod.js + omnimod_bg.wasm (wasm-bindgen --target web).
#
# Usage: scripts/web-build.sh [--wasm-opt] [--serve [PORT]]
#   --wasm-opt    also shrink the wasm with wasm-opt -Os (needs binaryen; run on cargo's output,
#                 before wasm-bindgen: Debian's wasm-opt 108 breaks the page when run after it)
#   --serve PORT  then serve dist/ on http://127.0.0.1:PORT/ (default 8080) until Ctrl-C
#
# It installs the wasm32 target and the wasm-bindgen CLI matching Cargo.lock's wasm-bindgen
# when they are missing, and builds in target/wasm, apart from the native builds in target/.
set -euo pipefail
cd "$(dirname "$0")/.."

wasm_opt=false
serve=false
port=8080
while [ $# -gt 0 ]; do
    case "$1" in
        --wasm-opt) wasm_opt=true ;;
        --serve)
            serve=true
            if [ $# -gt 1 ] && [[ "$2" =~ ^[0-9]+$ ]]; then
                port="$2"
                shift
            fi
            ;;
        -h | --help)
            sed -n '2,13p' "$0"
            exit 0
            ;;
        *)
            echo "web-build.sh: unknown argument $1 (see --help)" >&2
            exit 2
            ;;
    esac
    shift
done

target_dir=target/wasm
wasm="$target_dir/wasm32-unknown-unknown/release/omnimod.wasm"
stage_dir="$target_dir/dist.new"

# The CLI must be exactly the version of the wasm-bindgen crate in Cargo.lock: the glue and the
# wasm's custom section have to agree.
bindgen_version=$(grep -A1 '^name = "wasm-bindgen"$' Cargo.lock | sed -n 's/^version = "\(.*\)"$/\1/p')
if [ -z "$bindgen_version" ]; then
    echo "web-build.sh: no wasm-bindgen in Cargo.lock" >&2
    exit 1
fi
cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
case ":$PATH:" in *":$cargo_bin:"*) ;; *) export PATH="$cargo_bin:$PATH" ;; esac
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [ "$have" != "$bindgen_version" ]; then
    echo "installing wasm-bindgen-cli $bindgen_version (found: ${have:-none}); takes a few minutes"
    # No --locked: one of the CLI's locked dependencies is missing from the registry mirror.
    cargo install wasm-bindgen-cli --version "$bindgen_version"
fi
rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown

echo "cargo build (release, wasm32) in $target_dir"
CARGO_TARGET_DIR="$target_dir" cargo build --release --locked --target wasm32-unknown-unknown -p omnimod --bin omnimod

rm -rf "$stage_dir"
mkdir -p "$stage_dir/pkg" "$stage_dir/web"
input="$wasm"
if $wasm_opt; then
    command -v wasm-opt >/dev/null || { echo "web-build.sh: --wasm-opt needs wasm-opt (apt-get install binaryen)" >&2; exit 1; }
    # The features rustc enables by default for wasm32-unknown-unknown.
    wasm-opt -Os --enable-bulk-memory --enable-mutable-globals --enable-nontrapping-float-to-int \
        --enable-sign-ext --enable-reference-types --enable-multivalue \
        -o "$target_dir/omnimod.opt.wasm" "$wasm"
    input="$target_dir/omnimod.opt.wasm"
fi
wasm-bindgen --target web --no-typescript --out-dir "$stage_dir/pkg" --out-name omnimod "$input"

cp index.html "$stage_dir/"
cp web/loader.js web/style.css web/icon.svg "$stage_dir/web/"
# The service worker's cache is named after everything it caches, so each build has its own.
version=$(cd "$stage_dir" && cat index.html web/* pkg/* | sha256sum | cut -c1-16)
sed "s/^const VERSION = 'dev';$/const VERSION = '$version';/" web/sw.js >"$stage_dir/sw.js"
grep -q "^const VERSION = '$version';$" "$stage_dir/sw.js" || {
    echo "web-build.sh: could not set the version in sw.js" >&2
    exit 1
}

rm -rf dist
mv "$stage_dir" dist

raw=$(stat -c %s dist/pkg/omnimod_bg.wasm)
gz=$(gzip -9 -c dist/pkg/omnimod_bg.wasm | wc -c)
echo "dist/ built (cache version $version): omnimod_bg.wasm $raw bytes ($((raw / 1024)) KiB), gzip -9 $gz bytes ($((gz / 1024)) KiB)"

if $serve; then
    echo "open http://127.0.0.1:$port/ (Ctrl-C stops the server)"
    exec python3 scripts/web-serve.py --dir dist --bind 127.0.0.1 --port "$port"
fi
