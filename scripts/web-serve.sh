#!/usr/bin/env bash
# The web version in one command: builds dist/ (scripts/web-build.sh) and serves it on
# http://127.0.0.1:PORT/ (default 8080) until Ctrl-C.
# Usage: scripts/web-serve.sh [PORT]
set -euo pipefail
cd "$(dirname "$0")/.."
exec bash scripts/web-build.sh --serve "${1:-8080}"
