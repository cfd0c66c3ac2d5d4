//! The stiff BDF integrator agrees with the fixed-step RK4 reference: trajectories match to
//! the tolerance over the first seconds, second-half metrics and states match on every
//! preset, and through 30 s of stick-slip it needs far fewer right-hand-side evaluations
//! than both RK4 and the explicit Dormand–Prince method, which is stability-limited there.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{Integrator, PRESETS, Params, run_with};

#[test]
fn trajectories_match_rk4_over_the_first_seconds() {
    for preset in PRESETS {
        let p = preset.params();
        let mut rk4 = Vec::new();
        let mut bdf = Vec::new();
        let every = 100;
        run_with(&p, 2.0, every, Integrator::Rk4, |s| rk4.push(*s)).unwrap();
        run_with(&p, 2.0, every, Integrator::Bdf { rtol: 1e-8 }, |s| bdf.push(*s)).unwrap();
        assert_eq!(rk4.len(), bdf.len());
        let mut worst_pos: f64 = 0.0;
        let mut worst_speed: f64 = 0.0;
        for (a, b) in rk4.iter().zip(&bdf) {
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
        let b = run_with(&p, 20.0, 1000, Integrator::Bdf { rtol: 1e-6 }, |_| {}).unwrap();
        let (ma, mb) = (a.metrics, b.metrics);
        let msg = format!("{}: rk4 {ma:?}\nbdf {mb:?}", preset.id);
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
fn fewest_evaluations_through_stick_slip() {
    // Default scenario: 30 s of bit stick-slip with wall creep.
    let p = Params::default();
    let dp = run_with(&p, 30.0, 1000, Integrator::Adaptive { rtol: 1e-6 }, |_| {}).unwrap();
    let bdf = run_with(&p, 30.0, 1000, Integrator::Bdf { rtol: 1e-6 }, |_| {}).unwrap();
    eprintln!(
        "dopri5 {} evaluations; bdf {} ({} accepted, {} rejected)",
        dp.rhs_evaluations, bdf.rhs_evaluations, bdf.accepted_steps, bdf.rejected_steps
    );
    assert!(bdf.rhs_evaluations < dp.rhs_evaluations / 3, "{bdf:?}");
    assert!(bdf.rejected_steps < bdf.accepted_steps / 10, "{bdf:?}");
    assert_eq!(bdf.lateral_state, dp.lateral_state);
    assert_eq!(bdf.torsional_state, dp.torsional_state);
}

#[test]
fn tightening_the_tolerance_brings_it_closer_to_a_fine_rk4_run() {
    // Over 1 s (the drop onto the wall and the first stick), against RK4 at dt = 2e-5.
    let fine = Params { dt: 2e-5, ..Params::default() };
    let mut reference = Vec::new();
    run_with(&fine, 1.0, 50, Integrator::Rk4, |s| reference.push(s.state)).unwrap();
    let error = |rtol: f64| {
        let mut rows = Vec::new();
        run_with(&fine, 1.0, 50, Integrator::Bdf { rtol }, |s| rows.push(s.state)).unwrap();
        rows.iter().zip(&reference).map(|(a, b)| (a.phi_dot - b.phi_dot).abs()).fold(0.0, f64::max)
    };
    let (loose, tight) = (error(1e-4), error(1e-8));
    eprintln!("max |phi_dot error|: rtol 1e-4 {loose:e}, 1e-8 {tight:e} rad/s");
    assert!(tight < loose / 10.0, "loose {loose:e}, tight {tight:e}");
    assert!(tight < 1e-4, "{tight:e}");
}
