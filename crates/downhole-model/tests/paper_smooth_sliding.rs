//! MODEL.md 6.2: horizontal well at 150 rpm and 60 kN: no bit stick after the start-up
//! (min φ̇ > 0.5 Ω over the second half) and the span slides on the low side.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::LateralState;

#[test]
fn fast_rotation_and_low_wob_cure_bit_stick_and_slide() {
    let s = common::paper_run(&[("alpha_deg", 90.0), ("rpm", 150.0), ("wob_kn", 60.0)]);
    let m = s.metrics;
    let omega = 150.0 * std::f64::consts::TAU / 60.0;
    assert!(m.min_phi_dot > 0.5 * omega, "no bit stick: {m:?}");
    assert_eq!(m.bit_stick_fraction, 0.0);
    assert!(m.contact_fraction >= 0.9, "on the low side: {m:?}");
    assert!(m.roll_fraction < 0.05, "slides: {m:?}");
    assert!(m.fan_center_deg.abs() < 30.0, "near the low side: {m:?}");
    assert_eq!(s.lateral_state, LateralState::Sliding);
}
