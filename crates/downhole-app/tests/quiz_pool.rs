//! The quiz's scenario pool against PLAYBOOK.md's "What a quiz question must be". Every
//! scenario is run as the quiz runs it (steady drilling, its change after the first telemetry
//! frame, the decision two frames later, the answer's procedure, the verdict once the motion
//! has settled), and the invariants are:
//! - at the decision the classifier names the dysfunction the scenario is built to teach;
//! - the playbook's first response, done as its procedure, leaves no dysfunction at the
//!   verdict, and none still [`DURABLE_S`] later (a cure that comes undone teaches nothing);
//! - keep drilling does not cure it (for "no dysfunction": drilling stays free of one);
//! - the scenario's plausible wrong action does not cure it (for "no dysfunction": it brings
//!   one on: an unnecessary change can start a dysfunction).
//!
//! On today's pool of presets started from rest these fail: both backward-whirl questions,
//! one stick-slip question (the browser measurement), and "keep drilling" cures the
//! start-up transients. The table of docs/MODEL-NOTES.md ("The crew quiz") is this test's
//! output (`cargo test --release -p downhole-app --test quiz_pool -- --nocapture`).

#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use std::sync::Mutex;

use downhole_app::lab::Lab;
use downhole_app::quiz::run::Reading;
use downhole_app::quiz::{CrewAction, POOL, Question, QuizRun, Stage, playbook};
use downhole_model::Dysfunction;

/// How long after the verdict a cure must still hold (s).
const DURABLE_S: f64 = 20.0;

/// Run the lab to its stop and let the quiz follow; repeat until the quiz is at `stage`.
fn run_to(lab: &mut Lab, quiz: &mut QuizRun, stage: Stage) {
    for _ in 0..10_000 {
        if quiz.stage() == stage {
            return;
        }
        assert!(lab.stop_at().is_some(), "the quiz always has a stop ahead");
        lab.advance_steps(u64::MAX / 4);
        quiz.update(lab).expect("the quiz follows the run");
    }
    panic!("never reached {stage:?} (t = {})", lab.time());
}

/// What one question answered with `action` gives.
struct Run {
    found: Reading,
    outcome: Reading,
    /// The dysfunction [`DURABLE_S`] after the verdict.
    later: Dysfunction,
    /// When the classifier's dysfunction last changed, from the end of the procedure (s; 0
    /// when it did not change after it).
    settled_s: f64,
    /// Simulated time from the end of the procedure to the verdict (s), and the verdict's time.
    wait_s: f64,
    verdict_s: f64,
    wall_s: f64,
}

/// A quiz of the pool's scenario `i`, stopped at its decision.
fn at_decision(i: usize) -> (Lab, QuizRun) {
    let q = Question::of(&POOL[i]);
    let (mut lab, err) = Lab::new(q.params);
    assert!(err.is_none(), "{}: {err:?}", q.scenario.id);
    let mut quiz = QuizRun::with_questions(1, vec![q], &mut lab).unwrap();
    run_to(&mut lab, &mut quiz, Stage::Answering);
    (lab, quiz)
}

/// Answer the question waiting in `(lab, quiz)` with `action` (named as the classifier
/// names it) and run to the verdict, and on for [`DURABLE_S`] when `durable`. The run is
/// stepped at most a second at a time (which changes nothing: a stop time is reached exactly
/// whatever the chunks) to see when the classifier's dysfunction last changed.
fn answer(mut lab: Lab, mut quiz: QuizRun, action: CrewAction, durable: bool) -> Run {
    let t0 = std::time::Instant::now();
    let found = lab.metrics().dysfunction();
    quiz.answer(&mut lab, found, action).unwrap();
    let second = (1.0 / lab.params().dt).round() as u64;
    let mut last = found;
    let mut changed_s = f64::NAN;
    let mut watch = |lab: &Lab, changed_s: &mut f64| {
        let d = lab.metrics().dysfunction();
        if d != last {
            last = d;
            *changed_s = lab.time();
        }
    };
    for _ in 0..100_000 {
        if quiz.stage() == Stage::Verdict {
            break;
        }
        assert!(lab.stop_at().is_some(), "the quiz always has a stop ahead");
        lab.advance_steps(second);
        watch(&lab, &mut changed_s);
        if lab.at_stop() {
            quiz.update(&mut lab).expect("the quiz follows the run");
        }
    }
    assert_eq!(quiz.stage(), Stage::Verdict);
    let a = quiz.answers()[0].clone();
    let outcome = a.outcome.unwrap();
    let end = a.procedure.finished_s().unwrap();
    let later = if durable {
        let stop = lab.time() + DURABLE_S;
        lab.set_stop_at(Some(stop));
        while !lab.at_stop() {
            lab.advance_steps(second);
            watch(&lab, &mut changed_s);
        }
        lab.metrics().dysfunction()
    } else {
        outcome.dysfunction
    };
    Run {
        found: a.found,
        outcome,
        later,
        settled_s: if changed_s.is_nan() { 0.0 } else { (changed_s - end).max(0.0) },
        wait_s: outcome.t - end,
        verdict_s: outcome.t,
        wall_s: t0.elapsed().as_secs_f64(),
    }
}

#[test]
fn every_pool_scenario_is_a_question_that_teaches_the_playbook() {
    assert!(POOL.len() >= 15, "at least 15 scenarios: {}", POOL.len());
    // Per scenario: the playbook's first response (and on, to see it last), keep drilling,
    // the plausible wrong action; all from the same decision.
    let mut jobs: Vec<(usize, Vec<(CrewAction, bool)>)> = Vec::new();
    for (i, s) in POOL.iter().enumerate() {
        let mut actions = vec![(playbook(s.teaches)[0], true)];
        if s.teaches != Dysfunction::None {
            actions.push((CrewAction::KeepDrilling, false));
        }
        assert!(
            !playbook(s.teaches).contains(&s.wrong),
            "{}: the wrong action is the playbook's",
            s.id
        );
        actions.push((s.wrong, false));
        jobs.push((i, actions));
    }
    let results: Mutex<Vec<(usize, CrewAction, Run)>> = Mutex::new(Vec::new());
    let next = Mutex::new(0usize);
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| {
                loop {
                    let k = {
                        let mut n = next.lock().unwrap();
                        *n += 1;
                        *n - 1
                    };
                    let Some((i, actions)) = jobs.get(k) else { break };
                    let t0 = std::time::Instant::now();
                    let (lab, quiz) = at_decision(*i);
                    let prefix = t0.elapsed().as_secs_f64();
                    for &(action, durable) in actions {
                        let mut run = answer(lab.clone(), quiz.clone(), action, durable);
                        run.wall_s += prefix / actions.len() as f64;
                        results.lock().unwrap().push((*i, action, run));
                    }
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap();
    results.sort_by_key(|(i, a, _)| (*i, CrewAction::ALL.iter().position(|b| b == a)));
    let mut failures = Vec::new();
    let mut wall = 0.0;
    let mut shown = usize::MAX;
    for (i, action, r) in &results {
        let s = &POOL[*i];
        wall += r.wall_s;
        if shown != *i {
            shown = *i;
            let f = &r.found.metrics;
            println!(
                "{:<26} decision {:.0} s: {} (stick {:.2} ssi {:.2} orbit {:.2} ratio {:+.2} \
                 contact {:.2}); critical {:?}, lateral critical {:.0} rpm",
                s.id,
                r.found.t,
                r.found.dysfunction.as_str(),
                f.bit_stick_fraction,
                f.ssi,
                f.orbit_mean,
                f.whirl_ratio,
                f.contact_fraction,
                r.found.critical,
                r.found.lateral_critical_rpm
            );
        }
        let m = &r.outcome.metrics;
        println!(
            "{:<26} {:<18} found {:<21} outcome {:<21} later {:<21} verdict {:>4.0} s (+{:.0}) \
             settled +{:.0} s ssi {:.2} stick {:.2} orbit {:.2} ratio {:+.2} contact {:.2} ({:.1} s wall)",
            s.id,
            action.id(),
            r.found.dysfunction.as_str(),
            r.outcome.dysfunction.as_str(),
            r.later.as_str(),
            r.verdict_s,
            r.wait_s,
            r.settled_s,
            m.ssi,
            m.bit_stick_fraction,
            m.orbit_mean,
            m.whirl_ratio,
            m.contact_fraction,
            r.wall_s
        );
        if r.found.dysfunction != s.teaches {
            failures.push(format!("{}: the decision shows {}", s.id, r.found.dysfunction));
        }
        let first = playbook(s.teaches)[0];
        let cured = r.outcome.dysfunction == Dysfunction::None;
        if *action == first && !(cured && r.later == Dysfunction::None) {
            failures.push(format!(
                "{}: {} leaves {} at the verdict, {} later",
                s.id,
                action.id(),
                r.outcome.dysfunction,
                r.later
            ));
        }
        if *action != first && cured {
            failures.push(format!("{}: {} cures it", s.id, action.id()));
        }
    }
    println!("pool: {} runs, {wall:.0} s of wall time in all", results.len());
    assert!(failures.is_empty(), "{failures:#?}");
}
