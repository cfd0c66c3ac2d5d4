#!/usr/bin/env bash
# Build the downhole CLI (release) and compare it with the scipy reference on the 30 s
# default scenario. Extra arguments go to compare.py (e.g. --repeat 5, --quick, --json f).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p downhole-cli
uptime
exec python3 benchmarks/compare.py --no-build "$@"
