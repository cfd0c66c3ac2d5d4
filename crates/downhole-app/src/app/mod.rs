//! The eframe app: the frame loop ([`frame`]) steps the lab within a per-frame time budget,
//! draws the top bar ([`top_bar`]), the banners ([`banners`]), one of the two layouts
//! ([`layout`]: the views of the play area and the control panel, [`controls`],
//! [`readout`], [`advanced`]), the regime map window and the help window ([`help`]), and
//! applies what they return ([`action`]) in one place. The app's state is the lab, the map,
//! lesson and quiz panels (each owning its state, like egui_demo_lib's windows) and a few
//! small groups ([`settings`]); the look is [`style`], the exports
//! [`export`], the keyboard shortcuts [`keyboard`], the frame spacing that leaves the CPU to
//! a regime map's workers [`yielding`].

pub mod action;
pub mod advanced;
pub mod banners;
pub mod case_files;
pub mod controls;
pub mod driller;
pub mod export;
pub mod frame;
pub mod help;
pub mod keyboard;
pub mod layout;
pub mod lesson_panel;
pub mod quiz_panel;
pub mod readout;
pub mod screen;
pub mod settings;
pub mod style;
pub mod top_bar;
pub mod well_panel;
pub mod yielding;

use downhole_model::PRESETS;

pub use action::Action;
pub use settings::{DisplaySettings, FrameStats, Session, UiState, ViewMode};

use crate::lab::Lab;
use crate::lessons::LessonPanel;
use crate::map::MapPanel;
use crate::platform;
use crate::quiz::QuizPanel;
use crate::state::saved::Saved;
use crate::state::shared::SharedHandle;
use crate::state::url::parse_query;

/// How the app is started.
#[derive(Clone, Debug, Default)]
pub struct AppOptions {
    /// The URL query (`?alpha_deg=60&...`), or empty.
    pub query: String,
    /// Test mode: exactly this many model steps per frame while playing, whatever the clock
    /// says (deterministic snapshots); wall-clock figures are then not shown.
    pub fixed_steps_per_frame: Option<u64>,
    /// Shared state for an outside API (created when `None`).
    pub shared: Option<SharedHandle>,
    /// Where exports are written natively (default: the working directory); the web
    /// version downloads them instead.
    pub export_dir: Option<std::path::PathBuf>,
    /// Web Workers (on the web) or threads (natively) computing the regime map's cells: the
    /// web and desktop apps start one per core. 0 computes them on the UI thread within a
    /// frame budget, frame-synchronous (for tests).
    pub map_workers: usize,
}

/// The app. Its parts are private but for those a test writes: the lab (to pause it or
/// run it ahead), the settings (a snapshot's look), the map panel (a map of the test's own)
/// and the quiz panel (a quiz of one chosen question); the rest is read through the methods
/// below.
pub struct DownholeApp {
    /// The running experiment.
    pub lab: Lab,
    /// How things are shown (units, theme, projector, views' options, view).
    pub settings: DisplaySettings,
    /// The regime map window and its computation ([`crate::map`]).
    pub map: MapPanel,
    /// The crew quiz ([`crate::quiz`]).
    pub quiz: QuizPanel,
    /// The lesson being taken and the progress ([`crate::lessons`]).
    lesson: LessonPanel,
    /// This frame's screen state (touch, narrow menu, help window).
    ui: UiState,
    /// Preset, notices, parameter errors and the last action's note.
    session: Session,
    /// Frame timing.
    stats: FrameStats,
    fixed_steps: Option<u64>,
    exports: export::Exports,
    shared: SharedHandle,
    theme: style::Theme,
    last_frame: Option<f64>,
    last_query: String,
    /// What was last written to the saved settings (to write only on change).
    last_saved: Option<Saved>,
}

impl DownholeApp {
    /// Create the app.
    pub fn new(ctx: &egui::Context, opts: AppOptions) -> Self {
        let q = parse_query(&opts.query);
        let (mut lab, err) = Lab::new(q.params);
        let mut notices = q.notices;
        notices.extend(err);
        if let Some(w) = q.well
            && let Err(e) = lab.set_well(w)
        {
            notices.push(format!("URL: the well was not used: {e}"));
        }
        let shared = opts.shared.unwrap_or_default();
        let mut settings = DisplaySettings::default();
        {
            // What the page found before the start: notices about the saved settings, and
            // the display preferences saved with them.
            let mut sh = shared.borrow_mut();
            notices.append(&mut sh.startup_notices);
            if let Some(p) = sh.restore_prefs.take() {
                settings.set_prefs(p);
            }
        }
        let preset =
            q.preset.or_else(|| PRESETS.iter().find(|p| p.params() == q.params).map(|p| p.id));
        let (stored, keeping) = platform::load_progress();
        let mut app = Self {
            lab,
            settings,
            map: MapPanel::new(opts.map_workers, platform::start_cell_pool, platform::now_s),
            quiz: QuizPanel::default(),
            lesson: LessonPanel::new(stored.as_deref(), keeping, platform::store_progress),
            ui: UiState::default(),
            session: Session { preset, notices, ..Session::default() },
            stats: FrameStats::default(),
            fixed_steps: opts.fixed_steps_per_frame,
            exports: export::Exports::new(
                opts.export_dir.unwrap_or_else(|| std::path::PathBuf::from(".")),
            ),
            shared,
            theme: style::Theme::default(),
            last_frame: None,
            last_query: String::new(),
            last_saved: None,
        };
        app.theme.apply(ctx, &app.settings, app.ui.touch);
        if let Some(v) = q.view {
            match ViewMode::from_id(&v) {
                Some(view) => app.settings.set_view(view),
                None => app.session.notices.push(format!(
                    "URL: view '{}' is not one of lab, driller",
                    crate::state::url::clip(&v)
                )),
            }
        }
        // The driller's view's telemetry: the URL's, else the saved one.
        if let Some(m) = q.mwd {
            app.settings.mwd = m;
        }
        app.set_mwd_frame_s(q.mwd_frame_s.unwrap_or(app.settings.mwd_frame_s));
        if let Some(id) = q.lesson {
            app.start_lesson(&id);
        }
        if let Some(seed) = q.quiz {
            app.start_quiz(Some(seed));
        }
        app.publish_status();
        app
    }

    /// The shared state handle (status + command queue).
    pub fn shared(&self) -> SharedHandle {
        self.shared.clone()
    }

    /// The lesson panel: the lesson being taken, the progress.
    pub fn lesson(&self) -> &LessonPanel {
        &self.lesson
    }

    /// Preset, notices, parameter errors and the last action's note.
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// This frame's screen state (touch, narrow menu, help window).
    pub fn ui_state(&self) -> &UiState {
        &self.ui
    }
}
