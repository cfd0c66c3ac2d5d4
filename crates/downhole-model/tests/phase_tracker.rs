//! The instantaneous motion phase (`PhaseTracker`, rules in `phase.rs`) on synthetic sample
//! sequences, through its public API.
//!
//! Invariant: contact regained after at least 2 ms of flight is an impact for the first
//! 20 ms while the normal force exceeds 1.5 × the quasi-static wall load; on the wall a
//! contact point slipping less than 5 mm/s creeps; a slipping collar whose centre moves back
//! toward the low side at 1 mm/s or more (β·u < 0, u the tangential centre speed) slips
//! back, otherwise it slides.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{MotionPhase, PhaseTracker, Sample, State};

/// Quasi-static wall load of the tracker (N).
const LOAD: f64 = 8000.0;

/// A sample at time `t` (s) on the wall at angle β (degrees from the low side) with normal
/// force `f_n` (0: off the wall), contact slip `slip` (m/s) and tangential centre speed `u`
/// (m/s, positive with increasing β).
fn at(t: f64, beta_deg: f64, f_n: f64, slip: f64, u: f64) -> Sample {
    let beta = beta_deg.to_radians();
    let psi = beta - std::f64::consts::FRAC_PI_2;
    let r = 0.0256;
    let (x, y) = (r * psi.cos(), r * psi.sin());
    // The tangent t = (−y, x)/r: u along it.
    let (vx, vy) = (-u * y / r, u * x / r);
    Sample {
        t,
        state: State { x, y, vx, vy, phi_dot: 3.0, ..State::default() },
        normal_force: f_n,
        slip_velocity: slip,
        r,
        psi,
        beta,
        ..Sample::default()
    }
}

/// The phases of a flight of `flight_s` seconds off the wall (1 ms samples) followed by
/// contact samples with normal forces `forces` (1 ms apart, sliding at 0.1 m/s).
fn land(flight_s: f64, forces: &[f64]) -> Vec<MotionPhase> {
    let mut tr = PhaseTracker::new(LOAD);
    let mut t = 0.0;
    // On the wall first, so the flight has a start.
    assert_eq!(tr.update(&at(t, -10.0, LOAD, 0.1, 0.0)), MotionPhase::Sliding);
    let steps = (flight_s / 1e-3).round() as usize;
    for _ in 0..steps {
        t += 1e-3;
        assert_eq!(tr.update(&at(t, -10.0, 0.0, 0.0, 0.0)), MotionPhase::OffWall);
    }
    forces
        .iter()
        .map(|&f| {
            t += 1e-3;
            tr.update(&at(t, -10.0, f, 0.1, 0.0))
        })
        .collect()
}

#[test]
fn a_force_spike_after_a_flight_is_an_impact() {
    // 5 ms in the air, then 1.6 × the load: impact; 1.4 ×: plain sliding.
    assert_eq!(land(5e-3, &[1.6 * LOAD]), [MotionPhase::Impact]);
    assert_eq!(land(5e-3, &[1.4 * LOAD]), [MotionPhase::Sliding]);
    // The ratio is 1.5: just above and just below.
    assert_eq!(land(5e-3, &[1.51 * LOAD]), [MotionPhase::Impact]);
    assert_eq!(land(5e-3, &[1.49 * LOAD]), [MotionPhase::Sliding]);
    // Exactly 1.5 × the load is not above it.
    assert_eq!(land(5e-3, &[1.5 * LOAD]), [MotionPhase::Sliding]);
}

#[test]
fn an_impact_lasts_while_the_spike_does_within_the_first_20_ms() {
    // The spike decays below 1.5 × load: the impact ends there, and does not come back.
    let phases = land(5e-3, &[3.0 * LOAD, 2.0 * LOAD, 1.2 * LOAD, 2.5 * LOAD]);
    assert_eq!(phases[..3], [MotionPhase::Impact, MotionPhase::Impact, MotionPhase::Sliding]);
    // (Back above the ratio within the hold time: still the same impact.)
    assert_eq!(phases[3], MotionPhase::Impact);
    // A spike held for 30 ms counts as an impact for the first 20 ms only.
    let long = land(5e-3, &[3.0 * LOAD; 30]);
    let impacts = long.iter().filter(|&&p| p == MotionPhase::Impact).count();
    assert!((19..=21).contains(&impacts), "{impacts} impact samples: {long:?}");
    assert_eq!(long[29], MotionPhase::Sliding);
}

#[test]
fn a_touch_after_a_brief_lift_off_is_not_an_impact() {
    // The flight must last at least 2 ms: 1 ms off the wall is chatter, not a flight.
    assert_eq!(land(1e-3, &[3.0 * LOAD]), [MotionPhase::Sliding]);
    assert_eq!(land(3e-3, &[3.0 * LOAD]), [MotionPhase::Impact]);
    // The first contact of a run (never off the wall before) counts as after a long flight.
    let mut tr = PhaseTracker::new(LOAD);
    assert_eq!(tr.update(&at(0.0, 0.0, 3.0 * LOAD, 0.1, 0.0)), MotionPhase::Impact);
}

#[test]
fn the_reference_load_is_floored_at_one_newton() {
    // A vertical well has no gravity load: the tracker still needs a scale (1 N).
    let mut tr = PhaseTracker::new(0.0);
    assert_eq!(tr.update(&at(0.0, 0.0, 1.6, 0.1, 0.0)), MotionPhase::Impact);
    let mut tr = PhaseTracker::new(0.0);
    assert_eq!(tr.update(&at(0.0, 0.0, 1.4, 0.1, 0.0)), MotionPhase::Sliding);
}

#[test]
fn rolling_without_slip_is_creeping() {
    let mut tr = PhaseTracker::new(LOAD);
    tr.update(&at(0.0, -20.0, LOAD, 0.1, 0.0));
    for slip in [0.0, 4.9e-3, -4.9e-3] {
        assert_eq!(tr.update(&at(0.01, -20.0, LOAD, slip, 0.002)), MotionPhase::Creeping, "{slip}");
    }
    assert_ne!(tr.update(&at(0.02, -20.0, LOAD, 5.1e-3, 0.0)), MotionPhase::Creeping);
    assert_ne!(tr.update(&at(0.03, -20.0, LOAD, -5.1e-3, 0.0)), MotionPhase::Creeping);
    // The threshold itself is slipping (|v_slip| < 5 mm/s creeps), as in the window metrics.
    assert_eq!(tr.update(&at(0.04, -20.0, LOAD, 5e-3, 0.0)), MotionPhase::Sliding);
    assert_eq!(tr.update(&at(0.05, -20.0, LOAD, -5e-3, 0.0)), MotionPhase::Sliding);
}

#[test]
fn slipping_back_toward_the_low_side_needs_at_least_1_mm_per_s() {
    let phase = |beta: f64, u: f64| {
        let mut tr = PhaseTracker::new(LOAD);
        tr.update(&at(0.0, beta, LOAD, 0.1, 0.0));
        tr.update(&at(0.001, beta, LOAD, 0.1, u))
    };
    // Up the wall on the rolling side (β = −20°), the centre moving back toward β = 0.
    assert_eq!(phase(-20.0, 1.2e-3), MotionPhase::SlippingBack);
    assert_eq!(phase(-20.0, 0.8e-3), MotionPhase::Sliding, "slower than 1 mm/s: sliding");
    assert_eq!(phase(-20.0, 0.1), MotionPhase::SlippingBack);
    // Moving further up the wall: sliding.
    assert_eq!(phase(-20.0, -0.1), MotionPhase::Sliding);
    // The other side of the low side: back toward β = 0 is u < 0.
    assert_eq!(phase(25.0, -1.2e-3), MotionPhase::SlippingBack);
    assert_eq!(phase(25.0, -0.8e-3), MotionPhase::Sliding);
    assert_eq!(phase(25.0, 1.2e-3), MotionPhase::Sliding);
    // At the low side itself (β = 0) there is no "back": sliding either way.
    assert_eq!(phase(0.0, 0.1), MotionPhase::Sliding);
    assert_eq!(phase(0.0, -0.1), MotionPhase::Sliding);
}

/// The 20 ms of an impact count from the contact's start, at any time of the run: a contact
/// landing at t = 10 s whose spike dips and comes back within 20 ms is still the impact.
#[test]
fn the_hold_time_counts_from_the_contact_start_late_in_a_run() {
    let mut tr = PhaseTracker::new(LOAD);
    assert_eq!(tr.update(&at(9.99, 0.0, LOAD, 0.1, 0.0)), MotionPhase::Sliding);
    assert_eq!(tr.update(&at(9.995, 0.0, 0.0, 0.0, 0.0)), MotionPhase::OffWall);
    assert_eq!(tr.update(&at(10.0, 0.0, 3.0 * LOAD, 0.1, 0.0)), MotionPhase::Impact);
    assert_eq!(tr.update(&at(10.005, 0.0, LOAD, 0.1, 0.0)), MotionPhase::Sliding);
    assert_eq!(
        tr.update(&at(10.01, 0.0, 3.0 * LOAD, 0.1, 0.0)),
        MotionPhase::Impact,
        "within 20 ms"
    );
    assert_eq!(
        tr.update(&at(10.03, 0.0, 3.0 * LOAD, 0.1, 0.0)),
        MotionPhase::Sliding,
        "past 20 ms"
    );
}

#[test]
fn off_the_wall_is_off_the_wall() {
    let mut tr = PhaseTracker::new(LOAD);
    assert_eq!(tr.update(&at(0.0, 30.0, 0.0, 0.3, 0.5)), MotionPhase::OffWall);
}

/// `reset` forgets the contact history (the next contact is a first contact again, an impact
/// if it spikes, even right after another contact) and keeps the reference load;
/// `set_reference_load` changes the spike scale (floored at 1 N) and keeps the history (a
/// contact already going on is not a new impact).
#[test]
fn reset_forgets_the_history_and_a_new_reference_load_keeps_it() {
    let mut tr = PhaseTracker::new(LOAD);
    assert_eq!(tr.update(&at(0.0, 0.0, LOAD, 0.1, 0.0)), MotionPhase::Sliding);
    // 25 ms into the contact: past the hold time, a spike is no impact ...
    assert_eq!(tr.update(&at(0.025, 0.0, 3.0 * LOAD, 0.1, 0.0)), MotionPhase::Sliding);
    tr.reset();
    // ... but after a reset the same contact is a first contact, and the spike an impact.
    assert_eq!(tr.update(&at(0.026, 0.0, 3.0 * LOAD, 0.1, 0.0)), MotionPhase::Impact);
    tr.reset();
    assert_eq!(tr.update(&at(0.027, 0.0, 1.4 * LOAD, 0.1, 0.0)), MotionPhase::Sliding, "load kept");

    // A new reference load: the same force is a spike over 1 kN, not over 8 kN.
    let mut tr = PhaseTracker::new(LOAD);
    tr.set_reference_load(1000.0);
    assert_eq!(tr.update(&at(0.0, 0.0, 1600.0, 0.1, 0.0)), MotionPhase::Impact);
    // Changed during the impact: the impact goes on against the new scale ...
    tr.set_reference_load(2000.0);
    assert_eq!(tr.update(&at(0.001, 0.0, 1600.0, 0.1, 0.0)), MotionPhase::Sliding);
    assert_eq!(tr.update(&at(0.002, 0.0, 3100.0, 0.1, 0.0)), MotionPhase::Impact, "same impact");
    // ... and the contact is not restarted by the change.
    tr.set_reference_load(1000.0);
    assert_eq!(tr.update(&at(0.03, 0.0, 3000.0, 0.1, 0.0)), MotionPhase::Sliding, "past 20 ms");
    // Floored at 1 N.
    let mut tr = PhaseTracker::new(LOAD);
    tr.set_reference_load(0.0);
    assert_eq!(tr.update(&at(0.0, 0.0, 1.6, 0.1, 0.0)), MotionPhase::Impact);
    let mut tr = PhaseTracker::new(LOAD);
    tr.set_reference_load(-5.0);
    assert_eq!(tr.update(&at(0.0, 0.0, 1.4, 0.1, 0.0)), MotionPhase::Sliding);
}

/// Once the 20 ms of an impact are over, the contact stays a plain contact even if the force
/// spikes again, until the collar leaves the wall for 2 ms and lands again.
#[test]
fn after_the_hold_time_a_spike_is_not_an_impact_until_the_next_flight() {
    let mut tr = PhaseTracker::new(LOAD);
    assert_eq!(tr.update(&at(0.0, 0.0, 3.0 * LOAD, 0.1, 0.0)), MotionPhase::Impact);
    assert_eq!(tr.update(&at(0.021, 0.0, LOAD, 0.1, 0.0)), MotionPhase::Sliding);
    assert_eq!(tr.update(&at(0.022, 0.0, 3.0 * LOAD, 0.1, 0.0)), MotionPhase::Sliding);
    assert_eq!(tr.update(&at(0.023, 0.0, 0.0, 0.0, 0.0)), MotionPhase::OffWall);
    assert_eq!(
        tr.update(&at(0.026, 0.0, 3.0 * LOAD, 0.1, 0.0)),
        MotionPhase::Impact,
        "3 ms flight"
    );
}

/// At the hole centre (r = 0) there is no tangent: the centre does not move back, so a
/// slipping contact there slides.
#[test]
fn at_the_centre_a_slipping_contact_slides() {
    let mut tr = PhaseTracker::new(LOAD);
    let mut s = at(0.0, -30.0, LOAD, 0.1, 0.5);
    s.r = 0.0;
    assert_eq!(tr.update(&s), MotionPhase::Sliding);
}
