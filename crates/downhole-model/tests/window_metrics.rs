//! Window metrics of MODEL.md section 5 on synthetic samples, through the public
//! `MetricsWindow::push` API.
//!
//! Invariant: the stick-slip index is `(max φ̇ − min φ̇) / (2 mean φ̇)`, so a bit speed
//! `a + b sin t` sampled over whole periods has SSI = b/a; the mean |wall torque| is the mean
//! of the magnitudes, whatever their signs; the bit-speed extremes and mean are those of the
//! samples.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{MetricsWindow, Sample, State, TorsionalState};
use std::f64::consts::PI;

fn spinning(phi_dot: f64) -> Sample {
    Sample { state: State { phi_dot, ..State::default() }, ..Sample::default() }
}

/// φ̇ = a + b sin t over `periods` whole periods, 400 samples each (sin = ±1 is sampled).
fn sine_window(a: f64, b: f64, periods: usize) -> MetricsWindow {
    let n = 400 * periods;
    let mut w = MetricsWindow::new(n);
    for k in 0..n {
        let t = 2.0 * PI * k as f64 / 400.0;
        w.push(&spinning(a + b * t.sin()));
    }
    w
}

#[test]
fn ssi_of_a_sine_is_its_amplitude_over_its_mean() {
    // (max − min) / (2 mean) = ((a + b) − (a − b)) / (2a) = b / a.
    for (a, b) in [(4.0, 1.0), (6.5, 0.5), (2.0, 1.9), (1.0, 3.0)] {
        let m = sine_window(a, b, 3).metrics();
        assert!((m.ssi - b / a).abs() < 1e-9, "a = {a}, b = {b}: SSI {} vs {}", m.ssi, b / a);
        assert!((m.mean_phi_dot - a).abs() < 1e-9 * a, "mean {}", m.mean_phi_dot);
        assert!((m.max_phi_dot - (a + b)).abs() < 1e-12 && (m.min_phi_dot - (a - b)).abs() < 1e-12);
    }
    // SSI 0.25: a 4 ± 1 rad/s oscillation that never stops the bit is torsional oscillation
    // (SSI ≥ 0.2, no stick); 4 ± 0.4 (SSI 0.1) is smooth.
    assert_eq!(
        sine_window(4.0, 1.0, 1).metrics().torsional_state(),
        TorsionalState::TorsionalOscillation
    );
    assert_eq!(sine_window(4.0, 0.4, 1).metrics().torsional_state(), TorsionalState::Smooth);
}

#[test]
fn a_constant_bit_speed_has_no_stick_slip_index() {
    let mut w = MetricsWindow::new(10);
    for _ in 0..10 {
        w.push(&spinning(5.0));
    }
    let m = w.metrics();
    assert_eq!((m.ssi, m.min_phi_dot, m.max_phi_dot, m.mean_phi_dot), (0.0, 5.0, 5.0, 5.0));
}

#[test]
fn mean_wall_torque_is_the_mean_of_its_magnitudes() {
    // |−300| + |100| + |−50| + |0| + |−150| = 600 N·m over 5 samples: 120 N·m.
    let mut w = MetricsWindow::new(100);
    for torque in [-300.0, 100.0, -50.0, 0.0, -150.0] {
        w.push(&Sample { wall_torque: torque, ..spinning(3.0) });
    }
    let m = w.metrics();
    assert!((m.mean_abs_wall_torque - 120.0).abs() < 1e-12, "{}", m.mean_abs_wall_torque);
    assert_eq!(m.samples, 5);
}

#[test]
fn mean_wall_torque_covers_only_the_samples_in_the_window() {
    // A full window of 200 N·m samples, then as many 40 N·m ones: only the newest count.
    let mut w = MetricsWindow::new(50);
    for _ in 0..50 {
        w.push(&Sample { wall_torque: -200.0, ..spinning(3.0) });
    }
    assert!((w.metrics().mean_abs_wall_torque - 200.0).abs() < 1e-12);
    for _ in 0..50 {
        w.push(&Sample { wall_torque: 40.0, ..spinning(3.0) });
    }
    assert!((w.metrics().mean_abs_wall_torque - 40.0).abs() < 1e-12);
}

/// A sample at whirl angle ψ (β = ψ + 90°, wrapped), centre (x, y), spin angle φ and rate φ̇,
/// on the wall with slip `slip` when `contact`, with wall torque `torque`.
#[allow(clippy::too_many_arguments)]
fn at(
    psi_deg: f64,
    x: f64,
    y: f64,
    phi: f64,
    phi_dot: f64,
    contact: bool,
    slip: f64,
    torque: f64,
) -> Sample {
    let psi = psi_deg.to_radians();
    let mut beta = psi + PI / 2.0;
    if beta > PI {
        beta -= 2.0 * PI;
    }
    Sample {
        psi,
        beta,
        normal_force: if contact { 50.0 } else { 0.0 },
        slip_velocity: slip,
        wall_torque: torque,
        state: State { x, y, phi, phi_dot, ..State::default() },
        ..Sample::default()
    }
}

/// The window's bookkeeping: capacity is at least 1, `len`/`is_empty` count the samples held
/// up to the capacity, `clear` forgets them (and the whirl unwrapping: a fresh start), and
/// `set_scales` sets the clearance the orbit is measured in and the reported set point.
#[test]
fn capacity_length_clear_and_scales() {
    assert_eq!(MetricsWindow::new(0).capacity(), 1);
    let mut w = MetricsWindow::new(3);
    assert_eq!((w.capacity(), w.len(), w.is_empty()), (3, 0, true));
    assert_eq!(w.metrics(), downhole_model::Metrics::default(), "an empty window");
    for k in 0..5 {
        w.push(&at(0.0, 0.01 * f64::from(k), 0.0, 0.0, 1.0, false, 0.0, 0.0));
        assert_eq!(w.len(), (k as usize + 1).min(3));
        assert!(!w.is_empty());
    }
    assert_eq!(w.metrics().samples, 3);
    // Centres 0.02, 0.03, 0.04 m: mean distance from their mean 0.03 is 2/3 cm.
    assert!((w.metrics().orbit_mean - 0.02 / 3.0).abs() < 1e-9, "clearance 1 by default");
    w.set_scales(0.02, 6.5);
    let m = w.metrics();
    assert!((m.orbit_mean - 1.0 / 3.0).abs() < 1e-6, "{}", m.orbit_mean);
    assert_eq!(m.set_speed, 6.5);
    w.clear();
    assert_eq!((w.len(), w.is_empty(), w.capacity()), (0, true, 3));
    assert_eq!(w.metrics().samples, 0);
    // After clear, the first ψ starts the unwrapping afresh: no whirl from the old samples.
    // (On the wall, so that the whirl is counted about the hole axis, from ψ.)
    w.push(&at(170.0, 0.0, 0.0, 0.0, 1.0, true, 0.0, 0.0));
    w.push(&at(-170.0, 0.0, 0.0, 0.0, 1.0, true, 0.0, 0.0));
    assert!((w.metrics().whirl_revs - 20.0 / 360.0).abs() < 1e-9, "{}", w.metrics().whirl_revs);
    // A step of ψ under half a turn is taken as it is, either way (172° forward, 172° back).
    for step in [172.0, -172.0] {
        let mut w = MetricsWindow::new(4);
        w.push(&at(0.0, 0.0, 0.0, 0.0, 1.0, true, 0.0, 0.0));
        w.push(&at(step, 0.0, 0.0, 0.0, 1.0, true, 0.0, 0.0));
        let revs = w.metrics().whirl_revs;
        assert!((revs - step / 360.0).abs() < 1e-9, "step {step}°: {revs} revolutions");
    }
}

/// Every metric of a hand-worked window of 6 samples in a ring of capacity 5 (the first
/// sample is dropped): the shares count the samples held, the rolling share is over the
/// contact samples, a turning roll needs φ̇ ≥ 0.1, the bit-speed figures and mean |wall
/// torque| are over the samples held, spin and whirl revolutions are net changes between the
/// oldest and newest sample held, and the fan percentiles are nearest-rank.
#[test]
fn a_hand_worked_window() {
    let mut w = MetricsWindow::new(5);
    // Dropped: were it kept, the stick share would be 2/6 and the mean speed lower.
    w.push(&at(0.0, 9.0, 9.0, -100.0, 0.0, true, 0.0, 1e6));
    // (ψ°, x, y, φ, φ̇, contact, slip, wall torque)
    w.push(&at(-90.0, 0.0, -0.01, 0.0, 0.05, true, 0.001, -10.0)); // rolls, bit stuck
    w.push(&at(-80.0, 0.0, -0.01, 1.0, 2.0, true, 0.004, 20.0)); // rolls while turning
    w.push(&at(-100.0, 0.0, -0.01, 2.0, 4.0, true, 0.2, -30.0)); // slips
    w.push(&at(-60.0, 0.0, 0.01, 3.0, 6.0, false, 0.0, 0.0)); // off the wall
    w.push(&at(-45.0, 0.0, 0.01, 0.0 + 2.0 * PI, 3.0, true, -0.006, 40.0)); // slips (|−6 mm/s|)
    let m = w.metrics();
    assert_eq!(m.samples, 5);
    assert_eq!(m.contact_fraction, 4.0 / 5.0);
    assert_eq!(m.roll_fraction, 2.0 / 4.0);
    assert_eq!(m.turning_roll_fraction, 1.0 / 4.0);
    assert_eq!(m.bit_stick_fraction, 1.0 / 5.0);
    assert!((m.mean_phi_dot - 15.05 / 5.0).abs() < 1e-12);
    assert_eq!((m.min_phi_dot, m.max_phi_dot), (0.05, 6.0));
    assert!((m.ssi - (6.0 - 0.05) / (2.0 * 3.01)).abs() < 1e-12, "{}", m.ssi);
    assert_eq!(m.mean_abs_wall_torque, 100.0 / 5.0);
    // φ from 0 to 2π: one spin revolution; ψ from −90° to −45°: 1/8 whirl revolution.
    assert!((m.spin_revs - 1.0).abs() < 1e-12);
    assert!((m.whirl_revs - 0.125).abs() < 1e-9, "{}", m.whirl_revs);
    assert!((m.whirl_ratio - 0.125).abs() < 1e-9);
    // Contact β = ψ + 90°: 0, 10, −10, 45 → sorted −10, 0, 10, 45. Nearest rank over 3 gaps:
    // 2 % → index 0 (−10°), 98 % → index 3 (45°), median → index round(1.5) = 2 (10°).
    assert!((m.fan_low_deg + 10.0).abs() < 1e-4 && (m.fan_high_deg - 45.0).abs() < 1e-4);
    assert!((m.fan_span_deg - 55.0).abs() < 1e-4);
    assert!((m.fan_center_deg - 10.0).abs() < 1e-4, "{}", m.fan_center_deg);
    // Centre: two samples at y = +1 cm, three at −1 cm: mean y = −0.2 cm; distances 1.2 cm
    // (×2) and 0.8 cm (×3): mean 0.96 cm.
    assert!((m.orbit_mean - 0.0096).abs() < 1e-8, "{}", m.orbit_mean);
}

/// Without contact the rolling shares and the fan are exactly 0 (not 0/0), whatever the
/// samples' slip.
#[test]
fn without_contact_the_shares_over_contact_samples_are_zero() {
    let mut w = MetricsWindow::new(8);
    for k in 0..4 {
        w.push(&at(f64::from(k), 0.0, 0.0, 0.0, 1.0, false, 0.0, 0.0));
    }
    let m = w.metrics();
    assert_eq!(m.contact_fraction, 0.0);
    assert_eq!((m.roll_fraction, m.turning_roll_fraction), (0.0, 0.0), "{m:?}");
    assert_eq!(
        (m.fan_span_deg, m.fan_center_deg, m.fan_low_deg, m.fan_high_deg),
        (0.0, 0.0, 0.0, 0.0)
    );
}

/// The whirl ratio is whirl over |spin| revolutions only from 0.1 spin revolutions on (0
/// below: a ratio of small numbers); the whirl is counted with the spin's sign, so a
/// backward-spinning collar whose centre goes the same way whirls forward; the SSI is 0
/// unless the mean bit speed is positive. (On the wall: the whirl about the hole axis, ψ.)
#[test]
fn whirl_ratio_threshold_spin_sign_and_ssi_guard() {
    let ratio = |spin_revs: f64, phi_dot: f64| {
        let mut w = MetricsWindow::new(4);
        w.push(&at(0.0, 0.0, 0.0, 0.0, phi_dot, true, 0.0, 0.0));
        w.push(&at(36.0, 0.0, 0.0, spin_revs * 2.0 * PI, phi_dot, true, 0.0, 0.0));
        let m = w.metrics();
        assert_eq!(m.whirl_ratio, m.whirl_ratio_axis, "on the wall both count about the axis");
        m
    };
    assert_eq!(ratio(0.1 - 1e-6, 1.0).whirl_ratio, 0.0);
    assert!((ratio(0.1, 1.0).whirl_ratio - 1.0).abs() < 1e-9, "0.1 whirl rev per 0.1 spin rev");
    assert!((ratio(0.2, 1.0).whirl_ratio - 0.5).abs() < 1e-9);
    // Spinning backward (φ̇ < 0, φ decreasing) with ψ increasing: whirl against the spin.
    let back = ratio(-0.2, -1.0);
    assert!((back.whirl_revs + 0.1).abs() < 1e-9, "{}", back.whirl_revs);
    assert!((back.whirl_ratio + 0.5).abs() < 1e-9, "{}", back.whirl_ratio);
    assert_eq!(back.ssi, 0.0, "mean bit speed not positive");
    assert_eq!(ratio(0.2, 0.0).ssi, 0.0);
    let mut w = MetricsWindow::new(4);
    w.push(&at(0.0, 0.0, 0.0, 0.0, 0.4e-9, false, 0.0, 0.0));
    w.push(&at(0.0, 0.0, 0.0, 0.0, 1.4e-9, false, 0.0, 0.0));
    assert_eq!(w.metrics().ssi, 0.0, "mean 0.9e-9 rad/s is not above 1e-9");
    let mut w = MetricsWindow::new(4);
    w.push(&at(0.0, 0.0, 0.0, 0.0, 1e-8, false, 0.0, 0.0));
    w.push(&at(0.0, 0.0, 0.0, 0.0, 3e-8, false, 0.0, 0.0));
    assert!((w.metrics().ssi - 0.5).abs() < 1e-9, "mean 2e-8: SSI 2e-8 / 4e-8");
}

/// A fan across the high side (β near ±180°) is one arc: cut at the widest gap, so its span
/// is the arc's (38° between the nearest-rank 2nd and 98th percentiles of 41 samples 1°
/// apart: indices 1 and 39), not 320°; a fan that is not across it is unchanged; one contact
/// sample has no span.
#[test]
fn a_fan_across_the_high_side_is_one_arc() {
    let fan = |betas: &[f64]| {
        let mut w = MetricsWindow::new(64);
        for &b in betas {
            w.push(&at(b - 90.0, 0.0, 0.0, 0.0, 1.0, true, 0.1, 0.0));
        }
        w.metrics()
    };
    let across: Vec<f64> = (0..=40)
        .map(|k| 160.0 + f64::from(k))
        .map(|b| if b > 180.0 { b - 360.0 } else { b })
        .collect();
    let m = fan(&across);
    assert!((m.fan_span_deg - 38.0).abs() < 1e-3, "{m:?}");
    assert!((m.fan_low_deg - 161.0).abs() < 1e-3 && (m.fan_high_deg - 199.0).abs() < 1e-3);
    assert!((m.fan_center_deg.abs() - 180.0).abs() < 1e-3, "{}", m.fan_center_deg);
    let low: Vec<f64> = (0..=40).map(|k| -20.0 + f64::from(k)).collect();
    let m = fan(&low);
    assert!((m.fan_span_deg - 38.0).abs() < 1e-3 && (m.fan_low_deg + 19.0).abs() < 1e-3, "{m:?}");
    assert!(m.fan_center_deg.abs() < 1e-3);
    // Sorted −175, −170, −10, 170, 175: gaps 5, 160, 180, 5 and 10 across ±180°. The widest,
    // −10 → 170, is the cut: −175, −170, −10 move up by 360° and the arc reads 170, 175, 185,
    // 190, 350: 2nd percentile 170°, 98th 350°, median 185° (−175° wrapped).
    let m = fan(&[170.0, 175.0, -175.0, -170.0, -10.0]);
    assert!((m.fan_low_deg - 170.0).abs() < 1e-3 && (m.fan_high_deg - 350.0).abs() < 1e-3, "{m:?}");
    assert!((m.fan_span_deg - 180.0).abs() < 1e-3 && (m.fan_center_deg + 175.0).abs() < 1e-3);
    // Two samples across the high side, 170° and −170°: one arc of 20°, not 340°.
    let two = fan(&[170.0, -170.0]);
    assert!((two.fan_span_deg - 20.0).abs() < 1e-3, "{two:?}");
    assert!((two.fan_low_deg - 170.0).abs() < 1e-3 && (two.fan_high_deg - 190.0).abs() < 1e-3);
    // A tie between the gap across ±180° and an inner one keeps the cut across ±180°: −90°
    // and 90° read as the arc from −90° to 90° through the low side.
    let tie = fan(&[-90.0, 90.0]);
    assert!(
        (tie.fan_low_deg + 90.0).abs() < 1e-3 && (tie.fan_high_deg - 90.0).abs() < 1e-3,
        "{tie:?}"
    );
    let one = fan(&[30.0]);
    assert_eq!((one.fan_span_deg, one.fan_low_deg), (0.0, one.fan_high_deg));
    assert!((one.fan_center_deg - 30.0).abs() < 1e-4);
}

/// Every state and phase prints as its label (what the CLI's CSV, the app and the JS API
/// show), and each label is different.
#[test]
fn states_and_phases_display_as_their_labels() {
    use downhole_model::{LateralState, MotionPhase};
    let mut seen = Vec::new();
    for s in LateralState::ALL {
        assert_eq!(s.to_string(), s.as_str());
        seen.push(s.to_string());
    }
    for s in TorsionalState::ALL {
        assert_eq!(s.to_string(), s.as_str());
    }
    for (i, p) in MotionPhase::ALL.into_iter().enumerate() {
        assert_eq!(p.to_string(), p.as_str());
        assert_eq!(p.index(), i);
    }
    let phases: Vec<&str> = MotionPhase::ALL.iter().map(|p| p.as_str()).collect();
    assert_eq!(
        phases,
        ["off the wall", "creeping", "slipping back", "sliding", "impact", "resting", "rolling"]
    );
    seen.sort();
    seen.dedup();
    assert_eq!(seen.len(), LateralState::ALL.len());
    assert_eq!(TorsionalState::BitStickSlip.to_string(), "bit stick-slip");
    assert_eq!(LateralState::StickSlip.to_string(), "stick-slip");
}

/// `model_values` are MODEL.md section 5's metrics in the order of `MODEL_NAMES` (the columns
/// of a sweep's CSV).
#[test]
fn model_values_follow_model_names() {
    let m = downhole_model::Metrics {
        contact_fraction: 0.1,
        roll_fraction: 0.2,
        fan_span_deg: 30.0,
        fan_center_deg: -40.0,
        whirl_revs: 5.0,
        bit_stick_fraction: 0.6,
        ssi: 0.7,
        ..downhole_model::Metrics::default()
    };
    let named: Vec<(&str, f64)> =
        downhole_model::Metrics::MODEL_NAMES.iter().copied().zip(m.model_values()).collect();
    assert_eq!(
        named,
        [
            ("contact_fraction", 0.1),
            ("roll_fraction", 0.2),
            ("fan_span_deg", 30.0),
            ("fan_center_deg", -40.0),
            ("whirl_revs", 5.0),
            ("bit_stick_fraction", 0.6),
            ("ssi", 0.7)
        ]
    );
}

/// A rolling contact sample turns from φ̇ = 0.1 rad/s on (the bit-stick threshold), and a
/// window whose mean bit speed is exactly 0 counts its whirl as forward (the spin's sign is
/// taken as + there), on the wall and off it.
#[test]
fn turning_roll_threshold_and_the_sign_of_a_still_window() {
    let turning = |phi_dot: f64| {
        let mut w = MetricsWindow::new(4);
        w.push(&at(0.0, 0.0, 0.0, 0.0, phi_dot, true, 0.0, 0.0));
        w.metrics().turning_roll_fraction
    };
    assert_eq!(turning(0.1), 1.0);
    assert_eq!(turning(5.0), 1.0);
    assert_eq!(turning(0.1 - 1e-9), 0.0);
    assert_eq!(turning(-5.0), 0.0);
    // On the wall (the whirl about the hole axis, ψ) ...
    let mut w = MetricsWindow::new(4);
    w.push(&at(0.0, 0.0, 0.0, 0.0, 0.0, true, 0.0, 0.0));
    w.push(&at(36.0, 0.0, 0.0, 0.0, 0.0, true, 0.0, 0.0));
    assert!((w.metrics().whirl_revs - 0.1).abs() < 1e-9, "{}", w.metrics().whirl_revs);
    // ... and off it, about the mean centre: three points 120° apart on a circle, visited
    // counter-clockwise, are two thirds of a turn about their mean (whatever ψ says).
    let mut w = MetricsWindow::new(4);
    for k in 0..3 {
        let a = (120.0 * f64::from(k)).to_radians();
        w.push(&at(0.0, 0.01 * a.cos(), 0.01 * a.sin(), 0.0, 0.0, false, 0.0, 0.0));
    }
    let m = w.metrics();
    assert!((m.whirl_revs - 2.0 / 3.0).abs() < 1e-6, "{m:?}");
}

/// The spin revolutions are the net change of φ between the oldest and the newest sample
/// held, wherever φ starts; the SSI needs a mean bit speed above 1e-9 rad/s (at exactly
/// 1e-9 it is 0).
#[test]
fn spin_from_any_start_and_the_ssi_guard_at_its_threshold() {
    let mut w = MetricsWindow::new(4);
    w.push(&at(0.0, 0.0, 0.0, 5.0, 1.0, false, 0.0, 0.0));
    w.push(&at(0.0, 0.0, 0.0, 5.0 + PI, 1.0, false, 0.0, 0.0));
    assert!((w.metrics().spin_revs - 0.5).abs() < 1e-12, "{}", w.metrics().spin_revs);
    // φ̇ = 0 and 2e-9: the mean is exactly 1e-9 (halving is exact).
    let mut w = MetricsWindow::new(4);
    w.push(&at(0.0, 0.0, 0.0, 0.0, 0.0, false, 0.0, 0.0));
    w.push(&at(0.0, 0.0, 0.0, 0.0, 2e-9, false, 0.0, 0.0));
    assert_eq!(w.metrics().mean_phi_dot, 1e-9);
    assert_eq!(w.metrics().ssi, 0.0);
}
