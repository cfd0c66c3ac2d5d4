//! The lesson panel's state, kept in the app: the lesson being taken, the learner's progress
//! and where it is kept. The panel ([`crate::app::lesson_panel`]) draws it and returns
//! [`LessonAction`]s; [`LessonPanel::apply`] applies them. Like [`crate::map::MapPanel`], the
//! platform's part (storing the progress) is handed in as a function.

use crate::lab::Lab;
use crate::lessons::run::{Keeping, LessonRun, Progress, start_lab};
use crate::lessons::vars::Vars;
use crate::units::Units;

/// Writes the progress (its JSON text) where the platform keeps it, and says where that is.
pub type StoreProgress = fn(&str) -> Keeping;

/// A request from the lesson panel or the Lessons menu.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LessonAction {
    /// Start a lesson by id (its starting state replaces the run).
    Start(&'static str),
    /// Answer the prediction question (0-based choice).
    AnswerPrediction(usize),
    /// Go on to the next instruction.
    Next,
    /// Leave the lesson (the run carries on).
    Close,
}

/// What the JS API reads of the lesson panel, written once per frame.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonPanelStatus {
    /// The lesson being taken, as `lesson_status()` returns it (`null` without one).
    pub lesson_json: String,
    /// The built-in lessons with the learner's progress, as `lessons()` returns them.
    pub catalogue_json: String,
    /// How many choices the lesson's prediction has, while a lesson is being taken.
    pub choices: Option<usize>,
}

impl Default for LessonPanelStatus {
    fn default() -> Self {
        Self { lesson_json: "null".to_owned(), catalogue_json: "[]".to_owned(), choices: None }
    }
}

/// The lesson panel's state.
#[derive(Debug)]
pub struct LessonPanel {
    run: Option<LessonRun>,
    progress: Progress,
    keeping: Keeping,
    store: StoreProgress,
}

impl LessonPanel {
    /// A panel with the progress read from `stored` (the text the platform kept, if any),
    /// kept at `keeping`, and written back by `store` when a goal is met.
    pub fn new(stored: Option<&str>, keeping: Keeping, store: StoreProgress) -> Self {
        let progress = stored.map(Progress::parse).unwrap_or_default();
        Self { run: None, progress, keeping, store }
    }

    /// The lesson being taken, if any.
    pub fn run(&self) -> Option<&LessonRun> {
        self.run.as_ref()
    }

    /// The lessons completed.
    pub fn progress(&self) -> &Progress {
        &self.progress
    }

    /// Where the progress is kept.
    pub fn keeping(&self) -> Keeping {
        self.keeping
    }

    /// Start lesson `id` on `lab` in its starting state. The error names an unknown id and
    /// the known ones, or says why the starting state was refused.
    pub fn start(&mut self, id: &str, lab: &mut Lab) -> Result<(), String> {
        let Some(lesson) = crate::lessons::find(id) else {
            let known: Vec<&str> = crate::lessons::all().iter().map(|l| l.id.as_str()).collect();
            return Err(format!(
                "lesson '{}' is not one of {}",
                downhole_settings::url::clip(id),
                known.join(", ")
            ));
        };
        start_lab(lab, lesson).map_err(|e| format!("lesson '{id}': {e}"))?;
        self.run = Some(LessonRun::new(lesson));
        Ok(())
    }

    /// Leave the lesson (the run carries on).
    pub fn close(&mut self) {
        self.run = None;
    }

    /// Apply a request of the panel (not [`LessonAction::Start`], which changes the run and
    /// is the app's: [`LessonPanel::start`]). The error names what is wrong.
    pub fn apply(&mut self, action: LessonAction) -> Result<(), String> {
        match action {
            LessonAction::Start(id) => return Err(format!("lesson '{id}': started by the app")),
            LessonAction::AnswerPrediction(i) => {
                if let Some(run) = &mut self.run {
                    run.answer(i)?;
                }
            }
            LessonAction::Next => {
                if let Some(run) = &mut self.run {
                    run.next();
                }
            }
            LessonAction::Close => self.close(),
        }
        Ok(())
    }

    /// Check the lesson against the simulation (after it stepped); a goal met is kept in the
    /// progress and stored.
    pub fn update(&mut self, lab: &Lab, units: Units) {
        let Some(run) = &mut self.run else { return };
        run.update(&Vars::of_lab(lab, units));
        if run.goal_met() && self.progress.complete(&run.lesson().id) {
            self.keeping = (self.store)(&self.progress.to_json());
        }
    }

    /// What the JS API reads.
    pub fn status(&self) -> LessonPanelStatus {
        LessonPanelStatus {
            lesson_json: match &self.run {
                Some(run) => serde_json::to_string(&run.status()).unwrap_or_else(|_| "null".into()),
                None => "null".to_owned(),
            },
            catalogue_json: crate::lessons::catalogue_json(&self.progress),
            choices: self.run.as_ref().map(|l| l.lesson().prediction.choices.len()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kept_in_browser(_: &str) -> Keeping {
        Keeping::Browser
    }

    #[test]
    fn an_unknown_lesson_names_the_known_ones_and_changes_nothing() {
        let mut panel = LessonPanel::new(None, Keeping::ThisVisit, kept_in_browser);
        let (mut lab, _) = Lab::new(downhole_model::Params::default());
        let e = panel.start("flying", &mut lab).unwrap_err();
        assert!(e.contains("'flying'") && e.contains("hysteresis"), "{e}");
        assert!(panel.run().is_none());
        assert_eq!(panel.status().lesson_json, "null");
        assert_eq!(panel.status().choices, None);
    }

    #[test]
    fn the_status_follows_the_lesson_and_the_progress() {
        let mut panel =
            LessonPanel::new(Some("[\"tumbling\"]"), Keeping::ThisVisit, kept_in_browser);
        let (mut lab, _) = Lab::new(downhole_model::Params::default());
        panel.start("hysteresis", &mut lab).unwrap();
        panel.apply(LessonAction::AnswerPrediction(1)).unwrap();
        assert!(panel.apply(LessonAction::AnswerPrediction(9)).is_err(), "not a choice");
        let status = panel.status();
        assert!(status.lesson_json.contains("\"id\":\"hysteresis\""), "{}", status.lesson_json);
        assert!(status.lesson_json.contains("\"prediction\":1"), "{}", status.lesson_json);
        let catalogue: serde_json::Value = serde_json::from_str(&status.catalogue_json).unwrap();
        let done = |id: &str| {
            catalogue.as_array().unwrap().iter().find(|l| l["id"] == id).unwrap()["done"].clone()
        };
        assert_eq!((done("tumbling"), done("hysteresis")), (true.into(), false.into()));
        assert!(panel.progress().is_done("tumbling") && !panel.progress().is_done("hysteresis"));
        assert_eq!(status.choices, panel.run().map(|r| r.lesson().prediction.choices.len()));
        panel.apply(LessonAction::Close).unwrap();
        assert!(panel.run().is_none() && panel.progress().is_done("tumbling"), "progress kept");
    }
}
