//! What happens to every sample a run keeps (`record.rs`): the health check, the wall wear,
//! and the `Recorder` that strings them together with the phase tracker and the window.
//!
//! Invariants: a sample is healthy when its state is finite and it is no deeper in the wall
//! than the clearance (at the clearance is still healthy); the wear of a sample is its
//! friction power `|F_f| |v_slip|` times the interval, in the 10° sector of its whirl angle;
//! the recorder counts each sample's weight in its phase, feeds the window only when asked,
//! tracks the deepest penetration, follows a live model change and forgets on reset.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{
    Model, MotionPhase, Params, Recorder, Sample, State, WEAR_SECTORS, WallWear, health_check,
};
use std::f64::consts::PI;

fn deep(penetration: f64) -> Sample {
    Sample { penetration, ..Sample::default() }
}

#[test]
fn healthy_means_finite_and_no_deeper_than_the_clearance() {
    let clearance = 0.0254;
    assert_eq!(health_check(&deep(-0.01), clearance), Ok(()));
    assert_eq!(health_check(&deep(0.02), clearance), Ok(()));
    assert_eq!(health_check(&deep(clearance), clearance), Ok(()), "at the clearance: healthy");
    let e = health_check(&deep(clearance * (1.0 + 1e-12)), clearance).unwrap_err();
    assert!(e.contains("penetrated") && e.contains("k_wall"), "{e}");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let s = Sample { state: State { vy: bad, ..State::default() }, ..Sample::default() };
        let e = health_check(&s, clearance).unwrap_err();
        assert!(e.contains("non-finite") && e.contains("dt"), "{e}");
    }
}

/// A sliding contact sample at whirl angle ψ (degrees).
fn rubbing(psi_deg: f64, friction_force: f64, slip_velocity: f64) -> Sample {
    Sample { psi: psi_deg.to_radians(), friction_force, slip_velocity, ..Sample::default() }
}

#[test]
fn wear_is_friction_power_times_time_in_the_sector_of_the_contact() {
    assert_eq!(WEAR_SECTORS, 36);
    // Sector i covers ψ from i · 10° − 180°: ψ = −175° is sector 0, −90° sector 9, 0° sector
    // 18, 175° sector 35, and ψ = 180° (atan2's upper end) the last one too.
    for (psi, sector) in
        [(-175.0, 0), (-90.0, 9), (-85.0, 9), (0.0, 18), (5.0, 18), (175.0, 35), (180.0, 35)]
    {
        let mut w = WallWear::default();
        // 2 000 N of friction slipping at −0.3 m/s for 2 ms: 2000 · 0.3 · 0.002 = 1.2 J.
        w.add(&rubbing(psi, 2000.0, -0.3), 2e-3);
        let s = w.sectors();
        assert!((s[sector] - 1.2).abs() < 1e-12, "ψ = {psi}°: {:?}", s);
        assert_eq!(s.iter().filter(|&&x| x != 0.0).count(), 1, "ψ = {psi}°: one sector");
    }
    // It accumulates.
    let mut w = WallWear::default();
    w.add(&rubbing(-90.0, 1000.0, 0.5), 1e-3);
    w.add(&rubbing(-90.0, 3000.0, 0.1), 1e-3);
    assert!((w.sectors()[9] - (0.5 + 0.3)).abs() < 1e-12);
    w.clear();
    assert_eq!(w, WallWear::default());
}

#[test]
fn no_friction_or_no_time_no_wear() {
    let mut w = WallWear::default();
    w.add(&rubbing(10.0, 0.0, 0.5), 1e-3);
    w.add(&rubbing(10.0, 500.0, 0.5), 0.0);
    // An interval that runs backward (a clock reset) adds nothing either.
    w.add(&rubbing(10.0, 500.0, 0.5), -1e-3);
    assert_eq!(w.sectors(), &[0.0; WEAR_SECTORS]);
}

/// The default model, a 10-sample recorder and a sample on the low side, 1 mm into the wall,
/// sliding (φ̇ = 5 rad/s).
fn setup() -> (Model, Recorder, State) {
    let model = Model::new(&Params::default());
    let r = Recorder::new(&model, 10);
    let low = State { y: -(model.derived.clearance + 1e-3), phi_dot: 5.0, ..State::default() };
    (model, r, low)
}

#[test]
fn each_sample_counts_its_weight_in_its_phase_and_feeds_the_window_when_asked() {
    let (model, mut r, low) = setup();
    assert_eq!(r.phase(), MotionPhase::OffWall);
    assert_eq!(r.max_penetration(), f64::NEG_INFINITY);
    let off = State::default();
    r.record(&model.observe(0.000, &off), 7, true).unwrap();
    r.record(&model.observe(0.001, &off), 7, false).unwrap();
    let phase = r.record(&model.observe(0.002, &low), 3, true).unwrap();
    assert_eq!(r.phase(), phase);
    assert_ne!(phase, MotionPhase::OffWall);
    let counts = r.phase_counts();
    assert_eq!(counts[MotionPhase::OffWall.index()], 14);
    assert_eq!(counts[phase.index()], 3);
    assert_eq!(counts.iter().sum::<u64>(), 17);
    // Two of the three went into the window.
    assert_eq!(r.window().len(), 2);
    assert_eq!(r.metrics(), r.window().metrics());
    assert!((r.metrics().contact_fraction - 0.5).abs() < 1e-12);
    assert!((r.max_penetration() - 1e-3).abs() < 1e-12);
}

#[test]
fn wear_covers_the_interval_since_the_previous_sample() {
    let (model, mut r, low) = setup();
    let s0 = model.observe(0.010, &low);
    r.record(&s0, 1, true).unwrap();
    assert_eq!(r.wear().sectors(), &[0.0; WEAR_SECTORS], "the first sample has no interval");
    r.record(&model.observe(0.013, &low), 1, true).unwrap();
    // 3 ms of the low-side contact's friction power, in sector 9 (ψ = −90°).
    let want = s0.friction_force * s0.slip_velocity.abs() * 3e-3;
    assert!(want > 0.0);
    assert!((r.wear().sectors()[9] - want).abs() < 1e-9 * want, "{:?}", r.wear());
    r.clear_wear();
    assert_eq!(r.wear().sectors(), &[0.0; WEAR_SECTORS]);
    assert_eq!(r.window().len(), 2, "clearing the wear keeps the rest");
}

#[test]
fn an_unhealthy_sample_is_reported_and_a_non_finite_one_is_not_counted() {
    let (model, mut r, _) = setup();
    let nan = model.observe(0.0, &State { x: f64::NAN, ..State::default() });
    assert!(r.record(&nan, 5, true).unwrap_err().contains("non-finite"));
    assert_eq!((r.phase_counts(), r.window().len()), ([0; MotionPhase::COUNT], 0));
    let too_deep = State { y: -3.0 * model.derived.clearance, ..State::default() };
    let e = r.record(&model.observe(0.0, &too_deep), 5, true).unwrap_err();
    assert!(e.contains("penetrated"), "{e}");
    // Recorded, then reported.
    assert_eq!(r.phase_counts().iter().sum::<u64>(), 5);
    assert!((r.max_penetration() - 2.0 * model.derived.clearance).abs() < 1e-12);
}

#[test]
fn a_live_model_change_moves_the_health_check_the_tracker_and_the_window_scales() {
    let (model, mut r, _) = setup();
    // 30 mm into a 25.4 mm clearance: unhealthy; the same depth in a 42 mm clearance is not.
    let sample = Sample { t: 0.0, penetration: 0.030, ..Sample::default() };
    assert!(r.record(&sample, 1, false).is_err());
    let wide =
        Model::new(&Params { hole_d: 0.25, rpm: 120.0, alpha_deg: 0.0, ..Params::default() });
    r.set_model(&wide);
    assert!(r.record(&Sample { t: 0.001, ..sample }, 1, false).is_ok());
    // The window now reports the new set point, 120 rpm = 4π rad/s.
    r.record(&Sample { t: 0.002, ..sample }, 1, true).unwrap();
    assert!((r.metrics().set_speed - 4.0 * PI).abs() < 1e-12, "{}", r.metrics().set_speed);
    assert!((model.derived.omega - 2.0 * PI).abs() < 1e-12);
    // Vertical: the tracker's reference load is floored at 1 N, so 2 N after a long flight
    // is an impact (with the horizontal load, 8.7 kN, it would not be).
    let touch =
        Sample { t: 1.0, normal_force: 2.0, slip_velocity: 0.1, r: 0.043, ..Sample::default() };
    assert_eq!(r.record(&touch, 1, false).unwrap(), MotionPhase::Impact);
    let (_, mut horizontal, _) = setup();
    assert_ne!(horizontal.record(&touch, 1, false).unwrap(), MotionPhase::Impact);
}

#[test]
fn the_window_is_replaced_only_when_its_size_changes() {
    let (model, mut r, low) = setup();
    r.record(&model.observe(0.0, &low), 1, true).unwrap();
    r.resize_window(10);
    assert_eq!((r.window().capacity(), r.window().len()), (10, 1), "same size: kept");
    r.resize_window(50);
    assert_eq!((r.window().capacity(), r.window().len()), (50, 0), "new size: a new window");
    // The new window keeps the model's scales (clearance and set point).
    r.record(&model.observe(0.001, &low), 1, true).unwrap();
    assert!((r.metrics().set_speed - model.derived.omega).abs() < 1e-12);
}

#[test]
fn reset_forgets_everything_recorded() {
    let (model, mut r, low) = setup();
    for k in 0..5 {
        r.record(&model.observe(f64::from(k) * 1e-3, &low), 2, true).unwrap();
    }
    assert!(r.wear().sectors()[9] > 0.0);
    r.reset();
    assert_eq!(r.phase(), MotionPhase::OffWall);
    assert_eq!(r.phase_counts(), [0; MotionPhase::COUNT]);
    assert_eq!(r.max_penetration(), f64::NEG_INFINITY);
    assert_eq!(r.wear().sectors(), &[0.0; WEAR_SECTORS]);
    assert!(r.window().is_empty());
    // The clock is forgotten too: the next sample, whatever its time, adds no wear.
    r.record(&model.observe(9.0, &low), 1, true).unwrap();
    assert_eq!(r.wear().sectors(), &[0.0; WEAR_SECTORS]);
}
