//! How a cell looks: the fill of its lateral state from the one palette
//! ([`downhole_map::palette`], shared with the CLI's PNG map) and the mark of its torsional
//! state, the same in the grid and in the legend.

use downhole_model::{LateralState, TorsionalState};
use egui::{Color32, Rect, Stroke, pos2};

/// The fill of a cell: the lateral state's colour of the one palette
/// ([`downhole_map::palette`], shared with the CLI's PNG map), grey for a failed cell.
pub fn state_color(state: Option<LateralState>) -> Color32 {
    rgb(downhole_map::lateral_color(state))
}

/// Black or white, whichever reads better on `fill` ([`downhole_map::marker_color`]).
pub fn marker_color(fill: Color32) -> Color32 {
    rgb(downhole_map::marker_color([fill.r(), fill.g(), fill.b()]))
}

fn rgb([r, g, b]: downhole_map::Rgb) -> Color32 {
    Color32::from_rgb(r, g, b)
}

/// The torsional mark of a cell: a dot for bit stick-slip, a diagonal hatch for torsional
/// oscillation, nothing for smooth or at rest (as in the CLI's PNG).
pub fn torsional_mark(painter: &egui::Painter, r: Rect, t: TorsionalState, c: Color32) {
    match t {
        TorsionalState::Smooth | TorsionalState::AtRest => {}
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
