//! The crew quiz's stage machine and procedures against the model. Invariants: a question
//! starts in steady drilling, its change comes after the first telemetry frame and the
//! decision once two more frames have reached the surface; the dysfunction a question is
//! scored on is the classifier's on that very run; the procedure starts at the fixed
//! decision time whenever the answer comes, and its ramps and checks land at fixed simulated
//! times, so the verdict does not depend on the trainee's clock; each procedure does what
//! PLAYBOOK.md's does (raise in steps while the torque swings, at most +60 rpm; pick up, stop
//! until at rest, restart below the lateral critical speed, tag bottom and build WOB); the
//! score keeps the name, the playbook's action and the outcome apart; no verdict says that
//! the playbook is wrong.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

use downhole_app::lab::Lab;
use downhole_app::quiz::procedure::{
    RAISE_EVERY_S, RAISE_MAX_RPM, RAISE_STEP_RPM, REST_MIN_S, RPM_RAMP_S, WOB_BUILD_S,
    lateral_critical_rpm, restart_rpm,
};
use downhole_app::quiz::run::{START_UP_S, VERDICT_WAIT_S};
use downhole_app::quiz::{CrewAction, POOL, Question, QuizRun, Stage, StepState, Timing, draw};
use downhole_model::{Dysfunction, Params, TELEMETRY_DELAY_S, TELEMETRY_FRAME_S};

/// Run `lab` to its stop time and let the quiz follow; repeat until the quiz is at `stage`.
fn run_to(lab: &mut Lab, quiz: &mut QuizRun, stage: Stage) {
    for _ in 0..10_000 {
        if quiz.stage() == stage {
            return;
        }
        assert!(lab.stop_at().is_some(), "a stop is always ahead (t = {})", lab.time());
        lab.advance_steps(u64::MAX / 4); // never past the stop time
        quiz.update(lab).expect("the quiz follows the run");
    }
    panic!("never reached {stage:?}, t = {}", lab.time());
}

/// The pool's question `id`.
fn question(id: &str) -> Question {
    Question::of(POOL.iter().find(|s| s.id == id).expect("in the pool"))
}

/// A quiz of one question `id`, at its decision.
fn at_decision(id: &str) -> (Lab, QuizRun) {
    let (mut lab, _) = Lab::new(Params::default());
    let mut quiz = QuizRun::with_questions(3, vec![question(id)], &mut lab).unwrap();
    run_to(&mut lab, &mut quiz, Stage::Answering);
    (lab, quiz)
}

#[test]
fn the_decision_comes_two_telemetry_frames_after_the_change_in_steady_drilling() {
    let timing = Timing::of(TELEMETRY_FRAME_S, TELEMETRY_DELAY_S);
    assert_eq!(timing.change_s, TELEMETRY_FRAME_S);
    assert_eq!(timing.decision_s, 3.0 * TELEMETRY_FRAME_S + TELEMETRY_DELAY_S);
    let (mut lab, _) = Lab::new(Params::default());
    let q = question("rpm_cut_horizontal");
    let mut quiz = QuizRun::with_questions(3, vec![q], &mut lab).unwrap();
    assert_eq!(quiz.timing(), timing);
    assert_eq!(quiz.status().start, "steady");
    assert_eq!(quiz.status().scenario, "rpm_cut_horizontal");
    // Steady drilling from t = 0: the bit turns at the set speed at once.
    assert!((lab.sim().state().phi_dot - q.params.rpm * std::f64::consts::TAU / 60.0).abs() < 1e-9);
    // Until the change nothing moves the set point; by the decision it is the change's.
    while lab.time() < timing.change_s - 1e-9 {
        assert_eq!(lab.params().rpm, 60.0, "at {} s", lab.time());
        lab.advance_steps(u64::MAX / 4);
        quiz.update(&mut lab).unwrap();
    }
    run_to(&mut lab, &mut quiz, Stage::Answering);
    assert!((lab.time() - timing.decision_s).abs() < 1e-6, "stopped at {}", lab.time());
    assert_eq!(lab.params().rpm, 35.0);
    // Two frames measured after the change have arrived, the second just now.
    let frames: Vec<f64> = lab.telemetry().arrived().map(|f| f.measured_to_s).collect();
    assert_eq!(frames, [TELEMETRY_FRAME_S, 2.0 * TELEMETRY_FRAME_S, 3.0 * TELEMETRY_FRAME_S]);
    assert!(!quiz.revealed());
    assert_eq!(quiz.answers().len(), 0);
    assert_eq!(lab.metrics().dysfunction(), Dysfunction::StickSlip);
}

#[test]
fn raise_rpm_steps_up_20_rpm_every_10_s_while_the_torque_swings_at_most_60() {
    let (mut lab, mut quiz) = at_decision("rpm_cut_horizontal");
    let decision = quiz.timing().decision_s;
    quiz.answer(&mut lab, Dysfunction::StickSlip, CrewAction::RaiseRpm).unwrap();
    let mut rpm_at = Vec::new();
    let mut last = lab.params().rpm;
    while quiz.stage() == Stage::Acting {
        lab.advance_steps(1_000); // 0.1 s at a time, never past the stop
        if lab.at_stop() {
            quiz.update(&mut lab).unwrap();
        }
        let t = lab.time() - decision;
        for k in 0..3 {
            let ramp_end = k as f64 * RAISE_EVERY_S + RPM_RAMP_S;
            if (t - ramp_end).abs() < 1e-6 {
                rpm_at.push(lab.params().rpm);
            }
        }
        // A ramp moves the set point smoothly: never more than its rate allows in 0.1 s.
        let rate = RAISE_STEP_RPM / RPM_RAMP_S;
        assert!(lab.params().rpm - last <= rate * 0.1 + 1e-9, "at {t} s");
        last = lab.params().rpm;
    }
    // The torque swings in stick-slip: three raises to +60 rpm, each done at its time.
    let base = 35.0;
    let expect: Vec<f64> = (1..=3).map(|k| base + RAISE_STEP_RPM * k as f64).collect();
    assert_eq!(rpm_at, expect, "the set point at the end of each ramp");
    assert_eq!(lab.params().rpm, base + RAISE_MAX_RPM, "at most +60 rpm");
    let a = &quiz.answers()[0];
    let checks: Vec<&str> = a.procedure.steps().iter().filter_map(|s| s.note.as_deref()).collect();
    assert_eq!(checks.len(), 3, "{checks:?}");
    assert!(checks[0].contains("swings") && checks[0].contains("raise again"), "{checks:?}");
    assert_eq!(a.procedure.finished_s().unwrap() - decision, 3.0 * RAISE_EVERY_S);
    assert!(a.procedure.steps().iter().all(|s| s.state == StepState::Done));
    // The verdict: the procedure's end plus the documented wait, stick-slip gone.
    let v = a.outcome.unwrap();
    assert!((v.t - a.procedure.finished_s().unwrap() - VERDICT_WAIT_S).abs() < 1e-6);
    assert_eq!((a.named_right(), a.playbook_action(), a.cured()), (true, true, Some(true)));
    assert_eq!(a.points(), 3);
}

#[test]
fn raise_rpm_stops_raising_once_the_surface_torque_is_steady() {
    // No dysfunction at 48 rpm: the first raise, then the torque is steady: no second one.
    let (mut lab, mut quiz) = at_decision("wob_up_horizontal");
    let decision = quiz.timing().decision_s;
    quiz.answer(&mut lab, Dysfunction::None, CrewAction::RaiseRpm).unwrap();
    run_to(&mut lab, &mut quiz, Stage::Verdict);
    let a = &quiz.answers()[0];
    assert_eq!(lab.params().rpm, 48.0 + RAISE_STEP_RPM);
    assert_eq!(a.procedure.finished_s().unwrap() - decision, RAISE_EVERY_S);
    let note = a.procedure.steps().iter().find_map(|s| s.note.clone()).unwrap();
    assert!(note.contains("steady"), "{note}");
    // Not the playbook's answer to no dysfunction.
    assert!(!a.playbook_action());
}

#[test]
fn the_restart_picks_up_stops_until_at_rest_restarts_below_the_critical_and_builds_wob() {
    let (mut lab, mut quiz) = at_decision("rpm_cut_horizontal");
    let before = *lab.params();
    let decision = quiz.timing().decision_s;
    quiz.answer(&mut lab, Dysfunction::StickSlip, CrewAction::OffBottomRestart).unwrap();
    let mut seen_at_rest = false;
    let mut max_rpm_off_bottom: f64 = 0.0;
    while quiz.stage() == Stage::Acting {
        lab.advance_steps(u64::MAX / 4);
        let p = *lab.params();
        if p.wob_kn == 0.0 {
            max_rpm_off_bottom = max_rpm_off_bottom.max(p.rpm);
        }
        if p.rpm == 0.0 && p.wob_kn == 0.0 && downhole_app::quiz::procedure::string_at_rest(&lab) {
            seen_at_rest = true;
        }
        quiz.update(&mut lab).unwrap();
    }
    let a = &quiz.answers()[0];
    let steps = a.procedure.steps();
    let wait = steps
        .iter()
        .find(|s| {
            s.text(downhole_app::units::Units::Si).starts_with("wait until the string is at rest")
        })
        .unwrap();
    let waited = wait.ended_s.unwrap() - wait.started_s.unwrap();
    assert!(waited >= REST_MIN_S - 1e-6, "waited {waited} s");
    assert!(seen_at_rest, "the string came to rest before the restart");
    assert!(wait.note.as_deref().unwrap().contains("at rest"), "{:?}", wait.note);
    // Off bottom it turned no faster than the restart speed, below the lateral critical.
    let restart = restart_rpm(&before);
    assert_eq!(max_rpm_off_bottom, restart);
    assert!(restart <= 0.6 * lateral_critical_rpm(&before, before.wob_kn));
    assert!(restart <= before.rpm);
    // Tagged bottom and built the WOB back over its ramp; the verdict waited the start-up.
    let tag = a.procedure.tagged_bottom_s().unwrap();
    assert!((a.procedure.finished_s().unwrap() - tag - WOB_BUILD_S).abs() < 1e-6);
    assert_eq!(lab.params().wob_kn, before.wob_kn);
    let v = a.outcome.unwrap().t;
    assert!((v - (tag + START_UP_S).max(tag + WOB_BUILD_S + VERDICT_WAIT_S)).abs() < 1e-6);
    assert!(wait.started_s.unwrap() > decision);
    let text = quiz.explanation(downhole_app::units::Units::Si).join(" ");
    assert!(text.contains("start-up"), "{text}");
}

#[test]
fn the_verdict_does_not_depend_on_when_the_answer_comes() {
    let verdict = |idle_frames: usize| {
        let (mut lab, mut quiz) = at_decision("rpm_cut_horizontal");
        for _ in 0..idle_frames {
            lab.advance(0.05, &|| false); // the trainee thinks; the lab waits at the stop
            quiz.update(&mut lab).unwrap();
        }
        quiz.answer(&mut lab, Dysfunction::StickSlip, CrewAction::ReduceWob).unwrap();
        run_to(&mut lab, &mut quiz, Stage::Verdict);
        (lab.time(), *lab.sim().state(), quiz.answers()[0].outcome.unwrap().metrics)
    };
    assert_eq!(verdict(0), verdict(40));
}

#[test]
fn the_score_keeps_the_name_the_playbook_and_the_outcome_apart() {
    let score = |named: Dysfunction, action: CrewAction| {
        let (mut lab, mut quiz) = at_decision("rpm_cut_horizontal");
        quiz.answer(&mut lab, named, action).unwrap();
        run_to(&mut lab, &mut quiz, Stage::Verdict);
        let a = quiz.answers()[0].clone();
        let status = quiz.status();
        let s = &status.answers[0];
        assert_eq!(
            (s.named_right, s.playbook_action, s.cured, s.points),
            (a.named_right(), a.playbook_action(), a.cured(), a.points())
        );
        assert_eq!(s.scenario, "rpm_cut_horizontal");
        assert_eq!(quiz.score(), (a.points(), 3));
        let text = quiz.explanation(downhole_app::units::Units::Si).join(" ");
        for wrong in ["model wins", "disagree", "playbook is wrong", "playbook fails"] {
            assert!(!text.contains(wrong), "{text}");
        }
        (a.named_right(), a.playbook_action(), a.cured())
    };
    // Wrong name, the playbook's first response, cured: two of three.
    assert_eq!(score(Dysfunction::None, CrewAction::RaiseRpm), (false, true, Some(true)));
    // Right name, not the playbook's, not cured: one.
    assert_eq!(score(Dysfunction::StickSlip, CrewAction::ReduceRpm), (true, false, Some(false)));
}

#[test]
fn more_wob_on_tumbling_is_explained_by_the_limit_the_playbook_lists() {
    let (mut lab, mut quiz) = at_decision("angle_built_30");
    assert_eq!(lab.metrics().dysfunction(), Dysfunction::Tumbling);
    quiz.answer(&mut lab, Dysfunction::Tumbling, CrewAction::IncreaseWob).unwrap();
    run_to(&mut lab, &mut quiz, Stage::Verdict);
    let a = &quiz.answers()[0];
    assert!(a.playbook_action(), "the playbook's second response to tumbling");
    assert_eq!(a.cured(), Some(false), "{:?}", a.outcome);
    let text = quiz.explanation(downhole_app::units::Units::Si).join(" ");
    assert!(text.contains("cannot show") && text.contains("softening the span"), "{text}");
    assert!(!text.contains("model wins"), "{text}");
    // The collar grazes the wall 4 % of the time: the verdict says why the rig floor hardly
    // saw it.
    assert!(text.contains("touched the wall only 4 %") && text.contains("read LOW"), "{text}");
}

#[test]
fn the_status_names_the_scenario_the_start_and_the_step_running() {
    let (mut lab, mut quiz) = at_decision("rpm_cut_horizontal");
    quiz.answer(&mut lab, Dysfunction::StickSlip, CrewAction::OffBottomRestart).unwrap();
    let s = quiz.status();
    assert_eq!(s.stage, Stage::Acting);
    assert_eq!(s.step.as_deref(), Some("pick up off bottom: WOB to 0 over 3 s"));
    assert_eq!(s.steps.len(), 6);
    assert_eq!(s.steps[0].state, "running");
    assert!(s.steps[1..].iter().all(|x| x.state == "pending"));
    let json = serde_json::to_string(&s).unwrap();
    for key in ["\"scenario\":", "\"start\":\"steady\"", "\"change\":", "\"step\":", "\"steps\":"] {
        assert!(json.contains(key), "{key} in {json}");
    }
    assert!(quiz.answer(&mut lab, Dysfunction::None, CrewAction::KeepDrilling).is_err());
}

#[test]
fn the_draw_is_seeded_and_covers_the_pool() {
    assert_eq!(draw(7, 5), draw(7, 5));
    assert_ne!(draw(7, 5), draw(8, 5));
    for seed in 0..20 {
        let mut ids: Vec<&str> = draw(seed, POOL.len()).iter().map(|q| q.scenario.id).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), POOL.len(), "seed {seed}: a shuffled deck");
    }
}
