//! The scenarios a quiz draws from, and the draw itself: a named, seeded generator
//! ([`rand_pcg::Pcg32`], PCG-XSH-RR 64/32, seeded by `seed_from_u64`), so the same seed gives
//! every trainee the same questions in the same order on every platform.
//!
//! A scenario is a preset with the rotary speed and WOB nudged by up to ±10 %, so a class
//! does not learn the numbers by heart. What each question *is* (the dysfunction) is never
//! written here: the classifier names it from the run.

use downhole_model::{Params, Start};
use rand_pcg::Pcg32;
use rand_pcg::rand_core::{Rng, SeedableRng};

/// A scenario of the pool.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario {
    /// Short machine name.
    pub id: &'static str,
    /// The preset it starts from.
    pub preset: &'static str,
    /// What the instructor may call it afterwards (never shown before the answer).
    pub title: &'static str,
    /// How far the speed and WOB are nudged, as a fraction (0: not at all).
    pub nudge: f64,
}

/// The pool: each the model's own case of a dysfunction (or of none).
pub static POOL: &[Scenario] = &[
    Scenario {
        id: "horizontal",
        preset: "horizontal",
        title: "horizontal well, 60 rpm",
        nudge: 0.1,
    },
    Scenario { id: "vertical", preset: "vertical", title: "vertical well, 60 rpm", nudge: 0.1 },
    Scenario { id: "build30", preset: "build30", title: "build section at 30 deg", nudge: 0.1 },
    Scenario { id: "smooth", preset: "smooth", title: "horizontal well, 150 rpm", nudge: 0.05 },
    Scenario {
        id: "swirl_whirl",
        preset: "swirl_whirl",
        title: "vertical well near resonance, swirling mud",
        nudge: 0.03,
    },
    Scenario {
        id: "backward_whirl",
        preset: "backward_whirl",
        title: "vertical well, 250 rpm, unbalanced collar, hard rock",
        nudge: 0.03,
    },
];

/// One question: a scenario and its drawn parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Question {
    /// The scenario.
    pub scenario: &'static Scenario,
    /// Its parameters for this question.
    pub params: Params,
    /// Where the run starts.
    pub start: Start,
}

/// A uniform draw in [0, 1) from the generator's next 32 bits.
fn unit(rng: &mut Pcg32) -> f64 {
    f64::from(rng.next_u32()) / 4_294_967_296.0
}

/// `n` questions for `seed`: every scenario once in a shuffled order before any repeats,
/// each nudged.
pub fn draw(seed: u64, n: usize) -> Vec<Question> {
    let mut rng = Pcg32::seed_from_u64(seed);
    let mut order: Vec<usize> = Vec::with_capacity(n);
    while order.len() < n {
        let mut deck: Vec<usize> = (0..POOL.len()).collect();
        // Fisher–Yates with the generator's own draws.
        for i in (1..deck.len()).rev() {
            let j = (unit(&mut rng) * (i + 1) as f64) as usize;
            deck.swap(i, j.min(i));
        }
        order.extend(deck);
    }
    order.truncate(n);
    order
        .into_iter()
        .map(|i| {
            let scenario = &POOL[i];
            let mut params = downhole_model::preset(scenario.preset)
                .map(downhole_model::Preset::params)
                .unwrap_or_default();
            let mut nudge = |v: f64| v * (1.0 + scenario.nudge * (2.0 * unit(&mut rng) - 1.0));
            params.rpm = nudge(params.rpm).round().clamp(0.0, 300.0);
            params.wob_kn = nudge(params.wob_kn).round().clamp(0.0, 400.0);
            Question { scenario, params, start: Start::Rest }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_seed_gives_the_same_questions_and_another_seed_others() {
        assert_eq!(draw(7, 5), draw(7, 5));
        assert_ne!(draw(7, 5), draw(8, 5));
        // Pinned: the generator is named so the sequence is the same everywhere (a change
        // of generator or of the draw breaks every link a class was given).
        let ids: Vec<&str> = draw(1, 6).iter().map(|q| q.scenario.id).collect();
        let rpms: Vec<f64> = draw(1, 6).iter().map(|q| q.params.rpm).collect();
        assert_eq!(ids, PINNED_IDS, "rpm {rpms:?}");
        assert_eq!(rpms, PINNED_RPMS);
    }

    const PINNED_IDS: [&str; 6] =
        ["swirl_whirl", "backward_whirl", "horizontal", "smooth", "build30", "vertical"];
    const PINNED_RPMS: [f64; 6] = [118.0, 244.0, 55.0, 147.0, 54.0, 64.0];

    #[test]
    fn the_first_questions_are_all_different_and_nudges_stay_in_range() {
        for seed in 0..50 {
            let qs = draw(seed, POOL.len());
            let mut ids: Vec<&str> = qs.iter().map(|q| q.scenario.id).collect();
            ids.sort_unstable();
            ids.dedup();
            assert_eq!(ids.len(), POOL.len(), "seed {seed}: a shuffled deck");
            for q in &qs {
                let base = downhole_model::preset(q.scenario.preset).unwrap().params();
                let tol = base.rpm * q.scenario.nudge + 0.5;
                assert!((q.params.rpm - base.rpm).abs() <= tol, "{q:?}");
                assert!(q.params.validate().is_ok(), "{q:?}");
            }
        }
    }

    #[test]
    fn every_pool_scenario_is_a_preset() {
        for s in POOL {
            assert!(downhole_model::preset(s.preset).is_some(), "{}", s.preset);
        }
    }
}
