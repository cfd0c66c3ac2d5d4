//! The quiz panel's state, kept in the app: the quiz being taken and the dysfunction the
//! trainee has picked for the current question. The panel ([`crate::app::quiz_panel`]) draws
//! it and returns [`QuizAction`]s; [`QuizPanel::apply`] applies them to the quiz and the lab.

use downhole_model::Dysfunction;

use crate::lab::Lab;
use crate::quiz::run::{QuizRun, Stage};
use crate::quiz::{CrewAction, Question};

/// A request from the quiz panel or the Lessons menu.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum QuizAction {
    /// Start a quiz with this seed (a fresh one when `None`).
    Start(Option<u64>),
    /// Name the dysfunction of the current question.
    Name(Dysfunction),
    /// Take this corrective action (after naming the dysfunction).
    Act(CrewAction),
    /// The next question after a verdict.
    Next,
    /// Leave the quiz.
    Close,
}

/// What the JS API reads of the quiz panel, written once per frame.
#[derive(Clone, Debug, PartialEq)]
pub struct QuizPanelStatus {
    /// The quiz being taken, as `quiz_status()` returns it (`null` without one).
    pub quiz_json: String,
    /// Its stage, if a quiz runs (to refuse an answer nobody waits for).
    pub stage: Option<Stage>,
}

impl Default for QuizPanelStatus {
    fn default() -> Self {
        Self { quiz_json: "null".to_owned(), stage: None }
    }
}

/// The quiz panel's state.
#[derive(Debug, Default)]
pub struct QuizPanel {
    run: Option<QuizRun>,
    named: Option<Dysfunction>,
}

impl QuizPanel {
    /// The quiz being taken, if any.
    pub fn run(&self) -> Option<&QuizRun> {
        self.run.as_ref()
    }

    /// The dysfunction picked for the current question, if any.
    pub fn named(&self) -> Option<Dysfunction> {
        self.named
    }

    /// True while a quiz runs (its questions run as drawn: nothing may change the run).
    pub fn is_running(&self) -> bool {
        self.run.is_some()
    }

    /// True while a question hides the downhole views (until its verdict).
    pub fn hides_downhole(&self) -> bool {
        self.run.as_ref().is_some_and(|q| !q.revealed())
    }

    /// Start a quiz of the pool's questions drawn with `seed` on `lab`.
    pub fn start(&mut self, seed: u64, lab: &mut Lab) -> Result<(), String> {
        let run = QuizRun::start(seed, lab).map_err(|e| format!("quiz {seed}: {e}"))?;
        self.take(run);
        Ok(())
    }

    /// Start a quiz of these questions (an instructor's own set, or a test's) on `lab`.
    pub fn start_with(
        &mut self,
        seed: u64,
        questions: Vec<Question>,
        lab: &mut Lab,
    ) -> Result<(), String> {
        let run = QuizRun::with_questions(seed, questions, lab)
            .map_err(|e| format!("quiz {seed}: {e}"))?;
        self.take(run);
        Ok(())
    }

    fn take(&mut self, run: QuizRun) {
        self.run = Some(run);
        self.named = None;
    }

    /// Follow the simulation after it stepped (the quiz's stages run on the lab's stops).
    pub fn update(&mut self, lab: &mut Lab) -> Result<(), String> {
        match &mut self.run {
            Some(quiz) => quiz.update(lab).map_err(|e| format!("quiz: {e}")),
            None => Ok(()),
        }
    }

    /// Answer the current question with `named` and `action`; the error says what is
    /// missing (no quiz, no question waiting).
    pub fn answer(
        &mut self,
        lab: &mut Lab,
        named: Dysfunction,
        action: CrewAction,
    ) -> Result<(), String> {
        let quiz = self.run.as_mut().ok_or("quiz_answer: no quiz is running")?;
        quiz.answer(lab, named, action)?;
        self.named = Some(named);
        Ok(())
    }

    /// Apply a request of the panel (not [`QuizAction::Start`], which also changes the view
    /// and is the app's: [`QuizPanel::start`]). The error says what is wrong.
    pub fn apply(&mut self, action: QuizAction, lab: &mut Lab) -> Result<(), String> {
        match action {
            QuizAction::Start(_) => return Err("quiz: started by the app".to_owned()),
            QuizAction::Name(d) => self.named = Some(d),
            QuizAction::Act(a) => match self.named {
                Some(d) => self.answer(lab, d, a)?,
                None => {
                    return Err(
                        "first name what is happening downhole, then pick the action".to_owned()
                    );
                }
            },
            QuizAction::Next => {
                self.named = None;
                if let Some(quiz) = &mut self.run {
                    quiz.next(lab).map_err(|e| format!("quiz: {e}"))?;
                }
            }
            QuizAction::Close => {
                self.run = None;
                self.named = None;
                lab.set_stop_at(None);
            }
        }
        Ok(())
    }

    /// The page's query while a quiz runs: its seed only (its parameters would give the
    /// scenario away).
    pub fn page_query(&self) -> Option<String> {
        self.run.as_ref().map(|q| format!("quiz={}", q.seed()))
    }

    /// What the JS API reads.
    pub fn status(&self) -> QuizPanelStatus {
        QuizPanelStatus {
            quiz_json: match &self.run {
                Some(q) => serde_json::to_string(&q.status()).unwrap_or_else(|_| "null".into()),
                None => "null".to_owned(),
            },
            stage: self.run.as_ref().map(QuizRun::stage),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_action_before_a_name_is_refused_and_close_frees_the_lab() {
        let (mut lab, _) = Lab::new(downhole_model::Params::default());
        let mut panel = QuizPanel::default();
        assert_eq!(panel.status(), QuizPanelStatus::default());
        panel.start(7, &mut lab).unwrap();
        assert!(panel.is_running() && panel.hides_downhole());
        assert_eq!(panel.page_query().as_deref(), Some("quiz=7"));
        let e = panel.apply(QuizAction::Act(CrewAction::RaiseRpm), &mut lab).unwrap_err();
        assert!(e.contains("first name"), "{e}");
        panel.apply(QuizAction::Name(Dysfunction::StickSlip), &mut lab).unwrap();
        let e = panel.apply(QuizAction::Act(CrewAction::RaiseRpm), &mut lab).unwrap_err();
        assert!(e.contains("no question is waiting"), "still observing: {e}");
        let status = panel.status();
        assert_eq!(status.stage, Some(Stage::Observing));
        assert!(status.quiz_json.contains("\"seed\":7"), "{}", status.quiz_json);
        panel.apply(QuizAction::Close, &mut lab).unwrap();
        assert!(!panel.is_running() && panel.named().is_none() && panel.page_query().is_none());
        assert!(!lab.at_stop(), "no stop left behind");
    }
}
