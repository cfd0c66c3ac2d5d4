//! Golden trajectories: a hash of a fixed-length run of every preset with every integrator,
//! pinned here, so that a change meant to leave the physics alone (a refactor, a move, a
//! new build setting) is proven bit for bit. The invariant: the same parameters, integrator
//! and duration give the same bits as when the hashes were pinned.
//!
//! Each hash is FNV-1a over the bits of every output row (`Sample::trace_row`, every 10
//! steps of 3 s from the default initial state) followed by the second-half metrics and the
//! integrator's step counters of the summary.
//!
//! **When the physics changes on purpose** (a force law, a default parameter, a preset, an
//! integrator's algorithm or tolerance), the test fails and prints every hash it computed.
//! Check that the change is the one you meant (the other physics tests say whether the
//! behaviour is still right), then paste the printed table over [`GOLDEN`] in the same
//! commit as the change, and say so in the commit message. Never update it in a commit
//! that claims to change nothing.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_model::{Integrator, PRESETS, RunSummary, run_with};

/// Simulated time of every golden run (s).
const DURATION_S: f64 = 3.0;
/// Output interval (steps of dt).
const EVERY: u64 = 10;

/// (preset, integrator, hash), as printed by the test.
const GOLDEN: &[(&str, &str, u64)] = &[
    ("horizontal", "rk4", 0xaa562ea07cfdcd5a),
    ("horizontal", "adaptive", 0xb4fd1535d7a6edc9),
    ("horizontal", "bdf", 0xbce55188a576e333),
    ("build60", "rk4", 0x39be39e22e5efb91),
    ("build60", "adaptive", 0x9cfc77d93593fa65),
    ("build60", "bdf", 0x8dd6154527074c82),
    ("build30", "rk4", 0xc9cd7fe15a49641d),
    ("build30", "adaptive", 0x149268d7d184b7b6),
    ("build30", "bdf", 0x54549cf280b5b796),
    ("vertical", "rk4", 0x466cd5c6b2768fb2),
    ("vertical", "adaptive", 0x720e240a627a5a96),
    ("vertical", "bdf", 0x305df4dcaf96edca),
    ("smooth", "rk4", 0xaa76592f6a50f3c8),
    ("smooth", "adaptive", 0x885e0ee51e91dccf),
    ("smooth", "bdf", 0xcc8d553f294b085a),
    ("swirl_whirl", "rk4", 0x0d5acae020be7275),
    ("swirl_whirl", "adaptive", 0x1da9bda7c4ce439e),
    ("swirl_whirl", "bdf", 0xbd3b1b24802d47fe),
    ("backward_whirl", "rk4", 0xfedc6f00c8f7e31d),
    ("backward_whirl", "adaptive", 0x4c12fe3708285994),
    ("backward_whirl", "bdf", 0x15597b4ccf075748),
    ("soft_torque", "rk4", 0x865ee081a2dd91ee),
    ("soft_torque", "adaptive", 0x9abdcce2e918c7dd),
    ("soft_torque", "bdf", 0x6d386925471d5a40),
    ("near_buckling", "rk4", 0x2edb90b21a65bf70),
    ("near_buckling", "adaptive", 0x0850567e77abdda6),
    ("near_buckling", "bdf", 0xce7d99ce8986942e),
];

/// FNV-1a, 64 bit.
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn u64(&mut self, v: u64) {
        for b in v.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

fn integrators() -> Vec<Integrator> {
    vec![
        Integrator::Rk4,
        Integrator::Adaptive { rtol: 1e-6 },
        #[cfg(feature = "bdf")]
        Integrator::Bdf { rtol: 1e-6 },
    ]
}

fn hash_run(params: &downhole_model::Params, integrator: Integrator) -> u64 {
    let mut h = Fnv::new();
    let summary: RunSummary = run_with(params, DURATION_S, EVERY, integrator, |s| {
        for v in s.trace_row() {
            h.f64(v);
        }
    })
    .unwrap();
    let m = summary.metrics;
    for v in m.model_values() {
        h.f64(v);
    }
    for v in [m.fan_low_deg, m.fan_high_deg, m.mean_phi_dot, m.min_phi_dot, m.max_phi_dot] {
        h.f64(v);
    }
    h.f64(m.mean_abs_wall_torque);
    h.u64(m.samples as u64);
    for v in
        [summary.steps, summary.rhs_evaluations, summary.accepted_steps, summary.rejected_steps]
    {
        h.u64(v);
    }
    h.f64(summary.max_penetration);
    for c in summary.phase_counts {
        h.u64(c);
    }
    h.0
}

#[test]
fn every_preset_and_integrator_reproduces_its_pinned_hash() {
    let mut computed = Vec::new();
    for preset in PRESETS {
        for integrator in integrators() {
            computed.push((preset.id, integrator.name(), hash_run(&preset.params(), integrator)));
        }
    }
    let table: String =
        computed.iter().map(|(p, i, h)| format!("    (\"{p}\", \"{i}\", 0x{h:016x}),\n")).collect();
    let mut wrong = Vec::new();
    for (p, i, h) in &computed {
        match GOLDEN.iter().find(|(gp, gi, _)| gp == p && gi == i) {
            Some((_, _, g)) if g == h => {}
            Some((_, _, g)) => wrong.push(format!("{p}/{i}: pinned 0x{g:016x}, got 0x{h:016x}")),
            None => wrong.push(format!("{p}/{i}: no pinned hash")),
        }
    }
    assert!(
        wrong.is_empty(),
        "golden trajectories differ:\n{}\n\nIf the physics changed on purpose, replace GOLDEN \
         by:\n{table}",
        wrong.join("\n")
    );
}

#[test]
fn the_hash_sees_a_one_ulp_change() {
    // The test can fail: a parameter one ulp away gives another hash.
    let p = PRESETS[0].params();
    let mut q = p;
    q.rpm = f64::from_bits(q.rpm.to_bits() + 1);
    assert_ne!(hash_run(&p, Integrator::Rk4), hash_run(&q, Integrator::Rk4));
}
