//! MODEL.md 6.4: with no rotation in a horizontal hole the span comes to rest on the low side
//! at y = −(W_s + k_wall δ)/(k_eff + k_wall), x = 0.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::Simulation;

#[test]
fn span_settles_at_the_analytic_rest_position() {
    let p = common::params(&[("alpha_deg", 90.0), ("rpm", 0.0), ("ecc", 0.0)]);
    let mut sim = Simulation::new(p).unwrap();
    sim.step_n(200_000).unwrap(); // 20 s: the contact and lateral modes are damped out
    let d = sim.model().derived;
    let y_rest = -(d.buoyed_weight + p.k_wall * d.clearance) / (d.k_eff + p.k_wall);
    let s = sim.state();
    assert!((s.y - y_rest).abs() < 1e-9, "y = {} vs analytic {}", s.y, y_rest);
    assert!(s.x.abs() < 1e-9, "x = {}", s.x);
    assert!(s.vy.abs() < 1e-8 && s.vx.abs() < 1e-8);
    // The normal force balances gravity minus the span's own spring.
    let sample = sim.sample();
    let expected = d.buoyed_weight + d.k_eff * s.y;
    assert!((sample.normal_force - expected).abs() < 1e-4 * expected, "{sample:?}");
}
