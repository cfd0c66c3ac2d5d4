//! Settled runs ([`BatchRun::with_settle`]): each kind of settled state on a case that shows
//! it, the same states as the run to full length, and a trajectory that settling never
//! changes.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;

use common::params;
use downhole_model::settle::{WindowStats, cycles_agree, windows_agree};
use downhole_model::{
    BatchRun, Integrator, LateralState, Metrics, RunSummary, SettleKind, TorsionalState,
};

const ADAPTIVE: Integrator = Integrator::Adaptive { rtol: 1e-6 };

fn summary(p: &[(&str, f64)], duration: f64, settle: bool) -> RunSummary {
    BatchRun::summary_only(&params(p), duration, ADAPTIVE)
        .unwrap()
        .with_settle(settle)
        .finish(|_| {})
        .unwrap()
}

fn states(s: &RunSummary) -> (LateralState, TorsionalState) {
    (s.lateral_state, s.torsional_state)
}

/// Nothing turns (0 rpm, horizontal): the collar drops onto the low side and stays there, so
/// two steady windows agree within a few seconds, with the states of the full run.
#[test]
fn a_still_collar_settles_in_steady_windows() {
    let p = [("rpm", 0.0)];
    let full = summary(&p, 20.0, false);
    let settled = summary(&p, 20.0, true);
    let st = settled.settled.expect("settled");
    assert_eq!(st.kind, SettleKind::Steady);
    assert!(st.t <= 5.0 && settled.duration_s <= 5.0 + 1e-9, "{st:?}");
    assert!(settled.steps < full.steps && settled.rhs_evaluations < full.rhs_evaluations / 3);
    assert_eq!(states(&settled), states(&full));
    assert_eq!(states(&full), (LateralState::AtRest, TorsionalState::AtRest));
    assert!(full.settled.is_none(), "settling is off by default");
}

/// At 10 rpm the pipe winds up for about 30 s before the bit breaks free: a 20 s run is
/// stuck to its end and settles early, a 60 s run (the bit breaks free at about 30 s) must
/// not stop while the bit is stuck.
#[test]
fn a_stuck_bit_settles_only_when_it_cannot_break_free_before_the_end() {
    let p = [("rpm", 10.0)];
    let full = summary(&p, 20.0, false);
    let settled = summary(&p, 20.0, true);
    let st = settled.settled.expect("settled");
    let SettleKind::StuckToEnd { breakout_after_s } = st.kind else {
        panic!("not stuck to the end: {st:?}");
    };
    assert!(breakout_after_s > 20.0 && st.t <= 5.0, "{st:?}");
    assert_eq!(states(&settled), states(&full));
    assert_eq!(states(&full), (LateralState::AtRest, TorsionalState::BitStickSlip));
    let long = summary(&p, 60.0, true);
    assert!(
        !matches!(long.settled.map(|s| s.kind), Some(SettleKind::StuckToEnd { .. })),
        "{:?}",
        long.settled
    );
    assert!(long.settled.is_none_or(|s| s.t > 30.0), "{:?}", long.settled);
    assert_eq!(states(&long), states(&summary(&p, 60.0, false)));
}

/// The default horizontal case sticks and slips with a 5.8 s limit cycle: two consecutive
/// cycles agree and the run stops before its end, with the states of the full run.
#[test]
fn stick_slip_settles_on_its_limit_cycle() {
    let p = [("rpm", 80.0)];
    let full = summary(&p, 20.0, false);
    let settled = summary(&p, 20.0, true);
    let st = settled.settled.expect("settled");
    let SettleKind::Periodic { period_s } = st.kind else { panic!("not periodic: {st:?}") };
    assert!((5.0..6.5).contains(&period_s), "{st:?}");
    assert!(st.t < 19.0, "{st:?}");
    assert_eq!(states(&settled), states(&full));
    assert_eq!(states(&full), (LateralState::StickSlip, TorsionalState::BitStickSlip));
}

/// A decaying torsional oscillation (sliding at 120 rpm: the start-up breakout rings the
/// pipe's torsional mode, period about 5 s, each swing about 0.6 of the one before) settles
/// as converging once the classifier's window holds its last peak and trough: before the
/// end, after a steady window of the window, with the full run's states. The SSI bounds it
/// stopped on hold the full run's SSI, and the run's own window so far is what it reports.
#[test]
fn a_decaying_oscillation_settles_once_the_window_holds_its_last_peak_and_trough() {
    let p = [("rpm", 120.0)];
    let full = summary(&p, 20.0, false);
    let settled = summary(&p, 20.0, true);
    let st = settled.settled.expect("settled");
    let SettleKind::Converging { ssi_bounds: (lo, hi) } = st.kind else {
        panic!("not converging: {st:?}");
    };
    assert!(st.t > 11.0 && st.t < 17.0, "{st:?}");
    assert_eq!(states(&settled), states(&full));
    assert_eq!(states(&full), (LateralState::Sliding, TorsionalState::TorsionalOscillation));
    assert!(lo <= full.metrics.ssi && full.metrics.ssi <= hi, "{lo} {} {hi}", full.metrics.ssi);
    assert!(lo >= downhole_model::SSI_SMOOTH, "both bounds above the threshold: {lo}");
    // The window reported is the run's own second half so far (10 s to the stop).
    let reported_s = settled.metrics.samples as f64 * 1e-3;
    assert!((reported_s - (st.t - 10.0)).abs() < 0.01, "{reported_s} s for a stop at {}", st.t);
    assert!(
        settled.rhs_evaluations < full.rhs_evaluations * 9 / 10,
        "{} {}",
        settled.rhs_evaluations,
        full.rhs_evaluations
    );
}

/// A stick-slip limit cycle does not decay: it never settles as converging, whatever its
/// length (it settles as periodic or runs to full length).
#[test]
fn a_limit_cycle_never_settles_as_converging() {
    for rpm in [40.0, 60.0, 90.0] {
        let s = summary(&[("rpm", rpm)], 20.0, true);
        assert_eq!(s.torsional_state, TorsionalState::BitStickSlip, "{rpm} rpm");
        let kind = s.settled.map(|st| st.kind);
        assert!(!matches!(kind, Some(SettleKind::Converging { .. })), "{rpm} rpm: {kind:?}");
    }
}

/// Past the swirl's whirl threshold the centred collar is unstable: in a vertical well with
/// swirl 0.5 at 220 rpm and 120 kN the orbit looks steady at 0.25 clearances at 14 s, then
/// grows into a forward whirl (0.30 over the window). The converging test is not used there,
/// and the settled run keeps the full run's whirl.
#[test]
fn a_whirl_growing_under_swirl_is_not_taken_for_pure_rotation() {
    let p = [("alpha_deg", 0.0), ("fluid_swirl", 0.5), ("rpm", 220.0), ("wob_kn", 120.0)];
    let full = summary(&p, 20.0, false);
    let settled = summary(&p, 20.0, true);
    assert_eq!(full.lateral_state, LateralState::ForwardWhirl);
    assert_eq!(states(&settled), states(&full), "{:?}", settled.settled);
    let kind = settled.settled.map(|st| st.kind);
    assert!(!matches!(kind, Some(SettleKind::Converging { .. })), "{kind:?}");
}

/// Invariant: settling only reads samples. The rows of a settled run are the first rows of
/// the full run, bit for bit.
#[test]
fn settling_never_changes_the_trajectory() {
    let p = params(&[("rpm", 0.0)]);
    let rows = |settle: bool| {
        let mut rows = Vec::new();
        BatchRun::new(&p, 20.0, 100, ADAPTIVE)
            .unwrap()
            .with_settle(settle)
            .finish(|s| rows.push(s.trace_row().map(f64::to_bits)))
            .unwrap();
        rows
    };
    let (full, settled) = (rows(false), rows(true));
    assert!(settled.len() > 10 && settled.len() < full.len() / 2, "{}", settled.len());
    assert_eq!(full[..settled.len()], settled[..]);
}

fn window(contact: f64, torque: f64) -> WindowStats {
    let metrics = Metrics {
        samples: 1000,
        contact_fraction: contact,
        roll_fraction: 0.5,
        fan_span_deg: 30.0,
        mean_phi_dot: 6.0,
        min_phi_dot: 0.0,
        max_phi_dot: 16.0,
        bit_stick_fraction: 0.3,
        ssi: 1.3,
        orbit_mean: 0.1,
        spin_revs: 5.0,
        set_speed: 6.0,
        ..Metrics::default()
    };
    WindowStats { metrics, mean_string_torque: torque, duration_s: 5.8 }
}

/// The tolerances bind: a window that differs in one metric beyond its tolerance, or whose
/// pipe torque grows, does not agree.
#[test]
fn windows_disagree_beyond_their_tolerances() {
    let a = window(1.0, 6000.0);
    assert!(windows_agree(&a, &a, 6.0, 1.0) && cycles_agree(&a, &a, 1.0));
    let contact = window(0.97, 6000.0);
    assert!(!windows_agree(&a, &contact, 6.0, 1.0), "contact 0.03 apart");
    assert!(windows_agree(&a, &window(0.99, 6000.0), 6.0, 1.0), "contact 0.01 apart");
    assert!(!windows_agree(&a, &window(1.0, 6100.0), 6.0, 1.0), "torque 1.7 % apart");
    assert!(!cycles_agree(&a, &window(1.0, 6300.0), 1.0), "torque 5 % apart");
    assert!(cycles_agree(&a, &window(1.0, 6100.0), 1.0), "torque 1.7 % apart, a cycle");
    // A cycle whose contact moves by more than its margin to the 0.9 threshold.
    assert!(!cycles_agree(&window(0.99, 6000.0), &window(0.93, 6000.0), 1.0));
    assert!(cycles_agree(&window(0.99, 6000.0), &window(0.97, 6000.0), 1.0));
    // The same step, with 5 more cycles to go: 5 x 0.02 crosses the 0.07 margin.
    assert!(!cycles_agree(&window(0.99, 6000.0), &window(0.97, 6000.0), 5.0));
    // A steady pair 0.01 apart in contact, 0.1 above the threshold, 20 windows before the end.
    assert!(!windows_agree(&window(1.0, 6000.0), &window(0.99, 6000.0), 6.0, 20.0));
    assert!(windows_agree(&window(1.0, 6000.0), &window(0.99, 6000.0), 6.0, 5.0));
}

/// A slow pattern is no steady state: at 10°, 100 rpm the collar orbits off the wall at just
/// over 0.3 clearances and the whirl ratio about the hole axis of 1 s windows repeats −0.10,
/// −0.09, +0.19 (it once stopped at 43 s as a backward whirl, named by that sign). Counted
/// about the orbit's own centre, as the classifier now does off the wall, it goes round
/// forward at about +1: a 60 s run keeps the full run's forward whirl.
#[test]
fn a_pattern_of_windows_is_no_steady_state() {
    let p = [("alpha_deg", 10.0), ("rpm", 100.0)];
    let full = summary(&p, 60.0, false);
    let settled = summary(&p, 60.0, true);
    assert_eq!(full.lateral_state, LateralState::ForwardWhirl);
    assert_eq!(states(&settled), states(&full), "{:?}", settled.settled);
}
