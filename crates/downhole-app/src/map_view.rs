//! The regime map window: controls (axes, resolution, time per cell, Start/Cancel, progress),
//! the grid coloured by lateral state with the torsional state as a mark, ticks, a legend,
//! the live operating point, a tooltip per cell, and a click that loads the cell's
//! parameters into the live simulation. The computation is [`crate::regime_map`]; its cells
//! go to Web Workers on the web (`map_workers.rs`) and to threads in the desktop app
//! (`map_threads.rs`); without either they are advanced here within [`MAP_BUDGET_S`] of wall
//! time per frame.
//!
//! On the web, `window.downhole.map_start(resolution?, cell_s?, axes?)` opens the map and
//! starts it (arguments as [`MapSpec::from_names`]; returns "" or the error), and
//! `window.downhole.map_status()` returns `{"progress":…,"cells":…,"done":…,
//! "elapsed_s":…,"compute_s":…,"running":…,"workers":…}` (JSON text; progress `null`
//! without a map; `compute_s` counts only the time computed on the UI thread, `workers` the
//! Web Workers computing cells; also `x`, `y` (axis names), `columns` and `lateral`, every
//! cell's [`CellResult::label`] row by row from the bottom);
//! both are installed by this module once the app's JS API exists.

use downhole_model::{LateralState, Params, TorsionalState};
use egui::{Align2, Color32, FontId, Pos2, Rect, RichText, Sense, Stroke, Ui, pos2, vec2};

use crate::app::DownholeApp;
use crate::clock::now_s;
use crate::regime_map::{CELL_TIMES_S, CellResult, MapAxes, MapSpec, RegimeMap, Resolution};

/// Wall time the map may use per frame (s), on top of the live simulation's budget.
pub const MAP_BUDGET_S: f64 = 0.012;

/// The fill of a cell: the lateral state's colour of the one palette
/// ([`downhole_map::palette`], shared with the CLI's PNG map), grey for a failed cell.
pub fn state_color(state: Option<LateralState>) -> Color32 {
    rgb(downhole_map::lateral_color(state))
}

/// Black or white, whichever reads better on `fill` ([`downhole_map::marker_color`]).
fn marker_color(fill: Color32) -> Color32 {
    rgb(downhole_map::marker_color([fill.r(), fill.g(), fill.b()]))
}

fn rgb([r, g, b]: downhole_map::Rgb) -> Color32 {
    Color32::from_rgb(r, g, b)
}

/// The map window's state (kept in the app).
#[derive(Debug)]
pub struct MapPanel {
    /// Window shown.
    pub open: bool,
    /// What the controls ask for; the map restarts when it changes.
    pub spec: MapSpec,
    /// The map, once started.
    pub map: Option<RegimeMap>,
    /// Where the grid was drawn last frame (screen points), for tests.
    pub grid_rect: Option<Rect>,
    /// The parameters last loaded from a cell (x name, x, y name, y).
    pub loaded: Option<(&'static str, f64, &'static str, f64)>,
    started_at: f64,
    finished_at: Option<f64>,
    #[cfg(target_arch = "wasm32")]
    js_installed: bool,
    /// The Web Workers or threads computing the cells (started with the first map).
    workers: Option<Pool>,
    workers_tried: bool,
    /// How many Web Workers or threads to start (0: compute on the UI thread).
    workers_wanted: usize,
}

#[cfg(target_arch = "wasm32")]
type Pool = crate::map_workers::MapWorkers;
#[cfg(not(target_arch = "wasm32"))]
type Pool = crate::map_threads::MapThreads;

impl Default for MapPanel {
    fn default() -> Self {
        Self {
            open: false,
            spec: MapSpec::default(),
            map: None,
            grid_rect: None,
            loaded: None,
            started_at: 0.0,
            finished_at: None,
            #[cfg(target_arch = "wasm32")]
            js_installed: false,
            workers: None,
            workers_tried: false,
            workers_wanted: 0,
        }
    }
}

impl MapPanel {
    /// Start a map of the chosen spec around `live` (a fresh one unless the current map is
    /// the same spec and base and only cancelled part-way).
    pub fn start(&mut self, live: &Params) {
        let resume = self.map.as_ref().is_some_and(|m| {
            m.spec() == self.spec && m.base() == &off_axes(live, m) && !m.is_complete()
        });
        if !resume {
            self.map = Some(RegimeMap::new(self.spec, *live));
            self.started_at = now_s();
            self.finished_at = None;
        }
        if let Some(m) = &mut self.map {
            m.start();
        }
    }

    /// Cancel the computation (finished cells stay).
    pub fn cancel(&mut self) {
        if let Some(m) = &mut self.map {
            m.cancel();
        }
    }

    /// Share done, 0 to 1, or `None` without a map.
    pub fn progress(&self) -> Option<f64> {
        self.map.as_ref().map(RegimeMap::progress)
    }

    /// Wall time from Start to the last cell (or to now while running), s.
    pub fn elapsed_s(&self) -> f64 {
        match (&self.map, self.finished_at) {
            (None, _) => 0.0,
            (Some(_), Some(t)) => t - self.started_at,
            (Some(_), None) => now_s() - self.started_at,
        }
    }

    /// A panel whose maps are computed by `workers` Web Workers on the web or background
    /// threads natively (0: on the UI thread within [`MAP_BUDGET_S`] per frame).
    pub fn with_workers(workers: usize) -> Self {
        Self { workers_wanted: workers, ..Self::default() }
    }

    /// Background computers of cells: the Web Workers or threads alive (0 when the map is
    /// computed within the frame budget on the UI thread).
    pub fn workers(&self) -> usize {
        self.workers.as_ref().map_or(0, Pool::alive)
    }

    /// Advance the map (call once per frame): hand cells to the Web Workers or threads and
    /// collect their results, or, without them, compute within [`MAP_BUDGET_S`] here.
    pub fn advance(&mut self, live: &Params) {
        let Some(m) = &mut self.map else { return };
        if m.respec(self.spec, *live) {
            self.started_at = now_s();
            self.finished_at = None;
        }
        if !m.is_running() {
            return;
        }
        if !self.workers_tried {
            self.workers_tried = true;
            self.workers = Pool::spawn(self.workers_wanted);
        }
        match self.workers.as_mut().filter(|w| w.alive() > 0) {
            Some(w) => w.pump(m),
            None => {
                let t0 = now_s();
                m.advance(&mut || now_s() - t0 > MAP_BUDGET_S, &now_s);
            }
        }
        if m.is_complete() && self.finished_at.is_none() {
            self.finished_at = Some(now_s());
        }
    }
}

/// `live` with the map's axis parameters set to the base's values: equal to the base when
/// only the axis parameters changed since the map was made.
fn off_axes(live: &Params, m: &RegimeMap) -> Params {
    let mut p = *live;
    for name in [m.x_axis().name, m.y_axis().name] {
        if let Ok(v) = m.base().get(name) {
            let _ = p.set(name, v);
        }
    }
    p
}

/// The map's part of a frame: advance it, handle the JS hooks, draw the window when open.
pub fn frame(ui: &mut Ui, app: &mut DownholeApp) {
    #[cfg(target_arch = "wasm32")]
    js::frame(app);
    let live = *app.lab.params();
    app.map.advance(&live);
    if app.map.map.as_ref().is_some_and(RegimeMap::is_running) {
        ui.ctx().request_repaint();
    }
    if !app.map.open {
        app.map.grid_rect = None;
        return;
    }
    let mut open = true;
    let ctx = ui.ctx().clone();
    egui::Window::new("Regime map")
        .open(&mut open)
        .default_size([780.0, 520.0])
        .default_pos([120.0, 90.0])
        .resizable(true)
        .show(&ctx, |ui| window_contents(ui, app));
    app.map.open = open;
}

fn window_contents(ui: &mut Ui, app: &mut DownholeApp) {
    let live = *app.lab.params();
    controls(ui, app, &live);
    let Some(m) = &app.map.map else {
        ui.label("Press Start to compute the map at the live parameters.");
        app.map.grid_rect = None;
        return;
    };
    let stale = m.base() != &off_axes(&live, m);
    let mut note = format!(
        "{} cells of {} s at {}",
        m.cells().len(),
        m.spec().cell_s,
        match m.spec().axes {
            MapAxes::AlphaRpm => format!("WOB {} kN", m.base().wob_kn),
            MapAxes::WobRpm => format!("inclination {} deg", m.base().alpha_deg),
        }
    );
    if stale {
        note.push_str(" (live parameters changed since; Start recomputes)");
    }
    ui.label(RichText::new(note).small());
    // Narrow (phone): the legend goes under the grid, in two columns.
    let narrow = ui.available_width() < NARROW_MAP_W;
    let min = if narrow { vec2(260.0, 300.0 + NARROW_LEGEND_H) } else { vec2(420.0, 300.0) };
    let size = ui.available_size().max(min);
    let clicked = draw_map(ui, m, &live, size, &mut app.map.grid_rect);
    if let Some((xn, xv, yn, yv)) = clicked {
        app.set_param(xn, xv);
        app.set_param(yn, yv);
        app.map.loaded = Some((xn, xv, yn, yv));
    }
}

fn controls(ui: &mut Ui, app: &mut DownholeApp, live: &Params) {
    ui.horizontal_wrapped(|ui| {
        let spec = &mut app.map.spec;
        egui::ComboBox::from_label("axes").selected_text(spec.axes.label()).show_ui(ui, |ui| {
            for a in MapAxes::ALL {
                ui.selectable_value(&mut spec.axes, a, a.label());
            }
        });
        egui::ComboBox::from_label("grid").selected_text(spec.resolution.label()).show_ui(
            ui,
            |ui| {
                for r in Resolution::ALL {
                    ui.selectable_value(&mut spec.resolution, r, r.label());
                }
            },
        );
        egui::ComboBox::from_label("per cell").selected_text(format!("{} s", spec.cell_s)).show_ui(
            ui,
            |ui| {
                for t in CELL_TIMES_S {
                    ui.selectable_value(&mut spec.cell_s, t, format!("{t} s"));
                }
            },
        );
    });
    // Wrapped: on a phone the progress bar goes under the buttons.
    ui.horizontal_wrapped(|ui| {
        let running = app.map.map.as_ref().is_some_and(RegimeMap::is_running);
        if ui
            .add_enabled(!running, egui::Button::new("Start"))
            .on_hover_text("Compute the map at the live parameters")
            .clicked()
        {
            app.map.start(live);
        }
        if ui.add_enabled(running, egui::Button::new("Cancel")).clicked() {
            app.map.cancel();
        }
        if let Some(m) = &app.map.map {
            let p = m.progress() as f32;
            let workers = match app.map.workers() {
                0 => String::new(),
                1 => " · 1 worker".to_owned(),
                n => format!(" · {n} workers"),
            };
            let text = format!(
                "{} / {} cells · {:.1} s{workers}",
                m.cells_done(),
                m.cells().len(),
                app.map.elapsed_s()
            );
            ui.add(egui::ProgressBar::new(p).text(text).desired_width(300.0));
        }
    });
}

/// Below this width (points) the legend goes under the grid instead of beside it.
const NARROW_MAP_W: f32 = 560.0;
/// Height of the two-column legend under the grid (9 rows).
const NARROW_LEGEND_H: f32 = 9.0 * LEGEND_ROW_H + 12.0;
/// One legend row (points).
const LEGEND_ROW_H: f32 = 19.0;

/// Draw the grid, ticks, legend and operating point; returns the parameters of a clicked
/// cell.
fn draw_map(
    ui: &mut Ui,
    m: &RegimeMap,
    live: &Params,
    size: egui::Vec2,
    grid_out: &mut Option<Rect>,
) -> Option<(&'static str, f64, &'static str, f64)> {
    let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    let ink = visuals.text_color();
    let font = FontId::proportional(12.0);
    let narrow = size.x < NARROW_MAP_W;
    let (legend_w, legend_h) = if narrow { (0.0, NARROW_LEGEND_H) } else { (190.0, 0.0) };
    let (left, bottom, top) = (58.0, 44.0, 8.0);
    let area = Rect::from_min_max(
        pos2(rect.left() + left, rect.top() + top),
        pos2(rect.right() - legend_w - 8.0, rect.bottom() - bottom - legend_h),
    );
    let (xa, ya) = (m.x_axis(), m.y_axis());
    let (nx, ny) = (xa.len().max(1), ya.len().max(1));
    // Square cells, as large as fit.
    let cs = (area.width() / nx as f32).min(area.height() / ny as f32).max(2.0);
    let grid = Rect::from_min_size(
        pos2(area.left(), area.bottom() - cs * ny as f32),
        vec2(cs * nx as f32, cs * ny as f32),
    );
    *grid_out = Some(grid);
    let cell_rect = |i: usize, j: usize| {
        Rect::from_min_size(
            pos2(grid.left() + i as f32 * cs, grid.bottom() - (j + 1) as f32 * cs),
            vec2(cs, cs),
        )
    };
    let pending = visuals.faint_bg_color;
    let gap = if cs >= 8.0 { 1.0 } else { 0.0 };
    for c in m.cells() {
        let r = cell_rect(c.i, c.j).shrink(gap * 0.5);
        match &c.result {
            CellResult::Pending => {
                painter.rect_filled(r, 0.0, pending);
            }
            CellResult::Failed(_) => {
                painter.rect_filled(r, 0.0, state_color(None));
            }
            CellResult::Done { lateral, torsional } => {
                let fill = state_color(Some(*lateral));
                painter.rect_filled(r, 0.0, fill);
                torsional_mark(&painter, r, *torsional, marker_color(fill));
            }
        }
    }
    painter.rect_stroke(grid, 0.0, Stroke::new(1.0, ink), egui::StrokeKind::Outside);

    // Ticks: every value when the labels fit, else every k-th.
    let every = |n_label_px: f32| (n_label_px / cs).ceil().max(1.0) as usize;
    let kx = every(34.0);
    for (i, v) in xa.values.iter().enumerate().filter(|(i, _)| i % kx == 0) {
        let x = grid.left() + (i as f32 + 0.5) * cs;
        painter.line_segment([pos2(x, grid.bottom()), pos2(x, grid.bottom() + 4.0)], (1.0, ink));
        painter.text(pos2(x, grid.bottom() + 5.0), Align2::CENTER_TOP, fmt(*v), font.clone(), ink);
    }
    let ky = every(16.0);
    for (j, v) in ya.values.iter().enumerate().filter(|(j, _)| j % ky == 0) {
        let y = grid.bottom() - (j as f32 + 0.5) * cs;
        painter.line_segment([pos2(grid.left() - 4.0, y), pos2(grid.left(), y)], (1.0, ink));
        painter.text(pos2(grid.left() - 6.0, y), Align2::RIGHT_CENTER, fmt(*v), font.clone(), ink);
    }
    painter.text(
        pos2(grid.center().x, grid.bottom() + 24.0),
        Align2::CENTER_TOP,
        xa.title,
        font.clone(),
        ink,
    );
    let ytitle = egui::epaint::TextShape::new(
        pos2(rect.left() + 2.0, grid.center().y + 50.0),
        ui.fonts_mut(|f| f.layout_no_wrap(ya.title.to_owned(), font.clone(), ink)),
        ink,
    )
    .with_angle(-std::f32::consts::FRAC_PI_2);
    painter.add(ytitle);

    // The live operating point: a ring and a crosshair at the live values.
    let px = |a: &crate::regime_map::Axis, v: f64| {
        let (v0, v1) = (a.values[0], a.values[a.len() - 1]);
        let step = if a.len() > 1 { (v1 - v0) / (a.len() - 1) as f64 } else { 1.0 };
        ((v - v0) / step + 0.5) as f32 * cs
    };
    if let (Ok(lx), Ok(ly)) = (live.get(xa.name), live.get(ya.name)) {
        let p = pos2(grid.left() + px(xa, lx), grid.bottom() - px(ya, ly));
        if grid.expand(cs * 0.5).contains(p) {
            let r = (cs * 0.45).clamp(5.0, 14.0);
            for (w, c) in [(4.0, Color32::WHITE), (2.0, Color32::BLACK)] {
                painter.circle_stroke(p, r, Stroke::new(w, c));
                painter.line_segment([pos2(p.x - r - 5.0, p.y), pos2(p.x - r + 3.0, p.y)], (w, c));
                painter.line_segment([pos2(p.x + r - 3.0, p.y), pos2(p.x + r + 5.0, p.y)], (w, c));
                painter.line_segment([pos2(p.x, p.y - r - 5.0), pos2(p.x, p.y - r + 3.0)], (w, c));
                painter.line_segment([pos2(p.x, p.y + r - 3.0), pos2(p.x, p.y + r + 5.0)], (w, c));
            }
        }
    }

    if narrow {
        let at = pos2(rect.left() + 8.0, rect.bottom() - legend_h + 8.0);
        legend(&painter, at, Some(rect.width() * 0.5), ink, pending);
    } else {
        legend(&painter, pos2(rect.right() - legend_w + 4.0, rect.top() + top), None, ink, pending);
    }

    // Hover and click.
    let resp = ui.interact(grid, ui.scope_id().with("regime_map_grid"), Sense::click());
    let cell_at = |p: Pos2| {
        let i = ((p.x - grid.left()) / cs).floor();
        let j = ((grid.bottom() - p.y) / cs).floor();
        (i >= 0.0 && j >= 0.0).then(|| m.cell(i as usize, j as usize)).flatten()
    };
    let hovered = resp.hover_pos().and_then(cell_at).cloned();
    let clicked = if resp.clicked() { resp.interact_pointer_pos().and_then(cell_at) } else { None };
    let out = clicked.map(|c| (xa.name, c.x, ya.name, c.y));
    if let Some(c) = hovered {
        painter.rect_stroke(
            cell_rect(c.i, c.j),
            0.0,
            Stroke::new(2.0, ink),
            egui::StrokeKind::Inside,
        );
        resp.on_hover_ui_at_pointer(|ui| {
            ui.label(format!("{} = {} {}", xa.name, fmt(c.x), xa.unit));
            ui.label(format!("{} = {} {}", ya.name, fmt(c.y), ya.unit));
            match &c.result {
                CellResult::Pending => ui.label("not computed yet"),
                CellResult::Failed(e) => ui.label(format!("failed: {e}")),
                CellResult::Done { lateral, torsional } => {
                    ui.label(format!("lateral: {}", lateral.as_str()));
                    ui.label(format!("bit: {}", torsional.as_str()))
                }
            };
            ui.label(RichText::new("click to load into the live simulation").small());
        });
    }
    out
}

/// The torsional mark of a cell: a dot for bit stick-slip, a diagonal hatch for torsional
/// oscillation, nothing for smooth (as in the CLI's PNG).
fn torsional_mark(painter: &egui::Painter, r: Rect, t: TorsionalState, c: Color32) {
    match t {
        TorsionalState::Smooth => {}
        TorsionalState::BitStickSlip => {
            painter.circle_filled(r.center(), (r.width().min(r.height()) * 0.16).max(1.5), c);
        }
        TorsionalState::TorsionalOscillation => {
            let p = painter.with_clip_rect(r);
            let s = r.width();
            let w = (s / 16.0).clamp(1.0, 2.0);
            for k in [-0.5_f32, 0.0, 0.5] {
                // Lines of slope +1 (bottom-left to top-right), offset along x.
                let a = pos2(r.left() + k * s, r.bottom());
                let b = pos2(r.left() + k * s + s, r.top());
                p.line_segment([a, b], Stroke::new(w, c));
            }
        }
    }
}

/// The legend from `at` down; with `second_column = Some(dx)` the torsional marks and the
/// operating point start a second column `dx` to the right.
fn legend(
    painter: &egui::Painter,
    at: Pos2,
    second_column: Option<f32>,
    ink: Color32,
    pending: Color32,
) {
    let font = FontId::proportional(12.0);
    let sw = 14.0;
    let mut x = at.x;
    let mut y = at.y;
    let row = |y: &mut f32, fill: Color32, mark: Option<TorsionalState>, text: &str, x: f32| {
        let r = Rect::from_min_size(pos2(x, *y), vec2(sw, sw));
        painter.rect_filled(r, 0.0, fill);
        if fill == pending {
            painter.rect_stroke(r, 0.0, Stroke::new(1.0, ink), egui::StrokeKind::Inside);
        }
        if let Some(t) = mark {
            torsional_mark(painter, r, t, marker_color(fill));
            painter.rect_stroke(r, 0.0, Stroke::new(1.0, ink), egui::StrokeKind::Inside);
        }
        painter.text(
            pos2(x + sw + 6.0, *y + sw * 0.5),
            Align2::LEFT_CENTER,
            text,
            font.clone(),
            ink,
        );
        *y += LEGEND_ROW_H;
    };
    for s in LateralState::ALL {
        row(&mut y, state_color(Some(s)), None, s.as_str(), x);
    }
    row(&mut y, state_color(None), None, "failed (diverged)", x);
    row(&mut y, pending, None, "not computed yet", x);
    if let Some(dx) = second_column {
        x += dx;
        y = at.y;
    }
    let neutral = Color32::from_gray(0xDD);
    row(&mut y, neutral, Some(TorsionalState::BitStickSlip), "dot: bit stick-slip", x);
    row(&mut y, neutral, Some(TorsionalState::TorsionalOscillation), "hatch: torsional osc.", x);
    row(&mut y, neutral, Some(TorsionalState::Smooth), "plain: smooth bit", x);
    let c = pos2(x + sw * 0.5, y + sw * 0.5);
    painter.circle_stroke(c, 6.0, Stroke::new(2.0, ink));
    painter.text(pos2(x + sw + 6.0, c.y), Align2::LEFT_CENTER, "live operating point", font, ink);
}

/// A tick value without trailing zeros.
fn fmt(v: f64) -> String {
    let s = format!("{v:.1}");
    s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
}

#[cfg(target_arch = "wasm32")]
mod js {
    //! `window.downhole.map_start(resolution?, cell_s?, axes?)` and `map_status()`, added to
    //! the app's JS API object.
    use std::cell::RefCell;
    use wasm_bindgen::JsCast;
    use wasm_bindgen::prelude::*;

    use crate::app::DownholeApp;
    use crate::regime_map::MapSpec;

    thread_local! {
        static START: RefCell<Option<MapSpec>> = const { RefCell::new(None) };
        static STATUS: RefCell<String> = RefCell::new("{\"progress\":null}".to_owned());
    }

    /// Install the hooks once, apply a pending start, publish the status.
    pub(super) fn frame(app: &mut DownholeApp) {
        if !app.map.js_installed {
            app.map.js_installed = install();
        }
        if let Some(spec) = START.with(|s| s.borrow_mut().take()) {
            app.map.open = true;
            app.map.spec = spec;
            let live = *app.lab.params();
            app.map.start(&live);
        }
        let m = &app.map;
        let json = match &m.map {
            None => "{\"progress\":null}".to_owned(),
            Some(map) => {
                // Built every frame: one string, not one allocation per cell.
                let mut lateral = String::with_capacity(map.cells().len() * 12);
                for (i, c) in map.cells().iter().enumerate() {
                    lateral.push_str(if i == 0 { "\"" } else { ",\"" });
                    lateral.push_str(c.result.label());
                    lateral.push('"');
                }
                format!(
                    "{{\"progress\":{},\"cells\":{},\"done\":{},\"elapsed_s\":{},\
                     \"compute_s\":{},\"running\":{},\"workers\":{},\"x\":\"{}\",\
                     \"y\":\"{}\",\"columns\":{},\"lateral\":[{}]}}",
                    map.progress(),
                    map.cells().len(),
                    map.cells_done(),
                    m.elapsed_s(),
                    map.compute_s(),
                    map.is_running(),
                    m.workers(),
                    map.x_axis().name,
                    map.y_axis().name,
                    map.x_axis().len(),
                    lateral
                )
            }
        };
        STATUS.with(|s| *s.borrow_mut() = json);
    }

    /// `map_start(resolution?, cell_s?, axes?)`: returns "" when started, else the error.
    fn start(resolution: JsValue, cell_s: JsValue, axes: JsValue) -> String {
        let text = |v: &JsValue| v.as_string();
        let cell_s = match (cell_s.is_undefined() || cell_s.is_null(), cell_s.as_f64()) {
            (true, _) => None,
            (false, Some(t)) => Some(t),
            (false, None) => return "map cell_s must be a number of seconds".to_owned(),
        };
        match MapSpec::from_names(text(&resolution).as_deref(), cell_s, text(&axes).as_deref()) {
            Ok(spec) => {
                START.with(|s| *s.borrow_mut() = Some(spec));
                String::new()
            }
            Err(e) => e,
        }
    }

    fn install() -> bool {
        let Some(window) = web_sys::window() else { return false };
        let Ok(api) = js_sys::Reflect::get(&window, &"downhole".into()) else { return false };
        let Some(api) = api.dyn_ref::<js_sys::Object>() else { return false };
        let start = Closure::<dyn Fn(JsValue, JsValue, JsValue) -> String>::new(start);
        let status = Closure::<dyn Fn() -> String>::new(|| STATUS.with(|s| s.borrow().clone()));
        js_sys::Reflect::set(api, &"map_start".into(), &start.into_js_value()).is_ok()
            && js_sys::Reflect::set(api, &"map_status".into(), &status.into_js_value()).is_ok()
    }
}
