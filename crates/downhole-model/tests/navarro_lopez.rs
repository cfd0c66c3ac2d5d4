//! Checked against a published model: with `alpha_deg = 0` and `ecc = 0` the collar stays on
//! the hole axis, and the torsional chain is exactly the two-inertia drill-string model of
//! Navarro-López and Suárez (2004), "Practical approach to modelling and controlling
//! stick-slip oscillations in oilwell drillstrings" (IEEE CCA), with its parameter set as
//! public implementations use it. Mapping (docs/MODEL-NOTES.md):
//!
//! | theirs | ours |
//! |---|---|
//! | J_r = 2122, J_b = 471.9698 kg m² | `j_td`, `j_bha` |
//! | k_t = 861.5336 N m/rad, c_t = 172.3067 N m s/rad | `k_tors`, `c_tors` |
//! | c_b = 50 N m s/rad (viscous torque on the bit) | `c_visc` |
//! | motor torque u = 6000 N m, c_r = 425 N m s/rad | PI with `ki = 0`, `kp = c_r`, `rpm` = (u / c_r) · 60/2π = 134.8 |
//! | R_b = 0.155575 m, μ_cb = 0.5, μ_sb = 0.8, γ_b = 0.9 s/rad | `bit_r`, `mu_cb`, `mu_sb`, `gamma_b` |
//!
//! Their bit friction has a true stick phase (the bit stays stopped while the torque on it
//! is within the static limit, a switch model); ours is regularised (`tanh(ω / w_reg)`). The
//! two are solved independently: here their equations with their switching logic (fixed-step
//! RK4 with the mode decided at each step), against our `run_with`. A regularised and a
//! true-stick model drift apart in phase, so the comparison is of what a driller would read
//! off the curves: the steady bit speed (WOB 30 and 50 kN, within 0.2 %) and, for the 60 kN
//! stick-slip, the number of stick phases in 60 s (within 1), the peak bit speed (within
//! 5 %) and the stick time per cycle (within 10 %).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;

use downhole_model::{Integrator, Params, run_with};

const J_R: f64 = 2122.0;
const J_B: f64 = 471.9698;
const K_T: f64 = 861.5336;
const C_T: f64 = 172.3067;
const C_R: f64 = 425.0;
const C_B: f64 = 50.0;
const R_B: f64 = 0.155575;
const MU_CB: f64 = 0.5;
const MU_SB: f64 = 0.8;
const GAMMA_B: f64 = 0.9;
const U: f64 = 6000.0;
/// Their dead band around zero bit speed (rad/s): a speed within it is a stop.
const D_V: f64 = 1e-6;

/// Their model: state (θ_r − θ_b, θ̇_r, θ̇_b). Returns the bit speed every `every` steps of
/// `h` over `seconds`, from rest.
fn navarro_lopez(wob: f64, seconds: f64, h: f64, every: usize) -> Vec<(f64, f64)> {
    let t_sb = wob * R_B * MU_SB;
    // The torque on the bit from the pipe and its own damping, the friction aside.
    let t_eb = |s: &[f64; 3]| C_T * (s[1] - s[2]) + K_T * s[0] - C_B * s[2];
    let stuck = |s: &[f64; 3]| s[2].abs() < D_V && t_eb(s).abs() <= t_sb;
    let friction = |s: &[f64; 3]| {
        let w = s[2];
        if w.abs() < D_V {
            // At rest and breaking free: the static limit, in the direction of the torque.
            t_sb * t_eb(s).signum()
        } else {
            wob * R_B * (MU_CB + (MU_SB - MU_CB) * (-GAMMA_B * w.abs()).exp()) * w.signum()
        }
    };
    let f = |s: &[f64; 3], stick: bool| {
        let string = C_T * (s[1] - s[2]) + K_T * s[0];
        let rotary = (U - C_R * s[1] - string) / J_R;
        let bit = if stick { 0.0 } else { (string - C_B * s[2] - friction(s)) / J_B };
        [s[1] - s[2], rotary, bit]
    };
    let add =
        |a: &[f64; 3], k: &[f64; 3], c: f64| [a[0] + c * k[0], a[1] + c * k[1], a[2] + c * k[2]];
    let mut s = [0.0; 3];
    let mut out = Vec::new();
    let n = (seconds / h).round() as usize;
    for i in 0..=n {
        if i % every == 0 {
            out.push((i as f64 * h, s[2]));
        }
        let stick = stuck(&s);
        let k1 = f(&s, stick);
        let k2 = f(&add(&s, &k1, 0.5 * h), stick);
        let k3 = f(&add(&s, &k2, 0.5 * h), stick);
        let k4 = f(&add(&s, &k3, h), stick);
        let prev = s[2];
        for j in 0..3 {
            s[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
        }
        if stick {
            s[2] = 0.0;
        } else if prev * s[2] < 0.0 || (prev != 0.0 && s[2].abs() < D_V) {
            // The bit speed crossed zero: it stops (and sticks if the torque allows).
            s[2] = 0.0;
        }
    }
    out
}

/// Ours, mapped onto their parameters.
fn ours(wob_kn: f64, seconds: f64) -> Vec<(f64, f64)> {
    let p: Params = common::params(&[
        ("alpha_deg", 0.0),
        ("ecc", 0.0),
        ("j_td", J_R),
        ("j_bha", J_B),
        ("k_tors", K_T),
        ("c_tors", C_T),
        ("c_visc", C_B),
        ("kp", C_R),
        ("ki", 0.0),
        ("rpm", U / C_R * 60.0 / std::f64::consts::TAU),
        ("bit_r", R_B),
        ("mu_cb", MU_CB),
        ("mu_sb", MU_SB),
        ("gamma_b", GAMMA_B),
        ("wob_kn", wob_kn),
    ]);
    let mut rows = Vec::new();
    run_with(&p, seconds, 10, Integrator::Rk4, |s| rows.push((s.t, s.state.phi_dot))).unwrap();
    rows
}

/// Mean bit speed over the last 10 s.
fn steady(rows: &[(f64, f64)]) -> f64 {
    let t_end = rows.last().unwrap().0;
    let tail: Vec<f64> = rows.iter().filter(|(t, _)| *t > t_end - 10.0).map(|r| r.1).collect();
    tail.iter().sum::<f64>() / tail.len() as f64
}

/// The stick phases (start, end) of a bit-speed record: intervals with the speed below
/// 0.1 rad/s (the metrics' bit-stick threshold, for both models: a true stick is 0), the
/// last one open at the end of the record.
fn sticks(rows: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut start = None;
    for &(t, w) in rows {
        match (w.abs() < downhole_model::BIT_STICK_THRESHOLD, start) {
            (true, None) => start = Some(t),
            (false, Some(t0)) => {
                out.push((t0, t));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(t0) = start {
        out.push((t0, rows.last().unwrap().0));
    }
    out
}

/// Mean duration of the stick phases between slips (not the first, from rest, nor the last).
fn stick_time_per_cycle(s: &[(f64, f64)]) -> f64 {
    let inner = &s[1..s.len() - 1];
    inner.iter().map(|(a, b)| b - a).sum::<f64>() / inner.len() as f64
}

fn peak(rows: &[(f64, f64)]) -> f64 {
    rows.iter().map(|r| r.1).fold(0.0, f64::max)
}

#[test]
fn steady_bit_speed_at_30_and_50_kn_matches() {
    for wob in [30.0, 50.0] {
        let theirs = steady(&navarro_lopez(wob * 1e3, 100.0, 1e-4, 10));
        let mine = steady(&ours(wob, 100.0));
        eprintln!("WOB {wob} kN: steady bit speed theirs {theirs:.4} rad/s, ours {mine:.4}");
        assert!((mine / theirs - 1.0).abs() < 2e-3, "{wob} kN: {theirs} vs {mine}");
        // And it is steady: after the start from rest the bit never sticks again.
        assert_eq!(sticks(&ours(wob, 100.0)).len(), 1, "{wob} kN sticks again");
    }
}

#[test]
fn stick_slip_at_60_kn_matches_in_count_peak_and_stick_time() {
    // At 60 kN the static bit torque (7.5 kN m) exceeds the motor's 6 kN m: after a few
    // stick-slip cycles the bit stops for good, in both models.
    let (theirs, mine) = (navarro_lopez(60e3, 60.0, 1e-4, 10), ours(60.0, 60.0));
    let (st, sm) = (sticks(&theirs), sticks(&mine));
    eprintln!("60 kN: stick phases theirs {st:.2?}\n                ours {sm:.2?}");
    eprintln!(
        "peak bit speed {:.3} vs {:.3} rad/s; stick time per cycle {:.2} vs {:.2} s; \
         stops for good at {:.2} vs {:.2} s",
        peak(&theirs),
        peak(&mine),
        stick_time_per_cycle(&st),
        stick_time_per_cycle(&sm),
        st.last().unwrap().0,
        sm.last().unwrap().0
    );
    assert!(st.len() >= 3, "their model stick-slips: {st:?}");
    assert!(st.len().abs_diff(sm.len()) <= 1, "stick phases {st:?} vs {sm:?}");
    assert!((peak(&mine) / peak(&theirs) - 1.0).abs() < 0.05);
    let (a, b) = (stick_time_per_cycle(&st), stick_time_per_cycle(&sm));
    assert!((b / a - 1.0).abs() < 0.1, "stick time per cycle {a} vs {b}");
}
