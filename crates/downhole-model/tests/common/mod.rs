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
        sim.step().unwrap();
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

/// An error-controlled integrator agrees with the RK4 reference over the first 2 s of every
/// preset (before stick-slip makes any two integrations drift apart): positions within
/// 5e-5 m, bit speed within 1e-3 rad/s, rows at the same times.
pub fn assert_trajectories_match_rk4(integrator: downhole_model::Integrator) {
    use downhole_model::{Integrator, PRESETS, run_with};
    for preset in PRESETS {
        let p = preset.params();
        let mut rk4 = Vec::new();
        let mut other = Vec::new();
        let every = 100;
        run_with(&p, 2.0, every, Integrator::Rk4, |s| rk4.push(*s)).unwrap();
        run_with(&p, 2.0, every, integrator, |s| other.push(*s)).unwrap();
        assert_eq!(rk4.len(), other.len());
        let mut worst_pos: f64 = 0.0;
        let mut worst_speed: f64 = 0.0;
        for (a, b) in rk4.iter().zip(&other) {
            assert_eq!(a.t, b.t, "rows at the same times");
            worst_pos =
                worst_pos.max((a.state.x - b.state.x).abs()).max((a.state.y - b.state.y).abs());
            worst_speed = worst_speed.max((a.state.phi_dot - b.state.phi_dot).abs());
        }
        eprintln!("{} {integrator:?}: {worst_pos:e} m, {worst_speed:e} rad/s", preset.id);
        assert!(worst_pos < 5e-5, "{}: position differs by {worst_pos} m", preset.id);
        assert!(worst_speed < 1e-3, "{}: bit speed differs by {worst_speed} rad/s", preset.id);
    }
}

/// Over 20 s of every preset, an integrator gives the RK4 reference's lateral and torsional
/// states and second-half metrics within a few percent.
pub fn assert_metrics_match_rk4(integrator: downhole_model::Integrator) {
    use downhole_model::{Integrator, PRESETS, run_with};
    for preset in PRESETS {
        let p = preset.params();
        let a = run_with(&p, 20.0, 1000, Integrator::Rk4, |_| {}).unwrap();
        let b = run_with(&p, 20.0, 1000, integrator, |_| {}).unwrap();
        let (ma, mb) = (a.metrics, b.metrics);
        let msg = format!("{}: rk4 {ma:?}\n{integrator:?} {mb:?}", preset.id);
        assert_eq!(a.lateral_state, b.lateral_state, "{msg}");
        assert_eq!(a.torsional_state, b.torsional_state, "{msg}");
        assert!((ma.contact_fraction - mb.contact_fraction).abs() < 0.05, "{msg}");
        assert!((ma.roll_fraction - mb.roll_fraction).abs() < 0.1, "{msg}");
        assert!((ma.bit_stick_fraction - mb.bit_stick_fraction).abs() < 0.05, "{msg}");
        assert!(
            (ma.fan_span_deg - mb.fan_span_deg).abs() < 0.25 * ma.fan_span_deg.max(8.0),
            "{msg}"
        );
        assert!(
            (ma.mean_phi_dot - mb.mean_phi_dot).abs() < 0.05 * ma.mean_phi_dot.abs().max(1.0),
            "{msg}"
        );
    }
}
