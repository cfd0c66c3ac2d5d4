//! The regime map window: the controls (axes, resolution, time per cell, Start/Cancel,
//! progress), a line on what the map was computed at, and the grid ([`crate::map::grid`]).
//! It draws the [`MapPanel`] it is given and returns what the user asked for as
//! [`MapAction`]s; the app applies them (a chosen cell goes into the live simulation).

use downhole_model::Params;
use egui::{Rect, RichText, Ui, vec2};

use crate::map::grid::{NARROW_LEGEND_H, NARROW_MAP_W, draw_map};
use crate::map::model::{CELL_TIMES_S, MapAxes, MapSpec, Resolution};
use crate::map::panel::{CellChoice, MapPanel, off_axes};

/// What the user asked for in the map window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MapAction {
    /// Compute this map next (the controls changed).
    SetSpec(MapSpec),
    /// Start (or resume) the map at the live parameters.
    Start,
    /// Stop computing (finished cells stay).
    Cancel,
    /// Load a cell's two parameters into the live simulation.
    LoadCell(CellChoice),
    /// The window was closed.
    Close,
}

/// What one frame of the window gave.
#[derive(Debug, Default)]
pub struct MapWindowOutput {
    /// The user's requests, in order.
    pub actions: Vec<MapAction>,
    /// Where the grid was drawn (screen points), `None` when it was not.
    pub grid_rect: Option<Rect>,
}

/// Draw the map window when `panel` is open, around the `live` parameters; `slowed_fps` is
/// the live view's frame rate when it yields the CPU to the map (app/yielding.rs); the note
/// quotes the map's fixed WOB in `units`.
pub fn show(
    ctx: &egui::Context,
    panel: &MapPanel,
    live: &Params,
    slowed_fps: Option<f64>,
    units: crate::units::Units,
) -> MapWindowOutput {
    let mut out = MapWindowOutput::default();
    if !panel.open {
        return out;
    }
    let mut open = true;
    egui::Window::new("Regime map")
        .open(&mut open)
        .default_size([780.0, 520.0])
        .default_pos([120.0, 90.0])
        .resizable(true)
        .show(ctx, |ui| {
            if let Some(fps) = slowed_fps {
                ui.label(format!(
                    "The live view draws {fps:.1} frames/s while the map computes, so the \
                     map's workers get the processor (the simulation keeps running)."
                ));
            }
            contents(ui, panel, live, units, &mut out)
        });
    if !open {
        out.actions.push(MapAction::Close);
    }
    out
}

fn contents(
    ui: &mut Ui,
    panel: &MapPanel,
    live: &Params,
    units: crate::units::Units,
    out: &mut MapWindowOutput,
) {
    out.actions.extend(controls(ui, panel));
    let Some(m) = &panel.map else {
        ui.label("Press Start to compute the map at the live parameters.");
        return;
    };
    let stale = m.base() != &off_axes(live, m);
    let mut note = format!(
        "{} cells of {} s at {}",
        m.cells().len(),
        m.spec().cell_s,
        match m.spec().axes {
            MapAxes::AlphaRpm => {
                format!("WOB {}", units.text(crate::units::Quantity::Force, m.base().wob_kn * 1e3))
            }
            MapAxes::WobRpm => format!("inclination {} deg", m.base().alpha_deg),
            MapAxes::StickSlipWhirl => format!(
                "inclination {} deg, mud swirl {} (this map's own), the rest live",
                m.base().alpha_deg,
                m.base().fluid_swirl
            ),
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
    if let Some(cell) = draw_map(ui, m, live, size, &mut out.grid_rect) {
        out.actions.push(MapAction::LoadCell(cell));
    }
}

fn controls(ui: &mut Ui, panel: &MapPanel) -> Vec<MapAction> {
    let mut actions = Vec::new();
    let mut spec = panel.spec;
    ui.horizontal_wrapped(|ui| {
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
    if spec != panel.spec {
        actions.push(MapAction::SetSpec(spec));
    }
    // Wrapped: on a phone the progress bar goes under the buttons.
    ui.horizontal_wrapped(|ui| {
        let running = panel.is_running();
        if ui
            .add_enabled(!running, egui::Button::new("Start"))
            .on_hover_text("Compute the map at the live parameters")
            .clicked()
        {
            actions.push(MapAction::Start);
        }
        if ui.add_enabled(running, egui::Button::new("Cancel")).clicked() {
            actions.push(MapAction::Cancel);
        }
        if let Some(m) = &panel.map {
            let p = m.progress() as f32;
            let workers = match panel.workers() {
                0 => String::new(),
                1 => " · 1 worker".to_owned(),
                n => format!(" · {n} workers"),
            };
            let text = format!(
                "{} / {} cells · {:.1} s{workers}",
                m.cells_done(),
                m.cells().len(),
                panel.elapsed_s()
            );
            ui.add(egui::ProgressBar::new(p).text(text).desired_width(300.0));
        }
    });
    actions
}
