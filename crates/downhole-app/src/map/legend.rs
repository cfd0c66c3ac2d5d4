//! The regime map's legend: one row per lateral state (plus failed and pending cells), the
//! torsional marks and the live operating point.

use downhole_model::{LateralState, TorsionalState};
use egui::{Align2, Color32, FontId, Pos2, Rect, Stroke, pos2, vec2};

use crate::map::palette::{marker_color, state_color, torsional_mark};

/// One legend row (points).
pub const LEGEND_ROW_H: f32 = 19.0;

/// The legend from `at` down; with `second_column = Some(dx)` the torsional marks and the
/// operating point start a second column `dx` to the right.
pub fn legend(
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
        if let Some(t) = mark {
            torsional_mark(painter, r, t, marker_color(fill));
        }
        // Every swatch outlined in the text colour: the black of lateral vibration on the dark
        // theme, and the pending cells' background colour, would vanish otherwise.
        painter.rect_stroke(r, 0.0, Stroke::new(1.0, ink), egui::StrokeKind::Inside);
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
    row(&mut y, neutral, Some(TorsionalState::Smooth), "plain: smooth, or not turning", x);
    let c = pos2(x + sw * 0.5, y + sw * 0.5);
    painter.circle_stroke(c, 6.0, Stroke::new(2.0, ink));
    painter.text(
        pos2(x + sw + 6.0, c.y),
        Align2::LEFT_CENTER,
        "live operating point",
        font.clone(),
        ink,
    );
    y += LEGEND_ROW_H;
    let c = pos2(x + sw * 0.5, y + sw * 0.5);
    painter.line_segment([c - vec2(sw * 0.5, 0.0), c + vec2(sw * 0.5, 0.0)], Stroke::new(2.5, ink));
    painter.text(
        pos2(x + sw + 6.0, c.y),
        Align2::LEFT_CENTER,
        "line: critical speed (WOB maps)",
        font,
        ink,
    );
}
