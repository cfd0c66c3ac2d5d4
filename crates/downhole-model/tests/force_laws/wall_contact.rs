//! The wall contact, MODEL.md section 3: penetration `d = r − δ`, normal force
//! `F_n = max(0, k_wall d + c_w (n·v))`, slip `v_slip = t·v + R φ̇`, force on the rotor
//! `−F_n n − mu(v_slip) F_n t` and friction torque on φ `−R mu(v_slip) F_n`.
//!
//! Invariant: nothing acts off the wall, however fast the collar moves; on the wall the
//! normal force is the spring plus the damper and never pulls; the friction force and
//! torque are mu F_n along −t and −R. Values below are worked by hand on a collar 1 mm into
//! the wall at ψ = −53.13° (n = (0.6, −0.8), t = (0.8, 0.6)).

use crate::assert_close;
use crate::wall_friction::law;
use glam::DVec2;

const N: DVec2 = DVec2::new(0.6, -0.8);
const T: DVec2 = DVec2::new(0.8, 0.6);

#[test]
fn off_the_wall_nothing_acts_whatever_the_velocity() {
    let l = law();
    // r = |(0.012, −0.016)| = 0.02 m < δ = 0.0254 m: 5.4 mm from the wall.
    let pos = DVec2::new(0.012, -0.016);
    for vel in [DVec2::ZERO, 10.0 * pos / 0.02, DVec2::new(-3.0, 2.0)] {
        let c = l.evaluate(pos, vel, 7.0);
        assert_eq!(
            (c.normal_force, c.force, c.torque, c.mu, c.slip_velocity),
            (0.0, DVec2::ZERO, 0.0, 0.0, 0.0),
            "off the wall at v = {vel}"
        );
        assert_close("penetration off the wall", c.penetration, 0.02 - 0.0254, 1e-14);
    }
    // At the clearance (to rounding): touching, no force yet.
    let c = l.evaluate(0.0254 * N, DVec2::ZERO, 3.0);
    assert!(c.normal_force <= 1e-6 && c.penetration.abs() <= 1e-15, "{c:?}");
}

#[test]
fn on_the_wall_force_and_torque_match_the_formulas() {
    let l = law();
    // r = 0.0264 m: d = 1 mm. Moving 0.01 m/s outward and 0.2 m/s along t; spinning at
    // φ̇ = −1 rad/s, so v_slip = 0.2 + 0.08255 · (−1) = 0.11745 m/s.
    let pos = 0.0264 * N;
    let vel = 0.01 * N + 0.2 * T;
    let c = l.evaluate(pos, vel, -1.0);
    assert_close("penetration", c.penetration, 1e-3, 1e-12);
    // F_n = 2e7 · 1e-3 + 1000 · 0.01 = 20 000 + 10 = 20 010 N.
    assert_close("F_n", c.normal_force, 20_010.0, 1e-12);
    assert_close("v_slip", c.slip_velocity, 0.117_45, 1e-12);
    // mu = [0.3 + 0.2 e^(−0.11745/0.05)] tanh(117.45) = 0.3 + 0.2 · 0.095 464 579 = 0.319 093.
    let mu = 0.3 + 0.2 * 0.095_464_579_078_245_1;
    assert_close("mu", c.mu, mu, 1e-12);
    // Force = −F_n n − mu F_n t; torque = −R mu F_n = −0.08255 · 0.319093 · 20010 = −527.09 N·m.
    let want = -20_010.0 * N - mu * 20_010.0 * T;
    assert_close("F_x", c.force.x, want.x, 1e-12);
    assert_close("F_y", c.force.y, want.y, 1e-12);
    assert_close("torque", c.torque, -0.082_55 * mu * 20_010.0, 1e-12);
    assert_close("torque, by hand", c.torque, -527.085_815_213_642_4, 1e-12);
}

#[test]
fn the_normal_force_is_a_spring_and_a_damper_in_the_direction_of_the_centre() {
    let l = law();
    // Anywhere round the hole, at rest, d deep: F_n = k d, along −n.
    for deg in [0.0_f64, 90.0, 135.0, -90.0, -170.0] {
        let n = DVec2::from_angle(deg.to_radians());
        for d in [1e-5, 1e-4, 2e-3] {
            let c = l.evaluate((0.0254 + d) * n, DVec2::ZERO, 0.0);
            assert_close("F_n = k d", c.normal_force, 2e7 * d, 1e-9);
            assert_close("force along −n", c.force.dot(n), -2e7 * d, 1e-9);
            assert!(c.force.perp_dot(n).abs() <= 1e-9 * c.normal_force, "no friction at rest");
            assert_eq!(c.torque, 0.0);
        }
        // Moving in at 0.5 m/s adds c_w · 0.5 = 500 N; moving out takes it off.
        let pos = 0.0255 * n; // d = 0.1 mm: k d = 2 000 N
        assert_close("in", l.evaluate(pos, 0.5 * n, 0.0).normal_force, 2500.0, 1e-9);
        assert_close("out", l.evaluate(pos, -0.5 * n, 0.0).normal_force, 1500.0, 1e-9);
    }
}

#[test]
fn the_wall_never_pulls_a_collar_that_leaves_it_fast() {
    let l = law();
    // d = 1 mm, but leaving at 30 m/s: k d + c_w n·v = 20 000 − 30 000 < 0, so F_n = 0.
    let pos = 0.0264 * N;
    let vel = -30.0 * N + 0.2 * T;
    let c = l.evaluate(pos, vel, 2.0);
    assert_eq!((c.normal_force, c.force, c.torque, c.mu), (0.0, DVec2::ZERO, 0.0, 0.0));
    // Still in geometric contact: the penetration and the slip are reported
    // (v_slip = 0.2 + 0.08255 · 2 = 0.3651 m/s).
    assert_close("penetration", c.penetration, 1e-3, 1e-12);
    assert_close("v_slip", c.slip_velocity, 0.365_1, 1e-12);
}

#[test]
fn friction_drags_the_contact_point_back_along_the_wall() {
    let l = law();
    let pos = 0.0264 * N;
    // The collar spins forward without moving its centre: the contact point slips along +t
    // at R φ̇, so friction pushes the centre along −t and brakes the spin.
    let c = l.evaluate(pos, DVec2::ZERO, 5.0);
    assert_close("v_slip = R φ̇", c.slip_velocity, 0.082_55 * 5.0, 1e-12);
    assert!(c.force.dot(T) < 0.0 && c.torque < 0.0, "{c:?}");
    assert_close("|F_t| = mu F_n", -c.force.dot(T), c.mu * c.normal_force, 1e-12);
    assert_close("T = −R |F_t|", c.torque, 0.082_55 * c.force.dot(T), 1e-12);
    // Spinning backward: both reverse.
    let back = l.evaluate(pos, DVec2::ZERO, -5.0);
    assert!(back.force.dot(T) > 0.0 && back.torque > 0.0, "{back:?}");
    // Rolling without slip (t·v = −R φ̇): no friction at all.
    let roll = l.evaluate(pos, -0.082_55 * 5.0 * T, 5.0);
    assert!(roll.slip_velocity.abs() < 1e-15 && roll.torque.abs() < 1e-9, "{roll:?}");
}
