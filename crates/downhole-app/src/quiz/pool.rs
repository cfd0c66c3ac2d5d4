//! The scenarios a quiz draws from, and the draw itself: a named, seeded generator
//! ([`rand_pcg::Pcg32`], PCG-XSH-RR 64/32, seeded by `seed_from_u64`), so the same seed gives
//! every trainee the same questions in the same order on every platform.
//!
//! A scenario is what a crew meets while drilling: the run starts in **steady drilling**
//! ([`Start::SteadyDrilling`]) at the scenario's parameters, and after the first telemetry
//! frame something changes (a harder formation, the driller raising the WOB or the rpm, the
//! hole building angle), ramped over seconds. The draw shuffles the pool; it does not nudge
//! the numbers (a nudged question would be one the pool test has not checked), and with
//! [`POOL`]'s size a class does not learn them by heart. Each scenario says which
//! dysfunction it is built to teach and one plausible wrong action; the quiz itself never
//! reads that: the classifier names the dysfunction from the run, and the pool test
//! (`tests/quiz_pool.rs`) checks that every scenario is what PLAYBOOK.md's "What a quiz
//! question must be" asks.

use downhole_model::{Dysfunction, Params, Start};
use rand_pcg::Pcg32;
use rand_pcg::rand_core::{Rng, SeedableRng};

use crate::quiz::playbook::CrewAction;

/// What changes while drilling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Change {
    /// What the crew would say happened; forces as `{100 kN}` placeholders
    /// (`lessons::template::quantities` shows them in the display units).
    pub what: &'static str,
    /// The parameters after it: (public name, value), ramped from the steady values.
    pub to: &'static [(&'static str, f64)],
    /// How long the change takes (s).
    pub over_s: f64,
}

/// A scenario of the pool.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario {
    /// Short machine name.
    pub id: &'static str,
    /// What the instructor may call it afterwards (never shown before the answer).
    pub title: &'static str,
    /// The steady drilling it starts from: overrides on the defaults (public name, value).
    pub base: &'static [(&'static str, f64)],
    /// What changes after the first telemetry frame.
    pub change: Change,
    /// The dysfunction it is built to teach (the pool test's, never the quiz's: the quiz
    /// scores the classifier's reading of the run).
    pub teaches: Dysfunction,
    /// A plausible wrong action that does not cure it (the pool test checks it).
    pub wrong: CrewAction,
}

impl Scenario {
    /// The steady-drilling parameters of this scenario (before its change).
    pub fn params(&self) -> Params {
        let mut p = Params::default();
        for &(name, value) in self.base {
            // The pool test checks every entry; a bad one is skipped rather than panicking.
            let _ = p.set_unchecked_relations(name, value);
        }
        p
    }
}

/// Vertical well, hard rock and a badly unbalanced collar: MODEL.md section 3's backward-whirl
/// set (the `backward_whirl` preset's), with its stiff wall and small step.
const HARD_ROCK_UNBALANCED: [(&str, f64); 9] = [
    ("alpha_deg", 0.0),
    ("rpm", 60.0),
    ("wob_kn", 50.0),
    ("ecc", 0.016),
    ("zeta_lat", 0.01),
    ("mu_s", 0.5),
    ("mu_k", 0.45),
    ("k_wall", 1e8),
    ("dt", 2e-5),
];

/// The pool: at least 15 scenarios, each the model's case of a dysfunction (or of none)
/// developing while drilling. docs/MODEL-NOTES.md ("The crew quiz") has what each shows.
pub static POOL: &[Scenario] = &[
    Scenario {
        id: "rpm_cut_horizontal",
        title: "horizontal well, the rotary slowed below the critical speed",
        base: &[("alpha_deg", 90.0), ("rpm", 60.0), ("wob_kn", 100.0)],
        change: Change {
            what: "the driller slows the rotary from 60 to 35 rpm",
            to: &[("rpm", 35.0)],
            over_s: 4.0,
        },
        teaches: Dysfunction::StickSlip,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "rpm_cut_vertical",
        title: "vertical well at {70 kN}, the rotary slowed below the critical speed",
        base: &[("alpha_deg", 0.0), ("rpm", 60.0), ("wob_kn", 70.0)],
        change: Change {
            what: "the driller slows the rotary from 60 to 30 rpm",
            to: &[("rpm", 30.0)],
            over_s: 4.0,
        },
        teaches: Dysfunction::StickSlip,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "rpm_cut_60deg",
        title: "60° well, the rotary slowed below the critical speed",
        base: &[("alpha_deg", 60.0), ("rpm", 60.0), ("wob_kn", 80.0)],
        change: Change {
            what: "the driller slows the rotary from 60 to 30 rpm",
            to: &[("rpm", 30.0)],
            over_s: 4.0,
        },
        teaches: Dysfunction::StickSlip,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "wob_up_slow_rotary",
        title: "horizontal well at 35 rpm, the WOB doubled",
        base: &[("alpha_deg", 90.0), ("rpm", 35.0), ("wob_kn", 50.0)],
        change: Change {
            what: "the driller raises the WOB from {50 kN} to {100 kN}",
            to: &[("wob_kn", 100.0)],
            over_s: 10.0,
        },
        teaches: Dysfunction::StickSlip,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "harder_rock_slow_rotary",
        title: "horizontal well at 30 rpm and {40 kN}, a harder formation",
        base: &[("alpha_deg", 90.0), ("rpm", 30.0), ("wob_kn", 40.0)],
        change: Change {
            what: "the bit enters a harder formation: its static friction rises from 0.8 to 1.2",
            to: &[("mu_sb", 1.2)],
            over_s: 5.0,
        },
        teaches: Dysfunction::StickSlip,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "rpm_cut_slow_weakening",
        title: "a formation whose bit friction falls slowly with speed, the rotary slowed",
        base: &[("alpha_deg", 90.0), ("rpm", 95.0), ("wob_kn", 100.0), ("gamma_b", 0.3)],
        change: Change {
            what: "the driller slows the rotary from 95 to 79 rpm",
            to: &[("rpm", 79.0)],
            over_s: 2.0,
        },
        teaches: Dysfunction::TorsionalOscillation,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "rpm_into_critical_swirl",
        title: "vertical well, the rotary raised into the lateral critical speed, swirling mud",
        base: &[
            ("alpha_deg", 0.0),
            ("rpm", 80.0),
            ("wob_kn", 60.0),
            ("fluid_swirl", 0.5),
            ("zeta_lat", 0.02),
            ("mu_s", 0.1),
            ("mu_k", 0.05),
            ("ecc", 0.003),
        ],
        change: Change {
            what: "the driller raises the rotary from 80 to 120 rpm",
            to: &[("rpm", 120.0)],
            over_s: 6.0,
        },
        teaches: Dysfunction::ForwardWhirl,
        wrong: CrewAction::ReduceWob,
    },
    Scenario {
        id: "rpm_into_critical",
        title: "vertical well, the rotary raised into the lateral critical speed",
        base: &[
            ("alpha_deg", 0.0),
            ("rpm", 80.0),
            ("wob_kn", 60.0),
            ("zeta_lat", 0.02),
            ("ecc", 0.003),
        ],
        change: Change {
            what: "the driller raises the rotary from 80 to 110 rpm",
            to: &[("rpm", 110.0)],
            over_s: 6.0,
        },
        teaches: Dysfunction::ForwardWhirl,
        wrong: CrewAction::ReduceWob,
    },
    Scenario {
        id: "rpm_jump_hard_rock",
        title: "vertical well in hard rock, unbalanced collar, the rotary brought up fast",
        base: &HARD_ROCK_UNBALANCED,
        change: Change {
            what: "the driller brings the rotary up from 60 to 250 rpm in one second",
            to: &[("rpm", 250.0)],
            over_s: 1.0,
        },
        teaches: Dysfunction::BackwardWhirl,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "angle_built_30",
        title: "the hole builds angle to where the collar lifts off the low side",
        base: &[("alpha_deg", 20.0), ("rpm", 95.0), ("wob_kn", 60.0)],
        change: Change {
            what: "the hole builds angle from 20° to 30°",
            to: &[("alpha_deg", 30.0)],
            over_s: 10.0,
        },
        teaches: Dysfunction::Tumbling,
        wrong: CrewAction::RaiseRpm,
    },
    Scenario {
        id: "angle_dropped_30",
        title: "the hole drops angle to where the collar lifts off the low side",
        base: &[("alpha_deg", 45.0), ("rpm", 95.0), ("wob_kn", 60.0)],
        change: Change {
            what: "the hole drops angle from 45° to 30°",
            to: &[("alpha_deg", 30.0)],
            over_s: 10.0,
        },
        teaches: Dysfunction::Tumbling,
        wrong: CrewAction::RaiseRpm,
    },
    Scenario {
        id: "angle_built_28_heavy",
        title: "the hole builds angle at {100 kN} to where the collar lifts off the low side",
        base: &[("alpha_deg", 20.0), ("rpm", 95.0), ("wob_kn", 100.0)],
        change: Change {
            what: "the hole builds angle from 20° to 28°",
            to: &[("alpha_deg", 28.0)],
            over_s: 10.0,
        },
        teaches: Dysfunction::Tumbling,
        wrong: CrewAction::RaiseRpm,
    },
    Scenario {
        id: "wob_up_vertical",
        title: "vertical well at 80 rpm, the WOB raised",
        base: &[
            ("alpha_deg", 0.0),
            ("rpm", 80.0),
            ("wob_kn", 60.0),
            ("zeta_lat", 0.02),
            ("ecc", 0.003),
        ],
        change: Change {
            what: "the driller raises the WOB from {60 kN} to {80 kN}",
            to: &[("wob_kn", 80.0)],
            over_s: 5.0,
        },
        teaches: Dysfunction::None,
        wrong: CrewAction::RaiseRpm,
    },
    Scenario {
        id: "wob_up_horizontal",
        title: "horizontal well at 48 rpm, the WOB raised",
        base: &[("alpha_deg", 90.0), ("rpm", 48.0), ("wob_kn", 90.0)],
        change: Change {
            what: "the driller raises the WOB from {90 kN} to {110 kN}",
            to: &[("wob_kn", 110.0)],
            over_s: 5.0,
        },
        teaches: Dysfunction::None,
        wrong: CrewAction::ReduceRpm,
    },
    Scenario {
        id: "softer_rock",
        title: "horizontal well at 40 rpm, a softer formation",
        base: &[("alpha_deg", 90.0), ("rpm", 40.0), ("wob_kn", 100.0)],
        change: Change {
            what: "the bit enters a softer formation: its static friction falls from 0.8 to 0.7",
            to: &[("mu_sb", 0.7)],
            over_s: 5.0,
        },
        teaches: Dysfunction::None,
        wrong: CrewAction::ReduceRpm,
    },
];

/// One question: a scenario and its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Question {
    /// The scenario.
    pub scenario: &'static Scenario,
    /// Its steady-drilling parameters (before the change).
    pub params: Params,
    /// Where the run starts.
    pub start: Start,
}

impl Question {
    /// The question of `scenario`.
    pub fn of(scenario: &'static Scenario) -> Self {
        Self { scenario, params: scenario.params(), start: Start::SteadyDrilling }
    }
}

/// A uniform draw in [0, 1) from the generator's next 32 bits.
fn unit(rng: &mut Pcg32) -> f64 {
    f64::from(rng.next_u32()) / 4_294_967_296.0
}

/// `n` questions for `seed`: every scenario once in a shuffled order before any repeats.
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
    order.into_iter().map(|i| Question::of(&POOL[i])).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_seed_gives_the_same_questions_and_another_seed_others() {
        assert_eq!(draw(7, 5), draw(7, 5));
        assert_ne!(draw(7, 5), draw(8, 5));
        // Pinned: the generator is named so the sequence is the same everywhere (a change
        // of generator, of the draw or of the pool breaks every link a class was given).
        let ids: Vec<&str> = draw(1, 6).iter().map(|q| q.scenario.id).collect();
        assert_eq!(ids, PINNED_IDS);
    }

    const PINNED_IDS: [&str; 6] = [
        "softer_rock",
        "rpm_cut_slow_weakening",
        "rpm_cut_60deg",
        "harder_rock_slow_rotary",
        "angle_built_30",
        "rpm_jump_hard_rock",
    ];

    #[test]
    fn the_first_questions_are_all_different_and_start_in_steady_drilling() {
        for seed in 0..50 {
            let qs = draw(seed, POOL.len());
            let mut ids: Vec<&str> = qs.iter().map(|q| q.scenario.id).collect();
            ids.sort_unstable();
            ids.dedup();
            assert_eq!(ids.len(), POOL.len(), "seed {seed}: a shuffled deck");
            for q in &qs {
                assert_eq!(q.start, Start::SteadyDrilling);
                assert!(
                    q.start.state(&q.params).is_ok(),
                    "{}: steady drilling exists",
                    q.scenario.id
                );
            }
        }
    }

    #[test]
    fn every_scenario_is_valid_before_and_after_its_change_and_ids_are_unique() {
        let mut ids: Vec<&str> = POOL.iter().map(|s| s.id).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), POOL.len(), "unique ids");
        for s in POOL {
            let mut p = Params::default();
            for &(name, value) in s.base {
                p.set_unchecked_relations(name, value).unwrap_or_else(|e| panic!("{}: {e}", s.id));
            }
            assert!(p.validate().is_ok(), "{}: {:?}", s.id, p.validate());
            assert_eq!(p, s.params());
            for &(name, value) in s.change.to {
                p.set(name, value).unwrap_or_else(|e| panic!("{} after the change: {e}", s.id));
            }
            assert!(s.change.over_s >= 0.0 && s.change.over_s <= 10.0, "{}", s.id);
            assert!(!s.change.what.is_empty() && !s.title.is_empty());
        }
    }

    /// The story a field-units crew reads quotes its forces in klbf: no text writes a force
    /// after a number itself.
    #[test]
    fn the_story_follows_the_display_units() {
        use crate::lessons::{template, vars::Vars};
        use crate::units::Units;
        for s in POOL {
            for text in [s.title, s.change.what] {
                assert!(template::check(text, &Vars::default()).is_ok(), "{}: {text}", s.id);
            }
        }
        let s =
            POOL.iter().find(|s| s.id == "wob_up_slow_rotary").expect("the WOB-doubling scenario");
        assert_eq!(
            template::quantities(s.change.what, Units::Field),
            "the driller raises the WOB from 11 klbf to 22 klbf"
        );
    }
}
