#!/usr/bin/env bash
# Mutation testing of downhole-model with cargo-mutants 27.1.0 (docs/TESTING.md).
#
# Usage:
#   bash scripts/mutants.sh [--list] [FILE...]   FILEs under crates/downhole-model/src (e.g.
#                                                 contact.rs integrate/bdf.rs); default: the
#                                                 covered set (force laws, dynamics, derived
#                                                 quantities, integrators, recorder, steady
#                                                 drilling, polynomials)
#   bash scripts/mutants.sh --ci [--force]       the force-law files (contact.rs, bit.rs,
#                                                 fluid.rs, top_drive.rs) against the fast
#                                                 force-law tests; fails on any missed mutant.
#                                                 Skipped (about 23 minutes saved) when those
#                                                 files, tests/force_laws/ and
#                                                 .cargo/mutants.toml are byte for byte the
#                                                 ones of the last full pass, whose SHA-256
#                                                 sums scripts/mutants-ci.sha256 holds (a pass
#                                                 rewrites it: commit it). --force: run anyway
#   bash scripts/mutants.sh --settings                the app's parsers (crates/downhole-settings:
#                                                 url.rs, saved.rs) against that crate's tests
#   bash scripts/mutants.sh [--lib] --test NAME... FILE...
#                                                 FILEs against only these test targets of
#                                                 downhole-model (--lib: its unit tests),
#                                                 built at opt-level 1: much faster than the
#                                                 whole suite (e.g. --lib --test
#                                                 window_metrics --test phase_tracker
#                                                 metrics.rs phase.rs)
#
# Every mutant must be caught by a test or listed as equivalent, with its reason, in
# .cargo/mutants.toml (exclude_re). Exit status: 0 when every mutant tried was caught (a
# timeout counts as caught: the mutant made a test loop) or unviable, cargo-mutants' own
# status otherwise (2: some mutant missed, 4: the unmutated tests fail).
#
# Environment: MUTANTS_JOBS (mutants built and tested at a time; default 2 with --ci or --test, 1
# otherwise: the development machines are shared),
# MUTANTS_OUT (output folder, default target/mutants; cargo-mutants writes mutants.out there),
# MUTANTS_NO_FAIL_FAST=1 (run every test binary on every mutant, not just up to the first
# that fails: slower, but each mutant's log then says which tests catch it),
# MUTANTS_ITERATE=1 (re-test only the mutants not caught in the last run in MUTANTS_OUT).
# cargo-mutants is installed (cargo install --locked, about 2 minutes) when `cargo mutants
# --version` does not print 27.1.0.
set -euo pipefail
LOG_TAG=mutants
# shellcheck source=scripts/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"

MUTANTS_VERSION="27.1.0"
SRC="crates/downhole-model/src"
PKG="downhole-model"

# The covered set: everything with physics or numerics in it, the metrics, the classifier
# and the phase tracker.
COVERED=(
  contact.rs bit.rs fluid.rs top_drive.rs
  dynamics.rs derived.rs
  integrate/mod.rs integrate/rk4.rs integrate/dopri5.rs integrate/bdf.rs integrate/linalg.rs integrate/step_control.rs
  record.rs steady_drilling.rs poly.rs
  metrics.rs phase.rs
)
# What CI runs: the force laws.
CI_FILES=(contact.rs bit.rs fluid.rs top_drive.rs)
# --settings: the app's untrusted-input parsers, in their own crate (no egui to build).
SETTINGS_FILES=(url.rs saved.rs)

# The tests every mutant is run against. Skipped: the doctests (usage examples, rebuilt for
# every mutant) and the golden-trajectory hashes (a snapshot of current output: it "catches"
# any change of any bit and so says nothing about which behaviour a test guards).
FULL_TEST_ARGS=(--lib --tests -- --skip every_preset_and_integrator_reproduces_its_pinned_hash)
# CI: the closed-form and invariant tests of the force laws only (tests/force_laws). They
# alone catch every mutant of CI_FILES that is not excluded. Passed as cargo arguments (not
# test arguments) so that each mutant builds only that test binary, and the model at
# opt-level 1 (the tests take milliseconds either way; the build is what costs): a few
# seconds per mutant. Two mutants at a time unless MUTANTS_JOBS says otherwise.
CI_CARGO_ARGS=(--test force_laws
  --config 'profile.test.package.downhole-model.opt-level=1'
  --config 'profile.dev.package.downhole-model.opt-level=1')

ci=0 force=0 list=0 settings=0 files=() cargo_args=() scoped=()
next_is_test=0
for arg in "$@"; do
  if [ "$next_is_test" = 1 ]; then scoped+=(--test "$arg"); next_is_test=0; continue; fi
  case "$arg" in
    --ci) ci=1 ;;
    --force) force=1 ;;
    --settings) settings=1 ;;
    --list) list=1 ;;
    --lib) scoped+=(--lib) ;;
    --test) next_is_test=1 ;;
    -h | --help) sed -n '2,37p' "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) die "unknown option $arg (see --help)" ;;
    *) files+=("${arg#"$SRC"/}") ;;
  esac
done
if [ "$settings" = 1 ]; then
  [ "${#files[@]}" -eq 0 ] && [ "$ci" = 0 ] && [ "${#scoped[@]}" -eq 0 ] ||
    die "--settings takes no FILE, --ci or --test: it runs ${SETTINGS_FILES[*]} against every test of the crate"
  SRC="crates/downhole-settings/src"
  PKG="downhole-settings"
  files=("${SETTINGS_FILES[@]}")
  test_args=()
  jobs="${MUTANTS_JOBS:-2}"
elif [ "$ci" = 1 ]; then
  [ "${#files[@]}" -eq 0 ] || die "--ci takes no FILE: it runs ${CI_FILES[*]}"
  files=("${CI_FILES[@]}")
  test_args=()
  jobs="${MUTANTS_JOBS:-2}"
  for a in "${CI_CARGO_ARGS[@]}"; do cargo_args+=("--cargo-arg=$a"); done
elif [ "${#scoped[@]}" -gt 0 ]; then
  [ "${#files[@]}" -gt 0 ] || die "--lib/--test need the FILEs they cover"
  test_args=()
  jobs="${MUTANTS_JOBS:-2}"
  for a in "${scoped[@]}" "${CI_CARGO_ARGS[@]:2}"; do cargo_args+=("--cargo-arg=$a"); done
else
  [ "${#files[@]}" -gt 0 ] || files=("${COVERED[@]}")
  test_args=("${FULL_TEST_ARGS[@]}")
  jobs="${MUTANTS_JOBS:-1}"
fi
[ "$next_is_test" = 0 ] || die "--test needs a test target name"
if [ "${MUTANTS_NO_FAIL_FAST:-0}" = 1 ]; then test_args=(--no-fail-fast "${test_args[@]}"); fi
extra=()
if [ "${MUTANTS_ITERATE:-0}" = 1 ]; then extra+=(--iterate); fi
file_args=()
for f in "${files[@]}"; do
  [ -f "$SRC/$f" ] || die "no such file: $SRC/$f"
  file_args+=(-f "$SRC/$f")
done

# ---- --ci: skipped when the force laws and their tests are those of the last full pass --------
FINGERPRINT="$ROOT/scripts/mutants-ci.sha256"
fingerprint() {
  (export LC_ALL=C; cd "$ROOT" && sha256sum "${CI_FILES[@]/#/$SRC/}" crates/downhole-model/tests/force_laws/*.rs .cargo/mutants.toml)
}
if [ "$ci" = 1 ] && [ "$force" = 0 ] && [ -f "$FINGERPRINT" ] && [ "$(fingerprint)" = "$(cat "$FINGERPRINT")" ]; then
  log "skipped: the force laws, tests/force_laws/ and .cargo/mutants.toml are unchanged since the last full pass (scripts/mutants-ci.sha256); --force runs it anyway"
  exit 0
fi

# ---- cargo-mutants 27.1.0, installed only when missing ----------------------------------------
have="$(cargo mutants --version 2>/dev/null || true)"
if [ "$have" != "cargo-mutants $MUTANTS_VERSION" ]; then
  log "installing cargo-mutants $MUTANTS_VERSION (found: ${have:-none}); about 2 minutes on 2 cores"
  run cargo install cargo-mutants --version "$MUTANTS_VERSION" --locked --force
fi

if [ "$list" = 1 ]; then
  exec cargo mutants -p "$PKG" "${file_args[@]}" --list
fi

# The mutants are built and tested in a copy of the tree under /tmp, where ../shared (beside the
# clone) is not: point the parameter-table test at MODEL.md explicitly.
if [ -z "${DOWNHOLE_MODEL_MD:-}" ] && [ -f "$ROOT/../shared/MODEL.md" ]; then
  export DOWNHOLE_MODEL_MD="$ROOT/../shared/MODEL.md"
fi

out="${MUTANTS_OUT:-$ROOT/target/mutants}"
mkdir -p "$out"
log "files: ${files[*]}"
log "tests: cargo test ${cargo_args[*]} ${test_args[*]}"
rc=0
cargo mutants -p "$PKG" "${file_args[@]}" --jobs "$jobs" \
  --output "$out" --no-shuffle "${extra[@]}" "${cargo_args[@]}" -- "${test_args[@]}" || rc=$?
results="$out/mutants.out"
for kind in missed timeout; do
  if [ -s "$results/$kind.txt" ]; then
    printf '\n%s mutants (%s):\n' "$kind" "$results/$kind.txt"
    cat "$results/$kind.txt"
  fi
done
case "$rc" in
  0) log "every mutant was caught (or unviable)" ;;
esac
if [ "$ci" = 1 ] && { [ "$rc" = 0 ] || [ "$rc" = 3 ]; }; then
  fingerprint >"$FINGERPRINT"
  log "wrote scripts/mutants-ci.sha256 (commit it: CI skips this run while these files stay as they are)"
fi
case "$rc" in
  0) ;;
  2) log "FAILED: some mutants were missed: kill each with a test that states the behaviour, or, if it cannot change behaviour, exclude it in .cargo/mutants.toml with the reason" ;;
  3) log "every mutant was caught or unviable; those listed above by timeout (check each is an endless loop, not a slow test)"
     rc=0 ;;
  4) log "FAILED: the tests fail on the unmutated tree" ;;
  *) log "FAILED: cargo mutants exited with status $rc" ;;
esac
exit "$rc"
