//! What the panels draw this frame: read-only views of the app's parts, handed to the top
//! bar, the layouts and the control panel (which return [`crate::app::action::Action`]s and
//! change nothing themselves).

use crate::app::settings::{DisplaySettings, FrameStats, Session, UiState};
use crate::lab::Lab;
use crate::lessons::{LessonPanel, vars::Vars};
use crate::quiz::QuizPanel;

/// The app as the panels see it.
#[derive(Clone, Copy)]
pub struct Screen<'a> {
    /// The running experiment.
    pub lab: &'a Lab,
    /// How things are shown.
    pub settings: &'a DisplaySettings,
    /// Preset, notices, parameter errors and the last action's note.
    pub session: &'a Session,
    /// Frame timing; `None` in test mode (fixed steps per frame: no wall-clock figures).
    pub stats: Option<&'a FrameStats>,
    /// Whether the regime map window is open.
    pub map_open: bool,
    /// The screen's own state (touch, narrow menu).
    pub ui: &'a UiState,
    /// The lesson panel.
    pub lesson: &'a LessonPanel,
    /// The live values a lesson's texts and checks quote (`None` without a lesson).
    pub lesson_vars: Option<&'a Vars>,
    /// The quiz panel.
    pub quiz: &'a QuizPanel,
}
