//! MODEL.md 4 and 6.4: with damping, friction, drive, bit and swirl all off, the total energy
//! T + V is conserved, including through penalty wall impacts and with the unbalance.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{Simulation, State};

/// Largest |E(t) − E(0)| over 5 s, relative to the initial spin energy, and how many
/// samples were in wall contact.
fn drift(alpha: f64, dt: f64) -> (f64, usize) {
    // The unbalance of the motion this test was written for (MODEL.md's 3 mm; the default
    // is 2 mm since the fan calibration): the impacts it produces give a drift that halves
    // cleanly with the step.
    let p = common::conservative(&[("alpha_deg", alpha), ("dt", dt), ("ecc", 0.003)]);
    let steps_per_sample = (1e-3 / dt).round() as u64;
    let start = State { x: 0.01, vy: 0.3, phi_dot: 8.0, theta_dot: 8.0, ..State::default() };
    let mut sim = Simulation::with_state(p, start).unwrap();
    let m = *sim.model();
    let e0 = m.energy(sim.state());
    let scale = 0.5 * m.derived.j_phi * 64.0; // initial spin energy, the largest term
    let mut worst: f64 = 0.0;
    let mut contact_samples = 0;
    for _ in 0..5_000 {
        sim.step_n(steps_per_sample).unwrap();
        worst = worst.max((m.energy(sim.state()) - e0).abs());
        if sim.sample().normal_force > 0.0 {
            contact_samples += 1;
        }
    }
    (worst / scale, contact_samples)
}

#[test]
fn energy_is_conserved_with_dissipation_off() {
    // Off the wall the only error is RK4's O(h⁴) truncation.
    let (free, contacts) = drift(0.0, 1e-4);
    assert_eq!(contacts, 0);
    assert!(free < 1e-10, "vertical, off the wall: relative drift {free:e}");
    for alpha in [90.0, 45.0] {
        // The penalty force has a kink at first contact, so each impact leaves a small
        // integration error; it must shrink with the step (it is numerical, not physical).
        let (coarse, contacts) = drift(alpha, 1e-4);
        let (fine, _) = drift(alpha, 5e-5);
        assert!(contacts > 100, "alpha {alpha}: the test must hit the wall");
        assert!(coarse < 2e-6, "alpha {alpha}: relative drift {coarse:e}");
        assert!(fine < coarse / 3.0, "alpha {alpha}: drift {coarse:e} -> {fine:e} on halving dt");
    }
}

#[test]
fn dissipation_removes_energy() {
    // The converse: with the default damping the same motion loses energy.
    let p = common::params(&[("rpm", 0.0), ("wob_kn", 0.0), ("kp", 0.0), ("ki", 0.0)]);
    let start = State { x: 0.01, vy: 0.3, phi_dot: 8.0, theta_dot: 8.0, ..State::default() };
    let mut sim = Simulation::with_state(p, start).unwrap();
    let e0 = sim.model().energy(sim.state());
    sim.step_n(20_000).unwrap();
    let e1 = sim.model().energy(sim.state());
    assert!(e1 < e0 - 100.0, "{e0} -> {e1}");
}
