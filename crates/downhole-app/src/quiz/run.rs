//! A quiz being taken: each question runs its scenario to [`DECISION_S`] and stops there;
//! the trainee, who sees only the driller's view, names the dysfunction and picks an
//! action; the action is applied at exactly [`DECISION_S`] (whenever the answer comes) and
//! the run goes on for [`OUTCOME_S`]; then the downhole views are revealed with the verdict.
//! Both answers are scored against the classifier on this run: the dysfunction it names at
//! the decision, and whether that dysfunction is gone at the end.

use downhole_model::{CriticalSpeed, Dysfunction, Metrics, Params};
use serde::Serialize;

use crate::lab::Lab;
use crate::quiz::playbook::{CrewAction, playbook};
use crate::quiz::pool::{Question, draw};

/// Questions in a quiz.
pub const QUESTIONS: usize = 5;
/// Simulated time at which the trainee decides (s): two telemetry frames have arrived.
pub const DECISION_S: f64 = 25.0;
/// Simulated time from the decision to the verdict (s).
pub const OUTCOME_S: f64 = 20.0;
/// Simulation speed the quiz runs at (simulated s per wall-clock s); the trainee may
/// change it, which changes nothing but the wait.
pub const QUIZ_SPEED: f64 = 4.0;

/// Where a question stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// The scenario runs towards the decision time.
    Observing,
    /// Stopped at the decision time, waiting for the answer.
    Answering,
    /// The chosen action runs.
    Acting,
    /// The verdict is shown and the downhole views revealed.
    Verdict,
    /// Every question answered.
    Finished,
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
    /// The rotary speed set then (rpm).
    pub rpm: f64,
    /// The critical speed of steady drilling at the parameters then.
    pub critical: CriticalSpeed,
    /// The unbalance's rotating force m e Ω² at the set speed (N).
    pub unbalance_force_n: f64,
    /// Well inclination (°).
    pub alpha_deg: f64,
}

impl Reading {
    fn of(lab: &Lab) -> Self {
        let d = &lab.sim().model().derived;
        Self {
            t: lab.time(),
            dysfunction: lab.metrics().dysfunction(),
            metrics: *lab.metrics(),
            rpm: lab.params().rpm,
            critical: lab.critical_speed(),
            unbalance_force_n: d.me * d.omega * d.omega,
            alpha_deg: lab.params().alpha_deg,
        }
    }
}

/// One answered question.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Answer {
    /// What the trainee named.
    pub named: Dysfunction,
    /// What the trainee did.
    pub action: CrewAction,
    /// The classifier at the decision.
    pub found: Reading,
    /// The classifier at the end (once the action has run).
    pub outcome: Option<Reading>,
    /// The parameters before the action.
    pub before: Params,
}

impl Answer {
    /// The name was the classifier's.
    pub fn named_right(&self) -> bool {
        self.named == self.found.dysfunction
    }

    /// The action left no dysfunction at the end (`None` while it runs).
    pub fn action_worked(&self) -> Option<bool> {
        self.outcome.map(|o| o.dysfunction == Dysfunction::None)
    }

    /// Points: one for the name, one for an action that worked.
    pub fn points(&self) -> u32 {
        u32::from(self.named_right()) + u32::from(self.action_worked() == Some(true))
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
    /// Parameter changes still to come: (simulated time, parameters).
    pending: Vec<(f64, Params)>,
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
            pending: Vec::new(),
            found: None,
        };
        quiz.begin(lab)?;
        Ok(quiz)
    }

    /// Put `lab` at the start of the current question, running towards the decision.
    fn begin(&mut self, lab: &mut Lab) -> Result<(), String> {
        let q = &self.questions[self.index];
        lab.set_stop_at(None);
        lab.set_params(q.params)?;
        lab.set_start(q.start)?;
        lab.set_stop_at(Some(DECISION_S));
        lab.speed = QUIZ_SPEED;
        lab.paused = false;
        self.stage = Stage::Observing;
        self.pending.clear();
        self.found = None;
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

    /// The current question (0-based) and how many there are.
    pub fn position(&self) -> (usize, usize) {
        (self.index, self.questions.len())
    }

    /// The current question.
    pub fn question(&self) -> &Question {
        &self.questions[self.index.min(self.questions.len() - 1)]
    }

    /// The answers so far.
    pub fn answers(&self) -> &[Answer] {
        &self.answers
    }

    /// The answer to the current question, once given.
    pub fn current_answer(&self) -> Option<&Answer> {
        (self.answers.len() > self.index).then(|| &self.answers[self.index])
    }

    /// Points so far and the most there can be.
    pub fn score(&self) -> (u32, u32) {
        (self.answers.iter().map(Answer::points).sum(), 2 * self.questions.len() as u32)
    }

    /// True when the downhole views may be shown (the verdict and after).
    pub fn revealed(&self) -> bool {
        matches!(self.stage, Stage::Verdict | Stage::Finished)
    }

    /// Follow the simulation (call every frame after stepping): stop for the answer at the
    /// decision, apply the action's later changes at their times, read the verdict at the
    /// end. The lab must not be changed by anyone else meanwhile.
    pub fn update(&mut self, lab: &mut Lab) -> Result<(), String> {
        if !lab.at_stop() {
            return Ok(());
        }
        match self.stage {
            Stage::Observing => {
                self.found = Some(Reading::of(lab));
                self.stage = Stage::Answering;
            }
            Stage::Acting => {
                if let Some((_, p)) = (!self.pending.is_empty()).then(|| self.pending.remove(0)) {
                    lab.set_params(p)?;
                    self.schedule_next(lab);
                } else if let Some(a) = self.answers.last_mut() {
                    a.outcome = Some(Reading::of(lab));
                    lab.set_stop_at(None);
                    self.stage = Stage::Verdict;
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// Stop at the next change, or at the end of the outcome time; run on.
    fn schedule_next(&mut self, lab: &mut Lab) {
        let next = self.pending.first().map_or(DECISION_S + OUTCOME_S, |&(t, _)| t);
        lab.set_stop_at(Some(next));
        lab.paused = false;
    }

    /// Answer the current question: `named` the dysfunction, `action` what to do. Only
    /// while [`Stage::Answering`]; the action starts at [`DECISION_S`] whenever this comes.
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
        let before = *lab.params();
        let mut changes = action.changes(&before);
        if changes.first().is_some_and(|&(dt, _)| dt <= 0.0) {
            lab.set_params(changes.remove(0).1)?;
        }
        self.pending = changes.into_iter().map(|(dt, p)| (DECISION_S + dt, p)).collect();
        self.answers.push(Answer { named, action, found, outcome: None, before });
        self.stage = Stage::Acting;
        self.schedule_next(lab);
        Ok(())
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

    /// The verdict of the current question in sentences quoting the run (empty before).
    pub fn explanation(&self) -> Vec<String> {
        let Some(a) = self.current_answer() else { return Vec::new() };
        explain(a)
    }

    /// The JS API's view of the quiz.
    pub fn status(&self) -> QuizStatus {
        let (score, max_score) = self.score();
        QuizStatus {
            seed: self.seed,
            question: self.index + 1,
            questions: self.questions.len(),
            stage: self.stage,
            decision_s: DECISION_S,
            verdict_s: DECISION_S + OUTCOME_S,
            score,
            max_score,
            revealed: self.revealed(),
            answers: self
                .answers
                .iter()
                .map(|a| AnswerStatus {
                    named: a.named.id(),
                    action: a.action.id(),
                    found: a.found.dysfunction.id(),
                    found_lateral: a.found.metrics.lateral_state().as_str(),
                    found_torsional: a.found.metrics.torsional_state().as_str(),
                    outcome: a.outcome.map(|o| o.dysfunction.id()),
                    named_right: a.named_right(),
                    action_worked: a.action_worked(),
                    points: a.points(),
                })
                .collect(),
        }
    }
}

fn stage_name(s: Stage) -> &'static str {
    match s {
        Stage::Observing => "still running towards the decision time",
        Stage::Answering => "waiting for an answer",
        Stage::Acting => "running the chosen action",
        Stage::Verdict => "showing a verdict",
        Stage::Finished => "finished",
    }
}

/// The numbers behind a reading, in a clause.
fn evidence(r: &Reading) -> String {
    let m = &r.metrics;
    let states =
        format!("collar: {}, bit: {}", m.lateral_state().as_str(), m.torsional_state().as_str());
    let numbers = match r.dysfunction {
        Dysfunction::StickSlip => format!(
            "the bit stood still {:.0} % of the last 5 s, stick-slip index {:.2}",
            100.0 * m.bit_stick_fraction,
            m.ssi
        ),
        Dysfunction::TorsionalOscillation => {
            format!("bit speed swinging by ±{:.0} % without stopping", 100.0 * m.ssi)
        }
        Dysfunction::ForwardWhirl | Dysfunction::BackwardWhirl => format!(
            "whirl ratio {:+.2} turns of the centre per turn of the collar, orbit {:.0} % of \
             the clearance",
            m.whirl_ratio,
            100.0 * m.orbit_mean
        ),
        Dysfunction::Tumbling => format!(
            "wall contact {:.0} % of the time, sweeping {:.0}°",
            100.0 * m.contact_fraction,
            m.fan_span_deg
        ),
        Dysfunction::LateralVibration => format!(
            "the centre swinging {:.0} % of the clearance off the wall without going round \
             ({:+.2} turns per turn of the collar)",
            100.0 * m.orbit_mean,
            m.whirl_ratio
        ),
        Dysfunction::None => format!(
            "bit speed steady within ±{:.0} %, the centre moving {:.0} % of the clearance",
            100.0 * m.ssi,
            100.0 * m.orbit_mean
        ),
    };
    format!("{states}; {numbers}")
}

/// The verdict of answer `a` in sentences.
fn explain(a: &Answer) -> Vec<String> {
    let f = &a.found;
    let mut out = vec![format!(
        "At {:.0} s the classifier named {} ({}). You named {}: {}.",
        f.t,
        f.dysfunction.as_str(),
        evidence(f),
        a.named.as_str(),
        if a.named_right() { "right" } else { "not what the run shows" }
    )];
    let book = playbook(f.dysfunction);
    let in_book = book.contains(&a.action);
    let book_text: Vec<&str> = book.iter().map(|b| b.label()).collect();
    out.push(format!(
        "You chose: {}. The playbook's answer to {}: {}.",
        a.action.label(),
        f.dysfunction.as_str(),
        book_text.join("; or ")
    ));
    if let Some(o) = &a.outcome {
        let worked = o.dysfunction == Dysfunction::None;
        out.push(format!(
            "At {:.0} s, {:.0} s after the action, the classifier finds {} ({}): {}.",
            o.t,
            o.t - f.t,
            o.dysfunction.as_str(),
            evidence(o),
            match (f.dysfunction == Dysfunction::None, worked) {
                (true, true) => "drilling stayed free of dysfunction",
                (true, false) => "the action brought it on",
                (false, true) => "the action worked",
                (false, false) => "the action did not cure it",
            }
        ));
        if in_book && !worked && f.dysfunction != Dysfunction::None {
            out.push(format!(
                "Here the model and the playbook disagree, and the model wins: {}",
                why_it_stayed(o)
            ));
        } else if !in_book && worked {
            out.push(
                "Not the playbook's answer, but in this run it worked: the model is the judge."
                    .to_owned(),
            );
        }
    }
    out
}

/// Why the run still shows a dysfunction at reading `o`, from what the model knows of it.
fn why_it_stayed(o: &Reading) -> String {
    let m = &o.metrics;
    match o.dysfunction {
        Dysfunction::StickSlip => match o.critical {
            CriticalSpeed::Rpm(c) if o.rpm < c => format!(
                "at {:.0} rpm the drive runs below the critical speed of these parameters \
                 ({c:.0} rpm), where even steady drilling is unstable, so the bit keeps \
                 sticking ({:.0} % of the last 5 s).",
                o.rpm,
                100.0 * m.bit_stick_fraction
            ),
            CriticalSpeed::Rpm(c) => format!(
                "{:.0} rpm is above the critical speed of these parameters ({c:.0} rpm), \
                 where steady drilling, once reached, stays smooth; but this string was \
                 already stick-slipping, and stick-slip that is running keeps going above \
                 the critical speed (the hysteresis lesson): the bit still stood still {:.0} % \
                 of the last 5 s.",
                o.rpm,
                100.0 * m.bit_stick_fraction
            ),
            CriticalSpeed::AboveRange => format!(
                "steady drilling is unstable at every speed the top drive has with these \
                 parameters, and the bit still stood still {:.0} % of the last 5 s.",
                100.0 * m.bit_stick_fraction
            ),
            CriticalSpeed::Never => format!(
                "steady drilling is stable at these parameters, but the stick-slip already \
                 running had not died out within {OUTCOME_S:.0} s (the bit stood still {:.0} % \
                 of the last 5 s).",
                100.0 * m.bit_stick_fraction
            ),
        },
        Dysfunction::TorsionalOscillation => format!(
            "the bit no longer stops, but its speed still swings by ±{:.0} %: the oscillation \
             had not died out within {OUTCOME_S:.0} s.",
            100.0 * m.ssi
        ),
        Dysfunction::ForwardWhirl | Dysfunction::BackwardWhirl => {
            let push = if o.alpha_deg.abs() < 1.0 {
                "in a vertical well nothing holds the collar to one side, and"
            } else {
                "even with gravity holding it to the low side,"
            };
            format!(
                "{push} the collar's unbalance still turns with it at {:.0} rpm, a rotating \
                 push of {:.1} kN, and the collar still whirls (whirl ratio {:+.2}, wall contact \
                 {:.0} % of the time).",
                o.rpm,
                o.unbalance_force_n / 1e3,
                m.whirl_ratio,
                100.0 * m.contact_fraction
            )
        }
        Dysfunction::Tumbling => format!(
            "the collar still leaves and meets the wall ({:.0} % contact).",
            100.0 * m.contact_fraction
        ),
        Dysfunction::LateralVibration => format!(
            "at {:.0} rpm the collar still swings {:.0} % of the clearance off the wall.",
            o.rpm,
            100.0 * m.orbit_mean
        ),
        Dysfunction::None => String::new(),
    }
}

/// One answer as the JS API reports it.
#[derive(Clone, Debug, Serialize)]
pub struct AnswerStatus {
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
    /// The classifier's dysfunction at the end (id), once the action has run.
    pub outcome: Option<&'static str>,
    /// The name was right.
    pub named_right: bool,
    /// The action worked (`None` while it runs).
    pub action_worked: Option<bool>,
    /// Points for this answer.
    pub points: u32,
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
    /// Simulated time of each decision (s).
    pub decision_s: f64,
    /// Simulated time of each verdict (s).
    pub verdict_s: f64,
    /// Points so far.
    pub score: u32,
    /// The most there can be.
    pub max_score: u32,
    /// The downhole views are shown.
    pub revealed: bool,
    /// The answers so far.
    pub answers: Vec<AnswerStatus>,
}
