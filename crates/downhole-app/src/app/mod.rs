//! The eframe app: the frame loop ([`frame`]) steps the lab within a per-frame time budget,
//! draws the top bar ([`top_bar`]), the banners ([`banners`]), one of the two layouts
//! ([`layout`]: the views of the play area and the control panel, [`controls`],
//! [`readout`], [`advanced`]), the regime map window and the help window ([`help`]), and
//! applies what they return ([`action`]) in one place. The app's state is the lab, the map
//! panel and a few small groups ([`settings`]); the look is [`style`], the exports
//! [`export`], the keyboard shortcuts [`keyboard`], the frame spacing that leaves the CPU to
//! a regime map's workers [`yielding`].

pub mod action;
pub mod advanced;
pub mod banners;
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
pub mod yielding;

use downhole_model::PRESETS;

pub use action::Action;
pub use settings::{DisplaySettings, FrameStats, Session, ViewMode};

use crate::lab::Lab;
use crate::map::MapPanel;
use crate::platform;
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

/// The app.
pub struct DownholeApp {
    /// The running experiment.
    pub lab: Lab,
    /// How things are shown (units, theme, projector, views' options, help).
    pub settings: DisplaySettings,
    /// Preset, notices, parameter errors and the last action's note.
    pub session: Session,
    /// Frame timing.
    pub stats: FrameStats,
    /// The regime map window and its computation ([`crate::map`]).
    pub map: MapPanel,
    /// The lesson being taken, if any ([`crate::lessons`]).
    pub lesson: Option<crate::lessons::LessonRun>,
    /// The lessons completed.
    pub progress: crate::lessons::Progress,
    /// Where the progress is kept.
    pub keeping: crate::lessons::Keeping,
    /// The crew quiz being taken, if any ([`crate::quiz`]).
    pub quiz: Option<crate::quiz::QuizRun>,
    /// The dysfunction the trainee has picked for the current question.
    pub quiz_named: Option<downhole_model::Dysfunction>,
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
        let (lab, err) = Lab::new(q.params);
        let mut notices = q.notices;
        notices.extend(err);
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
        let progress = stored.as_deref().map(crate::lessons::Progress::parse).unwrap_or_default();
        let mut app = Self {
            lab,
            settings,
            session: Session { preset, notices, ..Session::default() },
            stats: FrameStats::default(),
            map: MapPanel::new(opts.map_workers, platform::start_cell_pool, platform::now_s),
            lesson: None,
            progress,
            keeping,
            quiz: None,
            quiz_named: None,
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
        app.theme.apply(ctx, &app.settings);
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
            app.start_lesson(id);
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
}
