//! What the user can ask for, from any panel, key or window: the panels return [`Action`]s
//! and the frame loop applies them here, in one place ([`DownholeApp::apply`]).

use downhole_model::{DriveTuning, Params, Start, well_spec};
use downhole_settings::case_file::{Case, case_toml};

use crate::app::DownholeApp;
use crate::app::settings::ViewMode;
use crate::lessons::LessonAction;
use crate::map::MapAction;
use crate::quiz::QuizAction;
use crate::state::shared::Command;
use crate::state::url::{Mwd, telemetry_query, to_query_with_well};
use crate::units::Units;
use crate::views::Projection;

/// A request from the user.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "a few actions a frame, copied: a case (about 300 bytes) is cheaper than a box"
)]
pub enum Action {
    /// Play or pause the simulation.
    TogglePause,
    /// Pause (`true`) or play.
    SetPaused(bool),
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
    /// Set one key of the well (depth, pipe, BHA length) on the well shown: the string
    /// follows it (MODEL.md section 9).
    SetWellKey(&'static str, f64),
    /// Drill pipe of this outer diameter and bore (m).
    SetPipe(f64, f64),
    /// Collars of this outer diameter and bore (m).
    SetCollars(f64, f64),
    /// A bit of this diameter (m): the hole and the bit's radius together.
    SetBit(f64),
    /// Show the file picker (web) or dialog (desktop) to open a case file.
    OpenCaseFile,
    /// Save the case (parameters and well) as a TOML case file.
    SaveCase,
    /// Take the case of an opened file: its parameters and well, the motion carrying on.
    LoadCase(Case),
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
    /// Open the regime map window and compute this map around the live parameters.
    StartMap(downhole_map::MapSpec),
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
    /// A request from the lesson panel or the Lessons menu.
    Lesson(LessonAction),
    /// Show the lab or the driller's view.
    SetView(ViewMode),
    /// In the driller's view: show or hide the downhole views.
    SetRevealed(bool),
    /// What the rig's MWD sends up (vibration frames, or nothing).
    SetMwd(Mwd),
    /// The telemetry frame length (whole seconds, checked here against the allowed range).
    SetMwdFrame(u32),
    /// Show or hide the frame timings in the top bar.
    ToggleTimings,
    /// Open or close the narrow top bar's menu.
    ToggleMenu,
    /// A request from the quiz panel or the Lessons menu.
    Quiz(QuizAction),
}

impl Action {
    /// What a command of the JS API asks for: the same requests as the panels', applied by
    /// [`DownholeApp::apply`] with the same guard and the same place for errors. `None` for the
    /// test hooks (panic, fast forward), which are no user's request.
    pub fn of_command(c: Command) -> Option<Vec<Action>> {
        Some(match c {
            Command::Set(name, v) if well_spec(name).is_some() => vec![Self::SetWellKey(name, v)],
            Command::Set(name, v) => vec![Self::SetParam(name, v)],
            Command::Pause => vec![Self::SetPaused(true)],
            Command::Play => vec![Self::SetPaused(false)],
            Command::Reset => vec![Self::Reset],
            Command::MapStart(spec) => vec![Self::StartMap(spec)],
            Command::LessonStart(id) => vec![Self::Lesson(LessonAction::Start(id))],
            Command::LessonAnswer(i) => vec![Self::Lesson(LessonAction::AnswerPrediction(i))],
            Command::LessonNext => vec![Self::Lesson(LessonAction::Next)],
            Command::View(v) => vec![Self::SetView(v)],
            Command::Reveal(on) => vec![Self::SetRevealed(on)],
            Command::Speed(x) => vec![Self::SetSpeed(x)],
            Command::QuizNext => vec![Self::Quiz(QuizAction::Next)],
            Command::QuizStart(seed) => vec![Self::Quiz(QuizAction::Start(Some(seed)))],
            Command::QuizAnswer(named, action) => {
                vec![Self::Quiz(QuizAction::Name(named)), Self::Quiz(QuizAction::Act(action))]
            }
            Command::TestPanic | Command::TestAdvance(_) => return None,
        })
    }

    /// True for the requests that change the run's parameters or restart it, or what the
    /// rig floor receives of it: refused while a quiz runs, whose questions must run as
    /// drawn.
    pub fn changes_the_run(&self) -> bool {
        matches!(
            self,
            Self::Reset
                | Self::SetStart(_)
                | Self::SetDrive(_)
                | Self::LoadPreset(_)
                | Self::SetParam(..)
                | Self::AllParamsToDefaults
                | Self::SetWellKey(..)
                | Self::SetPipe(..)
                | Self::SetCollars(..)
                | Self::SetBit(_)
                | Self::LoadCase(_)
                | Self::Lesson(LessonAction::Start(_))
                | Self::Map(MapAction::LoadCell(_))
                | Self::SetMwd(_)
                | Self::SetMwdFrame(_)
        )
    }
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

    /// Change the live parameters to `p` (a collar or bit size); an error is kept beside the
    /// field `key`.
    fn set_sizes(&mut self, key: &'static str, p: Params) {
        match self.lab.set_params(p) {
            Ok(()) => {
                self.session.param_errors.remove(key);
            }
            Err(e) => {
                self.session.param_errors.insert(key, e);
            }
        }
    }

    /// Change the well shown (a custom string starts again from the default well) with
    /// `change`, and take its string; an error is kept beside the field `key`, and nothing
    /// changes then.
    fn change_well(
        &mut self,
        key: &'static str,
        change: impl FnOnce(&mut downhole_model::Well) -> Result<(), downhole_model::ParamError>,
    ) {
        let mut w = self.lab.string().shown_well();
        // A soft-torque drive is tuned to the string: it follows the new one.
        let soft = DriveTuning::of_for(self.lab.params(), self.lab.well())
            == Some(DriveTuning::SoftTorque);
        let result = change(&mut w).map_err(|e| e.to_string()).and_then(|()| self.lab.set_well(w));
        let result = result.and_then(|()| {
            if !soft {
                return Ok(());
            }
            let (kp, ki) = DriveTuning::SoftTorque.gains_for(self.lab.params(), Some(&w));
            self.lab.set_params(Params { kp, ki, ..*self.lab.params() })
        });
        match result {
            Ok(()) => {
                for s in downhole_model::WELL_SPECS {
                    self.session.param_errors.remove(s.name);
                }
            }
            Err(e) => {
                self.session.param_errors.insert(key, e);
            }
        }
    }

    /// The live case: the parameters, and the well when the string is one's.
    pub fn case(&self) -> Case {
        Case { params: *self.lab.params(), well: self.lab.well().copied() }
    }

    /// Take a case opened from a file; the motion carries on.
    fn load_case(&mut self, case: Case) {
        match self.lab.set_case(case.params, case.well) {
            Ok(()) => {
                self.session.preset = None;
                self.session.param_errors.clear();
            }
            Err(e) => self.session.notices.push(e),
        }
    }

    /// Reset the lab; a note (steady drilling no longer available) goes to the notices.
    pub fn reset(&mut self) {
        if let Some(note) = self.lab.reset() {
            self.session.notices.push(note);
        }
    }

    /// Start lesson `id` in its starting state (any quiz must be closed first: the guard
    /// refuses the request while one runs); a failure is a notice.
    pub fn start_lesson(&mut self, id: &str) {
        match self.lesson.start(id, &mut self.lab) {
            Ok(()) => {
                let lesson = self.lesson.run().map(crate::lessons::LessonRun::lesson);
                self.session.preset = lesson
                    .and_then(|l| l.start.preset.as_deref())
                    .and_then(|p| downhole_model::preset(p).map(|p| p.id));
                self.session.param_errors.clear();
            }
            Err(e) => self.session.notices.push(e),
        }
    }

    /// Start a crew quiz (`None`: a seed from the clock), in the driller's view with the
    /// downhole hidden; any lesson is closed. A failure is a notice.
    pub fn start_quiz(&mut self, seed: Option<u64>) {
        let seed = seed.unwrap_or_else(|| (crate::platform::now_s() * 1e3) as u64 % 100_000);
        self.lesson.close();
        self.settings.set_view(ViewMode::Driller);
        self.settings.revealed = false;
        match self.quiz.start(seed, &mut self.lab) {
            Ok(()) => {
                self.session.preset = None;
                self.session.param_errors.clear();
            }
            Err(e) => self.session.notices.push(e),
        }
    }

    /// Follow the lesson and the quiz after the physics stepped: a quiz's verdict reveals
    /// the downhole views.
    pub(crate) fn update_panels(&mut self) {
        self.lesson.update(&self.lab, self.settings.units);
        if let Err(e) = self.quiz.update(&mut self.lab) {
            self.session.notices.push(e);
        }
        if self.quiz.run().is_some_and(crate::quiz::QuizRun::revealed) {
            self.settings.revealed = true;
        }
    }

    fn apply_quiz(&mut self, action: QuizAction) {
        let result = match action {
            QuizAction::Start(seed) => {
                self.start_quiz(seed);
                Ok(())
            }
            a => self.quiz.apply(a, &mut self.lab),
        };
        if let Err(e) = result {
            self.session.notices.push(e);
        }
        // The next question hides the downhole again.
        if action == QuizAction::Next && self.quiz.hides_downhole() {
            self.settings.revealed = false;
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

    /// The page's query: the quiz's seed while a quiz runs (its parameters would give the
    /// scenario away), else the parameters, the view and the lesson.
    pub fn page_query(&self) -> String {
        if let Some(q) = self.quiz.page_query() {
            return q;
        }
        let mut q = to_query_with_well(self.lab.params(), self.lab.well());
        if self.settings.view != ViewMode::Lab {
            q.push_str(&format!("&view={}", self.settings.view.id()));
        }
        if let Some(run) = self.lesson.run() {
            q.push_str(&format!("&lesson={}", run.lesson().id));
        }
        let telemetry = telemetry_query(self.settings.mwd, self.settings.mwd_frame_s);
        if !telemetry.is_empty() {
            q.push('&');
            q.push_str(&telemetry);
        }
        q
    }

    /// Set the telemetry frame length (s) in the settings and in the lab; a length outside
    /// the allowed range is refused with a notice naming it and the range.
    pub fn set_mwd_frame_s(&mut self, frame_s: u32) {
        match crate::state::url::parse_mwd_frame_s(&frame_s.to_string()) {
            Ok(s) => {
                self.settings.mwd_frame_s = s;
                self.lab.set_telemetry_frame_s(f64::from(s));
            }
            Err(e) => self.session.notices.push(e),
        }
    }

    /// Apply the user's requests, in order.
    pub fn apply(&mut self, ctx: &egui::Context, actions: impl IntoIterator<Item = Action>) {
        for a in actions {
            self.apply_one(ctx, a);
        }
    }

    fn apply_one(&mut self, ctx: &egui::Context, action: Action) {
        if self.quiz.is_running() && action.changes_the_run() {
            self.session.notices.push(
                "refused while a quiz runs: its questions run as drawn (close the quiz to change \
                 the run)"
                    .to_owned(),
            );
            return;
        }
        let settings = &mut self.settings;
        match action {
            Action::TogglePause => self.lab.paused = !self.lab.paused,
            Action::SetPaused(on) => self.lab.paused = on,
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
                let (kp, ki) = tuning.gains_for(self.lab.params(), self.lab.well());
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
            Action::SetWellKey(name, v) => self.change_well(name, |w| w.set(name, v)),
            Action::SetPipe(od, id) => self.change_well("pipe_od_m", |w| {
                w.set("pipe_od_m", od)?;
                w.set("pipe_id_m", id)
            }),
            Action::SetCollars(od, id) => {
                // The presets' string becomes the default well's, so that the BHA's inertia
                // follows the new collars (as it does on any well).
                let adopt = self.lab.string() == crate::lab::StringCase::Presets;
                let p = Params { collar_od: od, collar_id: id, ..*self.lab.params() };
                self.set_sizes("collar_od", p);
                if adopt && !self.session.param_errors.contains_key("collar_od") {
                    self.change_well("collar_od", |_| Ok(()));
                }
            }
            Action::SetBit(d) => {
                let p = downhole_model::with_bit(self.lab.params(), d);
                self.set_sizes("hole_d", p);
            }
            Action::OpenCaseFile => {
                if let Some(note) = crate::platform::open_case_file() {
                    self.session.notices.push(note);
                }
            }
            Action::SaveCase => {
                let text = case_toml(&self.case());
                self.session.action_note = self.exports.case_file(&text);
            }
            Action::LoadCase(case) => self.load_case(case),
            Action::ResetWear => self.lab.reset_wear(),
            Action::ToggleHelp => self.ui.show_help = !self.ui.show_help,
            Action::CloseHelp => self.ui.show_help = false,
            Action::SetUnits(u) => settings.units = u,
            Action::ToggleProjector => settings.projector = !settings.projector,
            Action::ToggleDark => settings.dark = !settings.dark,
            Action::SetMapOpen(open) => self.map.open = open,
            Action::StartMap(spec) => {
                self.map.open = true;
                self.map.spec = spec;
                let live = *self.lab.params();
                self.map.start(&live);
            }
            Action::ShareLink => {
                let url = crate::platform::share_url(&self.page_query());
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
            Action::Lesson(LessonAction::Start(id)) => self.start_lesson(id),
            Action::Lesson(a) => {
                if let Err(e) = self.lesson.apply(a) {
                    self.session.notices.push(e);
                }
            }
            Action::SetView(v) => settings.set_view(v),
            Action::SetRevealed(on) => {
                // A quiz question keeps the downhole hidden until its verdict.
                settings.revealed = on && !self.quiz.hides_downhole();
            }
            Action::SetMwd(m) => settings.mwd = m,
            Action::SetMwdFrame(s) => self.set_mwd_frame_s(s),
            Action::ToggleTimings => settings.show_timings = !settings.show_timings,
            Action::ToggleMenu => self.ui.menu_open = !self.ui.menu_open,
            Action::Quiz(q) => self.apply_quiz(q),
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
