//! The eframe app: top bar, play area (cross-section, phase portrait, torque trace) and the
//! control panel; stepping the lab within a per-frame time budget.

use std::collections::BTreeMap;

use downhole_model::{PARAM_SPECS, PRESETS, ParamGroup, Params, preset};
use egui::{Color32, RichText, Slider, Ui, vec2};

use crate::clock::now_s;
use crate::colors;
use crate::lab::{Lab, METRICS_WINDOW_S};
use crate::shared::{Command, Shared, SharedHandle};
use crate::teaching;
use crate::units::Units;
use crate::url_params::{parse_query, to_query};
use crate::views::{self, CrossOptions, Projection, TRACE_WINDOWS};

/// Physics time budget per frame (s): past it the simulation slows down instead of
/// freezing the page.
pub const PHYSICS_BUDGET_S: f64 = 0.008;
/// Width below which the layout becomes one scrolling column (points).
pub const NARROW_WIDTH: f32 = 900.0;
/// Zoom factor of the projector mode: 1280×720 then lays out as 1024×576 points, still the
/// wide layout (above [`NARROW_WIDTH`]) with the traces readable (checked by a snapshot).
pub const PROJECTOR_ZOOM: f32 = 1.25;
/// Row height of the controls on a touch screen or a narrow screen (points).
pub const TOUCH_ROW_HEIGHT: f32 = 40.0;
/// The keyboard shortcuts, shown in the help window.
pub const SHORTCUTS: [(&str, &str); 7] = [
    ("Space", "play / pause"),
    ("R", "reset to t = 0"),
    ("?  or  F1", "this help (Esc closes it)"),
    ("Tab / Shift+Tab", "move between the controls"),
    ("Enter", "press the focused button"),
    ("Left / Right", "move the focused slider"),
    ("Ctrl + / Ctrl -", "zoom (or use Projector)"),
];
/// Simulation speeds offered.
pub const SPEEDS: [f64; 7] = [0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 5.0];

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
    /// Display units.
    pub units: Units,
    /// Selected preset (None after the user changed parameters off a preset... kept as last).
    pub preset: Option<&'static str>,
    /// Notices shown in the banner (URL and parameter problems).
    pub notices: Vec<String>,
    /// Last error per parameter from the advanced panel or the sliders.
    pub param_errors: BTreeMap<&'static str, String>,
    /// Projection of the phase portrait.
    pub projection: Projection,
    /// Cross-section options.
    pub cross: CrossOptions,
    /// Trace window (s).
    pub trace_window_s: f64,
    /// Dark theme.
    pub dark: bool,
    /// Projector mode (larger zoom).
    pub projector: bool,
    /// The help window (shortcuts) is open.
    pub show_help: bool,
    /// Touch-sized controls (a touch screen was used, or the screen is narrow).
    pub touch: bool,
    /// Frames rendered.
    pub frames: u64,
    /// Smoothed frames per second.
    pub fps: f64,
    /// Smoothed real-time factor.
    pub realtime_factor: f64,
    /// Smoothed physics time per frame (ms).
    pub physics_ms: f64,
    /// Smoothed UI time per frame (ms), without rendering.
    pub ui_ms: f64,
    /// Last status line of an action (export, share).
    pub action_note: String,
    /// The regime map window ([`crate::map_view`]).
    pub map: crate::map_view::MapPanel,
    fixed_steps: Option<u64>,
    export_dir: std::path::PathBuf,
    shared: SharedHandle,
    screenshot: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
    last_frame: Option<f64>,
    last_query: String,
    style_applied: Option<(bool, bool, bool)>,
}

impl DownholeApp {
    /// Create the app.
    pub fn new(ctx: &egui::Context, opts: AppOptions) -> Self {
        let q = parse_query(&opts.query);
        let (lab, err) = Lab::new(q.params);
        let mut notices = q.notices;
        notices.extend(err);
        let shared = opts.shared.unwrap_or_default();
        let mut app = Self {
            lab,
            units: Units::Si,
            preset: q
                .preset
                .or_else(|| PRESETS.iter().find(|p| p.params() == q.params).map(|p| p.id)),
            notices,
            param_errors: BTreeMap::new(),
            projection: Projection::Orbit,
            cross: CrossOptions::default(),
            trace_window_s: 10.0,
            dark: true,
            projector: false,
            show_help: false,
            touch: false,
            frames: 0,
            fps: 0.0,
            realtime_factor: 0.0,
            physics_ms: 0.0,
            ui_ms: 0.0,
            action_note: String::new(),
            map: crate::map_view::MapPanel::with_workers(opts.map_workers),
            fixed_steps: opts.fixed_steps_per_frame,
            export_dir: opts.export_dir.unwrap_or_else(|| std::path::PathBuf::from(".")),
            shared,
            screenshot: Default::default(),
            last_frame: None,
            last_query: String::new(),
            style_applied: None,
        };
        app.apply_style(ctx);
        app.publish_status();
        app
    }

    /// The shared state handle (status + command queue).
    pub fn shared(&self) -> SharedHandle {
        self.shared.clone()
    }

    fn apply_style(&mut self, ctx: &egui::Context) {
        let key = (self.dark, self.projector, self.touch);
        if self.style_applied == Some(key) {
            return;
        }
        self.style_applied = Some(key);
        ctx.set_theme(if self.dark { egui::Theme::Dark } else { egui::Theme::Light });
        ctx.all_styles_mut(|s| {
            use egui::{FontFamily, FontId, TextStyle};
            s.text_styles = [
                (TextStyle::Small, FontId::new(12.5, FontFamily::Proportional)),
                (TextStyle::Body, FontId::new(15.5, FontFamily::Proportional)),
                (TextStyle::Button, FontId::new(15.5, FontFamily::Proportional)),
                (TextStyle::Heading, FontId::new(21.0, FontFamily::Proportional)),
                (TextStyle::Monospace, FontId::new(14.5, FontFamily::Monospace)),
            ]
            .into();
            s.spacing.slider_width = 150.0;
            s.spacing.interact_size.y = 26.0;
            s.spacing.button_padding = vec2(8.0, 4.0);
            if self.touch {
                // A finger needs about 9 mm: taller rows, fatter slider handles and rails.
                s.spacing.interact_size.y = TOUCH_ROW_HEIGHT;
                s.spacing.button_padding = vec2(12.0, 9.0);
                s.spacing.item_spacing.y = 8.0;
                s.spacing.slider_rail_height = 10.0;
            }
        });
        ctx.set_zoom_factor(if self.projector { PROJECTOR_ZOOM } else { 1.0 });
    }

    /// Apply a parameter change from any control; errors are kept for display.
    pub fn set_param(&mut self, name: &'static str, value: f64) {
        match self.lab.set_param(name, value) {
            Ok(()) => {
                self.param_errors.remove(name);
            }
            Err(e) => {
                self.param_errors.insert(name, e);
            }
        }
    }

    /// Load a preset by id (parameters only; the motion carries on).
    pub fn load_preset(&mut self, id: &str) -> Result<(), String> {
        let p = preset(id).ok_or_else(|| format!("unknown preset '{id}'"))?;
        self.lab.set_params(p.params())?;
        self.preset = Some(p.id);
        self.param_errors.clear();
        Ok(())
    }

    /// Drain the outside command queue.
    fn drain_commands(&mut self) {
        let cmds = std::mem::take(&mut self.shared.borrow_mut().commands);
        for c in cmds {
            match c {
                Command::Set(name, v) => {
                    if let Err(e) = self.lab.set_param(&name, v) {
                        self.notices.push(e);
                    }
                }
                Command::Pause => self.lab.paused = true,
                Command::Play => self.lab.paused = false,
                Command::Reset => self.lab.reset(),
            }
        }
    }

    fn publish_status(&self) {
        let mut sh = self.shared.borrow_mut();
        let Shared { status, .. } = &mut *sh;
        status.t = self.lab.time();
        status.params = *self.lab.params();
        status.lateral_state = self.lab.lateral_state().as_str().to_owned();
        status.torsional_state = self.lab.torsional_state().as_str().to_owned();
        status.motion_phase = self.lab.phase().as_str().to_owned();
        status.fps = self.fps;
        status.realtime_factor = self.realtime_factor;
        status.paused = self.lab.paused;
        status.notices.clone_from(&self.notices);
        status.physics_ms = self.physics_ms;
        status.ui_ms = self.ui_ms;
        status.frames = self.frames;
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
        if self.fixed_steps.is_none() && wall_dt > 0.0 {
            let a = (wall_dt / 0.5).min(1.0);
            self.fps += a * (1.0 / wall_dt - self.fps);
            self.realtime_factor += a * (adv.sim_s / wall_dt - self.realtime_factor);
            self.physics_ms += a * (phys * 1e3 - self.physics_ms);
        }
    }

    fn keyboard(&mut self, ui: &Ui) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let (space, r, help, esc) = ui.input_mut(|i| {
            (
                i.consume_key(egui::Modifiers::NONE, egui::Key::Space),
                i.consume_key(egui::Modifiers::NONE, egui::Key::R),
                i.consume_key(egui::Modifiers::NONE, egui::Key::F1)
                    || i.consume_key(egui::Modifiers::SHIFT, egui::Key::Questionmark)
                    || i.consume_key(egui::Modifiers::NONE, egui::Key::Questionmark),
                i.key_pressed(egui::Key::Escape),
            )
        });
        if help {
            self.show_help = !self.show_help;
        }
        if esc {
            self.show_help = false;
        }
        if space {
            self.lab.paused = !self.lab.paused;
        }
        if r {
            self.lab.reset();
        }
    }

    fn top_bar(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.heading(RichText::new("Downhole").strong());
            ui.label(RichText::new(format!("t = {:.2} s", self.lab.time())).monospace().strong());
            ui.separator();
            let label = if self.lab.paused { "Play" } else { "Pause" };
            if ui.button(label).on_hover_text("Space").clicked() {
                self.lab.paused = !self.lab.paused;
            }
            if ui
                .add_enabled(self.lab.paused, egui::Button::new("Step"))
                .on_hover_text("Advance 10 ms of simulated time (while paused)")
                .clicked()
            {
                self.lab.single_step();
            }
            if ui.button("Reset").on_hover_text("Back to t = 0 (R)").clicked() {
                self.lab.reset();
            }
            egui::ComboBox::from_label("speed")
                .width(56.0)
                .selected_text(format!("{}×", self.lab.speed))
                .show_ui(ui, |ui| {
                    for s in SPEEDS {
                        ui.selectable_value(&mut self.lab.speed, s, format!("{s}×"));
                    }
                });
            let title = match self.preset.and_then(preset) {
                Some(p) if p.params() == *self.lab.params() => p.title.to_owned(),
                Some(p) => format!("{} (changed)", p.title),
                None => "custom".to_owned(),
            };
            let mut chosen = None;
            egui::ComboBox::from_label("Preset").selected_text(title).width(200.0).show_ui(
                ui,
                |ui| {
                    for p in PRESETS {
                        if ui
                            .selectable_label(self.preset == Some(p.id), p.title)
                            .on_hover_text(p.description)
                            .clicked()
                        {
                            chosen = Some(p.id);
                        }
                    }
                },
            );
            if let Some(id) = chosen
                && let Err(e) = self.load_preset(id)
            {
                self.notices.push(e);
            }
            ui.separator();
            ui.selectable_value(&mut self.units, Units::Si, "SI");
            ui.selectable_value(&mut self.units, Units::Field, "Field");
            ui.separator();
            if ui
                .selectable_label(self.projector, "Projector")
                .on_hover_text("Larger text")
                .clicked()
            {
                self.projector = !self.projector;
            }
            if ui.button(if self.dark { "Light" } else { "Dark" }).on_hover_text("Theme").clicked()
            {
                self.dark = !self.dark;
            }
            ui.toggle_value(&mut self.map.open, "Map")
                .on_hover_text("Regime map (inclination or WOB × rotary speed)");
            if ui.button("Share link").on_hover_text("Copy a link with these parameters").clicked()
            {
                let q = to_query(self.lab.params());
                let url = crate::platform::share_url(&q);
                ui.ctx().copy_text(url.clone());
                self.action_note = format!("copied: {url}");
            }
            ui.menu_button("Export", |ui| {
                if ui
                    .button("Trace as CSV")
                    .on_hover_text("The recorded trace (last 40 s)")
                    .clicked()
                {
                    self.action_note = crate::platform::save_text(
                        &self.export_dir,
                        "downhole-trace.csv",
                        &self.lab.trace_csv(),
                    );
                    ui.close();
                }
                if ui.button("View as PNG").on_hover_text("A picture of the whole screen").clicked()
                {
                    let slot = self.screenshot.clone();
                    let ctx = ui.ctx().clone();
                    let cb = egui::ScreenshotCallback::new(move |img| {
                        if let Ok(mut s) = slot.lock() {
                            *s = Some(img);
                        }
                        ctx.request_repaint();
                    });
                    ui.ctx().send_viewport_cmd(egui::ViewportCommand::Screenshot(cb));
                    ui.close();
                }
            });
            if ui.button("?").on_hover_text("Keyboard shortcuts and help (? or F1)").clicked() {
                self.show_help = !self.show_help;
            }
            if self.fixed_steps.is_none() {
                ui.label(
                    RichText::new(format!(
                        "{:.0} fps · {:.2}× real time · physics {:.1} ms · UI {:.1} ms",
                        self.fps, self.realtime_factor, self.physics_ms, self.ui_ms
                    ))
                    .small(),
                );
            } else {
                ui.label(RichText::new("test clock").small());
            }
        });
        if !self.action_note.is_empty() {
            ui.horizontal(|ui| {
                ui.label(RichText::new(&self.action_note).small());
                if ui.small_button("close").clicked() {
                    self.action_note.clear();
                }
            });
        }
    }

    fn help_window(&mut self, ctx: &egui::Context) {
        let mut open = self.show_help;
        egui::Window::new("Help")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, vec2(0.0, 0.0))
            .show(ctx, |ui| {
                ui.label(RichText::new("Keyboard shortcuts").strong());
                egui::Grid::new("shortcuts").num_columns(2).spacing([24.0, 6.0]).show(ui, |ui| {
                    for (k, what) in SHORTCUTS {
                        ui.label(RichText::new(k).monospace().strong());
                        ui.label(what);
                        ui.end_row();
                    }
                });
                ui.add_space(6.0);
                ui.label(
                    "Move the sliders on the right and watch the cross-section: the state \
                     label and its explanation change with the motion. Units: SI or Field \
                     (oilfield) in the top bar; Projector makes everything larger.",
                );
            });
        self.show_help = open && self.show_help;
    }

    fn notices_banner(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Notice:").color(colors::NOTICE).strong());
            ui.vertical(|ui| {
                for n in &self.notices {
                    ui.label(RichText::new(n).color(if self.dark {
                        colors::NOTICE
                    } else {
                        Color32::from_rgb(0x80, 0x50, 0)
                    }));
                }
            });
            if ui.button("Dismiss").clicked() {
                self.notices.clear();
            }
        });
    }

    fn operation_sliders(&mut self, ui: &mut Ui) {
        let p = *self.lab.params();
        let units = self.units;
        let mut alpha = p.alpha_deg;
        let r = ui
            .add(Slider::new(&mut alpha, 0.0..=90.0).text("Inclination").step_by(1.0).suffix(" °"));
        if r.on_hover_text("Well inclination: 0 vertical, 90 horizontal").changed() {
            self.set_param("alpha_deg", alpha);
        }
        let mut wob = p.wob_kn;
        let conv = units.param("kN");
        let r = ui.add(
            Slider::new(&mut wob, 0.0..=250.0)
                .text("WOB")
                .step_by(1.0)
                .custom_formatter(move |v, _| format!("{:.1} {}", conv.show(v), conv.unit))
                .custom_parser(move |s| {
                    s.trim()
                        .trim_end_matches(conv.unit)
                        .trim()
                        .parse::<f64>()
                        .ok()
                        .map(|v| conv.back(v))
                }),
        );
        if r.on_hover_text("Weight on bit").changed() {
            self.set_param("wob_kn", wob);
        }
        let mut rpm = p.rpm;
        let r = ui.add(
            Slider::new(&mut rpm, 0.0..=250.0).text("Rotary speed").step_by(1.0).suffix(" rpm"),
        );
        if r.on_hover_text("Top-drive speed set point").changed() {
            self.set_param("rpm", rpm);
        }
        let d = self.lab.sim().model().derived;
        let len = units.small_length();
        let digits = units.small_length_decimals();
        ui.label(
            RichText::new(format!(
                "hole {:.*} {u} · collar {:.*} {u} · clearance {:.*} {u}",
                digits,
                len.show(2.0 * d.hole_r),
                digits,
                len.show(2.0 * d.collar_r),
                digits,
                len.show(d.clearance),
                u = len.unit
            ))
            .small(),
        );
        for name in ["alpha_deg", "wob_kn", "rpm"] {
            if let Some(e) = self.param_errors.get(name) {
                ui.colored_label(colors::WALL, e);
            }
        }
    }

    fn metrics_readout(&mut self, ui: &mut Ui) {
        let lat = self.lab.lateral_state();
        let tor = self.lab.torsional_state();
        ui.label(RichText::new(format!("STATE: {}", lat.as_str())).size(22.0).strong());
        ui.label(
            RichText::new(format!("bit: {}", tor.as_str()))
                .size(18.0)
                .strong()
                .color(colors::text(colors::BIT, self.dark)),
        );
        let m = *self.lab.metrics();
        let now = self.lab.latest();
        let (force, torque) = (self.units.force(), self.units.torque());
        egui::Grid::new("metrics").num_columns(2).spacing([16.0, 2.0]).show(ui, |ui| {
            let rows: [(&str, String, &str); 8] = [
                (
                    "contact",
                    format!("{:.0} %", 100.0 * m.contact_fraction),
                    "share of the last 5 s on the wall",
                ),
                (
                    "fan",
                    format!("{:.0}° around {:.0}°", m.fan_span_deg, m.fan_center_deg),
                    "2nd–98th percentile span and median of β (from the low side) while in contact",
                ),
                (
                    "roll",
                    format!("{:.2}", m.roll_fraction),
                    "share of contact time rolling without slip",
                ),
                ("SSI", format!("{:.2}", m.ssi), "stick-slip index of the bit speed"),
                (
                    "whirl",
                    format!("{:+.2} rev", m.whirl_revs),
                    "net whirl revolutions in the window, + with the spin",
                ),
                (
                    "bit stuck",
                    format!("{:.0} %", 100.0 * m.bit_stick_fraction),
                    "share of time the bit is stopped",
                ),
                (
                    "wall force",
                    format!("{:.2} {}", force.show(now.normal_force), force.unit),
                    "normal force of the wall on the collar, now",
                ),
                (
                    "string torque",
                    format!("{:.2} {}", torque.show(now.string_torque), torque.unit),
                    "torque in the drill pipe, now",
                ),
            ];
            for (k, v, tip) in rows {
                ui.label(k).on_hover_text(tip);
                ui.label(RichText::new(v).monospace());
                ui.end_row();
            }
        });
        ui.label(
            RichText::new(format!(
                "metrics over the last {METRICS_WINDOW_S} s · now: {} ({})",
                self.lab.phase().as_str(),
                teaching::phase(self.lab.phase())
            ))
            .small(),
        );
        ui.add_space(4.0);
        ui.label(teaching::lateral(lat));
        ui.add_space(2.0);
        ui.label(teaching::torsional(tor));
    }

    fn advanced(&mut self, ui: &mut Ui) {
        egui::CollapsingHeader::new("Advanced parameters").default_open(false).show(ui, |ui| {
            if ui.button("All to defaults").clicked() {
                if let Err(e) = self.lab.set_params(Params::default()) {
                    self.notices.push(e);
                }
                self.param_errors.clear();
            }
            let groups = [
                ParamGroup::Operation,
                ParamGroup::Geometry,
                ParamGroup::Fluid,
                ParamGroup::Wall,
                ParamGroup::Torsion,
                ParamGroup::Bit,
                ParamGroup::Numerics,
            ];
            for g in groups {
                egui::CollapsingHeader::new(g.title()).id_salt(g.title()).show(ui, |ui| {
                    egui::Grid::new(g.title()).num_columns(3).show(ui, |ui| {
                        for s in PARAM_SPECS.iter().filter(|s| s.group == g) {
                            let conv = self.units.param(s.unit);
                            ui.label(s.name).on_hover_text(s.meaning);
                            let mut v = conv.show(s.get(self.lab.params()));
                            let speed = (conv.show(s.max) - conv.show(s.min)).abs() / 500.0;
                            let r =
                                ui.add(egui::DragValue::new(&mut v).speed(speed).max_decimals(6));
                            let r = r.on_hover_text(format!(
                                "{} (allowed {} to {} {})",
                                s.meaning,
                                conv.show(s.min),
                                conv.show(s.max),
                                conv.unit
                            ));
                            if r.changed() {
                                self.set_param(s.name, conv.back(v));
                            }
                            ui.label(conv.unit);
                            ui.end_row();
                            if let Some(e) = self.param_errors.get(s.name) {
                                ui.label("");
                                ui.colored_label(colors::WALL, e);
                                ui.end_row();
                            }
                        }
                    });
                });
            }
        });
    }

    fn view_options(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("clearance ×");
            ui.add(
                Slider::new(&mut self.cross.exaggeration, 1.0..=3.0).step_by(0.5).fixed_decimals(1),
            )
            .on_hover_text("Exaggerate the clearance so small motions show (1 = to scale)");
            ui.checkbox(&mut self.cross.show_wear, "wall wear");
            if ui.small_button("reset wear").clicked() {
                self.lab.reset_wear();
            }
        });
    }

    fn controls(&mut self, ui: &mut Ui) {
        ui.add_space(4.0);
        // The sliders take what the value box and the label ("Rotary speed") leave, so
        // nothing is clipped in a narrower panel or at the projector's zoom.
        ui.spacing_mut().slider_width = (ui.available_width() - 200.0).clamp(90.0, 150.0);
        self.operation_sliders(ui);
        ui.separator();
        self.metrics_readout(ui);
        ui.separator();
        self.view_options(ui);
        self.advanced(ui);
        ui.add_space(8.0);
        ui.label(RichText::new("Space: play/pause · R: reset").small().weak());
    }

    fn portrait_header(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Phase portrait").strong());
            egui::ComboBox::from_label("projection")
                .selected_text(self.projection.label())
                .show_ui(ui, |ui| {
                    for p in Projection::ALL {
                        ui.selectable_value(&mut self.projection, p, p.label());
                    }
                });
        });
    }

    fn trace_header(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("Torque and speed").strong());
            ui.label("window");
            for w in TRACE_WINDOWS {
                ui.selectable_value(&mut self.trace_window_s, w, format!("{w} s"));
            }
        });
    }

    fn wide_layout(&mut self, ui: &mut Ui) {
        let panel_w = if self.projector { 340.0 } else { 350.0 };
        egui::Panel::right("controls").resizable(false).exact_size(panel_w).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui));
        });
        egui::CentralPanel::default().show(ui, |ui| {
            let avail = ui.available_size();
            // The projector's larger text needs more room for the traces' axes and legends.
            let top_share = if self.projector { 0.52 } else { 0.56 };
            let top_h = (avail.y * top_share).max(200.0);
            let half = (avail.x - 8.0) * 0.5;
            ui.horizontal(|ui| {
                ui.vertical(|ui| {
                    views::cross_section(ui, &self.lab, &self.cross, vec2(half, top_h));
                });
                ui.vertical(|ui| {
                    self.portrait_header(ui);
                    let h = top_h - 30.0;
                    views::phase_portrait(
                        ui,
                        &self.lab,
                        self.projection,
                        self.units,
                        vec2(half, h),
                    );
                });
            });
            ui.add_space(4.0);
            self.trace_header(ui);
            let h = ui.available_height();
            views::torque_trace(
                ui,
                &self.lab,
                self.units,
                self.trace_window_s,
                vec2(ui.available_width(), h),
            );
        });
    }

    fn narrow_layout(&mut self, ui: &mut Ui) {
        egui::CentralPanel::default().show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                self.top_bar(ui);
                ui.separator();
                let w = ui.available_width();
                views::cross_section(ui, &self.lab, &self.cross, vec2(w, w.min(420.0)));
                self.controls(ui);
                ui.separator();
                self.portrait_header(ui);
                views::phase_portrait(ui, &self.lab, self.projection, self.units, vec2(w, 260.0));
                self.trace_header(ui);
                views::torque_trace(ui, &self.lab, self.units, self.trace_window_s, vec2(w, 360.0));
            });
        });
    }
}

impl eframe::App for DownholeApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        let t0 = now_s();
        self.drain_commands();
        self.keyboard(ui);
        let shot = self.screenshot.lock().ok().and_then(|mut s| s.take());
        if let Some(img) = shot {
            self.action_note = match crate::platform::encode_png(&img) {
                Ok(bytes) => crate::platform::save_bytes(
                    &self.export_dir,
                    "downhole-view.png",
                    "image/png",
                    &bytes,
                ),
                Err(e) => format!("could not encode the PNG: {e}"),
            };
        }
        self.step_physics();
        let t_ui = now_s();
        let touch_screen = ui.input(|i| i.has_touch_screen());
        self.touch = touch_screen || ui.available_width() < NARROW_WIDTH;
        self.apply_style(&ui.ctx().clone());

        // On a narrow screen the top bar wraps onto several rows: it scrolls with the single
        // column there (a top panel would keep the height of its first, shorter layout and
        // clip the last row).
        let narrow = ui.available_width() < NARROW_WIDTH;
        if !narrow {
            egui::Panel::top("top_bar").show(ui, |ui| {
                ui.add_space(2.0);
                self.top_bar(ui);
                ui.add_space(2.0);
            });
        }
        crate::failsafe::frame(ui, self);
        if !self.notices.is_empty() {
            egui::Panel::top("notices").show(ui, |ui| self.notices_banner(ui));
        }
        if narrow {
            self.narrow_layout(ui);
        } else {
            self.wide_layout(ui);
        }
        crate::map_view::frame(ui, self);
        if self.show_help {
            self.help_window(&ui.ctx().clone());
        }

        self.frames += 1;
        if self.fixed_steps.is_none() && t0 > 0.0 {
            let a = 0.1;
            self.ui_ms += a * ((now_s() - t_ui) * 1e3 - self.ui_ms);
        }
        self.publish_status();
        let q = to_query(self.lab.params());
        if q != self.last_query {
            crate::platform::replace_url_query(&q);
            self.last_query = q;
        }
        if !self.lab.paused {
            ui.ctx().request_repaint();
        }
    }
}
