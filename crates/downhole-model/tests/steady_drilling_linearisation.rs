//! Steady drilling and its linear stability (MODEL.md section 7, `steady_drilling.rs`),
//! checked against the model itself rather than against the formulas of the module.
//!
//! Invariants: the steady state makes the torsional rows of `Model::rhs` vanish (the
//! equilibrium twist, controller integral and rest position are exact); the eigenvalues are
//! those of the Jacobian of `Model::rhs` in (θ − φ, θ̇, φ̇, ξ) at the equilibrium, taken by
//! finite differences here (every principal minor of the Jacobian agrees with the
//! eigenvalues' symmetric functions); "stable" is "every eigenvalue in the left half-plane";
//! the critical speed is where that changes, to 1e-6 rpm, with no instability above it.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure
#![allow(clippy::needless_range_loop)] // small dense matrices read best with index loops

use downhole_model::{
    Complex, CriticalSpeed, Model, Params, RunError, Start, State, SteadyDrilling, critical_speed,
    drilling_stability,
};

/// The default string without unbalance (the chain of section 7) at `alpha_deg`, `rpm`.
fn chain(alpha_deg: f64, rpm: f64) -> Params {
    Params { alpha_deg, rpm, ecc: 0.0, ..Params::default() }
}

#[track_caller]
fn small(what: &str, got: f64, scale: f64, tol: f64) {
    assert!(got.abs() <= tol * scale, "{what}: {got:e} against a scale of {scale:e}");
}

#[test]
fn the_steady_state_is_an_equilibrium_of_the_torsional_rows() {
    for (alpha, rpm, ki) in
        [(90.0, 60.0, 1000.0), (90.0, 150.0, 1000.0), (0.0, 80.0, 1000.0), (20.0, 100.0, 300.0)]
    {
        let p = Params { ki, ..chain(alpha, rpm) };
        let m = Model::new(&p);
        let sd = SteadyDrilling::of(&p).unwrap();
        let omega = m.derived.omega;
        assert_eq!(sd.bit_speed, omega, "with ki > 0 the bit turns at the set speed");
        let s = sd.state();
        let f = m.rhs(&s);
        // T_string − c_visc w + T_wall − T_bit = 0 and T_motor = T_string.
        let torque_scale = p.k_tors * sd.twist.abs() + 1.0;
        small("J φ̈", f.phi_dot * p.j_bha, torque_scale, 1e-12);
        small("J θ̈", f.theta_dot * p.j_td, torque_scale, 1e-12);
        small("ξ'", f.xi, omega, 1e-15);
        // The controller's integral carries the whole string torque at the set point.
        assert!(
            (p.ki * sd.controller_integral - p.k_tors * sd.twist).abs() <= 1e-12 * torque_scale
        );
        assert_eq!(sd.bit_torque, m.bit.torque(omega));
        // The collar rests: no vertical acceleration (its weight, its spring and the wall
        // balance; friction only pushes it sideways).
        small("M_l a_y", f.vy * m.derived.lateral_mass, m.derived.buoyed_weight + 1.0, 1e-9);
        assert_eq!((s.x, s.vx, s.vy, s.phi), (0.0, 0.0, 0.0, 0.0));
        assert_eq!(
            (s.y, s.theta, s.phi_dot, s.theta_dot, s.xi),
            (sd.rest_y, sd.twist, omega, omega, sd.controller_integral)
        );
        assert!(sd.twist > 0.0, "the pipe is wound up to drive the bit");
    }
}

#[test]
fn the_rest_position_lies_on_the_low_side_or_at_the_free_sag() {
    // Horizontal: on the wall at y = −(W_s + k_wall δ)/(k_eff + k_wall) (MODEL.md 6.4), with
    // the wall carrying F_n = k_wall (|y| − δ).
    let p = chain(90.0, 60.0);
    let d = Model::new(&p).derived;
    let sd = SteadyDrilling::of(&p).unwrap();
    let y = -(d.buoyed_weight + p.k_wall * d.clearance) / (d.k_eff + p.k_wall);
    assert!((sd.rest_y - y).abs() < 1e-15, "{} vs {y}", sd.rest_y);
    assert!((sd.normal_force - p.k_wall * (-y - d.clearance)).abs() < 1e-9 * sd.normal_force);
    assert!((sd.normal_force - (d.buoyed_weight + d.k_eff * y)).abs() < 1e-6 * sd.normal_force);
    // 10°: the free sag W_s sin α / k_eff is inside the clearance, off the wall.
    let p = chain(10.0, 60.0);
    let d = Model::new(&p).derived;
    let sd = SteadyDrilling::of(&p).unwrap();
    assert!(d.free_sag() < d.clearance);
    assert_eq!((sd.rest_y, sd.normal_force), (-d.free_sag(), 0.0));
    // Vertical: centred.
    let sd = SteadyDrilling::of(&chain(0.0, 60.0)).unwrap();
    assert_eq!((sd.rest_y, sd.normal_force), (0.0, 0.0));
}

#[test]
fn a_proportional_drive_settles_at_the_highest_speed_it_can_hold() {
    // ki = 0: the drive holds the speed w < Ω where kp (Ω − w) equals the resisting torque.
    let p = Params { ki: 0.0, kp: 2000.0, ..chain(90.0, 60.0) };
    let m = Model::new(&p);
    let sd = SteadyDrilling::of(&p).unwrap();
    let omega = m.derived.omega;
    let w = sd.bit_speed;
    assert!(w > 0.0 && w < omega, "w = {w}");
    assert_eq!(sd.controller_integral, 0.0);
    let f = m.rhs(&sd.state());
    let scale = p.kp * omega;
    small("J φ̈", f.phi_dot * p.j_bha, scale, 1e-9);
    small("J θ̈", f.theta_dot * p.j_td, scale, 1e-9);
    // The highest root: between w and Ω the drive cannot keep up anywhere.
    let resisting = |v: f64| {
        p.c_visc * v
            + m.bit.torque(v)
            + m.wall.collar_r * m.wall.friction_coefficient(m.wall.collar_r * v) * sd.normal_force
    };
    for k in 1..=50 {
        let v = w + (omega - w) * f64::from(k) / 50.0;
        assert!(p.kp * (omega - v) < resisting(v), "a higher equilibrium at {v} rad/s");
    }
    // A drive far too weak for the bit's static torque still finds the crawl at which the
    // regularised bit law lets it turn (the resisting torque vanishes at w = 0).
    let weak = SteadyDrilling::of(&Params { kp: 1.0, ..p }).unwrap();
    assert!(weak.bit_speed > 0.0 && weak.bit_speed < 1e-5, "{weak:?}");
    // A drive whose stall torque kp Ω lies between the bit's dynamic and static torques
    // meets the resisting torque three times (the crawl, the Stribeck drop, and near Ω):
    // the highest is the one the drive holds.
    let mid = Params { kp: 1350.0, ..p };
    let sd = SteadyDrilling::of(&mid).unwrap();
    let (w, omega) = (sd.bit_speed, m.derived.omega);
    let resisting_mid = |v: f64| {
        mid.c_visc * v
            + m.bit.torque(v)
            + m.wall.collar_r * m.wall.friction_coefficient(m.wall.collar_r * v) * sd.normal_force
    };
    let g = |v: f64| mid.kp * (omega - v) - resisting_mid(v);
    let sign_changes = (0..2000)
        .filter(|&k| {
            let (a, b) = (omega * f64::from(k) / 2000.0, omega * f64::from(k + 1) / 2000.0);
            (g(a) > 0.0) != (g(b) > 0.0)
        })
        .count();
    assert!(sign_changes >= 3, "{sign_changes} equilibria");
    assert!(g(w).abs() < 1e-6 * mid.kp * omega, "g(w) = {}", g(w));
    for k in 1..=200 {
        let v = w + (omega - w) * f64::from(k) / 200.0;
        assert!(g(v) < 0.0, "a higher equilibrium at {v} rad/s (w = {w})");
    }
    // A proportional drive with a set point of 0 rests.
    let parked = SteadyDrilling::of(&Params { rpm: 0.0, ..p }).unwrap();
    assert_eq!((parked.bit_speed, parked.twist, parked.bit_torque), (0.0, 0.0, 0.0));
    // No gain at all: none while turning, rest when the set point is 0.
    let idle = Params { kp: 0.0, ki: 0.0, ..p };
    assert_eq!(SteadyDrilling::of(&idle), None);
    let parked = SteadyDrilling::of(&Params { rpm: 0.0, ..idle }).unwrap();
    assert_eq!((parked.bit_speed, parked.twist, parked.bit_torque), (0.0, 0.0, 0.0));
}

#[test]
fn starting_points_have_names_and_states() {
    for s in Start::ALL {
        assert_eq!(Start::from_name(s.name()), Some(s));
    }
    assert_eq!((Start::Rest.name(), Start::SteadyDrilling.name()), ("rest", "steady"));
    assert_eq!(Start::from_name("moving"), None);
    let p = chain(90.0, 60.0);
    assert_eq!(Start::Rest.state(&p).unwrap(), State::default());
    assert_eq!(Start::SteadyDrilling.state(&p).unwrap(), SteadyDrilling::of(&p).unwrap().state());
    let idle = Params { kp: 0.0, ki: 0.0, ..p };
    assert!(matches!(Start::SteadyDrilling.state(&idle), Err(RunError::BadOptions(_))));
}

// ---- the linearisation ------------------------------------------------------------------

type Matrix = Vec<Vec<f64>>;

/// The Jacobian of the torsional rows of `Model::rhs` in (θ − φ, θ̇, φ̇, ξ) at steady
/// drilling, by central differences (`order` 3 drops ξ).
fn jacobian(p: &Params, order: usize) -> Matrix {
    let m = Model::new(p);
    let s0 = SteadyDrilling::of(p).unwrap().state();
    let rows = |s: &State| {
        let f = m.rhs(s);
        [f.theta - f.phi, f.theta_dot, f.phi_dot, f.xi]
    };
    let perturb = |j: usize, h: f64| {
        let mut s = s0;
        match j {
            0 => s.theta += h,
            1 => s.theta_dot += h,
            2 => s.phi_dot += h,
            _ => s.xi += h,
        }
        s
    };
    let mut jac = vec![vec![0.0; order]; order];
    for j in 0..order {
        let h = 1e-6;
        let (up, down) = (rows(&perturb(j, h)), rows(&perturb(j, -h)));
        for i in 0..order {
            jac[i][j] = (up[i] - down[i]) / (2.0 * h);
        }
    }
    jac
}

/// Determinant by cofactor expansion (order ≤ 4).
fn det(a: &Matrix) -> f64 {
    match a.len() {
        0 => 1.0,
        1 => a[0][0],
        n => (0..n)
            .map(|j| {
                let minor: Matrix =
                    a[1..].iter().map(|row| [&row[..j], &row[j + 1..]].concat()).collect();
                let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
                sign * a[0][j] * det(&minor)
            })
            .sum(),
    }
}

/// Sum of the principal minors of order k: the k-th elementary symmetric function of the
/// eigenvalues.
fn principal_minor_sum(a: &Matrix, k: usize) -> f64 {
    let n = a.len();
    (0u32..1 << n)
        .filter(|mask| mask.count_ones() as usize == k)
        .map(|mask| {
            let idx: Vec<usize> = (0..n).filter(|i| mask & (1 << i) != 0).collect();
            det(&idx.iter().map(|&i| idx.iter().map(|&j| a[i][j]).collect()).collect())
        })
        .sum()
}

/// The k-th elementary symmetric function of complex numbers (real part; the set is closed
/// under conjugation).
fn elementary(z: &[Complex], k: usize) -> f64 {
    let n = z.len();
    (0u32..1 << n)
        .filter(|mask| mask.count_ones() as usize == k)
        .map(|mask| {
            (0..n).filter(|i| mask & (1 << i) != 0).fold((1.0, 0.0), |(re, im), i| {
                (re * z[i].re - im * z[i].im, re * z[i].im + im * z[i].re)
            })
        })
        .map(|(re, _)| re)
        .sum()
}

#[test]
fn the_eigenvalues_are_those_of_the_models_own_linearisation() {
    for (alpha, rpm, kp, ki) in [
        (90.0, 60.0, 5000.0, 1000.0),
        (90.0, 150.0, 5000.0, 1000.0),
        (0.0, 30.0, 5000.0, 1000.0),
        (60.0, 90.0, 297.8, 1181.6),
        (90.0, 60.0, 2000.0, 0.0),
    ] {
        let p = Params { kp, ki, ..chain(alpha, rpm) };
        let lin = drilling_stability(&p).unwrap();
        let order = if ki > 0.0 { 4 } else { 3 };
        assert_eq!(lin.order, order);
        assert_eq!(lin.steady, SteadyDrilling::of(&p).unwrap());
        let jac = jacobian(&p, order);
        let eig = &lin.eigenvalues[..order];
        for k in 1..=order {
            let want = principal_minor_sum(&jac, k);
            let got = elementary(eig, k);
            let scale = (1..=k).fold(1.0, |acc, _| {
                acc * jac.iter().flatten().map(|x| x.abs()).fold(1e-3, f64::max)
            });
            assert!(
                (got - want).abs() <= 1e-8 * scale,
                "α {alpha}, {rpm} rpm, kp {kp}, ki {ki}: e_{k} of the eigenvalues {got:e}, of the Jacobian {want:e}"
            );
        }
        let max_re = eig.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(lin.growth_rate, max_re);
        assert_eq!(lin.stable, max_re < 0.0, "{lin:?}");
        // The bit's contribution: WOB r_b mu_b'(w) (negative on the weakening branch).
        let m = Model::new(&p);
        let w = lin.steady.bit_speed;
        assert!(
            (lin.bit_damping - m.bit.wob_times_radius * m.bit.coefficient_slope(w)).abs()
                < 1e-9 * lin.bit_damping.abs()
        );
        assert!(lin.bit_damping < 0.0);
    }
    // Slow drilling is unstable (negative damping of the bit), fast drilling stable.
    assert!(!drilling_stability(&chain(0.0, 20.0)).unwrap().stable);
    assert!(drilling_stability(&chain(0.0, 150.0)).unwrap().stable);
    assert_eq!(drilling_stability(&Params { kp: 0.0, ki: 0.0, ..chain(90.0, 60.0) }), None);
}

#[test]
fn the_critical_speed_is_where_stability_changes_and_nothing_is_unstable_above() {
    let stable = |p: &Params, rpm: f64| drilling_stability(&Params { rpm, ..*p }).unwrap().stable;
    for alpha in [0.0, 90.0] {
        let p = chain(alpha, 60.0);
        let c = critical_speed(&p);
        let rpm = c.rpm().unwrap_or_else(|| panic!("α {alpha}: {c:?}"));
        assert_eq!(c, CriticalSpeed::Rpm(rpm));
        assert!(stable(&p, rpm), "stable at Ω_c = {rpm}");
        assert!(!stable(&p, rpm - 1.01e-6), "unstable 1e-6 rpm below Ω_c = {rpm}");
        let mut above = rpm + 0.25;
        while above <= 300.0 {
            assert!(stable(&p, above), "α {alpha}: unstable at {above} rpm above Ω_c = {rpm}");
            above += 2.5;
        }
    }
    // A bit that weakens slowly and strongly, with no viscous torque: unstable even at 300 rpm.
    let weak = Params {
        wob_kn: 400.0,
        mu_sb: 2.0,
        mu_cb: 0.0,
        gamma_b: 0.05,
        c_visc: 0.0,
        ..chain(0.0, 60.0)
    };
    assert_eq!(critical_speed(&weak), CriticalSpeed::AboveRange);
    assert!(!stable(&weak, 300.0));
    assert_eq!(CriticalSpeed::AboveRange.rpm(), None);
    // No WOB: nothing weakens, stable everywhere.
    let none = Params { wob_kn: 0.0, ..chain(0.0, 60.0) };
    assert_eq!(critical_speed(&none), CriticalSpeed::Never);
    assert_eq!(CriticalSpeed::Never.rpm(), None);
    assert!(stable(&none, 0.5) && stable(&none, 300.0));
}
