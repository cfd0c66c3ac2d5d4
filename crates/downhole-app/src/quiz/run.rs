//! A quiz being taken: the stage machine. Each question starts in steady drilling; its
//! scenario's change comes after the first telemetry frame ([`Timing::change_s`]) and the
//! run stops for the answer once two more frames have reached the surface
//! ([`Timing::decision_s`]: 34 s with 10 s frames). The trainee, who sees only the driller's
//! view, names the dysfunction and picks an action; the action's procedure
//! ([`Procedure::for_action`]) starts at exactly the decision time, whenever the answer
//! comes, and its steps run on the lab's stop times; the verdict comes [`VERDICT_WAIT_S`]
//! after its last step (and no sooner than [`START_UP_S`] after the bit tagged bottom), once
//! the motion after it has settled. Then the downhole views are revealed with the verdict
//! ([`crate::quiz::verdict`]).
//!
//! The score separates three things, a point each: the **name** (the classifier's
//! dysfunction on this run at the decision), the **playbook's action** (the action is one of
//! PLAYBOOK.md's responses to that dysfunction) and the **outcome in the model** (no
//! dysfunction at the verdict).

use downhole_model::{CriticalSpeed, Dysfunction, Metrics, Params};
use serde::Serialize;

use crate::lab::Lab;
use crate::quiz::playbook::{CrewAction, playbook};
use crate::quiz::pool::{Question, Scenario, draw};
use crate::quiz::procedure::{Procedure, StepState};

/// Questions in a quiz.
pub const QUESTIONS: usize = 5;
/// Simulated time from the end of the procedure to the verdict (s): every scenario of the
/// pool has settled by then, whatever the action (docs/MODEL-NOTES.md, "The crew quiz").
pub const VERDICT_WAIT_S: f64 = 30.0;
/// PLAYBOOK.md: the first minute after tagging bottom is a start-up, not scored; a verdict
/// after a tag-bottom comes no sooner than this (s).
pub const START_UP_S: f64 = 60.0;
/// Simulation speed the quiz runs at (simulated s per wall-clock s); the trainee may
/// change it, which changes nothing but the wait.
pub const QUIZ_SPEED: f64 = 5.0;

/// Where a question stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// The scenario runs towards the decision time.
    Observing,
    /// Stopped at the decision time, waiting for the answer.
    Answering,
    /// The chosen procedure runs, then the motion settles.
    Acting,
    /// The verdict is shown and the downhole views revealed.
    Verdict,
    /// Every question answered.
    Finished,
}

/// The times of a question, from the telemetry's frame length and delay.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Timing {
    /// The scenario's change starts (s): one frame of steady drilling has been measured.
    pub change_s: f64,
    /// The run stops for the answer (s): two frames after the change have reached the
    /// surface.
    pub decision_s: f64,
}

impl Timing {
    /// The times for telemetry frames of `frame_s` that reach the surface `delay_s` after
    /// they close: the change at `frame_s`, the decision at `3 frame_s + delay_s`.
    pub fn of(frame_s: f64, delay_s: f64) -> Self {
        Self { change_s: frame_s, decision_s: 3.0 * frame_s + delay_s }
    }
}

/// The classifier's reading of the run at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// Simulated time (s).
    pub t: f64,
    /// The dysfunction named by the rule.
    pub dysfunction: Dysfunction,
    /// The window metrics behind it.
    pub metrics: Metrics,
    /// The parameters then.
    pub params: Params,
    /// The critical speed of steady drilling at the parameters then.
    pub critical: CriticalSpeed,
    /// The lateral critical speed at the parameters then (rpm).
    pub lateral_critical_rpm: f64,
}

impl Reading {
    /// The reading of `lab` now.
    pub fn of(lab: &Lab) -> Self {
        let p = *lab.params();
        Self {
            t: lab.time(),
            dysfunction: lab.metrics().dysfunction(),
            metrics: *lab.metrics(),
            params: p,
            critical: lab.critical_speed(),
            lateral_critical_rpm: crate::quiz::procedure::lateral_critical_rpm(&p, p.wob_kn),
        }
    }
}

/// One answered question.
#[derive(Clone, Debug, PartialEq)]
pub struct Answer {
    /// The scenario asked.
    pub scenario: &'static Scenario,
    /// What the trainee named.
    pub named: Dysfunction,
    /// What the trainee did.
    pub action: CrewAction,
    /// The classifier at the decision.
    pub found: Reading,
    /// The procedure carried out (its steps, done and to come).
    pub procedure: Procedure,
    /// The verdict's time, once the procedure has ended (s).
    pub verdict_s: Option<f64>,
    /// The classifier at the verdict.
    pub outcome: Option<Reading>,
}

impl Answer {
    /// The name was the classifier's.
    pub fn named_right(&self) -> bool {
        self.named == self.found.dysfunction
    }

    /// The action is one of the playbook's responses to what the run showed.
    pub fn playbook_action(&self) -> bool {
        playbook(self.found.dysfunction).contains(&self.action)
    }

    /// The action is the playbook's first response.
    pub fn first_response(&self) -> bool {
        playbook(self.found.dysfunction).first() == Some(&self.action)
    }

    /// No dysfunction at the verdict (`None` before it).
    pub fn cured(&self) -> Option<bool> {
        self.outcome.map(|o| o.dysfunction == Dysfunction::None)
    }

    /// Points: one for the name, one for the playbook's action, one for the outcome.
    pub fn points(&self) -> u32 {
        u32::from(self.named_right())
            + u32::from(self.playbook_action())
            + u32::from(self.cured() == Some(true))
    }
}

/// A quiz in progress.
#[derive(Clone, Debug)]
pub struct QuizRun {
    seed: u64,
    questions: Vec<Question>,
    index: usize,
    stage: Stage,
    answers: Vec<Answer>,
    timing: Timing,
    /// The current question's change (a procedure of the scenario's, run while observing).
    change: Procedure,
    /// The classifier at the decision of the current question.
    found: Option<Reading>,
}

impl QuizRun {
    /// A quiz of [`QUESTIONS`] questions drawn with `seed`; `lab` starts the first one.
    pub fn start(seed: u64, lab: &mut Lab) -> Result<Self, String> {
        Self::with_questions(seed, draw(seed, QUESTIONS), lab)
    }

    /// A quiz of these questions (at least one; an instructor's own set, or a test's);
    /// `lab` starts the first one.
    pub fn with_questions(
        seed: u64,
        questions: Vec<Question>,
        lab: &mut Lab,
    ) -> Result<Self, String> {
        if questions.is_empty() {
            return Err("a quiz needs at least one question".to_owned());
        }
        let mut quiz = Self {
            seed,
            questions,
            index: 0,
            stage: Stage::Observing,
            answers: Vec::new(),
            timing: Timing::of(lab.telemetry().frame_s(), lab.telemetry().delay_s()),
            change: Procedure::of_steps(Vec::new()),
            found: None,
        };
        quiz.begin(lab)?;
        Ok(quiz)
    }

    /// Put `lab` at the start of the current question, running towards its change.
    fn begin(&mut self, lab: &mut Lab) -> Result<(), String> {
        let q = self.questions[self.index];
        lab.set_stop_at(None);
        lab.set_params(q.params)?;
        lab.set_start(q.start)?;
        self.timing = Timing::of(lab.telemetry().frame_s(), lab.telemetry().delay_s());
        let c = &q.scenario.change;
        self.change = Procedure::change(self.timing.change_s, c.to, c.over_s, c.what.to_owned());
        lab.speed = QUIZ_SPEED;
        self.stage = Stage::Observing;
        self.found = None;
        self.observe(lab)
    }

    /// While observing, at a stop: the change's next step, else the decision.
    fn observe(&mut self, lab: &mut Lab) -> Result<(), String> {
        let decision = self.timing.decision_s;
        if lab.time() + 0.5 * lab.params().dt >= decision {
            self.found = Some(Reading::of(lab));
            self.stage = Stage::Answering;
            return Ok(());
        }
        let next = self.change.advance(lab)?.map_or(decision, |t| t.min(decision));
        lab.set_stop_at(Some(next));
        lab.paused = false;
        Ok(())
    }

    /// While acting, at a stop: the procedure's next step, then the wait for the verdict,
    /// then the verdict.
    fn act(&mut self, lab: &mut Lab) -> Result<(), String> {
        let Some(a) = self.answers.last_mut() else { return Ok(()) };
        let verdict_s = match a.verdict_s {
            Some(v) => v,
            None => match a.procedure.advance(lab)? {
                Some(t) => {
                    lab.set_stop_at(Some(t));
                    lab.paused = false;
                    return Ok(());
                }
                None => {
                    let end = a.procedure.finished_s().unwrap_or(lab.time());
                    let after_tag = a.procedure.tagged_bottom_s().map_or(0.0, |t| t + START_UP_S);
                    let v = (end + VERDICT_WAIT_S).max(after_tag);
                    a.verdict_s = Some(v);
                    v
                }
            },
        };
        if lab.time() + 0.5 * lab.params().dt >= verdict_s {
            a.outcome = Some(Reading::of(lab));
            lab.set_stop_at(None);
            self.stage = Stage::Verdict;
        } else {
            lab.set_stop_at(Some(verdict_s));
            lab.paused = false;
        }
        Ok(())
    }

    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Where the quiz stands.
    pub fn stage(&self) -> Stage {
        self.stage
    }

    /// The current question's times.
    pub fn timing(&self) -> Timing {
        self.timing
    }

    /// The current question (0-based) and how many there are.
    pub fn position(&self) -> (usize, usize) {
        (self.index, self.questions.len())
    }

    /// The current question.
    pub fn question(&self) -> &Question {
        &self.questions[self.index.min(self.questions.len() - 1)]
    }

    /// The current question's change, as it runs while observing.
    pub fn change(&self) -> &Procedure {
        &self.change
    }

    /// The answers so far.
    pub fn answers(&self) -> &[Answer] {
        &self.answers
    }

    /// The answer to the current question, once given.
    pub fn current_answer(&self) -> Option<&Answer> {
        (self.answers.len() > self.index).then(|| &self.answers[self.index])
    }

    /// Points so far and the most there can be (three a question).
    pub fn score(&self) -> (u32, u32) {
        (self.answers.iter().map(Answer::points).sum(), 3 * self.questions.len() as u32)
    }

    /// True when the downhole views may be shown (the verdict and after).
    pub fn revealed(&self) -> bool {
        matches!(self.stage, Stage::Verdict | Stage::Finished)
    }

    /// Follow the simulation (call every frame after stepping): at each stop, the change's
    /// or the procedure's next step, the decision, the verdict. The lab must not be changed
    /// by anyone else meanwhile.
    pub fn update(&mut self, lab: &mut Lab) -> Result<(), String> {
        if !lab.at_stop() {
            return Ok(());
        }
        match self.stage {
            Stage::Observing => self.observe(lab),
            Stage::Acting => self.act(lab),
            _ => Ok(()),
        }
    }

    /// Answer the current question: `named` the dysfunction, `action` what to do. Only
    /// while [`Stage::Answering`]; the procedure starts at the decision time whenever this
    /// comes.
    pub fn answer(
        &mut self,
        lab: &mut Lab,
        named: Dysfunction,
        action: CrewAction,
    ) -> Result<(), String> {
        let found = match (self.stage, self.found) {
            (Stage::Answering, Some(f)) => f,
            (stage, _) => {
                return Err(format!(
                    "quiz_answer: no question is waiting for an answer (the quiz is {})",
                    stage_name(stage)
                ));
            }
        };
        self.answers.push(Answer {
            scenario: self.questions[self.index].scenario,
            named,
            action,
            found,
            procedure: Procedure::for_action(action, lab.params()),
            verdict_s: None,
            outcome: None,
        });
        self.stage = Stage::Acting;
        self.act(lab)
    }

    /// After a verdict: the next question, or the end of the quiz.
    pub fn next(&mut self, lab: &mut Lab) -> Result<(), String> {
        if self.stage != Stage::Verdict {
            return Ok(());
        }
        if self.index + 1 < self.questions.len() {
            self.index += 1;
            self.begin(lab)
        } else {
            self.stage = Stage::Finished;
            lab.set_stop_at(None);
            lab.paused = true;
            Ok(())
        }
    }

    /// The verdict of the current question in sentences quoting the run, its quantities in
    /// `units` (empty before).
    pub fn explanation(&self, units: crate::units::Units) -> Vec<String> {
        match self.current_answer() {
            Some(a) if a.outcome.is_some() => crate::quiz::verdict::explain(a, units),
            _ => Vec::new(),
        }
    }

    /// The step running now, its numbers in `units`: the procedure's while acting, the
    /// change's while observing.
    pub fn running_step(&self, units: crate::units::Units) -> Option<String> {
        match self.stage {
            Stage::Observing => self.change.current().map(|s| s.text(units)),
            Stage::Acting => {
                let a = self.current_answer()?;
                match a.procedure.current() {
                    Some(s) => Some(s.text(units)),
                    None => a.verdict_s.map(|_| WATCH_TEXT.to_owned()),
                }
            }
            _ => None,
        }
    }

    /// The JS API's view of the quiz.
    pub fn status(&self) -> QuizStatus {
        let (score, max_score) = self.score();
        let q = self.question();
        let current = self.current_answer();
        QuizStatus {
            seed: self.seed,
            question: self.index + 1,
            questions: self.questions.len(),
            stage: self.stage,
            scenario: q.scenario.id,
            start: q.start.name(),
            change: crate::lessons::template::quantities(
                q.scenario.change.what,
                crate::units::Units::Si,
            ),
            change_s: self.timing.change_s,
            decision_s: self.timing.decision_s,
            verdict_s: current.and_then(|a| a.verdict_s),
            step: self.running_step(crate::units::Units::Si),
            steps: current
                .map(|a| {
                    a.procedure
                        .steps()
                        .iter()
                        .map(|s| StepStatus {
                            text: s.text(crate::units::Units::Si),
                            state: match s.state {
                                StepState::Pending => "pending",
                                StepState::Running => "running",
                                StepState::Done => "done",
                            },
                            started_s: s.started_s,
                            ended_s: s.ended_s,
                            note: s.note.clone(),
                        })
                        .collect()
                })
                .unwrap_or_default(),
            score,
            max_score,
            revealed: self.revealed(),
            answers: self
                .answers
                .iter()
                .map(|a| AnswerStatus {
                    scenario: a.scenario.id,
                    named: a.named.id(),
                    action: a.action.id(),
                    found: a.found.dysfunction.id(),
                    found_lateral: a.found.metrics.lateral_state().as_str(),
                    found_torsional: a.found.metrics.torsional_state().as_str(),
                    outcome: a.outcome.map(|o| o.dysfunction.id()),
                    named_right: a.named_right(),
                    playbook_action: a.playbook_action(),
                    cured: a.cured(),
                    points: a.points(),
                    verdict_s: a.verdict_s,
                })
                .collect(),
        }
    }
}

/// The step shown while the motion settles after the procedure.
pub const WATCH_TEXT: &str = "watch the motion settle before the verdict";

fn stage_name(s: Stage) -> &'static str {
    match s {
        Stage::Observing => "still running towards the decision time",
        Stage::Answering => "waiting for an answer",
        Stage::Acting => "running the chosen procedure",
        Stage::Verdict => "showing a verdict",
        Stage::Finished => "finished",
    }
}

/// One step of a procedure as the JS API reports it.
#[derive(Clone, Debug, Serialize)]
pub struct StepStatus {
    /// What it does, in words.
    pub text: String,
    /// `pending`, `running` or `done`.
    pub state: &'static str,
    /// When it started (s).
    pub started_s: Option<f64>,
    /// When it ended (s).
    pub ended_s: Option<f64>,
    /// What a check found.
    pub note: Option<String>,
}

/// One answer as the JS API reports it.
#[derive(Clone, Debug, Serialize)]
pub struct AnswerStatus {
    /// The scenario's id.
    pub scenario: &'static str,
    /// The dysfunction named (id).
    pub named: &'static str,
    /// The action chosen (id).
    pub action: &'static str,
    /// The classifier's dysfunction at the decision (id).
    pub found: &'static str,
    /// The lateral state behind it.
    pub found_lateral: &'static str,
    /// The torsional state behind it.
    pub found_torsional: &'static str,
    /// The classifier's dysfunction at the verdict (id), once it has come.
    pub outcome: Option<&'static str>,
    /// The name was the classifier's: a point.
    pub named_right: bool,
    /// The action is one of the playbook's responses to what the run showed: a point.
    pub playbook_action: bool,
    /// No dysfunction at the verdict (`None` before it): a point.
    pub cured: Option<bool>,
    /// Points for this answer (0 to 3).
    pub points: u32,
    /// Simulated time of the verdict, once the procedure has ended (s).
    pub verdict_s: Option<f64>,
}

/// The quiz as the JS API reports it.
#[derive(Clone, Debug, Serialize)]
pub struct QuizStatus {
    /// The seed.
    pub seed: u64,
    /// The current question, 1-based.
    pub question: usize,
    /// Questions in all.
    pub questions: usize,
    /// Where it stands.
    pub stage: Stage,
    /// The current question's scenario id.
    pub scenario: &'static str,
    /// How its run started: `steady` (steady drilling) or `rest`.
    pub start: &'static str,
    /// What changes while drilling, in words.
    pub change: String,
    /// Simulated time of the change (s).
    pub change_s: f64,
    /// Simulated time of the decision (s).
    pub decision_s: f64,
    /// Simulated time of the verdict, once the procedure has ended (s).
    pub verdict_s: Option<f64>,
    /// The step running now (the change's, the procedure's, or the wait for the verdict).
    pub step: Option<String>,
    /// The current answer's procedure, step by step (empty before the answer).
    pub steps: Vec<StepStatus>,
    /// Points so far.
    pub score: u32,
    /// The most there can be (three a question).
    pub max_score: u32,
    /// The downhole views are shown.
    pub revealed: bool,
    /// The answers so far.
    pub answers: Vec<AnswerStatus>,
}
