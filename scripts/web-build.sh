#!/usr/bin/env bash
# Builds the web version into dist/:
#   dist/index.html, dist/web/{loader.js,style.css,icon.svg}, dist/sw.js (the service worker,
#   beside index.html so it covers the page, its cache named after a hash of the build),
#   dist/pkg/omnimod.js + omnimod_bg.wasm (wasm-bindgen --target web, then wasm-opt -Oz).
#
# Usage: scripts/web-build.sh [--no-wasm-opt] [--serve [PORT]]
#   --no-wasm-opt  skip wasm-opt (a quicker local build; the page works, its wasm is larger)
#   --serve PORT   then serve dist/ on http://127.0.0.1:PORT/ (default 8080) until Ctrl-C
#
# It installs, when missing, the wasm32 target, the wasm-bindgen CLI matching Cargo.lock's
# wasm-bindgen and the pinned wasm-opt crate (binaryen built from source: needs g++), and
# builds with the `web` profile in target/wasm, apart from the native builds in target/.
set -euo pipefail
cd "$(dirname "$0")/.."

wasm_opt=true
serve=false
port=8080
while [ $# -gt 0 ]; do
    case "$1" in
        --no-wasm-opt) wasm_opt=false ;;
        --serve)
            serve=true
            if [ $# -gt 1 ] && [[ "$2" =~ ^[0-9]+$ ]]; then
                port="$2"
                shift
            fi
            ;;
        -h | --help)
            sed -n '2,14p' "$0"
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
wasm="$target_dir/wasm32-unknown-unknown/web/omnimod.wasm"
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
# The wasm-opt crate of this version is binaryen 116. Debian's binaryen (108) is too old: run
# after wasm-bindgen it breaks the page (a Table.set TypeError at start). Called by its path, so
# a binaryen earlier on PATH is never the one used.
wasm_opt_version=0.116.1
binaryen_version=116
wasm_opt_bin="$cargo_bin/wasm-opt"
if $wasm_opt && ! "$wasm_opt_bin" --version 2>/dev/null | grep -qx "wasm-opt version $binaryen_version (version_$binaryen_version)"; then
    echo "installing the wasm-opt crate $wasm_opt_version (binaryen from source); takes 5-10 minutes, once"
    command -v g++ >/dev/null || {
        echo "web-build.sh: building wasm-opt needs a C++ compiler (apt-get install g++), or use --no-wasm-opt" >&2
        exit 1
    }
    cargo install wasm-opt --version "$wasm_opt_version" --locked
fi
rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown

echo "cargo build (profile web, wasm32) in $target_dir"
build_start=$SECONDS
CARGO_TARGET_DIR="$target_dir" cargo build --profile web --locked --target wasm32-unknown-unknown -p omnimod --bin omnimod
echo "cargo build: $((SECONDS - build_start)) s"

rm -rf "$stage_dir"
mkdir -p "$stage_dir/pkg" "$stage_dir/web"
wasm-bindgen --target web --no-typescript --out-dir "$stage_dir/pkg" --out-name omnimod "$wasm"
if $wasm_opt; then
    # The features rustc 1.95 enables by default for wasm32-unknown-unknown (the target_features
    # section of cargo's output): without them validation fails.
    opt_start=$SECONDS
    "$wasm_opt_bin" -Oz --enable-bulk-memory --enable-mutable-globals --enable-nontrapping-float-to-int \
        --enable-sign-ext --enable-reference-types --enable-multivalue \
        -o "$stage_dir/pkg/omnimod_bg.opt.wasm" "$stage_dir/pkg/omnimod_bg.wasm"
    mv "$stage_dir/pkg/omnimod_bg.opt.wasm" "$stage_dir/pkg/omnimod_bg.wasm"
    echo "wasm-opt -Oz ($("$wasm_opt_bin" --version)): $((SECONDS - opt_start)) s"
fi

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

echo "dist/ built (cache version $version); bytes, raw and gzip -9:"
total_raw=0
total_gz=0
for f in dist/pkg/omnimod_bg.wasm dist/pkg/omnimod.js; do
    raw=$(stat -c %s "$f")
    gz=$(gzip -9 -c "$f" | wc -c)
    total_raw=$((total_raw + raw))
    total_gz=$((total_gz + gz))
    printf '  %-26s %9d raw %9d gzip\n' "$f" "$raw" "$gz"
done
printf '  %-26s %9d raw %9d gzip (%d KiB)\n' "wasm + JS" "$total_raw" "$total_gz" $((total_gz / 1024))

# The page's download budget (issue 16: rapier's multibody model is linked in): the optimised
# wasm, gzipped, within 3 MB. A build without wasm-opt is larger and only warned about.
wasm_gz_limit=3000000
wasm_gz=$(gzip -9 -c dist/pkg/omnimod_bg.wasm | wc -c)
if [ "$wasm_gz" -gt "$wasm_gz_limit" ]; then
    if $wasm_opt; then
        echo "web-build.sh: the gzipped wasm is $wasm_gz bytes, over the $wasm_gz_limit-byte (3 MB) limit" >&2
        # Its own exit code: dist/ is built and can still be tested; only the budget failed.
        exit 3
    fi
    echo "warning: the gzipped wasm is $wasm_gz bytes, over the 3 MB limit (--no-wasm-opt; wasm-opt makes it smaller)" >&2
else
    echo "gzipped wasm: $wasm_gz bytes, within the $wasm_gz_limit-byte (3 MB) limit"
fi

if $serve; then
    echo "open http://127.0.0.1:$port/ (Ctrl-C stops the server)"
    exec python3 scripts/web-serve.py --dir dist --bind 127.0.0.1 --port "$port"
fi
