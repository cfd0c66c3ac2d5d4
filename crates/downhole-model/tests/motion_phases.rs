//! The instantaneous motion phase follows the cycle the source paper describes: on the
//! horizontal preset, within 30 s, the collar creeps up the wall, slips back, and slides or
//! impacts; in a vertical well it stays off the wall.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{MotionPhase, PhaseTracker, Simulation, preset};

fn phase_counts(params: downhole_model::Params, seconds: f64) -> [u64; 5] {
    let mut sim = Simulation::new(params).unwrap();
    let mut tracker = PhaseTracker::new(sim.model().derived.gravity_load);
    let mut counts = [0u64; 5];
    for _ in 0..(seconds * 1000.0) as u64 {
        sim.step_n(10).unwrap();
        counts[tracker.update(&sim.sample()).index()] += 1;
    }
    counts
}

#[test]
fn horizontal_preset_shows_creeping_slipping_back_and_sliding_or_impact() {
    let c = phase_counts(preset("horizontal").unwrap().params(), 30.0);
    let n = |p: MotionPhase| c[p.index()];
    assert!(n(MotionPhase::Creeping) > 100, "{c:?}");
    assert!(n(MotionPhase::SlippingBack) > 100, "{c:?}");
    assert!(n(MotionPhase::Sliding) + n(MotionPhase::Impact) > 10, "{c:?}");
    assert!(n(MotionPhase::Impact) > 0, "the start-up drop is an impact: {c:?}");
}

#[test]
fn vertical_preset_stays_off_the_wall() {
    let c = phase_counts(preset("vertical").unwrap().params(), 10.0);
    assert_eq!(c[MotionPhase::OffWall.index()], 10_000, "{c:?}");
}
