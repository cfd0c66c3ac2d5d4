//! Unit tests of the settled tests, on synthetic samples.

use super::*;
use crate::dynamics::{Model, Sample};
use crate::math::{exp, ln, sin_cos};
use crate::metrics::{Metrics, MetricsWindow};
use crate::params::Params;
use crate::settle::extrema::Extrema;
use crate::state::State;
use core::f64::consts::PI;

const OMEGA: f64 = 12.0;
const PERIOD_S: f64 = 5.0;

/// The bit speed of a torsional oscillation around `OMEGA` of amplitude `a0` at t = 0,
/// multiplied by `ratio` every period (below 1 it decays).
fn speed(t: f64, a0: f64, ratio: f64) -> f64 {
    OMEGA + a0 * exp(ln(ratio) * t / PERIOD_S) * sin_cos(2.0 * PI * t / PERIOD_S).0
}

/// A collar resting still on the low side, the bit at `phi_dot`.
fn sample(t: f64, phi_dot: f64) -> Sample {
    let mut s = Sample {
        t,
        psi: -PI / 2.0,
        beta: 0.0,
        normal_force: 1000.0,
        slip_velocity: 0.1,
        string_torque: 5000.0,
        state: State { phi_dot, ..State::default() },
        ..Sample::default()
    };
    s.state.y = -0.01;
    s
}

/// Feed a 20 s run (window from 10 s) of the bit speed `w(t)` to a detector, with the
/// run's own window as `BatchRun` keeps it; the settled state, if any.
fn run(w: impl Fn(f64) -> f64) -> Option<Settled> {
    let params = Params { rpm: OMEGA * 60.0 / (2.0 * PI), ..Params::default() };
    let model = Model::new(&params);
    let mut d = SettleDetector::new(&model, 1e-3, 10.0 - 0.5e-3, 20.0);
    let mut window = MetricsWindow::new(10_002);
    window.set_scales(model.derived.clearance, model.derived.omega);
    for k in 0..=20_000 {
        let t = f64::from(k) * 1e-3;
        let s = sample(t, w(t));
        if t >= 10.0 - 0.5e-3 {
            window.push(&s);
        }
        if let Some(st) = d.push(&s, &window) {
            return Some(*st);
        }
    }
    None
}

/// The peaks and troughs of a sampled sine are confirmed once the speed has moved back by
/// the hysteresis, at the sine's extremes; ripple below the hysteresis is no extremum.
#[test]
fn extrema_are_the_peaks_and_troughs_beyond_the_hysteresis() {
    let mut e = Extrema::new(0.1);
    let mut confirmed = 0;
    for k in 0..=10_000 {
        let t = f64::from(k) * 1e-3;
        // Ripple of 0.04 at 50 Hz on a 1 Hz sine of amplitude 1.
        let w = sin_cos(2.0 * PI * t).0 + 0.02 * sin_cos(2.0 * PI * 50.0 * t).0;
        confirmed += usize::from(e.push(w, t));
    }
    // 10 peaks and 10 troughs, the last trough (at 9.75 s) confirmed, the last peak
    // (at 9.25 s) too: 20 in all.
    assert_eq!(confirmed, 20);
    let [a, b, c, d] = e.four().unwrap();
    assert!((a.t - 8.25).abs() < 0.02 && a.value > 0.98, "{a:?}");
    assert!((b.t - 8.75).abs() < 0.02 && b.value < -0.98, "{b:?}");
    assert!((c.t - 9.25).abs() < 0.02 && (d.t - 9.75).abs() < 0.02, "{c:?} {d:?}");
    assert!(!e.decaying(), "a steady sine does not decay");
}

/// Decay is read from the last three swings: a sine that shrinks by 0.6 a period decays,
/// one that grows or keeps its size does not.
#[test]
fn only_shrinking_swings_decay() {
    for (ratio, decays) in [(0.6, true), (0.97, false), (1.0, false), (1.3, false)] {
        let mut e = Extrema::new(0.05);
        for k in 0..=20_000 {
            let t = f64::from(k) * 1e-3;
            e.push(speed(t, 5.0, ratio), t);
        }
        assert_eq!(e.decaying(), decays, "ratio {ratio}");
    }
}

/// The SSI of the whole window (10 to 20 s) of [`speed`], from the signal itself.
fn window_ssi(a0: f64, ratio: f64) -> f64 {
    let ws: Vec<f64> = (10_000..=20_000).map(|k| speed(f64::from(k) * 1e-3, a0, ratio)).collect();
    let min = ws.iter().copied().fold(f64::INFINITY, f64::min);
    let max = ws.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mean = ws.iter().sum::<f64>() / ws.len() as f64;
    (max - min) / (2.0 * mean)
}

/// A decaying oscillation with a still collar settles as converging inside the window,
/// with SSI bounds around the SSI of the whole window; a sustained or growing one never
/// does (the rest of the window could hold larger swings).
#[test]
fn a_decaying_oscillation_converges_and_a_sustained_one_does_not() {
    // Halving every period from 40 rad/s: the window's first peak (11.25 s) is 8.4 rad/s
    // above Ω, SSI about 0.6.
    let st = run(|t| speed(t, 40.0, 0.5)).expect("settles");
    let SettleKind::Converging { ssi_bounds: (lo, hi) } = st.kind else { panic!("{st:?}") };
    // The window's first trough is at 13.75 s: stopped once it is confirmed.
    assert!(st.t > 13.75 && st.t < 14.5, "{st:?}");
    let ssi = window_ssi(40.0, 0.5);
    assert!(lo <= ssi && ssi <= hi && lo > crate::metrics::SSI_SMOOTH, "{lo} {ssi} {hi}");
    for ratio in [1.0, 1.2] {
        let st = run(|t| speed(t, 4.0, ratio));
        let kind = st.map(|s| s.kind);
        assert!(!matches!(kind, Some(SettleKind::Converging { .. })), "{ratio}: {st:?}");
    }
}

/// A decaying oscillation whose window SSI sits on the smooth threshold does not
/// converge early: its bounds straddle it, and only the rest of the window can tell.
/// Slightly off it on either side, it does, on the right side.
#[test]
fn an_oscillation_on_the_smooth_threshold_runs_on() {
    // The window SSI grows with the amplitude (the mean too, a little): bisect.
    let (mut lo, mut hi) = (0.0, 40.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if window_ssi(mid, 0.5) < crate::metrics::SSI_SMOOTH { lo = mid } else { hi = mid }
    }
    let on_threshold = 0.5 * (lo + hi);
    // Only in the window's last second, when the rest can no longer move the mean, do
    // the bounds close in on one side (here, just below 0.2).
    let st = run(|t| speed(t, on_threshold, 0.5));
    let early = |s: &Settled| matches!(s.kind, SettleKind::Converging { .. }) && s.t < 19.0;
    assert!(!st.as_ref().is_some_and(early), "{st:?}");
    for (scale, smooth) in [(0.8, true), (1.25, false)] {
        let st = run(|t| speed(t, scale * on_threshold, 0.5)).expect("settles");
        let SettleKind::Converging { ssi_bounds: (lo, hi) } = st.kind else { panic!("{st:?}") };
        assert_eq!(hi < crate::metrics::SSI_SMOOTH, smooth, "{scale}: {lo} {hi}");
        assert_eq!(lo < crate::metrics::SSI_SMOOTH, smooth, "{scale}: {lo} {hi}");
    }
}

fn metrics(contact: f64, roll: f64, fan: f64) -> Metrics {
    Metrics {
        samples: 1000,
        contact_fraction: contact,
        roll_fraction: roll,
        fan_span_deg: fan,
        mean_phi_dot: OMEGA,
        min_phi_dot: OMEGA - 1.0,
        max_phi_dot: OMEGA + 1.0,
        orbit_mean: 0.1,
        set_speed: OMEGA,
        ..Metrics::default()
    }
}

/// Lateral robustness: metrics that vary from window to window but stay far from every
/// threshold are robust; the same spread next to a threshold (roll share 0.05) is not,
/// nor a window in another state.
#[test]
fn lateral_state_is_robust_only_far_from_its_thresholds() {
    let so_far = metrics(1.0, 0.0, 25.0);
    let recent = [metrics(1.0, 0.0, 15.0), metrics(1.0, 0.01, 38.0), metrics(1.0, 0.0, 22.0)];
    assert_eq!(so_far.lateral_state(), crate::LateralState::Sliding);
    assert!(lateral_robust(&so_far, &recent, 5.0));
    // Roll shares 0.03 to 0.045: widened by their spread they reach 0.06, past 0.05.
    let near = [metrics(1.0, 0.03, 20.0), metrics(1.0, 0.045, 20.0), metrics(1.0, 0.04, 20.0)];
    assert!(near.iter().all(|m| m.lateral_state() == crate::LateralState::Sliding));
    assert!(!lateral_robust(&metrics(1.0, 0.04, 20.0), &near, 5.0));
    // One window tumbling (fan over 90°).
    let other = [metrics(1.0, 0.0, 15.0), metrics(1.0, 0.0, 95.0), metrics(1.0, 0.0, 22.0)];
    assert!(!lateral_robust(&so_far, &other, 5.0));
    // An orbit off the wall growing 0.01 clearances a window, from 0.24 to 0.26: pure
    // rotation now, a whirl (0.3) in 4 more windows at that rate, not in 2.
    let orbit = |o: f64| Metrics { contact_fraction: 0.0, orbit_mean: o, ..metrics(0.0, 0.0, 0.0) };
    let growing = [orbit(0.24), orbit(0.25), orbit(0.26)];
    assert_eq!(orbit(0.25).lateral_state(), crate::LateralState::PureRotation);
    assert!(!lateral_robust(&orbit(0.25), &growing, 6.0));
    assert!(lateral_robust(&orbit(0.25), &growing, 2.0));
}
