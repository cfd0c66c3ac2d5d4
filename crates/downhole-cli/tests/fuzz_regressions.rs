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
    assert!(each_input("integrate_params", fuzz_bodies::integrate_params) >= 3);
}
