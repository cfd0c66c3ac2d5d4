//! The power balance of the equations of motion (MODEL.md section 4): along the flow of the
//! model, the total energy `E = T + V` changes only by the power of the forces that are not
//! in V:
//!
//! ```text
//! dE/dt = P_wall,nc + F_fluid·v − c_visc φ̇² − T_bit φ̇ + T_motor θ̇ − c_tors (θ̇ − φ̇)²
//! ```
//!
//! where `P_wall,nc` is the wall's power less that of its spring `k_wall d` (the spring is
//! in V): the contact damper's and the friction's. This holds for every state and every
//! parameter set exactly when the right-hand side solves `M(φ) q̈ = f` with the forces of
//! section 3 and the energy is the `T + V` of section 4, so it checks the sign and size of
//! every force, the unbalance coupling and the closed-form solve of the mass matrix at once.
//! `dE/dt` is measured by a central difference of [`Model::energy`] along [`Model::rhs`]; the
//! powers come from the force laws (checked on their own in `tests/force_laws`).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{Model, Params, State};
use glam::DVec2;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// The non-conservative powers at `s`, by name.
fn powers(m: &Model, s: &State) -> [(&'static str, f64); 6] {
    let p = &m.params;
    let pos = DVec2::new(s.x, s.y);
    let vel = DVec2::new(s.vx, s.vy);
    let wall = m.wall.evaluate(pos, vel, s.phi_dot);
    // The spring part of the wall force, k d n along −n, is conservative (½ k d² in V).
    let spring = if wall.penetration > 0.0 { p.k_wall * wall.penetration } else { 0.0 };
    let n = if pos.length() > 0.0 { pos / pos.length() } else { DVec2::ZERO };
    let wall_nc = wall.force.dot(vel) + wall.torque * s.phi_dot + spring * n.dot(vel);
    let fluid = m.fluid.force(pos, vel, s.phi_dot).dot(vel);
    let t_string = m.top_drive.string_torque(s.phi, s.theta, s.phi_dot, s.theta_dot);
    // The pipe's spring k_t (θ − φ) is in V; its damper acts on φ and, reversed, on θ.
    let pipe_damper = (t_string - p.k_tors * (s.theta - s.phi)) * (s.phi_dot - s.theta_dot);
    [
        ("wall damper and friction", wall_nc),
        ("fluid", fluid),
        ("viscous torque", -p.c_visc * s.phi_dot * s.phi_dot),
        ("bit", -m.bit.torque(s.phi_dot) * s.phi_dot),
        ("motor", m.top_drive.motor_torque(s.theta_dot, s.xi) * s.theta_dot),
        ("pipe damper", pipe_damper),
    ]
}

/// dE/dt along the flow by a central difference of step h (s).
fn energy_rate(m: &Model, s: &State, h: f64) -> f64 {
    let f = m.rhs(s);
    (m.energy(&(*s + h * f)) - m.energy(&(*s + (-h) * f))) / (2.0 * h)
}

/// Checks the balance at `s`; returns the relative mismatch.
fn mismatch(m: &Model, s: &State) -> f64 {
    let p = powers(m, s);
    let total: f64 = p.iter().map(|(_, w)| w).sum();
    // The scale of the terms that must cancel: every power and the rate of every energy term.
    let f = m.rhs(s);
    let d = &m.derived;
    let kinetic_rate = d.lateral_mass * (s.vx * f.vx).abs().max((s.vy * f.vy).abs())
        + d.j_phi * (s.phi_dot * f.phi_dot).abs()
        + m.params.j_td * (s.theta_dot * f.theta_dot).abs();
    let scale = p.iter().map(|(_, w)| w.abs()).sum::<f64>() + kinetic_rate + 1.0;
    let rate = energy_rate(m, s, 1e-7);
    (rate - total).abs() / scale
}

fn params() -> impl Strategy<Value = Params> {
    (
        (0.0..=90.0f64, 0.0..=300.0f64, 0.0..=300.0f64, 0.0..=0.02f64),
        (0.0..=1.5f64, 0.0..=1.0f64, 1e6..=1e9f64, 0.0..=1.0f64),
        (0.0..=1.0f64, 0.0..=0.5f64, 0.0..=5.0f64, 0.0..=2500.0f64),
        (0.0..=2.0f64, 0.0..=1.0f64, 0.0..=20.0f64),
        (0.0..=100.0f64, 0.0..=500.0f64, 0.0..=2e4f64, 0.0..=5e3f64),
    )
        .prop_map(
            |(
                (alpha_deg, wob_kn, rpm, ecc),
                (mu_s, k_frac, k_wall, zeta_wall),
                (zeta_lat, fluid_swirl, drag_cd, rho_mud),
                (mu_sb, cb_frac, gamma_b),
                (c_tors, c_visc, kp, ki),
            )| Params {
                alpha_deg,
                wob_kn,
                rpm,
                ecc,
                mu_s,
                mu_k: mu_s * k_frac,
                k_wall,
                zeta_wall,
                zeta_lat,
                fluid_swirl,
                drag_cd,
                rho_mud,
                mu_sb,
                mu_cb: mu_sb * cb_frac,
                gamma_b,
                c_tors,
                c_visc,
                kp,
                ki,
                ..Params::default()
            },
        )
}

/// A state on the wall (d from 0.1 to 2 mm) or clear of it (at least 0.1 mm away), moving.
fn state() -> impl Strategy<Value = State> {
    (
        (prop_oneof![0.0..0.99f64, 1.004..1.08f64], -3.2..3.2f64, -1.0..1.0f64, -1.0..1.0f64),
        (-7.0..7.0f64, -30.0..30.0f64, -5.0..5.0f64, -30.0..30.0f64, -1.0..1.0f64),
    )
        .prop_map(|((rf, psi, vx, vy), (phi, phi_dot, twist, theta_dot, xi))| {
            let r = rf * 0.0254;
            State {
                x: r * psi.cos(),
                y: r * psi.sin(),
                phi,
                theta: phi + twist,
                vx,
                vy,
                phi_dot,
                theta_dot,
                xi,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1000,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/power_balance.txt"
        ))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn energy_changes_only_by_the_power_of_the_non_conservative_forces(
        p in params(),
        s in state(),
    ) {
        let m = Model::new(&p);
        let e = mismatch(&m, &s);
        prop_assert!(e < 1e-6, "dE/dt off the power balance by {e:e} of its scale: {:?}",
            powers(&m, &s));
    }
}

/// With every dissipation, the drive and the bit off, E is constant along the flow: each
/// conservative force is the gradient of its potential, on and off the wall, with the
/// unbalance, in a deviated well.
#[test]
fn the_conservative_model_keeps_its_energy_at_every_state() {
    let p = Params {
        alpha_deg: 50.0,
        ecc: 0.01,
        zeta_lat: 0.0,
        drag_cd: 0.0,
        c_tors: 0.0,
        c_visc: 0.0,
        mu_s: 0.0,
        mu_k: 0.0,
        wob_kn: 0.0,
        kp: 0.0,
        ki: 0.0,
        zeta_wall: 0.0,
        fluid_swirl: 0.0,
        ..Params::default()
    };
    let m = Model::new(&p);
    for (r, psi) in [(0.0, 0.0), (0.012, 0.4), (0.0258, -1.9), (0.0262, 2.8)] {
        let s = State {
            x: r * f64::cos(psi),
            y: r * f64::sin(psi),
            phi: 0.7,
            theta: 3.1,
            vx: 0.3,
            vy: -0.2,
            phi_dot: 9.0,
            theta_dot: 4.0,
            xi: 0.1,
        };
        let scale = m.derived.j_phi * 81.0;
        let rate = energy_rate(&m, &s, 1e-7);
        assert!(rate.abs() < 1e-7 * scale, "r = {r}: dE/dt = {rate} W");
    }
}

/// The kinematic rows of the state-space form: the rates of the coordinates are the
/// velocities, and the controller integrates the speed error, ξ' = Ω − θ̇.
#[test]
fn coordinates_move_with_their_velocities_and_the_controller_integrates_the_speed_error() {
    let p = Params { rpm: 90.0, ..Params::default() };
    let m = Model::new(&p);
    let s = State {
        x: 0.003,
        y: -0.026,
        phi: 1.0,
        theta: 2.0,
        vx: 0.11,
        vy: -0.07,
        phi_dot: 5.5,
        theta_dot: 8.25,
        xi: 0.4,
    };
    let f = m.rhs(&s);
    assert_eq!((f.x, f.y, f.phi, f.theta), (0.11, -0.07, 5.5, 8.25));
    // Ω = 90 rpm = 3π rad/s.
    assert!((f.xi - (3.0 * std::f64::consts::PI - 8.25)).abs() < 1e-12, "{}", f.xi);
}
