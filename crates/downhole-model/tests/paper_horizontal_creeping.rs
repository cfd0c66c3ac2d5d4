//! MODEL.md 6.1: horizontal well, 60 rpm, 100 kN. The span stays on the low side, creeps up
//! the wall toward the rolling side (β < 0) and falls back over a fan of a few tens of
//! degrees, with wall stick, and the bit stick-slips.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{LateralState, TorsionalState};

#[test]
fn horizontal_section_creeps_in_a_fan_with_wall_stick_and_bit_stick_slip() {
    let s = common::paper_run(&[("alpha_deg", 90.0), ("rpm", 60.0), ("wob_kn", 100.0)]);
    let m = s.metrics;
    assert!(m.contact_fraction >= 0.9, "stays on the wall: {m:?}");
    assert!((15.0..=60.0).contains(&m.fan_span_deg), "fan of a few tens of degrees: {m:?}");
    assert!(m.fan_center_deg < 0.0, "fan on the rolling side: {m:?}");
    assert!((0.05..=0.95).contains(&m.roll_fraction), "wall stick: {m:?}");
    assert!(m.bit_stick_fraction > 0.0, "bit sticks: {m:?}");
    assert_eq!(s.torsional_state, TorsionalState::BitStickSlip);
    assert_eq!(s.lateral_state, LateralState::StickSlip);
}
