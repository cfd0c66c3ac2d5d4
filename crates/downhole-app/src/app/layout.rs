//! The two layouts of the screen: wide (the play area with the cross-section, phase
//! portrait and traces beside the control panel, the top bar above) and narrow (one
//! scrolling column with the top bar first), with the headers of the portrait and traces.

use egui::{RichText, Ui, vec2};

use crate::app::action::Action;
use crate::app::controls::controls;
use crate::app::screen::Screen;
use crate::app::top_bar::narrow_top_bar;
use crate::views::{self, Projection, TRACE_WINDOWS, TraceSet};

/// Width below which the layout becomes one scrolling column (points).
pub const NARROW_WIDTH: f32 = 900.0;

/// The wide layout: the control panel on the right, the play area in the middle (the top
/// bar is a panel of its own above). Returns what was asked for.
pub fn wide_layout(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let d = s.settings;
    let panel_w = if d.projector { 340.0 } else { 350.0 };
    egui::Panel::right("controls").resizable(false).exact_size(panel_w).show(ui, |ui| {
        egui::ScrollArea::vertical().show(ui, |ui| actions.extend(controls(ui, s)));
    });
    egui::CentralPanel::default().show(ui, |ui| {
        let avail = ui.available_size();
        // Four stacked traces below; the projector's larger text needs more room for their
        // axes and legends.
        let top_share = if d.projector { 0.5 } else { 0.52 };
        let top_h = (avail.y * top_share).max(200.0);
        let half = (avail.x - 8.0) * 0.5;
        ui.horizontal(|ui| {
            ui.vertical(|ui| {
                views::cross_section(ui, s.lab, &d.cross, vec2(half, top_h));
            });
            ui.vertical(|ui| {
                actions.extend(portrait_header(ui, d.projection));
                let h = top_h - 30.0;
                views::phase_portrait(ui, s.lab, d.projection, d.units, vec2(half, h));
            });
        });
        ui.add_space(4.0);
        actions.extend(trace_header(ui, d.trace_window_s, d.trace_set));
        let h = ui.available_height();
        let size = vec2(ui.available_width(), h);
        views::torque_trace(ui, s.lab, d.units, d.trace_window_s, d.trace_set, size);
    });
    actions
}

/// The narrow layout: one scrolling column, the top bar first. Returns what was asked for.
pub fn narrow_layout(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let d = s.settings;
    egui::CentralPanel::default().show(ui, |ui| {
        egui::ScrollArea::vertical().show(ui, |ui| {
            actions.extend(narrow_top_bar(ui, s));
            ui.separator();
            // The lesson first, then the cross-section: what a phone shows without scrolling.
            actions.extend(crate::app::controls::lesson(ui, s));
            let w = ui.available_width();
            views::cross_section(ui, s.lab, &d.cross, vec2(w, w.min(420.0)));
            actions.extend(controls(ui, s));
            ui.separator();
            actions.extend(portrait_header(ui, d.projection));
            views::phase_portrait(ui, s.lab, d.projection, d.units, vec2(w, 260.0));
            actions.extend(trace_header(ui, d.trace_window_s, d.trace_set));
            views::torque_trace(ui, s.lab, d.units, d.trace_window_s, d.trace_set, vec2(w, 480.0));
        });
    });
    actions
}

/// "Phase portrait" and the projection menu.
fn portrait_header(ui: &mut Ui, projection: Projection) -> Option<Action> {
    let mut chosen = projection;
    ui.horizontal(|ui| {
        ui.label(RichText::new("Phase portrait").strong());
        egui::ComboBox::from_label("projection").selected_text(projection.label()).show_ui(
            ui,
            |ui| {
                for p in Projection::ALL {
                    ui.selectable_value(&mut chosen, p, p.label());
                }
            },
        );
    });
    (chosen != projection).then_some(Action::SetProjection(chosen))
}

/// "Traces", the trace windows and which traces are drawn.
fn trace_header(ui: &mut Ui, window_s: f64, set: TraceSet) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Traces").strong());
        ui.label("window");
        let mut chosen = window_s;
        for w in TRACE_WINDOWS {
            if ui.selectable_value(&mut chosen, w, format!("{w} s")).changed() {
                actions.push(Action::SetTraceWindow(w));
            }
        }
        ui.separator();
        let mut shown = set;
        for t in TraceSet::ALL {
            if ui.selectable_value(&mut shown, t, t.label()).changed() {
                actions.push(Action::SetTraceSet(t));
            }
        }
    });
    actions
}
