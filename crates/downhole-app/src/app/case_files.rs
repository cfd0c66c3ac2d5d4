//! Case files coming in: from the file picker or dialog ([`crate::platform::take_opened`])
//! and dropped on the window (egui's dropped files, read by the platform). Each is read
//! whole by the one case-file reader the CLI uses ([`downhole_settings::case_file::read_case`]); a good one becomes an
//! [`Action::LoadCase`], a bad one a notice with the CLI's error, and nothing of it is
//! applied.

use downhole_settings::case_file::read_case;

use crate::app::DownholeApp;
use crate::app::action::Action;
use crate::platform::OpenedFile;

/// What a file asks for: its case, or the error naming what is wrong.
pub fn case_action(file: &OpenedFile) -> Result<Action, String> {
    let text = file
        .text
        .as_ref()
        .map_err(|e| format!("case file '{}': cannot read it: {e}", file.name))?;
    read_case(text, &file.name).map(Action::LoadCase).map_err(|e| e.0)
}

impl DownholeApp {
    /// Open the case files that came in since the last frame, through [`DownholeApp::apply`]
    /// (a quiz refuses them like any change of the run).
    pub(crate) fn open_cases(&mut self, ctx: &egui::Context) {
        crate::platform::receive_dropped(ctx.input(|i| i.raw.dropped_files.clone()));
        for file in crate::platform::take_opened() {
            match case_action(&file) {
                Ok(action) => {
                    let before = self.case();
                    self.apply(ctx, [action]);
                    if self.case() != before || !self.quiz.is_running() {
                        self.session.action_note = format!("opened case {}", file.name);
                    }
                }
                Err(e) => self.session.notices.push(e),
            }
        }
    }
}
