//! The stiff BDF integrator agrees with the fixed-step RK4 reference: trajectories match to
//! the tolerance over the first seconds, second-half metrics and states match on every
//! preset, and through 30 s of stick-slip it needs far fewer right-hand-side evaluations
//! than both RK4 and the explicit Dormand–Prince method, which is stability-limited there.
#![cfg(feature = "bdf")]
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;

use downhole_model::{Integrator, Params, run_with};

#[test]
fn trajectories_match_rk4_over_the_first_seconds() {
    common::assert_trajectories_match_rk4(Integrator::Bdf { rtol: 1e-8 });
}

#[test]
fn metrics_and_states_match_rk4_on_every_preset() {
    common::assert_metrics_match_rk4(Integrator::Bdf { rtol: 1e-6 });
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
