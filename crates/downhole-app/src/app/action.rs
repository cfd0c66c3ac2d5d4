//! What the user can ask for, from any panel, key or window: the panels return [`Action`]s
//! and the frame loop applies them here, in one place ([`DownholeApp::apply`]).

use downhole_model::{DriveTuning, Dysfunction, Params, Start};

use crate::app::DownholeApp;
use crate::app::settings::ViewMode;
use crate::map::MapAction;
use crate::quiz::{CrewAction, QuizRun};
use crate::state::shared::Command;
use crate::state::url::{Mwd, telemetry_query, to_query};
use crate::units::Units;
use crate::views::Projection;

/// A request from the user.
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// Start a lesson (its starting state replaces the run).
    StartLesson(&'static str),
    /// Answer the lesson's prediction question.
    AnswerPrediction(usize),
    /// Go on to the lesson's next instruction.
    LessonNext,
    /// Leave the lesson (the run carries on).
    CloseLesson,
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
    /// Start a crew quiz with this seed (a fresh one when `None`).
    StartQuiz(Option<u64>),
    /// Name the dysfunction of the current quiz question.
    QuizName(Dysfunction),
    /// Take this corrective action (after naming the dysfunction).
    QuizAct(CrewAction),
    /// The next quiz question after a verdict.
    QuizNext,
    /// Leave the quiz.
    CloseQuiz,
}

impl Action {
    /// What a command of the JS API asks for: the same requests as the panels', applied by
    /// [`DownholeApp::apply`] with the same guard and the same place for errors. `None` for the
    /// test hooks (panic, fast forward), which are no user's request.
    pub fn of_command(c: Command) -> Option<Vec<Action>> {
        Some(match c {
            Command::Set(name, v) => vec![Self::SetParam(name, v)],
            Command::Pause => vec![Self::SetPaused(true)],
            Command::Play => vec![Self::SetPaused(false)],
            Command::Reset => vec![Self::Reset],
            Command::MapStart(spec) => vec![Self::StartMap(spec)],
            Command::LessonStart(id) => vec![Self::StartLesson(id)],
            Command::LessonAnswer(i) => vec![Self::AnswerPrediction(i)],
            Command::LessonNext => vec![Self::LessonNext],
            Command::View(v) => vec![Self::SetView(v)],
            Command::Reveal(on) => vec![Self::SetRevealed(on)],
            Command::Speed(x) => vec![Self::SetSpeed(x)],
            Command::QuizNext => vec![Self::QuizNext],
            Command::QuizStart(seed) => vec![Self::StartQuiz(Some(seed))],
            Command::QuizAnswer(named, action) => {
                vec![Self::QuizName(named), Self::QuizAct(action)]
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
                | Self::StartLesson(_)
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
        run.update(&crate::lessons::vars::Vars::of_lab(&self.lab, self.settings.units));
        if run.goal_met() && self.progress.complete(&run.lesson().id) {
            self.keeping = crate::platform::store_progress(&self.progress.to_json());
        }
    }

    /// Start a crew quiz (`None`: a seed from the clock), in the driller's view; any lesson
    /// is closed. A failure is a notice.
    pub fn start_quiz(&mut self, seed: Option<u64>) {
        let seed = seed.unwrap_or_else(|| (crate::platform::now_s() * 1e3) as u64 % 100_000);
        self.lesson = None;
        self.settings.set_view(ViewMode::Driller);
        self.settings.revealed = false;
        self.quiz_named = None;
        match QuizRun::start(seed, &mut self.lab) {
            Ok(q) => {
                self.quiz = Some(q);
                self.session.preset = None;
                self.session.param_errors.clear();
            }
            Err(e) => self.session.notices.push(format!("quiz {seed}: {e}")),
        }
    }

    /// Follow the quiz after the physics stepped: the verdict reveals the downhole views.
    pub(crate) fn update_quiz(&mut self) {
        let Some(quiz) = &mut self.quiz else { return };
        if let Err(e) = quiz.update(&mut self.lab) {
            self.session.notices.push(format!("quiz: {e}"));
        }
        if quiz.revealed() {
            self.settings.revealed = true;
        }
    }

    /// Answer the current quiz question with the dysfunction picked and `action`; errors
    /// (no question waiting, nothing picked) are returned naming what is missing.
    pub fn quiz_answer(&mut self, named: Dysfunction, action: CrewAction) -> Result<(), String> {
        let quiz = self.quiz.as_mut().ok_or("quiz_answer: no quiz is running")?;
        quiz.answer(&mut self.lab, named, action)?;
        self.quiz_named = Some(named);
        Ok(())
    }

    /// The next quiz question (after a verdict): the downhole is hidden again.
    pub fn quiz_next(&mut self) {
        let Some(quiz) = &mut self.quiz else { return };
        if let Err(e) = quiz.next(&mut self.lab) {
            self.session.notices.push(format!("quiz: {e}"));
        }
        if !quiz.revealed() {
            self.settings.revealed = false;
        }
        self.quiz_named = None;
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
        if let Some(q) = &self.quiz {
            return format!("quiz={}", q.seed());
        }
        let mut q = to_query(self.lab.params());
        if self.settings.view != ViewMode::Lab {
            q.push_str(&format!("&view={}", self.settings.view.id()));
        }
        if let Some(run) = &self.lesson {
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
        if self.quiz.is_some() && action.changes_the_run() {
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
            Action::SetView(v) => settings.set_view(v),
            Action::SetRevealed(on) => {
                // A quiz question keeps the downhole hidden until its verdict.
                let hidden = self.quiz.as_ref().is_some_and(|q| !q.revealed());
                settings.revealed = on && !hidden;
            }
            Action::SetMwd(m) => settings.mwd = m,
            Action::SetMwdFrame(s) => self.set_mwd_frame_s(s),
            Action::ToggleTimings => settings.show_timings = !settings.show_timings,
            Action::ToggleMenu => settings.menu_open = !settings.menu_open,
            Action::StartQuiz(seed) => self.start_quiz(seed),
            Action::QuizName(d) => self.quiz_named = Some(d),
            Action::QuizAct(a) => match self.quiz_named {
                Some(d) => {
                    if let Err(e) = self.quiz_answer(d, a) {
                        self.session.notices.push(e);
                    }
                }
                None => self
                    .session
                    .notices
                    .push("first name what is happening downhole, then pick the action".to_owned()),
            },
            Action::QuizNext => self.quiz_next(),
            Action::CloseQuiz => {
                self.quiz = None;
                self.quiz_named = None;
                self.lab.set_stop_at(None);
            }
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
