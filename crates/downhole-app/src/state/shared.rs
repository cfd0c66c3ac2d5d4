//! State shared between the app and the outside world (the `window.downhole` JS API on the
//! web): the status snapshots the app writes every frame ([`crate::state::status`]) and a
//! queue of commands the app drains at the start of every frame. Plain Rust, so it is tested
//! natively.

use std::cell::RefCell;
use std::rc::Rc;

use downhole_map::MapSpec;
use downhole_model::Dysfunction;

use crate::lessons::LessonPanelStatus;
use crate::quiz::{CrewAction, QuizPanelStatus, Stage};
use downhole_settings::view::ViewMode;

use crate::state::saved::Prefs;
use crate::state::status::{MapStatus, Status};

/// A request from outside the app.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Set a parameter or a key of the well (already validated against [`Status::params`]
    /// and [`Status::well`]), by its public name.
    Set(&'static str, f64),
    /// Stop the clock.
    Pause,
    /// Start the clock.
    Play,
    /// Back to t = 0.
    Reset,
    /// Open the regime map window and start computing this map around the live parameters.
    MapStart(MapSpec),
    /// Start a lesson (its id checked against the built-in lessons).
    LessonStart(&'static str),
    /// Answer the lesson's prediction question (0-based choice).
    LessonAnswer(usize),
    /// Go on to the lesson's next instruction.
    LessonNext,
    /// Show a view.
    View(ViewMode),
    /// In the driller's view: show or hide the downhole views.
    Reveal(bool),
    /// Simulated seconds per wall-clock second.
    Speed(f64),
    /// After a quiz verdict: the next question.
    QuizNext,
    /// Start a crew quiz with this seed.
    QuizStart(u64),
    /// Answer the waiting quiz question.
    QuizAnswer(Dysfunction, CrewAction),
    /// Test hook: panic inside the app's next frame (`window.downhole.test_panic()`, only
    /// installed with `?test_hooks=1`).
    TestPanic,
    /// Test hook: integrate this many simulated seconds at once, never past the lab's stop
    /// and not while paused (`window.downhole.test_advance(s)`, only with `?test_hooks=1`): the e2e tests' fast
    /// forward through a quiz, whose questions run minutes of simulated time.
    TestAdvance(f64),
}

/// The longest fast forward one `test_advance` call may ask for (s of simulated time).
pub const TEST_ADVANCE_MAX_S: f64 = 60.0;

/// Status plus command queue.
#[derive(Debug, Default)]
pub struct Shared {
    /// Latest status of the live run.
    pub status: Status,
    /// Latest status of the regime map (`None` before the first map).
    pub map_status: Option<MapStatus>,
    /// The lesson panel's status (the lesson being taken, the catalogue with the progress).
    pub lesson: LessonPanelStatus,
    /// The quiz panel's status (the quiz being taken and its stage).
    pub quiz: QuizPanelStatus,
    /// Commands not yet applied.
    pub commands: Vec<Command>,
    /// Notices from before the app started (e.g. unreadable saved settings), added to the
    /// app's notices when it is made.
    pub startup_notices: Vec<String>,
    /// Display preferences restored from saved settings, applied when the app is made.
    pub restore_prefs: Option<Prefs>,
    /// The app's context, to wake it up when a command arrives while it is idle (paused, or
    /// stopped by a numerical failure, it does not repaint by itself).
    pub repaint: Option<egui::Context>,
}

/// Handle shared by the app and the JS closures.
pub type SharedHandle = Rc<RefCell<Shared>>;

impl Shared {
    /// Validate and queue a parameter change; the status reflects it at once.
    /// Returns the model's error text when the value is rejected.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        if let Some(spec) = downhole_model::well_spec(name) {
            // A well key: checked on the well shown (the default one for a string without a
            // well); the app derives the string and reports it in the next status.
            let mut w = self.status.well.unwrap_or_default();
            w.set(name, value).map_err(|e| e.to_string())?;
            let p = w.apply(&self.status.params).map_err(|e| e.to_string())?;
            self.status.params = p;
            self.status.well = Some(w);
            self.push(Command::Set(spec.name, value));
            return Ok(());
        }
        let mut p = self.status.params;
        p.set(name, value).map_err(|e| e.to_string())?;
        self.status.params = p;
        let name = downhole_model::spec(name).map(|s| s.name).ok_or("set: no such parameter")?;
        self.push(Command::Set(name, value));
        Ok(())
    }

    /// Queue a command and wake the app up.
    fn push(&mut self, c: Command) {
        self.commands.push(c);
        self.wake();
    }

    /// Ask the app for a frame (it idles while paused).
    pub fn wake(&self) {
        if let Some(ctx) = &self.repaint {
            ctx.request_repaint();
        }
    }

    /// Queue a pause.
    pub fn pause(&mut self) {
        self.status.paused = true;
        self.push(Command::Pause);
    }

    /// Queue a play.
    pub fn play(&mut self) {
        self.status.paused = false;
        self.push(Command::Play);
    }

    /// Queue a reset.
    pub fn reset(&mut self) {
        self.push(Command::Reset);
    }

    /// Queue the start of a regime map.
    pub fn map_start(&mut self, spec: MapSpec) {
        self.push(Command::MapStart(spec));
    }

    /// Queue the start of lesson `id`; the error names the id and the known lessons.
    pub fn lesson_start(&mut self, id: &str) -> Result<(), String> {
        let Some(lesson) = crate::lessons::find(id) else {
            let known: Vec<&str> = crate::lessons::all().iter().map(|l| l.id.as_str()).collect();
            return Err(format!(
                "lesson_start: lesson '{}' is not one of {}",
                crate::state::url::clip(id),
                known.join(", ")
            ));
        };
        self.push(Command::LessonStart(lesson.id.as_str()));
        Ok(())
    }

    /// Queue the answer to the lesson's prediction; the error names the choice and the
    /// allowed range (checked against the published lesson status).
    pub fn lesson_answer(&mut self, choice: f64) -> Result<(), String> {
        let n = self.lesson.choices.ok_or("lesson_answer: no lesson is being taken")?;
        if !(choice.is_finite() && choice >= 0.0 && choice.fract() == 0.0 && choice < n as f64) {
            return Err(format!(
                "lesson_answer: choice {choice} is not a whole number from 0 to {}",
                n.saturating_sub(1)
            ));
        }
        self.push(Command::LessonAnswer(choice as usize));
        Ok(())
    }

    /// Queue "next step" of the lesson.
    pub fn lesson_next(&mut self) -> Result<(), String> {
        self.lesson.choices.ok_or("lesson_next: no lesson is being taken")?;
        self.push(Command::LessonNext);
        Ok(())
    }

    /// Queue showing (`true`) or hiding the downhole views of the driller's view.
    pub fn reveal(&mut self, on: bool) {
        self.push(Command::Reveal(on));
    }

    /// Queue a simulation speed; the error names the value and the speeds offered.
    pub fn speed(&mut self, x: f64) -> Result<(), String> {
        let offered = crate::lab::SPEEDS;
        if !offered.contains(&x) {
            let list: Vec<String> = offered.iter().map(|v| format!("{v}")).collect();
            return Err(format!("speed: {x} is not one of {}", list.join(", ")));
        }
        self.push(Command::Speed(x));
        Ok(())
    }

    /// Queue the next quiz question (after a verdict).
    pub fn quiz_next(&mut self) -> Result<(), String> {
        match self.quiz.stage {
            Some(Stage::Verdict) => {
                self.quiz.stage = Some(Stage::Observing);
                self.push(Command::QuizNext);
                Ok(())
            }
            None => Err("quiz_next: no quiz is running".to_owned()),
            Some(_) => Err("quiz_next: the current question has no verdict yet".to_owned()),
        }
    }

    /// Queue a switch to the view `name`; the error names it and the views.
    pub fn view(&mut self, name: &str) -> Result<(), String> {
        let view = ViewMode::from_id(name).ok_or_else(|| {
            let known: Vec<&str> = ViewMode::ALL.iter().map(|v| v.id()).collect();
            format!("view: '{}' is not one of {}", crate::state::url::clip(name), known.join(", "))
        })?;
        self.push(Command::View(view));
        Ok(())
    }

    /// Queue the start of a quiz with `seed`.
    pub fn quiz_start(&mut self, seed: u64) {
        self.quiz.stage = Some(Stage::Observing);
        self.push(Command::QuizStart(seed));
    }

    /// Queue the answer to the waiting quiz question: the dysfunction `state` and the
    /// corrective `action`, by id. The error names what is wrong and what is allowed.
    pub fn quiz_answer(&mut self, state: &str, action: &str) -> Result<(), String> {
        let named = Dysfunction::from_name(state).ok_or_else(|| {
            let known: Vec<&str> = Dysfunction::ALL.iter().map(|d| d.id()).collect();
            format!(
                "quiz_answer: state '{}' is not one of {}",
                crate::state::url::clip(state),
                known.join(", ")
            )
        })?;
        let act = CrewAction::from_id(action).ok_or_else(|| {
            let known: Vec<&str> = CrewAction::ALL.iter().map(|a| a.id()).collect();
            format!(
                "quiz_answer: action '{}' is not one of {}",
                crate::state::url::clip(action),
                known.join(", ")
            )
        })?;
        match self.quiz.stage {
            Some(Stage::Answering) => {
                self.quiz.stage = Some(Stage::Acting);
                self.push(Command::QuizAnswer(named, act));
                Ok(())
            }
            None => Err("quiz_answer: no quiz is running (start one with quiz_start)".to_owned()),
            Some(_) => Err(
                "quiz_answer: no question is waiting for an answer yet (quiz_status().stage is \
                 not 'answering')"
                    .to_owned(),
            ),
        }
    }

    /// Queue the test hook's panic.
    pub fn test_panic(&mut self) {
        self.push(Command::TestPanic);
    }

    /// Queue a fast forward of `seconds` of simulated time (test hook); the error names the
    /// value and the allowed range.
    pub fn test_advance(&mut self, seconds: f64) -> Result<(), String> {
        if !(seconds.is_finite() && seconds > 0.0 && seconds <= TEST_ADVANCE_MAX_S) {
            return Err(format!(
                "test_advance: {seconds} s is outside the allowed range above 0 to \
                 {TEST_ADVANCE_MAX_S} s"
            ));
        }
        self.push(Command::TestAdvance(seconds));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_validates_before_queueing() {
        let mut sh = Shared::default();
        assert!(sh.set("rpm", 150.0).is_ok());
        assert_eq!(sh.status.params.rpm, 150.0);
        let e = sh.set("rpm", -1.0).unwrap_err();
        assert!(e.contains("'rpm'"), "{e}");
        assert!(sh.set("nope", 1.0).is_err());
        assert_eq!(sh.commands, vec![Command::Set("rpm", 150.0)]);
    }

    #[test]
    fn lesson_view_and_quiz_commands_are_checked_before_queueing() {
        let mut sh = Shared::default();
        let e = sh.lesson_start("flying").unwrap_err();
        assert!(e.contains("'flying'") && e.contains("hysteresis"), "{e}");
        sh.lesson_start("hysteresis").unwrap();
        assert!(sh.view("cockpit").unwrap_err().contains("lab, driller"));
        sh.view("driller").unwrap();
        assert!(sh.lesson_answer(0.0).unwrap_err().contains("no lesson"));
        sh.lesson.choices = Some(3);
        let e = sh.lesson_answer(3.0).unwrap_err();
        assert_eq!(e, "lesson_answer: choice 3 is not a whole number from 0 to 2");
        assert!(sh.lesson_answer(1.5).is_err() && sh.lesson_answer(f64::NAN).is_err());
        sh.lesson_answer(2.0).unwrap();
        assert!(sh.speed(7.0).unwrap_err().contains("0.05, 0.1"));
        sh.speed(5.0).unwrap();
        assert!(sh.quiz_next().unwrap_err().contains("no quiz"));
        let e = sh.quiz_answer("stick_slip", "raise_rpm").unwrap_err();
        assert!(e.contains("no quiz is running"), "{e}");
        sh.quiz_start(7);
        let e = sh.quiz_answer("stick_slip", "raise_rpm").unwrap_err();
        assert!(e.contains("not 'answering'"), "{e}");
        sh.quiz.stage = Some(Stage::Answering);
        let e = sh.quiz_answer("wobble", "raise_rpm").unwrap_err();
        assert!(e.contains("'wobble'") && e.contains("backward_whirl"), "{e}");
        let e = sh.quiz_answer("stick_slip", "pray").unwrap_err();
        assert!(e.contains("'pray'") && e.contains("off_bottom_restart"), "{e}");
        sh.quiz_answer("stick_slip", "raise_rpm").unwrap();
        assert!(sh.quiz_answer("stick_slip", "raise_rpm").is_err(), "answered once");
        assert_eq!(
            sh.commands,
            vec![
                Command::LessonStart("hysteresis"),
                Command::View(ViewMode::Driller),
                Command::LessonAnswer(2),
                Command::Speed(5.0),
                Command::QuizStart(7),
                Command::QuizAnswer(Dysfunction::StickSlip, CrewAction::RaiseRpm),
            ]
        );
    }

    #[test]
    fn map_start_and_the_panic_hook_are_queued() {
        let mut sh = Shared::default();
        sh.map_start(MapSpec::default());
        sh.test_panic();
        assert_eq!(sh.commands, vec![Command::MapStart(MapSpec::default()), Command::TestPanic]);
    }
}
