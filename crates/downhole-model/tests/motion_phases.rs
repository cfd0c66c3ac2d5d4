//! The instantaneous motion phase follows the cycle the source paper describes: on the
//! horizontal preset, within 30 s, the collar creeps up the wall, slips back, and slides or
//! impacts; in a vertical well it stays off the wall.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{MotionPhase, PhaseTracker, Simulation, preset};

fn phase_counts(params: downhole_model::Params, seconds: f64) -> [u64; MotionPhase::COUNT] {
    phase_counts_after(params, 0.0, seconds)
}

/// Phase counts of 1 ms samples from `skip_s` to `seconds`, with the tracker the recorder
/// uses ([`PhaseTracker::for_model`]).
fn phase_counts_after(
    params: downhole_model::Params,
    skip_s: f64,
    seconds: f64,
) -> [u64; MotionPhase::COUNT] {
    let steps_per_ms = (1e-3 / params.dt).round() as u64;
    let mut sim = Simulation::new(params).unwrap();
    let mut tracker = PhaseTracker::for_model(&sim.model().derived);
    let mut counts = [0u64; MotionPhase::COUNT];
    for k in 0..(seconds * 1000.0) as u64 {
        sim.step_n(steps_per_ms).unwrap();
        let phase = tracker.update(&sim.sample());
        if k as f64 >= skip_s * 1000.0 {
            counts[phase.index()] += 1;
        }
    }
    counts
}

/// Rolling round the wall at metres per second is not creep: once the `backward_whirl`
/// preset whirls (second half of 10 s), its samples without slip are rolling, and hardly
/// any creeping; the slow creep of the horizontal preset's stick phase stays creeping.
#[test]
fn a_backward_whirl_rolls_round_the_wall_it_does_not_creep() {
    let c = phase_counts_after(preset("backward_whirl").unwrap().params(), 5.0, 10.0);
    let n = |p: MotionPhase| c[p.index()];
    assert!(n(MotionPhase::Rolling) > 4_000, "{c:?}");
    assert!(n(MotionPhase::Creeping) < n(MotionPhase::Rolling) / 20, "{c:?}");
    let h = phase_counts(preset("horizontal").unwrap().params(), 20.0);
    assert!(h[MotionPhase::Creeping.index()] > 5_000, "{h:?}");
}

/// A vertical well has no low side: a collar rubbing round it (`swirl_whirl`, on the wall
/// most of the time) never "slips back" to one.
#[test]
fn a_vertical_well_has_no_slipping_back() {
    let p = preset("swirl_whirl").unwrap().params();
    assert!(p.alpha_deg < downhole_model::LOW_SIDE_MIN_INCLINATION_DEG);
    let c = phase_counts(p, 30.0);
    assert!(c[MotionPhase::Sliding.index()] > 1_000, "it does rub the wall: {c:?}");
    assert_eq!(c[MotionPhase::SlippingBack.index()], 0, "{c:?}");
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

/// The order of the stick-slip cycle that the screen tells: while the bit is stuck the
/// collar creeps up the wall without slip (β moving toward the rolling side, β < 0; the fall
/// back comes at the restick, when the collar slips), and
/// while the bit spins faster than the set speed its surface slips over the wall. Horizontal
/// preset, second half of 30 s.
#[test]
fn the_collar_creeps_while_the_bit_is_stuck_and_slips_while_it_spins() {
    let p = preset("horizontal").unwrap().params();
    let omega = p.rpm * core::f64::consts::TAU / 60.0;
    let mut sim = Simulation::new(p).unwrap();
    let mut tracker = PhaseTracker::for_model(&sim.model().derived);
    let (mut stuck, mut stuck_creeping, mut stuck_dbeta) = (0u32, 0u32, 0.0);
    let (mut fast, mut fast_slipping) = (0u32, 0u32);
    let mut last_beta: Option<f64> = None;
    for k in 0..30_000 {
        sim.step_n(10).unwrap();
        let s = sim.sample();
        let phase = tracker.update(&s);
        let beta = last_beta.replace(s.beta);
        if k < 15_000 || !s.in_contact() {
            continue;
        }
        if s.state.phi_dot < downhole_model::BIT_STICK_THRESHOLD {
            stuck += 1;
            if phase == MotionPhase::Creeping {
                stuck_creeping += 1;
                stuck_dbeta += beta.map_or(0.0, |b| s.beta - b);
            }
        } else if s.state.phi_dot > omega {
            fast += 1;
            let slipping = matches!(phase, MotionPhase::Sliding | MotionPhase::SlippingBack);
            fast_slipping += u32::from(slipping);
        }
    }
    assert!(stuck > 3_000 && fast > 3_000, "stuck {stuck}, fast {fast}");
    assert!(f64::from(stuck_creeping) > 0.9 * f64::from(stuck), "{stuck_creeping} of {stuck}");
    assert!(stuck_dbeta < -1e-3, "the creep goes up the β < 0 wall: Δβ {stuck_dbeta} rad");
    assert!(f64::from(fast_slipping) > 0.9 * f64::from(fast), "{fast_slipping} of {fast}");
}
