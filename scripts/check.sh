#!/usr/bin/env bash
# Command 2: every check and test of the project, failing fast with a clear message.
#   install-deps, cargo fmt, clippy (host and wasm32), the workspace's tests (unit, integration,
#   property, kittest snapshots; cargo-nextest where present, then the doctests), cargo doc with warnings as errors (broken intra-doc links fail), the
#   no_std build for x86_64-unknown-none, native vs wasm, the cargo-fuzz targets (in the
#   background, beside the builds from cargo doc to the bundle), trunk build --release, and
#   the headless-Chromium end-to-end tests in tests/e2e.
#   Mutation testing of the force laws (scripts/mutants.sh --ci, cargo-mutants 27.1.0, which
#   it installs when missing; docs/TESTING.md): about 23 minutes on 2 cores, so it runs only
#   when the force laws or their tests differ from the last full pass
#   (scripts/mutants-ci.sha256).
# Prints a header and the elapsed seconds for every section and a summary at the end.
# Usage: bash scripts/check.sh           everything (README command 2, what CI runs)
#        bash scripts/check.sh --quick   before a commit: fmt, clippy (host), the model's and
#                                        the map's unit tests and the CLI's tests; no installs,
#                                        a few minutes with a warm target/ (docs/DEVELOPING.md)
set -euo pipefail
LOG_TAG=check
# shellcheck source=scripts/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
# CI builds from a clean target/: incremental caches only cost disk there (about 460 MB).
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
total_start=$SECONDS
summary=()

print_summary() {
  printf '\n==== check summary (seconds) ====\n'
  local line
  for line in "${summary[@]}"; do printf '  %s\n' "$line"; done
  printf '  %-44s %5d s\n' "total" "$((SECONDS - total_start))"
}

# Free space where target/ lives: a clean run writes about 3.5 GB (target/ and fuzz/target/),
# and a full disk shows up as a linker crash (SIGBUS) rather than as "no space left".
disk_report() {
  local dir="$ROOT/target"
  [ -d "$dir" ] || dir="$ROOT"
  df -h "$dir" | awk -v d="$dir" 'NR == 2 { printf "disk: %s free of %s (%s used) at %s\n", $4, $2, $5, d }'
}

# section NAME COMMAND...: run one step with a header and its elapsed time; stop at a failure.
section() {
  local name="$1"; shift
  printf '\n==== %s ====\n$ %s\n' "$name" "$*"
  local t0=$SECONDS rc=0
  "$@" || rc=$?
  local dt=$((SECONDS - t0))
  if [ "$rc" -ne 0 ]; then
    summary+=("$(printf '%-44s %5d s  FAILED (exit %d)' "$name" "$dt" "$rc")")
    print_summary
    disk_report
    printf '\ncheck FAILED in section "%s" (exit %d, after %d s): see its output above.\n' "$name" "$rc" "$dt" >&2
    exit "$rc"
  fi
  summary+=("$(printf '%-44s %5d s  ok' "$name" "$dt")")
  printf -- '---- %s: ok (%d s)\n' "$name" "$dt"
}

# The model natively and as wasm (Node): bit-identical trajectories, speed ratio reported.
native_vs_wasm() {
  cargo build --release -p downhole-wasm-bench --bin native-bench &&
    cargo build --release -p downhole-wasm-bench --lib --target wasm32-unknown-unknown &&
    wasm-bindgen --target nodejs --out-dir "$ROOT/target/wasm-bench" \
      "$ROOT/target/wasm32-unknown-unknown/release/downhole_wasm_bench.wasm" &&
    node --test "$ROOT"/tests/wasm/*.test.js
}

# The cargo-fuzz targets (libFuzzer with AddressSanitizer), each for a fixed number of runs
# from a fixed seed, starting from the hand-written inputs in fuzz/regressions: the same
# inputs on every machine, so a CI result can be reproduced. Longer runs: fuzz/README.md.
# cargo-fuzz passes -Z flags to rustc; this machine has only stable Rust, where
# RUSTC_BOOTSTRAP=1 lets rustc take them (a nightly toolchain is used instead if present).
# -max_total_time is only a safety cap against a hang: a target that stops there has not done
# its runs, and that fails the check (libFuzzer's "Done N runs" line says how many it did).
FUZZ_RUNS=(scenario_text=300000 integrate_params=60000 url_query=200000 saved_settings=200000)
fuzz() {
  local cargo_cmd=(env RUSTC_BOOTSTRAP=1 cargo)
  if cargo +nightly --version >/dev/null 2>&1; then cargo_cmd=(cargo +nightly); fi
  local entry target runs corpus log done_runs rc=0
  for entry in "${FUZZ_RUNS[@]}"; do
    target="${entry%%=*}" runs="${entry#*=}"
    # New corpus entries go to a scratch folder; the committed seeds stay as they are.
    corpus="$(mktemp -d)" log="$(mktemp)"
    (cd "$ROOT/fuzz" && "${cargo_cmd[@]}" fuzz run "$target" "$corpus" "regressions/$target" -- \
      -seed=1 -runs="$runs" -max_total_time="${FUZZ_MAX_SECONDS:-900}") 2>&1 | tee "$log" || rc=$?
    done_runs="$(sed -n 's/^Done \([0-9]*\) runs in .*/\1/p' "$log" | tail -n 1)"
    rm -rf "$corpus" "$log"
    if [ "$rc" -ne 0 ]; then
      echo "fuzz target $target failed: the crash input is in fuzz/artifacts/$target (see fuzz/README.md)" >&2
      return "$rc"
    fi
    if [ "${done_runs:-0}" -lt "$runs" ]; then
      echo "fuzz target $target did ${done_runs:-no} runs of $runs: it hit the ${FUZZ_MAX_SECONDS:-900} s safety cap" >&2
      return 1
    fi
  done
}

# The fuzz runs are single-threaded: they run in the background beside the docs, the no_std
# and wasm builds and the bundle (whose link steps leave a core idle), and the check waits for
# them before the e2e tests. Their output is printed when they are waited for.
fuzz_log="" fuzz_pid="" fuzz_t0=0
# kill_tree PID: PID and everything it started (a failed section must not leave the fuzzer
# running).
kill_tree() {
  local child
  for child in $(pgrep -P "$1" 2>/dev/null); do kill_tree "$child"; done
  kill "$1" 2>/dev/null || true
}
fuzz_start() {
  fuzz_log="$(mktemp)" fuzz_t0=$SECONDS
  trap '[ -z "$fuzz_pid" ] || kill_tree "$fuzz_pid"; [ -z "$fuzz_log" ] || rm -f "$fuzz_log"' EXIT
  fuzz >"$fuzz_log" 2>&1 &
  fuzz_pid=$!
  printf '\n==== fuzz targets (libFuzzer): started in the background ====\n'
}
fuzz_wait() {
  local rc=0
  wait "$fuzz_pid" || rc=$?
  fuzz_pid=""
  cat "$fuzz_log"
  rm -f "$fuzz_log"
  fuzz_log=""
  printf 'fuzzing took %d s of wall time, beside the sections before this one\n' "$((SECONDS - fuzz_t0))"
  return "$rc"
}

# The workspace's tests: with cargo-nextest where the machine has it (every test binary side by
# side, one process per test: 286 s against cargo test's 415 s on 2 cores, the binaries
# built), then the doctests, which nextest does not run; plain cargo test otherwise.
workspace_tests() {
  if cargo nextest --version >/dev/null 2>&1; then
    cargo nextest run --workspace && cargo test --workspace --doc
  else
    cargo test --workspace
  fi
}

e2e() {
  [ -f "$ROOT/dist/index.html" ] || { echo "dist/index.html missing: trunk build did not produce the bundle" >&2; return 1; }
  node --test --test-concurrency=1 "$ROOT"/tests/e2e/*.test.js
  # The same bundle under a course server's sub-path: the app and offline tests again there
  # (the embedding test serves it under a sub-path already).
  DOWNHOLE_E2E_BASE=/course/y1/downhole/ node --test --test-concurrency=1 \
    "$ROOT"/tests/e2e/app.test.js "$ROOT"/tests/e2e/offline.test.js
}

quick=0
case "${1:-}" in
  "") ;;
  --quick) quick=1 ;;
  -h | --help) sed -n '2,16p' "${BASH_SOURCE[0]}"; exit 0 ;;
  *) die "unknown option $1 (bash scripts/check.sh [--quick])" ;;
esac

if [ "$quick" = 1 ]; then
  section "cargo fmt --check"                  cargo fmt --all --check
  section "clippy (host, all targets)"         cargo clippy --workspace --all-targets -- -D warnings
  section "model and map unit tests"           cargo test -p downhole-model -p downhole-map --lib
  section "CLI tests"                          cargo test -p downhole-cli
  print_summary
  printf '\nquick check passed (the full check: bash scripts/check.sh).\n'
  exit 0
fi

disk_report
section "install missing dependencies"        bash "$ROOT/scripts/install-deps.sh"
use_node20_if_installed   # install-deps may just have added Node.js 20 (a child process)
section "cargo fmt --check"                    cargo fmt --all --check
section "clippy (host, all targets)"           cargo clippy --workspace --all-targets -- -D warnings
section "clippy (app, map worker, wasm bench, DOM mirror; wasm32)" cargo clippy -p downhole-app -p downhole-map -p downhole-wasm-bench -p egui-dom-a11y --target wasm32-unknown-unknown -- -D warnings
section "tests (workspace; nextest, doctests)"  workspace_tests
# Mutation testing of the force laws (contact, bit, fluid, top drive): any missed mutant fails.
section "mutation testing (force laws)"        bash "$ROOT/scripts/mutants.sh" --ci
fuzz_start
section "cargo doc (warnings are errors)"       env RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
section "no_std build (x86_64-unknown-none)"   cargo build -p downhole-model -p downhole-map --lib --no-default-features --features downhole-model/libm,downhole-model/bdf --target x86_64-unknown-none
section "native vs wasm (bit-identical, speed)" native_vs_wasm
section "trunk build --release"                trunk build --release
section "fuzz targets (libFuzzer; wait for the background run)" fuzz_wait
section "e2e tests (headless Chromium)"        e2e

print_summary
disk_report
printf '\ncheck passed: all sections ok.\n'
