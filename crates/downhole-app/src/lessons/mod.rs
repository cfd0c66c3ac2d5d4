//! Guided lessons: predict, observe, explain. The lessons themselves are data, all in one
//! file an instructor can read, `assets/lessons.toml` (compiled in); this module reads and
//! checks them ([`spec`]), evaluates their live checks on the model's own numbers
//! ([`check`], [`vars`]), fills their explanations with the numbers measured on screen
//! ([`template`]), runs one lesson ([`run`]) and keeps the panel's state and progress
//! ([`panel`]). A goal is met only when the simulation
//! meets it: nothing here changes the physics.
//!
//! ## The file format
//!
//! ```toml
//! [[lesson]]
//! id = "bit_stick_slip"                 # ?lesson=bit_stick_slip opens it
//! title = "Bit stick-slip, and how WOB and rotary speed cure it"
//! goal = "One sentence."
//! start = { preset = "horizontal", from = "rest", set = { rpm = 60 } }
//!
//! [lesson.prediction]                   # asked before the learner acts
//! question = "..."
//! choices = ["...", "...", "..."]
//! expected = 2                          # 0-based; never graded harshly
//! reply = "shown whatever was chosen"
//!
//! [[lesson.step]]                       # one instruction at a time
//! do = "Cure it, keeping the WOB at 80 kN or more."
//! when = ["bit_stick_fraction <= 0", "wob_kn >= 80"]   # every condition ...
//! hold_s = 5                            # ... held this long (simulated seconds)
//! then = "At {rpm:.0} rpm the bit has not stuck for 5 s ({ssi:.2})."
//! ```
//!
//! A condition is `name op value` with `op` one of `<`, `<=`, `>`, `>=`, `==`, `!=`; the
//! value is a number, or a state's name for `lateral_state` and `torsional_state` (`==`,
//! `!=`). `{name:.N}` in a text quotes a number with N decimals, `{name:%}` a share in
//! percent, `{name}` as it comes. The names are those of [`vars::Vars`]. Every lesson is
//! checked when the app starts (and by a test): an unknown name, a malformed condition or
//! placeholder, an unknown preset or a prediction whose answer is not a choice is an error
//! naming the lesson and the text.

pub mod check;
pub mod panel;
pub mod run;
pub mod spec;
pub mod template;
pub mod vars;

pub use panel::{LessonAction, LessonPanel, LessonPanelStatus};
pub use run::{Keeping, LessonRun, LessonStatus, PROGRESS_KEY, Progress, start_lab};

/// The built-in lessons as `window.downhole.lessons()` lists them: `[{"id", "title",
/// "goal", "done"}, …]`.
pub fn catalogue_json(progress: &Progress) -> String {
    let list: Vec<serde_json::Value> = all()
        .iter()
        .map(|l| {
            serde_json::json!({
                "id": l.id, "title": l.title, "goal": l.goal, "done": progress.is_done(&l.id),
            })
        })
        .collect();
    serde_json::Value::Array(list).to_string()
}
pub use spec::{Lesson, all, find};
