//! One lesson being taken, and the learner's progress over all of them.

use crate::lessons::spec::Lesson;
use crate::lessons::template;
use crate::lessons::vars::{Value, Vars};

/// A lesson in progress: the prediction, the current step and its live check.
#[derive(Clone, Debug)]
pub struct LessonRun {
    lesson: &'static Lesson,
    prediction: Option<usize>,
    step: usize,
    /// When the current step's conditions began to hold without a break (simulated s).
    since: Option<f64>,
    last_t: f64,
    /// The explanations of the steps met, filled when each was met.
    explained: Vec<String>,
}

impl LessonRun {
    /// Start `lesson` (its starting state is the app's to set).
    pub fn new(lesson: &'static Lesson) -> Self {
        Self { lesson, prediction: None, step: 0, since: None, last_t: 0.0, explained: Vec::new() }
    }

    /// The lesson.
    pub fn lesson(&self) -> &'static Lesson {
        self.lesson
    }

    /// Answer the prediction question (once; the steps begin then). The error names what
    /// is wrong.
    pub fn answer(&mut self, choice: usize) -> Result<(), String> {
        let n = self.lesson.prediction.choices.len();
        if choice >= n {
            return Err(format!("prediction choice {choice} is not one of 0 to {}", n - 1));
        }
        if self.prediction.is_none() {
            self.prediction = Some(choice);
        }
        Ok(())
    }

    /// The choice made, if any.
    pub fn prediction(&self) -> Option<usize> {
        self.prediction
    }

    /// The current step (equal to the number of steps once the goal is met).
    pub fn step(&self) -> usize {
        self.step
    }

    /// The explanations of the steps met so far, in order.
    pub fn explained(&self) -> &[String] {
        &self.explained
    }

    /// True once every step's check has been met by the simulation.
    pub fn goal_met(&self) -> bool {
        self.step >= self.lesson.steps.len()
    }

    /// True when the current step is met and its explanation is waiting to be read (the
    /// next instruction comes with [`LessonRun::next`]).
    pub fn waiting(&self) -> bool {
        !self.goal_met() && self.explained.len() > self.step
    }

    /// The current instruction, with its numbers (`None` before the prediction and after
    /// the goal).
    pub fn instruction(&self, vars: &Vars) -> Option<String> {
        if self.prediction.is_none() || self.goal_met() {
            return None;
        }
        Some(template::fill(&self.lesson.steps[self.step].instruction, vars))
    }

    /// Seconds the current step's conditions have held, against what it needs.
    pub fn held(&self) -> (f64, f64) {
        let need = self.lesson.steps.get(self.step).map_or(0.0, |s| s.hold_s);
        (self.since.map_or(0.0, |t0| (self.last_t - t0).max(0.0)), need)
    }

    /// Check the current step against the simulation now. A reset (time going back) starts
    /// the hold afresh.
    pub fn update(&mut self, vars: &Vars) {
        let t = match vars.get("t") {
            Some(Value::Num(t)) => t,
            _ => return,
        };
        if t < self.last_t {
            self.since = None;
        }
        self.last_t = t;
        if self.prediction.is_none() || self.goal_met() || self.waiting() {
            return;
        }
        let step = &self.lesson.steps[self.step];
        if !step.conditions.iter().all(|c| c.holds(vars)) {
            self.since = None;
            return;
        }
        let t0 = *self.since.get_or_insert(t);
        if t - t0 >= step.hold_s {
            self.explained.push(template::fill(&step.then, vars));
            self.since = None;
            if self.step + 1 == self.lesson.steps.len() {
                self.step += 1;
            }
        }
    }

    /// The JS API's view of the lesson.
    pub fn status(&self) -> LessonStatus {
        let (held_s, need_s) = self.held();
        LessonStatus {
            id: self.lesson.id.clone(),
            step: self.step,
            steps: self.lesson.steps.len(),
            prediction: self.prediction,
            prediction_given: self.prediction.is_some(),
            waiting: self.waiting(),
            goal_met: self.goal_met(),
            held_s,
            need_s,
            explained: self.explained.clone(),
        }
    }

    /// Go on to the next instruction after reading an explanation.
    pub fn next(&mut self) {
        if self.waiting() {
            self.step += 1;
            self.since = None;
        }
    }
}

/// A lesson in progress as `window.downhole.lesson_status()` reports it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct LessonStatus {
    /// The lesson's id.
    pub id: String,
    /// The current step, 0-based (equal to `steps` once the goal is met).
    pub step: usize,
    /// Steps in the lesson.
    pub steps: usize,
    /// The prediction chosen (0-based), if any.
    pub prediction: Option<usize>,
    /// Whether the prediction has been given.
    pub prediction_given: bool,
    /// The current step is met and its explanation waits to be read.
    pub waiting: bool,
    /// Every step met by the simulation.
    pub goal_met: bool,
    /// Seconds the current step's conditions have held.
    pub held_s: f64,
    /// Seconds they must hold.
    pub need_s: f64,
    /// The explanations of the steps met, with the numbers measured.
    pub explained: Vec<String>,
}

/// A lesson's starting case: the preset (or the defaults) with the lesson's own values,
/// parameters or keys of the well (`depth_m` …: the string is then that well's), read as a
/// case file would be ([`downhole_settings::case_file::CaseBuilder`]). The error names the
/// key, the value and the range.
pub fn start_case(lesson: &Lesson) -> Result<downhole_settings::case_file::Case, String> {
    use downhole_settings::case_file::{CaseBuilder, Key, Layer, finish};
    let context = format!("lesson '{}'", lesson.id);
    let mut b = CaseBuilder::new();
    if let Some(id) = &lesson.start.preset {
        let pr = downhole_model::preset(id).ok_or(format!("{context}: unknown preset '{id}'"))?;
        b.preset(pr, &context).map_err(|e| e.0)?;
    }
    let mut layer = Layer::default();
    for (name, v) in &lesson.start.set {
        let key = match (downhole_model::well_spec(name), downhole_model::spec(name)) {
            (Some(w), _) => Key::Well(w),
            (None, Some(s)) => Key::Param(s),
            (None, None) => return Err(format!("{context}: unknown parameter '{name}'")),
        };
        b.key(&mut layer, key, *v, &context, &context).map_err(|e| e.0)?;
    }
    b.end_layer(layer);
    let case = b.build().map_err(|e| e.0)?;
    Ok(downhole_settings::case_file::Case { params: finish(case.params).map_err(|e| e.0)?, ..case })
}

/// Put `lab` in `lesson`'s starting state: the preset (or the defaults) with the lesson's
/// own parameters, reset to rest or to steady drilling, running. The error is the model's
/// text (the built-in lessons are checked, so only a changed file can fail).
pub fn start_lab(lab: &mut crate::lab::Lab, lesson: &Lesson) -> Result<(), String> {
    let case = start_case(lesson)?;
    lab.set_case(case.params, case.well)?;
    let from = lesson.start.from.as_deref().and_then(downhole_model::Start::from_name);
    lab.set_start(from.unwrap_or_default())?;
    lab.paused = false;
    Ok(())
}

/// The lessons completed, kept in the browser (`localStorage["downhole.lessons.v1"]`), or in
/// memory where storage is refused.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Progress {
    completed: Vec<String>,
}

/// Where the progress is kept, for the panel's last line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keeping {
    /// In the browser's storage.
    Browser,
    /// For this visit only (storage refused, or the desktop app).
    ThisVisit,
}

/// The storage key of the progress.
pub const PROGRESS_KEY: &str = "downhole.lessons.v1";

impl Progress {
    /// Whether lesson `id` was completed.
    pub fn is_done(&self, id: &str) -> bool {
        self.completed.iter().any(|c| c == id)
    }

    /// Mark lesson `id` completed; true when that is new.
    pub fn complete(&mut self, id: &str) -> bool {
        if self.is_done(id) {
            return false;
        }
        self.completed.push(id.to_owned());
        true
    }

    /// How many of the built-in lessons are done.
    pub fn count(&self) -> usize {
        crate::lessons::all().iter().filter(|l| self.is_done(&l.id)).count()
    }

    /// The stored text: a JSON list of ids.
    pub fn to_json(&self) -> String {
        serde_json::to_string(&self.completed).unwrap_or_else(|_| "[]".to_owned())
    }

    /// Read stored text: ids of built-in lessons only (others, or garbage, are dropped).
    pub fn parse(text: &str) -> Self {
        let ids: Vec<String> = serde_json::from_str(text).unwrap_or_default();
        let mut p = Self::default();
        for id in ids.iter().filter(|id| crate::lessons::find(id).is_some()) {
            p.complete(id);
        }
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::find;

    #[test]
    fn progress_round_trips_and_drops_what_it_does_not_know() {
        let mut p = Progress::default();
        assert!(p.complete("tumbling") && !p.complete("tumbling"));
        assert_eq!(Progress::parse(&p.to_json()), p);
        assert_eq!(Progress::parse("[\"tumbling\", \"nope\", 3]"), Progress::default());
        assert_eq!(Progress::parse("[\"tumbling\", \"nope\"]"), p);
        assert_eq!(Progress::parse("{garbage"), Progress::default());
        assert_eq!(p.count(), 1);
    }

    #[test]
    fn nothing_is_checked_before_the_prediction() {
        let lesson = find("hysteresis").expect("built in");
        let mut run = LessonRun::new(lesson);
        assert!(run.instruction(&Vars::example()).is_none());
        assert!(run.answer(9).is_err());
        run.answer(0).expect("a choice");
        run.answer(1).expect("a second answer is ignored");
        assert_eq!(run.prediction(), Some(0));
        assert!(run.instruction(&Vars::example()).is_some());
    }
}
