//! Fluid force on the lateral motion, MODEL.md section 3:
//! `F_fluid = −c_l v − c_h |v| v + fluid_swirl · c_l · phi_dot · (−y, x)`.
//!
//! Invariant: without swirl the fluid only ever takes energy out (F·v ≤ 0, linear plus
//! quadratic drag); the swirl force is tangential, pushes the centre round in the spin
//! direction and grows with the spin and the offset. Values worked by hand.

use crate::assert_close;
use downhole_model::FluidLaw;
use glam::DVec2;

#[test]
fn the_force_matches_the_formula() {
    // c_l = 100 N·s/m, c_h = 50 N·s²/m², swirl 0.3; centre at (0.01, −0.02) m moving at
    // (0.3, 0.4) m/s (|v| = 0.5 m/s), spin 6 rad/s:
    //   drag  −(100 + 50 · 0.5) (0.3, 0.4) = −125 (0.3, 0.4) = (−37.5, −50)
    //   swirl 0.3 · 100 · 6 · (0.02, 0.01) = 180 · (0.02, 0.01) = (3.6, 1.8)
    //   total (−33.9, −48.2) N.
    let law = FluidLaw { c_lat: 100.0, c_drag: 50.0, swirl: 0.3 };
    let f = law.force(DVec2::new(0.01, -0.02), DVec2::new(0.3, 0.4), 6.0);
    assert_close("F_x", f.x, -33.9, 1e-12);
    assert_close("F_y", f.y, -48.2, 1e-12);
}

#[test]
fn without_swirl_the_fluid_opposes_the_motion() {
    let law = FluidLaw { c_lat: 80.0, c_drag: 300.0, swirl: 0.0 };
    for vel in [DVec2::new(0.2, 0.0), DVec2::new(-1.5, 0.7), DVec2::new(0.0, -0.01)] {
        let f = law.force(DVec2::new(0.01, 0.003), vel, 9.0);
        // F·v = −(c_l + c_h |v|) |v|²: dissipation only.
        let speed = vel.length();
        assert_close("F·v", f.dot(vel), -(80.0 + 300.0 * speed) * speed * speed, 1e-12);
        assert!(f.perp_dot(vel).abs() <= 1e-12 * f.length(), "F ∥ −v");
    }
    assert_eq!(law.force(DVec2::new(0.01, 0.0), DVec2::ZERO, 9.0), DVec2::ZERO);
}

#[test]
fn the_swirl_force_is_tangential_and_turns_with_the_spin() {
    let law = FluidLaw { c_lat: 100.0, c_drag: 50.0, swirl: 0.5 };
    let pos = DVec2::new(0.012, -0.005); // r = 0.013 m
    let f = law.force(pos, DVec2::ZERO, 4.0);
    // At rest only the swirl acts: λ c_l φ̇ r = 0.5 · 100 · 4 · 0.013 = 2.6 N along +t.
    assert!(f.dot(pos).abs() <= 1e-15, "tangential: {f}");
    assert_close("|F|", f.length(), 2.6, 1e-12);
    assert!(pos.perp_dot(f) > 0.0, "turns +x toward +y with a positive spin");
    let back = law.force(pos, DVec2::ZERO, -4.0);
    assert_eq!(back, -f, "reverses with the spin");
}
