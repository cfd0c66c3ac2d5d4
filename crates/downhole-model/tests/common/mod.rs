//! Helpers shared by the model's integration tests.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure
#![allow(dead_code)]

use downhole_model::{Params, RunSummary, Simulation, State, run};

/// Defaults with some overrides by public name.
pub fn params(overrides: &[(&str, f64)]) -> Params {
    let mut p = Params::default();
    for &(k, v) in overrides {
        p.set_unchecked_relations(k, v).unwrap();
    }
    p.validate().unwrap();
    p
}

/// MODEL.md section 6: a 30 s run, metrics over its second half.
pub fn paper_run(overrides: &[(&str, f64)]) -> RunSummary {
    run(&params(overrides), 30.0, 1000, |_| {}).unwrap()
}

/// Every dissipation, drive, bit and swirl term off (MODEL.md section 4).
pub fn conservative(overrides: &[(&str, f64)]) -> Params {
    let mut all = vec![
        ("zeta_lat", 0.0),
        ("drag_cd", 0.0),
        ("c_tors", 0.0),
        ("c_visc", 0.0),
        ("mu_k", 0.0),
        ("mu_s", 0.0),
        ("wob_kn", 0.0),
        ("kp", 0.0),
        ("ki", 0.0),
        ("zeta_wall", 0.0),
        ("fluid_swirl", 0.0),
        ("rpm", 0.0),
    ];
    all.extend_from_slice(overrides);
    params(&all)
}

/// Times of upward zero crossings of `f(state)` (linear interpolation) over `steps` steps.
pub fn upward_crossings(sim: &mut Simulation, steps: u64, f: impl Fn(&State) -> f64) -> Vec<f64> {
    let dt = sim.params().dt;
    let mut out = Vec::new();
    let mut prev = f(sim.state());
    for i in 0..steps {
        sim.step();
        let cur = f(sim.state());
        if prev < 0.0 && cur >= 0.0 {
            let frac = prev / (prev - cur);
            out.push((i as f64 + frac) * dt);
        }
        prev = cur;
    }
    out
}

/// Mean period from a list of crossing times.
pub fn mean_period(crossings: &[f64]) -> f64 {
    assert!(crossings.len() >= 3, "too few crossings: {crossings:?}");
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}
