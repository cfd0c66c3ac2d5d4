//! Settled cells classify like full-length cells: the standard map (inclination × rotary
//! speed) and the WOB × rotary speed map, every cell computed with settling off and on, at
//! the app's defaults (20 s cells, [`downhole_map::MAP_RTOL`]).
//!
//! Invariant (issue 13, part 2): at least 98 % of the cells of each map have the same lateral
//! state with settling as at full length; the torsional agreement is printed too. The
//! figures are in docs/MODEL-NOTES.md ("Settled cells"). The physics is built optimised even
//! in test builds, so this takes seconds, not minutes (two threads).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_map::{CellStates, MAP_RTOL, MapAxes, MapSpec, classify_cell};
use downhole_model::Params;

/// Least share of cells whose lateral state must not change with settling.
const MIN_AGREEMENT: f64 = 0.98;

/// Every cell of `spec` around the defaults, settled and at full length.
fn map(spec: &MapSpec) -> Vec<(CellStates, CellStates)> {
    let (x, y) = spec.grid();
    let base = spec.base(&Params::default()).unwrap();
    let mut cells = Vec::new();
    for &yv in &y.values {
        for &xv in &x.values {
            let mut p = base;
            p.set(x.name, xv).unwrap();
            p.set(y.name, yv).unwrap();
            cells.push(p);
        }
    }
    let half = cells.len().div_ceil(2);
    let run = |ps: &[Params]| -> Vec<(CellStates, CellStates)> {
        ps.iter()
            .map(|p| {
                let full = classify_cell(p, spec.cell_s, MAP_RTOL, false).unwrap();
                let settled = classify_cell(p, spec.cell_s, MAP_RTOL, true).unwrap();
                (full, settled)
            })
            .collect()
    };
    std::thread::scope(|s| {
        let second = s.spawn(|| run(&cells[half..]));
        let mut out = run(&cells[..half]);
        out.extend(second.join().unwrap());
        out
    })
}

fn check(axes: MapAxes) {
    let spec = MapSpec { axes, ..MapSpec::default() };
    let cells = map(&spec);
    let n = cells.len() as f64;
    let share = |f: &dyn Fn(&(CellStates, CellStates)) -> bool| {
        cells.iter().filter(|c| f(c)).count() as f64 / n
    };
    let lateral = share(&|(f, s)| f.lateral == s.lateral);
    let torsional = share(&|(f, s)| f.torsional == s.torsional);
    let settled = share(&|(_, s)| s.settled_s.is_some());
    let mean_stop = cells.iter().map(|(_, s)| s.settled_s.unwrap_or(spec.cell_s)).sum::<f64>() / n;
    println!(
        "{}: {} cells, same lateral state {:.1} %, same torsional state {:.1} %, \
         {:.1} % settled, mean stop {mean_stop:.2} s of {} s",
        axes.name(),
        cells.len(),
        100.0 * lateral,
        100.0 * torsional,
        100.0 * settled,
        spec.cell_s
    );
    for (f, s) in cells.iter().filter(|(f, s)| f.lateral != s.lateral) {
        println!("  differs: full {f:?}, settled {s:?}");
    }
    assert!(cells.iter().all(|(f, _)| f.settled_s.is_none()), "settling off runs full length");
    assert!(settled > 0.2, "settling must stop some cells: {:.1} %", 100.0 * settled);
    assert!(
        lateral >= MIN_AGREEMENT,
        "{}: lateral agreement {:.1} %",
        axes.name(),
        100.0 * lateral
    );
}

#[test]
fn the_standard_map_classifies_the_same_with_settling() {
    check(MapAxes::AlphaRpm);
}

#[test]
fn the_wob_rpm_map_classifies_the_same_with_settling() {
    check(MapAxes::WobRpm);
}
