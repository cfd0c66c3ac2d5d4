//! MODEL.md section 7: the critical speed of the linearised torsional chain agrees with the
//! full simulation. The invariant: started from steady drilling with a small kick, a run 10 %
//! above `Ω_c` decays back to steady drilling and one 10 % below grows into bit stick-slip,
//! each at the growth rate the eigenvalues predict (within 10 %).
//!
//! Setting: `alpha_deg = 0` and `ecc = 0`, so the collar stays on the hole axis and the
//! torsional chain is the whole motion; the kick is +0.02 rad/s on the bit speed (small enough that the growth stays linear over the
//! first 25 s).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;

use downhole_model::{
    CriticalSpeed, Integrator, Params, Start, SteadyDrilling, critical_speed, drilling_stability,
};

const KICK_RAD_S: f64 = 0.02;

fn chain(rpm: f64) -> Params {
    common::params(&[("alpha_deg", 0.0), ("ecc", 0.0), ("rpm", rpm)])
}

/// Bit speed deviation from steady drilling, every 10 ms of a run of `seconds` from steady
/// drilling with the kick.
fn deviation(p: &Params, seconds: f64) -> (Vec<(f64, f64)>, downhole_model::RunSummary) {
    let steady = SteadyDrilling::of(p).unwrap();
    let mut start = Start::SteadyDrilling.state(p).unwrap();
    start.phi_dot += KICK_RAD_S;
    let mut rows = Vec::new();
    let run = downhole_model::BatchRun::with_start(p, seconds, 100, Integrator::Rk4, start)
        .unwrap()
        .finish(|s| rows.push((s.t, s.state.phi_dot - steady.bit_speed)))
        .unwrap();
    (rows, run)
}

/// Largest |deviation| over [t0, t1].
fn amplitude(rows: &[(f64, f64)], t0: f64, t1: f64) -> f64 {
    rows.iter().filter(|(t, _)| (t0..=t1).contains(t)).map(|(_, d)| d.abs()).fold(0.0, f64::max)
}

#[test]
fn steady_drilling_is_an_equilibrium_of_the_full_model() {
    // Started exactly in steady drilling (no kick) the chain stays there.
    let p = chain(60.0);
    let start = Start::SteadyDrilling.state(&p).unwrap();
    let steady = SteadyDrilling::of(&p).unwrap();
    let mut rows = Vec::new();
    downhole_model::BatchRun::with_start(&p, 5.0, 100, Integrator::Rk4, start)
        .unwrap()
        .finish(|s| rows.push(s.state))
        .unwrap();
    for s in &rows {
        assert!((s.phi_dot - steady.bit_speed).abs() < 1e-6, "{s:?}");
        assert!((s.theta - s.phi - steady.twist).abs() < 1e-6, "{s:?}");
    }
    assert!(steady.twist > 0.0 && steady.bit_torque > 0.0);
}

#[test]
fn ten_percent_above_the_critical_speed_decays_ten_percent_below_grows_into_stick_slip() {
    let omega_c = match critical_speed(&chain(60.0)) {
        CriticalSpeed::Rpm(r) => r,
        other => panic!("no critical speed: {other:?}"),
    };
    assert!((30.0..50.0).contains(&omega_c), "critical speed {omega_c} rpm at 100 kN");

    // Above: the kick decays, at about the predicted rate.
    let above = chain(1.1 * omega_c);
    let lin = drilling_stability(&above).unwrap();
    assert!(lin.stable && lin.growth_rate < 0.0, "{lin:?}");
    let (rows, summary) = deviation(&above, 80.0);
    let (early, late) = (amplitude(&rows, 5.0, 15.0), amplitude(&rows, 65.0, 80.0));
    assert!(late < 0.2 * early, "decays: {early} rad/s early, {late} late");
    let measured = (late / early).ln() / 60.0;
    eprintln!(
        "above (Ω = {:.2} rpm): predicted {:.4}/s, measured {measured:.4}/s",
        1.1 * omega_c,
        lin.growth_rate
    );
    assert!((measured / lin.growth_rate - 1.0).abs() < 0.1, "{measured} vs {}", lin.growth_rate);
    assert_eq!(summary.metrics.bit_stick_fraction, 0.0, "no stick after the kick");

    // Below: the kick grows, at about the predicted rate while it is small, into stick-slip.
    let below = chain(0.9 * omega_c);
    let lin = drilling_stability(&below).unwrap();
    assert!(!lin.stable && lin.growth_rate > 0.0, "{lin:?}");
    let (rows, summary) = deviation(&below, 100.0);
    let (a, b) = (amplitude(&rows, 5.0, 15.0), amplitude(&rows, 15.0, 25.0));
    let measured = (b / a).ln() / 10.0;
    eprintln!(
        "below (Ω = {:.2} rpm): predicted {:.4}/s, measured {measured:.4}/s while small",
        0.9 * omega_c,
        lin.growth_rate
    );
    assert!(measured > 0.0, "grows: {a} then {b}");
    assert!((measured / lin.growth_rate - 1.0).abs() < 0.1, "{measured} vs {}", lin.growth_rate);
    assert!(summary.metrics.bit_stick_fraction > 0.05, "stick-slip at the end: {summary:?}");
}

#[test]
fn the_critical_speed_rises_with_wob() {
    // More WOB, more negative damping from the bit: stick-slip survives to higher speeds.
    let at = |wob| critical_speed(&Params { wob_kn: wob, ..chain(60.0) }).rpm().unwrap();
    let (low, mid, high) = (at(30.0), at(100.0), at(200.0));
    assert!(low < mid && mid < high, "{low} {mid} {high}");
    // Without WOB the bit does not weaken: steady drilling is stable at every speed.
    assert_eq!(critical_speed(&Params { wob_kn: 0.0, ..chain(60.0) }), CriticalSpeed::Never);
}
