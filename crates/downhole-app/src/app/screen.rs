//! What the panels draw this frame: read-only views of the app's parts, handed to the top
//! bar, the layouts and the control panel (which return [`crate::app::action::Action`]s and
//! change nothing themselves).

use crate::app::settings::{DisplaySettings, FrameStats, Session};
use crate::lab::Lab;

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
    /// The lesson being taken, its live values, the progress and where it is kept.
    pub lesson: Option<(&'a crate::lessons::LessonRun, &'a crate::lessons::vars::Vars)>,
    /// The lessons completed.
    pub progress: &'a crate::lessons::Progress,
    /// Where the progress is kept.
    pub keeping: crate::lessons::Keeping,
    /// The crew quiz being taken, and the dysfunction picked for its question.
    pub quiz: Option<(&'a crate::quiz::QuizRun, Option<downhole_model::Dysfunction>)>,
}
