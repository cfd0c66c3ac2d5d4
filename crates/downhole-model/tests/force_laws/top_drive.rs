//! The top drive and the pipe, MODEL.md section 3: `T_motor = kp (Omega − theta_dot) +
//! ki xi` and `T_string = k_tors (theta − phi) + c_tors (theta_dot − phi_dot)`; and the two
//! tunings of section 8 (stiff: the default gains; soft torque: kp = sqrt(k_tors J_pipe),
//! ki = j_td ω_s²).
//!
//! Invariant: the motor pushes toward the set point and integrates the speed error; the pipe
//! is a spring and a damper between the top drive and the BHA. Values worked by hand.

use crate::assert_close;
use downhole_model::{DriveTuning, PIPE_INERTIA, Params, STICK_SLIP_FREQUENCY, TopDrive};
use std::f64::consts::PI;

fn drive() -> TopDrive {
    TopDrive { omega: 2.0 * PI, kp: 5000.0, ki: 1000.0, k_tors: 317.0, c_tors: 5.0 }
}

#[test]
fn the_motor_torque_is_proportional_plus_integral() {
    // Set point 2π rad/s (60 rpm), top drive at 6 rad/s, xi = 0.02 rad:
    // 5000 · (6.283185 − 6) + 1000 · 0.02 = 1415.9265 + 20 = 1435.9265 N·m.
    let t = drive().motor_torque(6.0, 0.02);
    assert_close("T_motor", t, 5000.0 * (2.0 * PI - 6.0) + 20.0, 1e-12);
    assert_close("T_motor, by hand", t, 1_435.926_535_897_93, 1e-12);
    // At the set point only the integral acts; above it the motor brakes.
    assert_close("at Ω", drive().motor_torque(2.0 * PI, 0.5), 500.0, 1e-12);
    assert!(drive().motor_torque(8.0, 0.0) < 0.0);
}

#[test]
fn the_pipe_is_a_torsional_spring_and_damper() {
    // theta = 3.5, phi = 1.25 (twist 2.25 rad); theta_dot = 6, phi_dot = 4.5 (1.5 rad/s):
    // 317 · 2.25 + 5 · 1.5 = 713.25 + 7.5 = 720.75 N·m on the BHA.
    assert_close("T_string", drive().string_torque(1.25, 3.5, 4.5, 6.0), 720.75, 1e-12);
    // Twisted the other way and unwinding: the torque reverses.
    assert_close("reversed", drive().string_torque(3.5, 1.25, 6.0, 4.5), -720.75, 1e-12);
    // Untwisted and turning together: no torque.
    assert_eq!(drive().string_torque(2.0, 2.0, 3.0, 3.0), 0.0);
}

#[test]
fn the_tunings_have_their_names_and_gains() {
    assert_eq!(DriveTuning::Stiff.label(), "stiff");
    assert_eq!(DriveTuning::SoftTorque.label(), "soft torque");
    let p = Params { k_tors: 400.0, j_td: 2000.0, ..Params::default() };
    // Stiff: the MODEL.md defaults, whatever the string.
    assert_eq!(DriveTuning::Stiff.gains(&p), (5000.0, 1000.0));
    // Soft torque: kp = sqrt(400 · 279.8) = sqrt(111 920) = 334.544 N·m·s/rad,
    // ki = 2000 · 1.087² = 2000 · 1.181 569 = 2363.138 N·m/rad.
    let (kp, ki) = DriveTuning::SoftTorque.gains(&p);
    assert_close("soft kp", kp, (400.0 * PIPE_INERTIA).sqrt(), 1e-12);
    assert_close("soft kp, by hand", kp, 334.544_466_401_7, 1e-9);
    assert_close("soft ki", ki, 2000.0 * STICK_SLIP_FREQUENCY * STICK_SLIP_FREQUENCY, 1e-12);
    assert_close("soft ki, by hand", ki, 2363.138, 1e-12);
}

#[test]
fn a_parameter_set_is_recognised_by_its_gains_within_half_a_percent() {
    let p = Params::default();
    assert_eq!(DriveTuning::of(&p), Some(DriveTuning::Stiff));
    let (kp, ki) = DriveTuning::SoftTorque.gains(&p);
    assert_eq!(DriveTuning::of(&Params { kp, ki, ..p }), Some(DriveTuning::SoftTorque));
    // 0.4 % off in either gain: still the tuning; 0.6 % off: custom.
    for (dkp, dki, want) in [
        (1.004, 1.0, Some(DriveTuning::Stiff)),
        (0.996, 1.0, Some(DriveTuning::Stiff)),
        (1.0, 1.004, Some(DriveTuning::Stiff)),
        (1.0, 0.996, Some(DriveTuning::Stiff)),
        (1.006, 1.0, None),
        (0.994, 1.0, None),
        (1.0, 1.006, None),
        (1.0, 0.994, None),
    ] {
        let q = Params { kp: 5000.0 * dkp, ki: 1000.0 * dki, ..p };
        assert_eq!(DriveTuning::of(&q), want, "kp × {dkp}, ki × {dki}");
    }
    // Both gains must match: the stiff kp with another ki is custom.
    assert_eq!(DriveTuning::of(&Params { ki: 2000.0, ..p }), None);
    assert_eq!(DriveTuning::of(&Params { kp: 1234.0, ..p }), None);
}
