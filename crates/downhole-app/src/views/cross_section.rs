//! The cross-section of the hole (custom painter): the wall, the collar with its spin marker
//! and fading centre trail, the fan arc of the metrics window, the wall-wear bars, the
//! contact forces, the whirl direction and gravity.
//!
//! **View convention** (also written in the UI): the cross-section is seen *looking
//! downhole*, with the high side up (+y of the model up) and +x to the right. The drilling
//! rotation (positive φ) then turns counter-clockwise on screen.

use std::f64::consts::{PI, TAU};

use egui::{Align2, Color32, FontId, Sense, Shape, Stroke, Ui, Vec2, pos2, vec2};

use crate::colors;
use crate::lab::{Lab, WEAR_SECTORS};
use crate::views::shapes::{arc, arc_arrow, arrow};
use crate::views::{reduced_motion, summary};

/// Options of the cross-section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrossOptions {
    /// Clearance exaggeration (1 = to scale).
    pub exaggeration: f64,
    /// Draw the wall-wear histogram.
    pub show_wear: bool,
    /// Seconds of centre trail.
    pub trail_s: f64,
}

impl Default for CrossOptions {
    fn default() -> Self {
        Self { exaggeration: 1.0, show_wear: true, trail_s: 1.0 }
    }
}

/// Gap between the wall and the fan arc (px).
const FAN_GAP_PX: f32 = 7.0;
/// Line width of the fan arc (px).
const FAN_WIDTH_PX: f32 = 8.0;

/// The 2nd and 98th percentiles of β (degrees from the low side) over the samples of the
/// metrics window that touch the wall, as the model's window computes them, or `None`
/// without contact.
pub fn fan_percentiles(lab: &Lab) -> Option<(f64, f64)> {
    let m = lab.metrics();
    (m.contact_fraction > 0.0).then_some((m.fan_low_deg, m.fan_high_deg))
}

/// Draw the cross-section in a square of side `size`.
pub fn cross_section(ui: &mut Ui, lab: &Lab, opts: &CrossOptions, size: Vec2) {
    let (resp, p) = ui.allocate_painter(size, Sense::hover());
    summary::describe(ui, resp.id, || summary::cross_section_summary(lab));
    let rect = resp.rect;
    let dark = ui.visuals().dark_mode;
    let text = ui.visuals().text_color();
    let weak = ui.visuals().weak_text_color();
    p.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);

    let d = &lab.sim().model().derived;
    let hole_r = d.hole_r;
    let clr = d.clearance.max(1e-9);
    let max_e = (0.7 * hole_r / clr).max(1.0);
    let e = opts.exaggeration.clamp(1.0, max_e);
    let shown_collar = hole_r - e * clr;
    // Room above and below the hole for the header, HIGH / LOW SIDE and the state line.
    let c = rect.center() + vec2(0.0, 10.0);
    let radius_px = (0.34 * rect.width()).min((rect.height() - 120.0) / 2.5).max(30.0);
    let k = radius_px as f64 / hole_r; // px per metre (of the hole)
    let to_screen = |x: f64, y: f64| c + vec2((x * k) as f32, -(y * k) as f32);

    // Wall wear: friction work per sector, drawn outward from the wall.
    if opts.show_wear {
        let wear = lab.wear();
        let max = wear.iter().copied().fold(0.0, f64::max);
        if max > 0.0 {
            for (i, w) in wear.iter().enumerate() {
                if *w <= 0.0 {
                    continue;
                }
                let a0 = -PI + TAU * i as f64 / WEAR_SECTORS as f64;
                let a1 = a0 + TAU / WEAR_SECTORS as f64;
                let len = 0.22 * radius_px * (*w / max) as f32;
                let r_in = radius_px + FAN_GAP_PX + FAN_WIDTH_PX + 2.0;
                let mut pts = arc(c, r_in, a0, a1);
                pts.extend(arc(c, r_in + len, a1, a0));
                p.add(Shape::convex_polygon(pts, colors::WALL.gamma_multiply(0.55), Stroke::NONE));
            }
        }
    }

    // Borehole wall.
    let wall_col = if dark { Color32::from_gray(170) } else { Color32::from_gray(70) };
    p.circle_stroke(c, radius_px, Stroke::new(3.0, wall_col));

    // Fan region of the metrics window: a thick sky-blue arc just outside the wall from the
    // 2nd to the 98th percentile of β (measured from the low side) while in contact.
    if let Some((b_lo, b_hi)) = fan_percentiles(lab) {
        // β is measured from the low side (ψ = −90°); at least 2° so a pinned fan shows.
        let mid = 0.5 * (b_lo + b_hi);
        let half = (0.5 * (b_hi - b_lo)).max(1.0);
        let (a0, a1) = ((mid - half).to_radians() - PI / 2.0, (mid + half).to_radians() - PI / 2.0);
        let r_fan = radius_px + FAN_GAP_PX;
        p.add(Shape::line(arc(c, r_fan, a0, a1), Stroke::new(FAN_WIDTH_PX, colors::FAN)));
        // End ticks across the wall mark the extent even where arrows cover the arc.
        for a in [a0, a1] {
            let d = vec2(a.cos() as f32, -a.sin() as f32);
            p.line_segment(
                [c + d * (radius_px - 6.0), c + d * (r_fan + 0.5 * FAN_WIDTH_PX + 3.0)],
                Stroke::new(2.5, colors::FAN),
            );
        }
        // Label beside the wall at the height of the arc end farthest from the vertical axis,
        // on that side (on the left for a fan around the low or high side: the gravity arrow
        // is on the right), clear of the wear bars, the side labels and the whirl arrow.
        let end = if a1.cos().abs() > a0.cos().abs() { a1 } else { a0 };
        let right = end.cos() > 0.2;
        let y = c.y - (radius_px * 0.85) * (end.sin() as f32).clamp(-1.0, 1.0);
        let x = if right { c.x + radius_px * 1.12 } else { c.x - radius_px * 1.12 };
        let align = if right { Align2::LEFT_CENTER } else { Align2::RIGHT_CENTER };
        p.text(
            pos2(x, y),
            align,
            format!("fan {:.0}°", b_hi - b_lo),
            FontId::proportional(15.0),
            colors::text(colors::FAN, dark),
        );
    }

    // Fading trail of the centre (none when the user asked for less motion).
    let latest = lab.latest();
    let trail_s = if reduced_motion(ui.ctx()) { 0.0 } else { opts.trail_s };
    let trail: Vec<_> =
        lab.trace().iter().rev().take_while(|r| latest.t - r.s.t <= trail_s).collect();
    let n = trail.len();
    for (i, w) in trail.windows(2).enumerate().step_by(2) {
        let a = 1.0 - i as f32 / n.max(1) as f32;
        let p0 = to_screen(w[0].s.state.x * e, w[0].s.state.y * e);
        let p1 = to_screen(w[1].s.state.x * e, w[1].s.state.y * e);
        p.line_segment([p0, p1], Stroke::new(2.0, colors::LATERAL.gamma_multiply(a * 0.9)));
    }

    // Rotor.
    let st = latest.state;
    let rc = to_screen(st.x * e, st.y * e);
    let rr = (shown_collar * k) as f32;
    let rotor_fill = if dark { Color32::from_gray(60) } else { Color32::from_gray(200) };
    p.circle(rc, rr, rotor_fill.gamma_multiply(0.9), Stroke::new(2.0, colors::LATERAL));
    // Spin marker: a diameter line turning with φ; the unbalance mass sits at angle φ.
    let ph = st.phi;
    let u = vec2(ph.cos() as f32, -ph.sin() as f32);
    p.line_segment(
        [rc - u * rr * 0.9, rc + u * rr * 0.9],
        Stroke::new(2.0, text.gamma_multiply(0.7)),
    );
    let ub = vec2((ph + PI / 2.0).cos() as f32, -(ph + PI / 2.0).sin() as f32);
    p.circle_filled(rc + ub * rr * 0.6, (rr * 0.13).max(4.0), colors::BIT);
    p.circle_filled(rc, 3.0, colors::LATERAL);

    // Spin direction (drilling rotation, counter-clockwise in this view).
    arc_arrow(&p, rc, rr * 0.45, 0.3, 2.0, Stroke::new(2.5, colors::BIT));

    // Whirl direction: angular velocity of the centre about the hole axis.
    let r2 = st.x * st.x + st.y * st.y;
    if r2 > (0.2 * clr) * (0.2 * clr) {
        let w = (st.x * st.vy - st.y * st.vx) / r2;
        if w.abs() > 0.05 {
            let psi = latest.psi;
            let span = 0.5_f64.copysign(w);
            arc_arrow(
                &p,
                c,
                radius_px * 1.28,
                psi - span,
                psi + span,
                Stroke::new(2.5, colors::LATERAL),
            );
            // The centre's motion now, not the window's whirl state (the readout gives that).
            let kind = if w > 0.0 { "centre: with spin" } else { "centre: against spin" };
            p.text(
                rect.right_bottom() + vec2(-8.0, -8.0),
                Align2::RIGHT_BOTTOM,
                kind,
                FontId::proportional(14.0),
                colors::text(colors::LATERAL, dark),
            );
        }
    }

    // Contact point with normal and friction force arrows (forces on the rotor).
    if latest.normal_force > 0.0 {
        let psi = latest.psi;
        let nrm = vec2(psi.cos() as f32, -psi.sin() as f32);
        let tan = vec2(-psi.sin() as f32, -psi.cos() as f32); // direction of increasing ψ on screen
        let cp = c + nrm * radius_px;
        let scale_ref = d.gravity_load.max(0.05 * d.buoyed_weight).max(1.0);
        let len = |f: f64| 0.55 * radius_px * (f / (f + scale_ref)) as f32;
        arrow(&p, cp, -nrm * len(latest.normal_force), Stroke::new(3.0, colors::NORMAL));
        let fdir = -(latest.slip_velocity.signum() as f32);
        arrow(&p, cp, tan * fdir * len(latest.friction_force), Stroke::new(3.0, colors::WALL));
        p.circle_filled(cp, 5.0, text);
    }

    // Labels: high/low side, gravity.
    let big = FontId::proportional(15.0);
    p.text(
        pos2(c.x, c.y - radius_px * 1.24 - 4.0),
        Align2::CENTER_BOTTOM,
        "HIGH SIDE",
        big.clone(),
        text,
    );
    p.text(
        pos2(c.x, c.y + radius_px * 1.24 + 4.0),
        Align2::CENTER_TOP,
        "LOW SIDE",
        big.clone(),
        text,
    );
    let g0 = pos2(rect.right() - 28.0, rect.bottom() - 110.0);
    let glen = 60.0 * d.sin_alpha as f32;
    if glen > 2.0 {
        arrow(&p, g0, vec2(0.0, glen), Stroke::new(3.0, text));
    } else {
        p.circle_stroke(g0 + vec2(0.0, 10.0), 6.0, Stroke::new(2.0, text));
        p.circle_filled(g0 + vec2(0.0, 10.0), 2.0, text);
    }
    p.text(g0 + vec2(-8.0, 0.0), Align2::RIGHT_TOP, "g", big.clone(), text);

    let titles =
        [(6.0, "Cross-section", 16.0, text), (26.0, "looking downhole, high side up", 12.0, weak)];
    for (dy, title, size, colour) in titles {
        p.text(
            rect.left_top() + vec2(8.0, dy),
            Align2::LEFT_TOP,
            title,
            FontId::proportional(size),
            colour,
        );
    }
    let scale_note =
        if (e - 1.0).abs() < 1e-9 { "to scale".to_owned() } else { format!("clearance ×{e:.1}") };
    p.text(
        rect.right_top() + vec2(-8.0, 6.0),
        Align2::RIGHT_TOP,
        scale_note,
        FontId::proportional(12.0),
        weak,
    );
    let phase = lab.phase();
    p.text(
        rect.left_bottom() + vec2(8.0, -8.0),
        Align2::LEFT_BOTTOM,
        format!("now: {}", phase.as_str()),
        FontId::proportional(18.0),
        text,
    );
}

#[cfg(test)]
mod motion_tests {
    use super::*;
    use downhole_model::Params;

    /// How many shapes the cross-section paints after 2 s of the default run.
    fn shapes(reduced_motion: bool) -> usize {
        let (mut lab, _) = Lab::new(Params::default());
        lab.advance_steps(20_000);
        let ctx = egui::Context::default();
        crate::views::set_reduced_motion(&ctx, reduced_motion);
        let out = ctx.run_ui(egui::RawInput::default(), |ui| {
            cross_section(ui, &lab, &CrossOptions::default(), vec2(400.0, 400.0));
        });
        let n = out.shapes.len();
        out.drop_without_applying_deltas();
        n
    }

    #[test]
    fn less_motion_paints_no_trail() {
        let (plain, still) = (shapes(false), shapes(true));
        // A second of trail at 1 ms samples is hundreds of segments.
        assert!(still + 100 < plain, "{still} shapes with less motion, {plain} without");
    }
}
