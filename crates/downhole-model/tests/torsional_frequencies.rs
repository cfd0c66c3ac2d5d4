//! MODEL.md 6.4: the torsional chain BHA — pipe — top drive, with the PI integral gain as the
//! top drive's spring to ground, has two natural frequencies: the eigenvalues of
//! K = [[k_t, −k_t], [−k_t, k_t + k_i]] with M = diag(J_φ, J_t). Started in one mode shape,
//! the undamped chain oscillates at that mode's frequency alone.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{Simulation, State};

#[test]
fn each_torsional_mode_oscillates_at_its_eigenfrequency() {
    let p = common::params(&[
        ("alpha_deg", 0.0),
        ("rpm", 0.0),
        ("wob_kn", 0.0),
        ("ecc", 0.0),
        ("kp", 0.0),
        ("c_tors", 0.0),
        ("c_visc", 0.0),
    ]);
    let probe = Simulation::new(p).unwrap();
    let (k, ki, jb, jt) = (p.k_tors, p.ki, probe.model().derived.j_phi, p.j_td);
    // det(K − ω² M) = 0: jb jt λ² − (k jt + (k + ki) jb) λ + k ki = 0, λ = ω².
    let (a, b, c) = (jb * jt, -(k * jt + (k + ki) * jb), k * ki);
    let disc = (b * b - 4.0 * a * c).sqrt();
    for lambda in [(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)] {
        let omega = lambda.sqrt();
        // Mode shape: (k − λ jb) φ = k θ.
        let phi = 0.1;
        let theta = (k - lambda * jb) / k * phi;
        // ξ' = −θ' with Ω = 0, so ξ = −θ makes k_i ξ the spring force −k_i θ.
        let start = State { phi, theta, xi: -theta, ..State::default() };
        let mut sim = Simulation::with_state(p, start).unwrap();
        let steps = (6.0 * std::f64::consts::TAU / omega / p.dt) as u64;
        let crossings = common::upward_crossings(&mut sim, steps, |s| s.phi_dot);
        let measured = common::mean_period(&crossings);
        let expected = std::f64::consts::TAU / omega;
        assert!(
            (measured - expected).abs() < 1e-4 * expected,
            "mode ω = {omega:.4} rad/s: period {measured} s vs {expected} s"
        );
    }
}
