//! MODEL.md 6.4: away from the wall and without damping, the lateral motion oscillates at
//! ω = sqrt(k_eff / M_l) (no rotation, no unbalance).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{Simulation, State};

#[test]
fn small_lateral_oscillation_has_the_modal_frequency() {
    for wob in [0.0, 100.0, 300.0] {
        let p = common::params(&[
            ("alpha_deg", 0.0),
            ("rpm", 0.0),
            ("ecc", 0.0),
            ("zeta_lat", 0.0),
            ("drag_cd", 0.0),
            ("wob_kn", wob),
        ]);
        let start = State { x: 0.005, ..State::default() };
        let mut sim = Simulation::with_state(p, start).unwrap();
        let crossings = common::upward_crossings(&mut sim, 60_000, |s| s.vx);
        let d = sim.model().derived;
        let expected = std::f64::consts::TAU / (d.k_eff / d.lateral_mass).sqrt();
        let measured = common::mean_period(&crossings);
        assert!(
            (measured - expected).abs() < 1e-4 * expected,
            "WOB {wob} kN: period {measured} s vs {expected} s"
        );
        assert!(sim.sample().normal_force == 0.0 && sim.state().x.abs() <= 0.0050001);
    }
}
