//! The instantaneous motion phase follows the cycle the source paper describes: on the
//! horizontal preset, within 30 s, the collar creeps up the wall, slips back, and slides or
//! impacts; in a vertical well it stays off the wall.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{MotionPhase, PhaseTracker, Simulation, preset};

fn phase_counts(params: downhole_model::Params, seconds: f64) -> [u64; MotionPhase::COUNT] {
    let mut sim = Simulation::new(params).unwrap();
    let mut tracker = PhaseTracker::new(sim.model().derived.gravity_load);
    let mut counts = [0u64; MotionPhase::COUNT];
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

/// With the drive stopped, the collar lies on the low side without turning: it does not slip,
/// and it does not roll either, so it is resting, never creeping (rolling needs turning).
#[test]
fn a_stopped_collar_on_the_wall_is_resting_not_creeping() {
    let mut p = preset("horizontal").unwrap().params();
    p.rpm = 0.0;
    let c = phase_counts(p, 5.0);
    let n = |p: MotionPhase| c[p.index()];
    assert_eq!(n(MotionPhase::Creeping), 0, "nothing turns, nothing creeps: {c:?}");
    assert!(n(MotionPhase::Resting) > 4_500, "on the wall, still: {c:?}");
}

/// The creep of stick-slip is rolling along the wall, however slowly (0.5–1 mm/s while the
/// bit sticks): on the horizontal preset the collar rests only in the first second, on the
/// low side before the drive's torque reaches it, and a resting sample neither turns nor
/// moves.
#[test]
fn while_rolling_without_slip_the_collar_creeps() {
    let mut sim = Simulation::new(preset("horizontal").unwrap().params()).unwrap();
    let mut tracker = PhaseTracker::new(sim.model().derived.gravity_load);
    let (mut creeping, mut resting) = (0, 0);
    for _ in 0..20_000 {
        sim.step_n(10).unwrap();
        let s = sim.sample();
        let u = (s.state.vy * s.state.x - s.state.vx * s.state.y) / s.r.max(1e-12);
        match tracker.update(&s) {
            MotionPhase::Creeping => creeping += 1,
            MotionPhase::Resting => {
                assert!(
                    s.state.phi_dot.abs() < downhole_model::RESTING_MAX_SPIN,
                    "resting at {s:?}"
                );
                assert!(u.abs() < downhole_model::CREEP_MIN_SPEED, "resting while moving: {s:?}");
                assert!(s.t < 1.0, "resting after the start, at {s:?}");
                resting += 1;
            }
            _ => {}
        }
    }
    assert!(creeping > 5_000, "the stick phases creep: {creeping}");
    assert!(resting < 1_000, "resting {resting}");
}
