//! The adaptive Dormand–Prince integrator agrees with the fixed-step RK4 reference: the
//! trajectories match to the tolerance over the first seconds (before the stick-slip
//! transitions make any two integrations drift apart), the second-half metrics and states
//! match on every preset, and the step count stays bounded through the stick-slip
//! transitions (far fewer right-hand-side evaluations than RK4).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;

use downhole_model::{Integrator, run_with};

#[test]
fn trajectories_match_rk4_over_the_first_seconds() {
    common::assert_trajectories_match_rk4(Integrator::Adaptive { rtol: 1e-8 });
}

#[test]
fn metrics_and_states_match_rk4_on_every_preset() {
    common::assert_metrics_match_rk4(Integrator::Adaptive { rtol: 1e-6 });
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
