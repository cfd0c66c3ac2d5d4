//! The frame loop: every frame the app applies the outside commands, the keyboard and the
//! case files opened or dropped,
//! saves a screenshot that arrived, steps the physics within [`PHYSICS_BUDGET_S`], draws the
//! top bar, banners, layout, map window and help, applies what they returned, and publishes
//! its status, saved settings and page address.

use egui::Ui;

use crate::app::DownholeApp;
use crate::app::action::Action;
use crate::app::banners::{failure_banner, notices_banner};
use crate::app::help::help_window;
use crate::app::keyboard::shortcuts;
use crate::app::layout::{NARROW_WIDTH, narrow_layout, wide_layout};
use crate::app::screen::Screen;
use crate::app::settings::ViewMode;
use crate::app::top_bar::top_bar;
use crate::map::window as map_window;
use crate::platform::{self, now_s};
use crate::state::saved::Saved;
use crate::state::shared::Command;

/// Physics time budget per frame (s): past it the simulation slows down instead of
/// freezing the page.
pub const PHYSICS_BUDGET_S: f64 = 0.008;

impl eframe::App for DownholeApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        let t0 = now_s();
        let ctx = ui.ctx().clone();
        self.drain_commands(&ctx);
        let keys = shortcuts(ui);
        self.apply(&ctx, keys);
        self.open_cases(&ctx);
        if let Some(note) = self.exports.save_screenshot() {
            self.session.action_note = note;
        }
        self.step_physics();
        self.update_panels();
        let t_ui = now_s();
        let touch_screen = ui.input(|i| i.has_touch_screen());
        self.ui.touch = touch_screen || ui.available_width() < NARROW_WIDTH;
        self.theme.apply(&ctx, &self.settings, self.ui.touch);

        let actions = self.panels(ui);
        self.apply(&ctx, actions);
        self.save_settings();
        self.map_window(ui);
        if self.ui.show_help {
            let closed = help_window(&ctx);
            self.apply(&ctx, closed);
        }

        self.stats.frames += 1;
        if self.fixed_steps.is_none() && t0 > 0.0 {
            let a = 0.1;
            self.stats.ui_ms += a * ((now_s() - t_ui) * 1e3 - self.stats.ui_ms);
        }
        self.publish_status();
        // The downhole states are announced only where the screen shows them: not in the
        // driller's view before "Reveal downhole" (a quiz's answer would be read out).
        if self.settings.view == ViewMode::Lab || self.settings.revealed {
            let (lat, tor) = (self.lab.lateral_state(), self.lab.torsional_state());
            platform::a11y::announce_states(&ctx, self.lab.time(), lat.as_str(), tor.as_str());
        }
        let q = self.page_query();
        if q != self.last_query {
            platform::replace_url_query(&q);
            self.last_query = q;
        }
        // While a map computes on workers the frames are spaced out (app/yielding.rs).
        let wait = self.next_frame_wait();
        if !self.lab.paused || self.map.is_running() {
            if wait > 0.0 {
                ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait));
            } else {
                ctx.request_repaint();
            }
        }
    }
}

impl DownholeApp {
    /// The top bar, the banners and the layout; returns what was asked for.
    fn panels(&self, ui: &mut Ui) -> Vec<Action> {
        let vars = self
            .lesson
            .run()
            .map(|_| crate::lessons::vars::Vars::of_lab(&self.lab, self.settings.units));
        let screen = Screen {
            lab: &self.lab,
            settings: &self.settings,
            session: &self.session,
            stats: self.fixed_steps.is_none().then_some(&self.stats),
            map_open: self.map.open,
            ui: &self.ui,
            lesson: &self.lesson,
            lesson_vars: vars.as_ref(),
            quiz: &self.quiz,
        };
        let mut actions = Vec::new();
        // On a narrow screen the top bar wraps onto several rows: it scrolls with the single
        // column there (a top panel would keep the height of its first, shorter layout and
        // clip the last row).
        let narrow = ui.available_width() < NARROW_WIDTH;
        if !narrow {
            egui::Panel::top("top_bar").show(ui, |ui| {
                ui.add_space(2.0);
                actions.extend(top_bar(ui, &screen));
                ui.add_space(2.0);
            });
        }
        if let Some(why) = self.lab.failure() {
            actions.extend(failure_banner(ui, why, self.lab.time()));
        }
        if !self.session.notices.is_empty() {
            actions.extend(notices_banner(ui, &self.session.notices, self.settings.dark));
        }
        actions.extend(match (self.settings.view, narrow) {
            (ViewMode::Lab, false) => wide_layout(ui, &screen),
            (ViewMode::Lab, true) => narrow_layout(ui, &screen),
            (ViewMode::Driller, false) => crate::app::driller::wide_driller(ui, &screen),
            (ViewMode::Driller, true) => crate::app::driller::narrow_driller(ui, &screen),
        });
        actions
    }

    /// The map's part of the frame: advance it, draw its window when open, apply what the
    /// window returned.
    fn map_window(&mut self, ui: &Ui) {
        let live = *self.lab.params();
        self.map.advance(&live);
        let slowed = self.yields_to_map().then_some(crate::app::yielding::YIELD_FPS);
        let out = map_window::show(ui.ctx(), &self.map, &live, slowed, self.settings.units);
        self.map.grid_rect = out.grid_rect;
        self.apply(ui.ctx(), out.actions.into_iter().map(Action::Map));
    }

    /// Drain the outside command queue: each command is applied as the requests a panel
    /// would make ([`Action::of_command`]).
    ///
    /// Panics on purpose when the test hook asked for it (`window.downhole.test_panic()`).
    fn drain_commands(&mut self, ctx: &egui::Context) {
        let cmds = std::mem::take(&mut self.shared.borrow_mut().commands);
        for c in cmds {
            match c {
                Command::TestPanic => panic!("test hook: window.downhole.test_panic() was called"),
                // As the clock would: not while paused (a quiz pauses at its verdict).
                Command::TestAdvance(s) if !self.lab.paused => {
                    let n = (s / self.lab.params().dt).round() as u64;
                    self.lab.advance_steps(n);
                }
                Command::TestAdvance(_) => {}
                c => self.apply(ctx, Action::of_command(c).unwrap_or_default()),
            }
        }
    }

    /// Run one frame's physics.
    fn step_physics(&mut self) {
        let t_start = now_s();
        let wall_dt = self.last_frame.map(|t| t_start - t).unwrap_or(0.0);
        self.last_frame = Some(t_start);
        let adv = match self.fixed_steps {
            Some(n) if !self.lab.paused => self.lab.advance_steps(n),
            Some(_) => Default::default(),
            None => self.lab.advance(wall_dt, &|| now_s() - t_start > PHYSICS_BUDGET_S),
        };
        let phys = now_s() - t_start;
        let f = &mut self.stats;
        if self.fixed_steps.is_none() && wall_dt > 0.0 {
            let a = (wall_dt / 0.5).min(1.0);
            f.fps += a * (1.0 / wall_dt - f.fps);
            f.realtime_factor += a * (adv.sim_s / wall_dt - f.realtime_factor);
            f.physics_ms += a * (phys * 1e3 - f.physics_ms);
        }
    }

    /// Write the saved settings when they changed (browser storage; nothing natively).
    fn save_settings(&mut self) {
        let now = Saved {
            params: *self.lab.params(),
            well: self.lab.well().copied(),
            prefs: self.settings.prefs(),
        };
        if self.last_saved != Some(now) {
            platform::store_settings(&now);
            self.last_saved = Some(now);
        }
    }

    /// Write the status of the live run and of the map for the outside world.
    pub(crate) fn publish_status(&self) {
        let mut sh = self.shared.borrow_mut();
        let status = &mut sh.status;
        status.t = self.lab.time();
        status.params = *self.lab.params();
        status.well = self.lab.well().copied();
        status.lateral_state = self.lab.lateral_state().as_str().to_owned();
        status.torsional_state = self.lab.torsional_state().as_str().to_owned();
        status.motion_phase = self.lab.phase().as_str().to_owned();
        status.fps = self.stats.fps;
        status.realtime_factor = self.stats.realtime_factor;
        status.paused = self.lab.paused;
        status.notices.clone_from(&self.session.notices);
        status.physics_ms = self.stats.physics_ms;
        status.ui_ms = self.stats.ui_ms;
        status.frames = self.stats.frames;
        status.failure = self.lab.failure().map(str::to_owned);
        status.view = self.settings.view.id();
        status.revealed = self.settings.view == ViewMode::Lab || self.settings.revealed;
        status.yielding = self.yields_to_map();
        sh.map_status = self.map.status();
        sh.lesson = self.lesson.status();
        sh.quiz = self.quiz.status();
    }
}
