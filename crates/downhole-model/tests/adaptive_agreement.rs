//! The adaptive Dormand–Prince integrator agrees with the fixed-step RK4 reference: the
//! trajectories match to the tolerance over the first seconds (before the stick-slip
//! transitions make any two integrations drift apart), the second-half metrics and states
//! match on every preset, and the step count stays bounded through the stick-slip
//! transitions (far fewer right-hand-side evaluations than RK4).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{Integrator, PRESETS, run_with};

#[test]
fn trajectories_match_rk4_over_the_first_seconds() {
    for preset in PRESETS {
        let p = preset.params();
        let mut rk4 = Vec::new();
        let mut ad = Vec::new();
        let every = 100;
        run_with(&p, 2.0, every, Integrator::Rk4, |s| rk4.push(*s)).unwrap();
        run_with(&p, 2.0, every, Integrator::Adaptive { rtol: 1e-8 }, |s| ad.push(*s)).unwrap();
        assert_eq!(rk4.len(), ad.len());
        let mut worst_pos: f64 = 0.0;
        let mut worst_speed: f64 = 0.0;
        for (a, b) in rk4.iter().zip(&ad) {
            assert_eq!(a.t, b.t, "rows at the same times");
            worst_pos =
                worst_pos.max((a.state.x - b.state.x).abs()).max((a.state.y - b.state.y).abs());
            worst_speed = worst_speed.max((a.state.phi_dot - b.state.phi_dot).abs());
        }
        eprintln!("{}: {worst_pos:e} m, {worst_speed:e} rad/s", preset.id);
        assert!(worst_pos < 5e-5, "{}: position differs by {worst_pos} m", preset.id);
        assert!(worst_speed < 1e-3, "{}: bit speed differs by {worst_speed} rad/s", preset.id);
    }
}

#[test]
fn metrics_and_states_match_rk4_on_every_preset() {
    for preset in PRESETS {
        let p = preset.params();
        let a = run_with(&p, 20.0, 1000, Integrator::Rk4, |_| {}).unwrap();
        let b = run_with(&p, 20.0, 1000, Integrator::Adaptive { rtol: 1e-6 }, |_| {}).unwrap();
        let (ma, mb) = (a.metrics, b.metrics);
        let msg = format!("{}: rk4 {ma:?}\nadaptive {mb:?}", preset.id);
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

#[test]
fn step_count_stays_bounded_through_stick_slip() {
    // Default scenario: 30 s of bit stick-slip with wall creep.
    let p = downhole_model::Params::default();
    let rk4 = run_with(&p, 30.0, 1000, Integrator::Rk4, |_| {}).unwrap();
    let ad = run_with(&p, 30.0, 1000, Integrator::Adaptive { rtol: 1e-6 }, |_| {}).unwrap();
    eprintln!(
        "rk4 {} evaluations, adaptive {} ({} accepted, {} rejected)",
        rk4.rhs_evaluations, ad.rhs_evaluations, ad.accepted_steps, ad.rejected_steps
    );
    assert_eq!(rk4.rhs_evaluations, 1_200_000);
    assert!(ad.rhs_evaluations < rk4.rhs_evaluations / 4, "{ad:?}");
    assert!(ad.rejected_steps < ad.accepted_steps / 5, "{ad:?}");
}
