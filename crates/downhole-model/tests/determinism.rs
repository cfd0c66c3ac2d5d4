//! Determinism: the same parameters and the same number of steps give the same bits, run
//! after run, whether stepped one at a time, in blocks, or through the batch runner.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::{Simulation, run};

#[test]
fn same_inputs_same_bits() {
    let p = common::params(&[]);
    let mut a = Simulation::new(p).unwrap();
    let mut b = Simulation::new(p).unwrap();
    for _ in 0..20_000 {
        a.step().unwrap();
    }
    b.step_n(20_000).unwrap();
    let (sa, sb) = (a.state().to_array(), b.state().to_array());
    for (x, y) in sa.iter().zip(sb.iter()) {
        assert_eq!(x.to_bits(), y.to_bits());
    }
    assert_eq!(a.time().to_bits(), b.time().to_bits());
}

#[test]
fn batch_runs_repeat_exactly() {
    let p = common::params(&[("rpm", 80.0)]);
    let mut rows_a = Vec::new();
    let mut rows_b = Vec::new();
    let sa = run(&p, 2.0, 100, |s| rows_a.push(s.state.to_array())).unwrap();
    let sb = run(&p, 2.0, 100, |s| rows_b.push(s.state.to_array())).unwrap();
    assert_eq!(rows_a.len(), 201);
    assert_eq!(rows_a, rows_b);
    assert_eq!(sa, sb);
}

#[test]
fn a_batch_run_advanced_in_slices_equals_one_run() {
    use downhole_model::{BatchRun, Integrator, run_with};
    for integrator in [
        Integrator::Rk4,
        Integrator::Adaptive { rtol: 1e-6 },
        #[cfg(feature = "bdf")]
        Integrator::Bdf { rtol: 1e-6 },
    ] {
        let p = common::params(&[("rpm", 90.0)]);
        let mut rows_whole = Vec::new();
        let whole = run_with(&p, 3.0, 50, integrator, |s| rows_whole.push(s.trace_row())).unwrap();
        let mut run = BatchRun::new(&p, 3.0, 50, integrator).unwrap();
        let mut rows = Vec::new();
        let mut slices = 0;
        let sliced = loop {
            slices += 1;
            assert!(run.progress() < 1.0 || run.is_finished());
            if let Some(s) = run.advance(777, |s| rows.push(s.trace_row())).unwrap() {
                break s;
            }
        };
        assert!(slices > 30, "{slices}");
        assert_eq!(whole, sliced, "{integrator:?}");
        assert_eq!(rows_whole, rows);
    }
}
