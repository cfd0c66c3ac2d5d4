//! A whirl is named only when the centre goes round (issue 19, part 2).
//!
//! Invariant: over a grid of low inclinations (5–25°, where the collar hangs off the wall or
//! only just touches it) × 80–140 rpm × two unbalances (the default 2 mm and 8 mm), 30 s from rest and
//! classified over the second half, every cell named forward (backward) whirl has a summary
//! `whirl_ratio` of its own sign, at least 0.3 in magnitude off the wall (contact under
//! `CONTACT_NONE`, where the ratio is counted about the orbit's mean centre) and at least 0.2
//! touching it (about the hole axis); and every large orbit off the wall (orbit ≥ 0.3) that
//! goes round less than 0.3 times per turn is named lateral vibration, never a whirl chosen
//! by the sign of a ratio near 0. Before this rule 13°, 100 rpm, 3 mm was "forward whirl"
//! with a whirl ratio of +0.003. The physics is built optimised even in test builds; the grid
//! runs on two threads.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{
    CONTACT_NONE, LateralState, OFF_WALL_WHIRL_RATIO_THRESHOLD, ORBIT_THRESHOLD, Params,
    RunSummary, WHIRL_RATIO_THRESHOLD, run,
};

const ALPHAS: [f64; 6] = [5.0, 10.0, 13.0, 15.0, 20.0, 25.0];
const RPMS: [f64; 4] = [80.0, 100.0, 120.0, 140.0];
const ECCS: [f64; 2] = [0.002, 0.008];

/// A 30 s run from rest, summarised over its second half (no rows written).
fn cell(alpha_deg: f64, rpm: f64, ecc: f64) -> RunSummary {
    let p = Params { alpha_deg, rpm, ecc, ..Params::default() };
    run(&p, 30.0, u64::MAX / 2, |_| {}).unwrap()
}

fn grid() -> Vec<((f64, f64, f64), RunSummary)> {
    let mut cases = Vec::new();
    for ecc in ECCS {
        for alpha in ALPHAS {
            for rpm in RPMS {
                cases.push((alpha, rpm, ecc));
            }
        }
    }
    let half = cases.len() / 2;
    let run_all = |cs: &[(f64, f64, f64)]| -> Vec<_> {
        cs.iter().map(|&(a, r, e)| ((a, r, e), cell(a, r, e))).collect()
    };
    std::thread::scope(|s| {
        let second = s.spawn(|| run_all(&cases[half..]));
        let mut out = run_all(&cases[..half]);
        out.extend(second.join().unwrap());
        out
    })
}

#[test]
fn every_named_whirl_goes_round_in_its_own_direction() {
    let mut bad = Vec::new();
    for ((alpha, rpm, ecc), s) in grid() {
        let m = &s.metrics;
        let off_wall = m.contact_fraction < CONTACT_NONE;
        let threshold =
            if off_wall { OFF_WALL_WHIRL_RATIO_THRESHOLD } else { WHIRL_RATIO_THRESHOLD };
        println!(
            "{alpha:>4}° {rpm:>4} rpm ecc {:.0} mm: {:<17} contact {:.3} orbit {:.2} whirl ratio \
             {:+.3} (about the axis {:+.3})",
            ecc * 1e3,
            s.lateral_state.as_str(),
            m.contact_fraction,
            m.orbit_mean,
            m.whirl_ratio,
            m.whirl_ratio_axis
        );
        let ok = match s.lateral_state {
            LateralState::ForwardWhirl => m.whirl_ratio >= threshold,
            LateralState::BackwardWhirl => m.whirl_ratio <= -threshold,
            LateralState::LateralVibration => {
                off_wall && m.orbit_mean >= ORBIT_THRESHOLD && m.whirl_ratio.abs() < threshold
            }
            _ => !(off_wall && m.orbit_mean >= ORBIT_THRESHOLD),
        };
        // Touching the wall the ratio the classifier read is the hole-axis one.
        let axis_ok = off_wall || m.whirl_ratio == m.whirl_ratio_axis;
        if !ok || !axis_ok {
            bad.push(format!("{alpha}° {rpm} rpm ecc {ecc}: {} {m:?}", s.lateral_state));
        }
    }
    assert!(bad.is_empty(), "named against the rule:\n{}", bad.join("\n"));
}
