//! Every saved fuzz input in `fuzz/regressions/<target>/` (crash inputs and hand-written
//! edge cases) still passes its fuzz target's checks.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_cli::fuzz_bodies;
use std::path::Path;

fn each_input(target: &str, body: fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/regressions").join(target);
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).expect("regression dir") {
        let path = entry.unwrap().path();
        let data = std::fs::read(&path).unwrap();
        let result = std::panic::catch_unwind(|| body(&data));
        assert!(result.is_ok(), "{} fails its fuzz check", path.display());
        n += 1;
    }
    n
}

#[test]
fn scenario_text_regressions() {
    assert!(each_input("scenario_text", fuzz_bodies::scenario_text) >= 5);
}

#[test]
fn integrate_params_regressions() {
    assert!(each_input("integrate_params", fuzz_bodies::integrate_params) >= 7);
}

/// The saved seeds reach every integrator of `decode_run`.
#[test]
fn integrate_params_seeds_reach_every_integrator() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/regressions/integrate_params");
    let mut names: Vec<&str> = std::fs::read_dir(&dir)
        .expect("regression dir")
        .map(|e| fuzz_bodies::decode_run(&std::fs::read(e.unwrap().path()).unwrap()).1.name())
        .collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names, ["adaptive", "bdf", "rk4"]);
}

/// Known bug, found by the fuzzer: a batch run health-checks only the samples of its 1 ms
/// metrics interval, so a row between two of them can be non-finite and is handed to the
/// caller (the CLI writes it to the CSV) before the divergence is reported. Rows before a
/// divergence must be finite whatever the output interval. Ignored until `batch.rs` checks
/// every row it hands out; then move the input into fuzz/regressions/integrate_params.
#[test]
#[ignore = "known bug: rows between metrics samples are not health-checked (batch.rs)"]
fn rows_before_a_divergence_are_finite_at_any_output_interval() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/known-bugs/integrate_params/nan_row_before_divergence.bin");
    let data = std::fs::read(path).unwrap();
    let (p, _) = fuzz_bodies::decode_run(&data);
    assert!(
        !fuzz_bodies::metrics_interval_steps(p.dt).is_multiple_of(7),
        "7 is off the metrics grid"
    );
    fuzz_bodies::integrate_params_every(&data, 7);
}
