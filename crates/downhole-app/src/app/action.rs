//! What the user can ask for, from any panel, key or window: the panels return [`Action`]s
//! and the frame loop applies them here, in one place ([`DownholeApp::apply`]).

use downhole_model::{DriveTuning, Params, Start};

use crate::app::DownholeApp;
use crate::map::MapAction;
use crate::state::url::to_query;
use crate::units::Units;
use crate::views::Projection;

/// A request from the user.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Action {
    /// Play or pause the simulation.
    TogglePause,
    /// Advance one step of simulated time (while paused).
    Step,
    /// Back to t = 0 with the same parameters (clears a numerical failure), from the chosen
    /// start.
    Reset,
    /// Start runs from rest or from steady drilling, and reset to it.
    SetStart(Start),
    /// Tune the top drive stiff or soft torque (sets `kp` and `ki`).
    SetDrive(DriveTuning),
    /// Simulated seconds per wall-clock second.
    SetSpeed(f64),
    /// Load a preset's parameters (the motion carries on).
    LoadPreset(&'static str),
    /// Set one parameter by its public name.
    SetParam(&'static str, f64),
    /// Every parameter back to its default.
    AllParamsToDefaults,
    /// Forget the wall-wear histogram.
    ResetWear,
    /// Open or close the help window.
    ToggleHelp,
    /// Close the help window.
    CloseHelp,
    /// Display units.
    SetUnits(Units),
    /// Projector mode on or off.
    ToggleProjector,
    /// Dark or light theme.
    ToggleDark,
    /// Open or close the regime map window.
    SetMapOpen(bool),
    /// Copy a link with these parameters.
    ShareLink,
    /// Save the recorded trace as CSV.
    ExportTraceCsv,
    /// Save a picture of the whole screen as PNG.
    ExportViewPng,
    /// Close the status line of the last action.
    CloseActionNote,
    /// Clear the notices banner.
    DismissNotices,
    /// Projection of the phase portrait.
    SetProjection(Projection),
    /// Trace window (s).
    SetTraceWindow(f64),
    /// Which traces are drawn.
    SetTraceSet(crate::views::TraceSet),
    /// Clearance exaggeration of the cross-section.
    SetExaggeration(f64),
    /// Draw the wall-wear bars or not.
    SetShowWear(bool),
    /// A request from the regime map window.
    Map(MapAction),
    /// Start a lesson (its starting state replaces the run).
    StartLesson(&'static str),
    /// Answer the lesson's prediction question.
    AnswerPrediction(usize),
    /// Go on to the lesson's next instruction.
    LessonNext,
    /// Leave the lesson (the run carries on).
    CloseLesson,
}

impl DownholeApp {
    /// Apply a parameter change from any control; errors are kept for display.
    pub fn set_param(&mut self, name: &'static str, value: f64) {
        match self.lab.set_param(name, value) {
            Ok(()) => {
                self.session.param_errors.remove(name);
            }
            Err(e) => {
                self.session.param_errors.insert(name, e);
            }
        }
    }

    /// Reset the lab; a note (steady drilling no longer available) goes to the notices.
    pub fn reset(&mut self) {
        if let Some(note) = self.lab.reset() {
            self.session.notices.push(note);
        }
    }

    /// Start lesson `id` in its starting state; an unknown id is a notice naming the known.
    pub fn start_lesson(&mut self, id: String) {
        let Some(lesson) = crate::lessons::find(&id) else {
            let known: Vec<&str> = crate::lessons::all().iter().map(|l| l.id.as_str()).collect();
            self.session.notices.push(format!(
                "lesson '{}' is not one of {}",
                crate::state::url::clip(&id),
                known.join(", ")
            ));
            return;
        };
        match crate::lessons::start_lab(&mut self.lab, lesson) {
            Ok(()) => {
                self.session.preset = lesson
                    .start
                    .preset
                    .as_deref()
                    .and_then(|p| downhole_model::preset(p).map(|p| p.id));
                self.session.param_errors.clear();
                self.lesson = Some(crate::lessons::LessonRun::new(lesson));
            }
            Err(e) => self.session.notices.push(format!("lesson '{id}': {e}")),
        }
    }

    /// Check the lesson against the simulation; a goal met is kept in the progress.
    pub(crate) fn update_lesson(&mut self) {
        let Some(run) = &mut self.lesson else { return };
        run.update(&crate::lessons::vars::Vars::of_lab(&self.lab));
        if run.goal_met() && self.progress.complete(&run.lesson().id) {
            self.keeping = crate::platform::store_progress(&self.progress.to_json());
        }
    }

    /// Load a preset by id (parameters only; the motion carries on).
    pub fn load_preset(&mut self, id: &str) -> Result<(), String> {
        let p = downhole_model::preset(id).ok_or_else(|| format!("unknown preset '{id}'"))?;
        self.lab.set_params(p.params())?;
        self.session.preset = Some(p.id);
        self.session.param_errors.clear();
        Ok(())
    }

    /// Apply the user's requests, in order.
    pub fn apply(&mut self, ctx: &egui::Context, actions: impl IntoIterator<Item = Action>) {
        for a in actions {
            self.apply_one(ctx, a);
        }
    }

    fn apply_one(&mut self, ctx: &egui::Context, action: Action) {
        let settings = &mut self.settings;
        match action {
            Action::TogglePause => self.lab.paused = !self.lab.paused,
            Action::Step => {
                self.lab.single_step();
            }
            Action::Reset => self.reset(),
            Action::SetStart(start) => {
                if let Err(e) = self.lab.set_start(start) {
                    self.session.notices.push(e);
                }
            }
            Action::SetDrive(tuning) => {
                let (kp, ki) = tuning.gains(self.lab.params());
                let p = Params { kp, ki, ..*self.lab.params() };
                if let Err(e) = self.lab.set_params(p) {
                    self.session.notices.push(e);
                }
            }
            Action::SetSpeed(s) => self.lab.speed = s,
            Action::LoadPreset(id) => {
                if let Err(e) = self.load_preset(id) {
                    self.session.notices.push(e);
                }
            }
            Action::SetParam(name, v) => self.set_param(name, v),
            Action::AllParamsToDefaults => {
                if let Err(e) = self.lab.set_params(Params::default()) {
                    self.session.notices.push(e);
                }
                self.session.param_errors.clear();
            }
            Action::ResetWear => self.lab.reset_wear(),
            Action::ToggleHelp => settings.show_help = !settings.show_help,
            Action::CloseHelp => settings.show_help = false,
            Action::SetUnits(u) => settings.units = u,
            Action::ToggleProjector => settings.projector = !settings.projector,
            Action::ToggleDark => settings.dark = !settings.dark,
            Action::SetMapOpen(open) => self.map.open = open,
            Action::ShareLink => {
                let url = crate::platform::share_url(&to_query(self.lab.params()));
                ctx.copy_text(url.clone());
                self.session.action_note = format!("copied: {url}");
            }
            Action::ExportTraceCsv => self.session.action_note = self.exports.trace_csv(&self.lab),
            Action::ExportViewPng => self.exports.request_screenshot(ctx),
            Action::CloseActionNote => self.session.action_note.clear(),
            Action::DismissNotices => self.session.notices.clear(),
            Action::SetProjection(p) => settings.projection = p,
            Action::SetTraceWindow(w) => settings.trace_window_s = w,
            Action::SetTraceSet(t) => settings.trace_set = t,
            Action::SetExaggeration(e) => settings.cross.exaggeration = e,
            Action::SetShowWear(on) => settings.cross.show_wear = on,
            Action::Map(m) => self.apply_map(m),
            Action::StartLesson(id) => self.start_lesson(id.to_owned()),
            Action::AnswerPrediction(i) => {
                if let Some(run) = &mut self.lesson
                    && let Err(e) = run.answer(i)
                {
                    self.session.notices.push(e);
                }
            }
            Action::LessonNext => {
                if let Some(run) = &mut self.lesson {
                    run.next();
                }
            }
            Action::CloseLesson => self.lesson = None,
        }
    }

    fn apply_map(&mut self, action: MapAction) {
        let live = *self.lab.params();
        match action {
            MapAction::SetSpec(spec) => self.map.spec = spec,
            MapAction::Start => self.map.start(&live),
            MapAction::Cancel => self.map.cancel(),
            MapAction::LoadCell(cell @ (xn, xv, yn, yv)) => {
                // A named map's own parameters too, so the live run is the cell's.
                let overrides =
                    self.map.map.as_ref().map_or(&[][..], |m| m.spec().axes.overrides());
                for &(name, v) in overrides {
                    self.set_param(name, v);
                }
                self.set_param(xn, xv);
                self.set_param(yn, yv);
                self.map.loaded = Some(cell);
            }
            MapAction::Close => self.map.open = false,
        }
    }
}
