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
