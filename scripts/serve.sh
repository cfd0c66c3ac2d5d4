#!/usr/bin/env bash
# Command 1: install what is missing, then build the web app in release mode and serve it at
# http://127.0.0.1:8080 (rebuilding on changes). Stop with Ctrl-C.
# Usage: bash scripts/serve.sh [extra trunk serve arguments]
#   PORT=9000 bash scripts/serve.sh      # another port
set -euo pipefail
LOG_TAG=serve
# shellcheck source=scripts/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

bash "$ROOT/scripts/install-deps.sh" --serve
[ -f "$ROOT/Trunk.toml" ] || die "Trunk.toml not found at the repository root: the web app is not set up yet"

port="${PORT:-8080}"
log "building (release) and serving at http://127.0.0.1:$port/  (the first build takes a few minutes)"
exec trunk serve --release --address 127.0.0.1 --port "$port" "$@"
