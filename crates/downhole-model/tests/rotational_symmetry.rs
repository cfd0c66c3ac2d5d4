//! Symmetry: with gravity (α = 0) and unbalance (e = 0) off, the model is invariant under
//! rotation about the hole axis, so rotating the initial lateral state by an angle rotates the
//! whole trajectory by that angle, wall impacts and friction included.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{Simulation, State};

fn rotate(s: &State, a: f64) -> State {
    let (sn, cs) = a.sin_cos();
    State {
        x: cs * s.x - sn * s.y,
        y: sn * s.x + cs * s.y,
        vx: cs * s.vx - sn * s.vy,
        vy: sn * s.vx + cs * s.vy,
        ..*s
    }
}

#[test]
fn rotated_initial_state_gives_rotated_trajectory() {
    let p = common::params(&[("alpha_deg", 0.0), ("ecc", 0.0), ("fluid_swirl", 0.3)]);
    // Thrown at the wall while spinning: impacts, friction and whirl all happen.
    let start =
        State { x: 0.015, vx: 0.4, vy: 0.2, phi_dot: 6.0, theta_dot: 6.0, ..State::default() };
    let mut reference = Simulation::with_state(p, start).unwrap();
    let mut contacts = 0;
    let mut trajectory = Vec::new();
    for _ in 0..500 {
        reference.step_n(10).unwrap();
        contacts += usize::from(reference.sample().normal_force > 0.0);
        trajectory.push(*reference.state());
    }
    assert!(contacts > 10, "the trajectory must touch the wall ({contacts} samples)");
    for angle in [0.7_f64, 2.0, -2.9] {
        let mut rotated = Simulation::with_state(p, rotate(&start, angle)).unwrap();
        for (i, expected) in trajectory.iter().enumerate() {
            rotated.step_n(10).unwrap();
            let want = rotate(expected, angle);
            let got = rotated.state();
            let err = (got.x - want.x).abs().max((got.y - want.y).abs());
            assert!(err < 1e-9, "angle {angle}, sample {i}: position off by {err} m");
            assert!((got.phi - want.phi).abs() < 1e-8, "angle {angle}, sample {i}: spin differs");
        }
    }
}

#[test]
fn gravity_breaks_the_symmetry() {
    // The converse, so the test above can fail: in a horizontal hole a rotated start does not
    // give a rotated trajectory.
    let p = common::params(&[("alpha_deg", 90.0), ("ecc", 0.0)]);
    let start = State { x: 0.015, vx: 0.4, phi_dot: 6.0, theta_dot: 6.0, ..State::default() };
    let mut a = Simulation::with_state(p, start).unwrap();
    let mut b = Simulation::with_state(p, rotate(&start, 2.0)).unwrap();
    a.step_n(5000).unwrap();
    b.step_n(5000).unwrap();
    let want = rotate(a.state(), 2.0);
    assert!((b.state().x - want.x).abs() + (b.state().y - want.y).abs() > 1e-3);
}
