//! Benchmarks of the reference integrator: one RK4 step of the default (horizontal, 60 rpm,
//! 100 kN) scenario in steady stick-slip, and a 10 s run (100 000 steps) from rest.
//!
//! `cargo bench -p downhole-model --bench step`; steps per second = 1 / (time per step).
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use criterion::{Criterion, Throughput, criterion_main};
use downhole_model::{Params, Simulation};
use std::hint::black_box;

fn one_step(c: &mut Criterion) {
    let mut sim = Simulation::new(Params::default()).unwrap();
    sim.step_n(100_000).unwrap(); // into the stick-slip cycle, on the wall
    let mut g = c.benchmark_group("rk4");
    g.throughput(Throughput::Elements(1));
    g.bench_function("one_step_default", |b| {
        b.iter(|| {
            sim.step().unwrap();
            black_box(sim.state());
        })
    });
    g.finish();
}

fn ten_seconds(c: &mut Criterion) {
    let mut g = c.benchmark_group("run");
    g.sample_size(20);
    g.throughput(Throughput::Elements(100_000));
    g.bench_function("ten_seconds_default", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(black_box(Params::default())).unwrap();
            sim.step_n(100_000).unwrap();
            black_box(*sim.state())
        })
    });
    g.finish();
}

/// The benchmark group (private, so criterion's generated function needs no docs).
mod group {
    use super::{one_step, ten_seconds};
    criterion::criterion_group!(benches, one_step, ten_seconds);
}
criterion_main!(group::benches);
