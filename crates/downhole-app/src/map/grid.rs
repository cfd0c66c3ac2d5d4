//! The regime map's grid: the cells coloured by lateral state with the torsional mark, the
//! ticks and axis titles, the live operating point, the legend beside or under the grid, a
//! tooltip per cell, and the cell a click chose.

use downhole_model::Params;
use egui::{Align2, Color32, FontId, Pos2, Rect, RichText, Sense, Stroke, Ui, pos2, vec2};

use crate::map::legend::{LEGEND_ROW_H, legend};
use crate::map::model::{Axis, CellResult, RegimeMap};
use crate::map::palette::{marker_color, state_color, torsional_mark};
use crate::map::panel::CellChoice;

/// Below this width (points) the legend goes under the grid instead of beside it.
pub const NARROW_MAP_W: f32 = 560.0;
/// Height of the two-column legend under the grid (10 rows: 8 lateral states, failed, not
/// computed yet; one row to spare).
pub const NARROW_LEGEND_H: f32 = 11.0 * LEGEND_ROW_H + 12.0;

/// Draw the grid, ticks, legend and operating point; returns the parameters of a clicked
/// cell.
pub fn draw_map(
    ui: &mut Ui,
    m: &RegimeMap,
    live: &Params,
    size: egui::Vec2,
    grid_out: &mut Option<Rect>,
) -> Option<CellChoice> {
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
            CellResult::Done { lateral, torsional, .. } => {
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
    let px = |a: &Axis, v: f64| {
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

    // The critical speed of steady drilling: stable above the line, any disturbance grows
    // into stick-slip below it.
    let line: Vec<Pos2> = m
        .critical_line()
        .iter()
        .map(|[w, r]| pos2(grid.left() + px(xa, *w), grid.bottom() - px(ya, *r)))
        .filter(|p| grid.contains(*p))
        .collect();
    if line.len() >= 2 {
        for (w, c) in [(5.0, Color32::WHITE), (2.5, Color32::BLACK)] {
            painter.add(egui::Shape::line(line.clone(), Stroke::new(w, c)));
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
                CellResult::Done { lateral, torsional, settled_s } => {
                    ui.label(format!("lateral: {}", lateral.as_str()));
                    ui.label(format!("bit: {}", torsional.as_str()));
                    match settled_s {
                        Some(t) => {
                            ui.label(format!("stopped at t = {t:.1} s: its state had settled"))
                        }
                        None => ui.label("ran the full cell time"),
                    }
                }
            };
            ui.label(RichText::new("click to load into the live simulation").small());
        });
    }
    out
}

/// A tick value without trailing zeros.
fn fmt(v: f64) -> String {
    let s = format!("{v:.1}");
    s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
}
