//! The observables of one state (MODEL.md section 5): what `Model::observe` reports is the
//! state itself, the forces of section 3 at that state, and the angles of section 1.
//!
//! Invariant: `r = |(x, y)|`, `ψ = atan2(y, x)`, `β = wrap(ψ + 90°)` in (−180°, 180°]
//! (0 on the low side); the torques are the laws' own; the slip velocity and friction are
//! reported only in contact; the trace row holds the `TRACE_COLUMNS` in their order.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{Model, Params, Sample, State, TRACE_COLUMNS};
use glam::DVec2;
use std::f64::consts::PI;

fn model() -> Model {
    Model::new(&Params { wob_kn: 120.0, ..Params::default() })
}

#[test]
fn radius_whirl_angle_and_angle_from_the_low_side() {
    let m = model();
    // (ψ, β) in degrees round the hole: the low side is ψ = −90°, β = 0; the high side
    // β = 180° (never −180°).
    for (psi_deg, beta_deg) in [
        (-90.0, 0.0),
        (0.0, 90.0),
        (45.0, 135.0),
        (90.0, 180.0),
        (120.0, -150.0),
        (180.0, -90.0),
        (-135.0, -45.0),
        (-30.0, 60.0),
    ] {
        let a = f64::to_radians(psi_deg);
        let s = State { x: 0.01 * a.cos(), y: 0.01 * a.sin(), ..State::default() };
        let o = m.observe(2.5, &s);
        assert!((o.r - 0.01).abs() < 1e-15, "r at {psi_deg}°");
        assert!((o.psi - s.y.atan2(s.x)).abs() < 1e-15, "ψ at {psi_deg}°");
        assert!((o.beta_deg() - beta_deg).abs() < 1e-9, "β at ψ = {psi_deg}°: {}", o.beta_deg());
        assert!(o.beta > -PI && o.beta <= PI);
        assert_eq!(o.beta_deg(), o.beta.to_degrees());
        assert_eq!((o.t, o.state), (2.5, s));
    }
    // Exactly on the high side (x = 0, y > 0: ψ = 90° exactly), β is +180°, not −180°.
    let top = m.observe(0.0, &State { y: 0.01, ..State::default() });
    assert_eq!(top.psi, PI / 2.0);
    assert_eq!(top.beta, PI, "β at the high side is in (−180°, 180°]");
}

#[test]
fn torques_are_those_of_the_laws_at_the_state() {
    let m = model();
    let s = State {
        x: 0.004,
        y: -0.0262,
        phi: 1.0,
        theta: 2.5,
        vx: 0.05,
        vy: 0.01,
        phi_dot: 3.0,
        theta_dot: 5.0,
        xi: 0.2,
    };
    let o = m.observe(0.0, &s);
    let wall = m.wall.evaluate(DVec2::new(s.x, s.y), DVec2::new(s.vx, s.vy), s.phi_dot);
    assert!(wall.normal_force > 0.0, "the state is on the wall");
    assert_eq!(o.normal_force, wall.normal_force);
    assert_eq!(o.slip_velocity, wall.slip_velocity);
    assert_eq!(o.wall_torque, wall.torque);
    assert_eq!(o.penetration, wall.penetration);
    assert_eq!(o.friction_force, (wall.mu * wall.normal_force).abs());
    assert_eq!(o.bit_torque, m.bit.torque(3.0));
    assert_eq!(o.string_torque, m.top_drive.string_torque(1.0, 2.5, 3.0, 5.0));
    assert_eq!(o.motor_torque, m.top_drive.motor_torque(5.0, 0.2));
    assert_eq!(m.wall_contact(&s), wall);
    assert!(o.in_contact());
    // Spinning backward, the friction force is still reported as a magnitude.
    let back = m.observe(0.0, &State { phi_dot: -3.0, ..s });
    assert!(back.friction_force > 0.0 && back.wall_torque > 0.0, "{back:?}");
}

#[test]
fn off_the_wall_there_is_no_contact_slip_or_friction() {
    let m = model();
    // d > 0 but leaving the wall fast: the force is zero, and so is the reported slip.
    let leaving = State { y: -0.0256, vy: 5.0, phi_dot: 4.0, ..State::default() };
    let o = m.observe(0.0, &leaving);
    assert!(o.penetration > 0.0 && m.wall_contact(&leaving).slip_velocity != 0.0);
    assert_eq!(
        (o.normal_force, o.slip_velocity, o.friction_force, o.wall_torque),
        (0.0, 0.0, 0.0, 0.0)
    );
    assert!(!o.in_contact());
    let centred = m.observe(0.0, &State { phi_dot: 4.0, ..State::default() });
    assert!(!centred.in_contact() && centred.penetration < 0.0);
    // The smallest force counts as contact.
    let touching = Sample { normal_force: f64::MIN_POSITIVE, ..Sample::default() };
    assert!(touching.in_contact());
}

#[test]
fn the_trace_row_holds_the_trace_columns_in_order() {
    let m = model();
    let s = State {
        x: 0.004,
        y: -0.0262,
        phi: 1.0,
        theta: 2.5,
        vx: 0.05,
        vy: 0.01,
        phi_dot: 3.0,
        theta_dot: 5.0,
        xi: 0.2,
    };
    let o = m.observe(7.25, &s);
    let row = o.trace_row();
    let want = [
        ("t", 7.25),
        ("x", s.x),
        ("y", s.y),
        ("phi", s.phi),
        ("theta", s.theta),
        ("vx", s.vx),
        ("vy", s.vy),
        ("phi_dot", s.phi_dot),
        ("theta_dot", s.theta_dot),
        ("xi", s.xi),
        ("normal_force", o.normal_force),
        ("slip_velocity", o.slip_velocity),
        ("string_torque", o.string_torque),
        ("bit_torque", o.bit_torque),
        ("wall_torque", o.wall_torque),
        ("motor_torque", o.motor_torque),
    ];
    assert_eq!(TRACE_COLUMNS.len(), want.len());
    for ((name, value), (column, got)) in want.iter().zip(TRACE_COLUMNS.iter().zip(row)) {
        assert_eq!(name, column);
        assert_eq!(*value, got, "column {column}");
    }
}
