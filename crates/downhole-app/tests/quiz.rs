//! The crew quiz against the model. Invariants: the dysfunction a question is scored on is
//! the classifier's on that very run (an independent run of the same scenario agrees); the
//! action lands at the fixed decision time whenever the answer comes, so the verdict does not
//! depend on the trainee's clock; an action scores only when the simulation cures the
//! dysfunction; where the playbook fails in the model, the verdict says so.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_app::lab::Lab;
use downhole_app::quiz::{
    CrewAction, DECISION_S, OUTCOME_S, POOL, QUESTIONS, Question, QuizRun, RESTART_PAUSE_S, Stage,
    draw, playbook,
};
use downhole_model::{Dysfunction, Params, Start};

/// Run `lab` to its stop time and let the quiz follow; repeat until the quiz is at `stage`.
fn run_to(lab: &mut Lab, quiz: &mut QuizRun, stage: Stage) {
    for _ in 0..10 {
        if quiz.stage() == stage {
            return;
        }
        lab.advance_steps(u64::MAX / 4); // never past the stop time
        quiz.update(lab).expect("the quiz follows the run");
    }
    assert_eq!(quiz.stage(), stage, "at t = {}", lab.time());
}

/// The classifier's dysfunction at the decision time on a fresh run of `q`.
fn independent(q: &Question) -> Dysfunction {
    let (mut lab, err) = Lab::new(q.params);
    assert!(err.is_none(), "{err:?}");
    lab.set_start(q.start).unwrap();
    lab.set_stop_at(Some(DECISION_S));
    lab.advance_steps(u64::MAX / 4);
    lab.metrics().dysfunction()
}

/// One question of the pool scenario `id`, at the preset's own numbers.
fn question(id: &str) -> Question {
    let scenario = POOL.iter().find(|s| s.id == id).expect("in the pool");
    let params = downhole_model::preset(scenario.preset).unwrap().params();
    Question { scenario, params, start: Start::Rest }
}

/// Take a quiz of `questions`, answering each with `pick(found)`; returns the quiz at the end.
fn take(
    questions: Vec<Question>,
    pick: impl Fn(Dysfunction) -> (Dysfunction, CrewAction),
) -> QuizRun {
    let (mut lab, _) = Lab::new(Params::default());
    let mut quiz = QuizRun::with_questions(3, questions, &mut lab).unwrap();
    loop {
        run_to(&mut lab, &mut quiz, Stage::Answering);
        assert!(!quiz.revealed(), "the downhole stays hidden until the verdict");
        assert!((lab.time() - DECISION_S).abs() < 1e-6, "stopped at {}", lab.time());
        let found = lab.metrics().dysfunction();
        let (named, action) = pick(found);
        quiz.answer(&mut lab, named, action).unwrap();
        run_to(&mut lab, &mut quiz, Stage::Verdict);
        assert!(quiz.revealed());
        assert!((lab.time() - DECISION_S - OUTCOME_S).abs() < 1e-6, "verdict at {}", lab.time());
        let text = quiz.explanation().join(" ");
        assert!(text.contains(found.as_str()), "the verdict names what the run showed: {text}");
        quiz.next(&mut lab).unwrap();
        if quiz.stage() == Stage::Finished {
            return quiz;
        }
    }
}

#[test]
fn the_quiz_names_what_the_classifier_found_on_that_run() {
    let questions = draw(11, QUESTIONS);
    let expected: Vec<Dysfunction> = questions.iter().map(independent).collect();
    let quiz = take(questions, |found| (found, playbook(found)[0]));
    let found: Vec<Dysfunction> = quiz.answers().iter().map(|a| a.found.dysfunction).collect();
    assert_eq!(found, expected, "the same scenario run on its own gives the same answers");
    // Named right every time: one point each, plus one per action the model says worked.
    let cured = quiz.answers().iter().filter(|a| a.action_worked() == Some(true)).count() as u32;
    assert_eq!(quiz.score(), (QUESTIONS as u32 + cured, 2 * QUESTIONS as u32));
    for a in quiz.answers() {
        assert_eq!(a.action_worked(), Some(a.outcome.unwrap().dysfunction == Dysfunction::None));
    }
}

#[test]
fn wrong_names_score_nothing_and_keep_drilling_cures_nothing_that_was_wrong() {
    let questions = draw(11, QUESTIONS);
    let quiz = take(questions, |found| {
        let wrong = Dysfunction::ALL.into_iter().find(|&d| d != found).unwrap();
        (wrong, CrewAction::KeepDrilling)
    });
    for a in quiz.answers() {
        assert!(!a.named_right());
        // Changing nothing leaves a dysfunction where there was one (within 20 s here).
        if a.found.dysfunction != Dysfunction::None {
            assert_eq!(a.action_worked(), Some(false), "{:?}", a.found.dysfunction);
        }
    }
    let cured = quiz.answers().iter().filter(|a| a.action_worked() == Some(true)).count() as u32;
    assert_eq!(quiz.score().0, cured, "only the actions that worked score");
}

#[test]
fn stick_slip_is_cured_by_less_wob_and_not_by_changing_nothing() {
    let quiz = take(vec![question("horizontal"), question("horizontal")], |found| {
        assert_eq!(found, Dysfunction::StickSlip, "the horizontal case stick-slips");
        (found, CrewAction::KeepDrilling)
    });
    assert_eq!(quiz.answers()[0].action_worked(), Some(false));
    let quiz = take(vec![question("horizontal")], |found| (found, CrewAction::ReduceWob));
    let a = &quiz.answers()[0];
    assert_eq!(a.outcome.unwrap().dysfunction, Dysfunction::None, "{:?}", a.outcome);
    assert_eq!(a.points(), 2);
    assert!((a.before.wob_kn - 100.0).abs() < 1e-9);
}

#[test]
fn the_playbook_restart_does_not_cure_this_backward_whirl_and_the_verdict_says_why() {
    let quiz = take(vec![question("backward_whirl")], |found| {
        assert_eq!(found, Dysfunction::BackwardWhirl);
        (found, CrewAction::OffBottomRestart)
    });
    let a = &quiz.answers()[0];
    let outcome = a.outcome.unwrap();
    assert_ne!(outcome.dysfunction, Dysfunction::None, "{outcome:?}");
    let text = quiz.explanation().join(" ");
    assert!(text.contains("the model and the playbook disagree"), "{text}");
    assert!(text.contains("unbalance"), "names the driver of the whirl: {text}");
}

#[test]
fn the_verdict_does_not_depend_on_when_the_answer_comes() {
    let verdict = |idle_frames: usize| {
        let (mut lab, _) = Lab::new(Params::default());
        let mut quiz = QuizRun::with_questions(5, vec![question("vertical")], &mut lab).unwrap();
        run_to(&mut lab, &mut quiz, Stage::Answering);
        for _ in 0..idle_frames {
            lab.advance(0.05, &|| false); // the trainee thinks; the lab waits at the stop
            quiz.update(&mut lab).unwrap();
        }
        quiz.answer(&mut lab, Dysfunction::StickSlip, CrewAction::RaiseRpm).unwrap();
        run_to(&mut lab, &mut quiz, Stage::Verdict);
        (lab.time(), *lab.sim().state(), quiz.answers()[0].outcome.unwrap().metrics)
    };
    assert_eq!(verdict(0), verdict(40));
}

#[test]
fn the_restart_stops_the_string_then_restarts_it_at_its_fixed_time() {
    let (mut lab, _) = Lab::new(Params::default());
    let mut quiz = QuizRun::with_questions(5, vec![question("horizontal")], &mut lab).unwrap();
    run_to(&mut lab, &mut quiz, Stage::Answering);
    quiz.answer(&mut lab, Dysfunction::StickSlip, CrewAction::OffBottomRestart).unwrap();
    assert_eq!((lab.params().rpm, lab.params().wob_kn), (0.0, 0.0), "off bottom, stopped");
    lab.advance_steps(u64::MAX / 4);
    assert!((lab.time() - DECISION_S - RESTART_PAUSE_S).abs() < 1e-6);
    quiz.update(&mut lab).unwrap();
    assert_eq!((lab.params().rpm, lab.params().wob_kn), (30.0, 150.0), "restarted");
    assert!(quiz.answer(&mut lab, Dysfunction::None, CrewAction::KeepDrilling).is_err());
}

#[test]
#[ignore]
fn print_verdicts() {
    for s in POOL {
        for k in 0..playbook(Dysfunction::StickSlip).len().max(1) {
            let quiz = take(vec![question(s.id)], |found| {
                let b = playbook(found);
                (found, b[k.min(b.len() - 1)])
            });
            println!("== {}\n{}\n", s.id, quiz.explanation().join("\n"));
        }
    }
}
