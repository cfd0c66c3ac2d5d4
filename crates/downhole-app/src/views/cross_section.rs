//! The cross-section of the hole (custom painter): the wall, the collar with its spin marker
//! and fading centre trail, the fan arc of the metrics window, the wall-wear bars, the
//! contact forces, the whirl direction and gravity.
//!
//! **View convention** (also written in the UI): the cross-section is seen *looking
//! downhole*, with the high side up (+y of the model up) and +x to the viewer's left, as a
//! crew pictures it from the rig floor. The drilling rotation (positive φ) turns clockwise on
//! screen, and a collar climbing on the β < 0 side climbs the right wall. Every point and
//! angle goes on screen through [`crate::views::downhole_view`], the one mapping.

use std::f64::consts::{PI, TAU};

use egui::{Align2, Color32, FontId, Sense, Shape, Stroke, Ui, Vec2, pos2, vec2};

use crate::colors;
use crate::lab::{Lab, WEAR_SECTORS};
use crate::views::downhole_view::{VIEW_CAPTION, screen_dir, screen_offset};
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
    let to_screen = |x: f64, y: f64| c + screen_offset(x, y, k);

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
            let d = screen_dir(a);
            p.line_segment(
                [c + d * (radius_px - 6.0), c + d * (r_fan + 0.5 * FAN_WIDTH_PX + 3.0)],
                Stroke::new(2.5, colors::FAN),
            );
        }
        // Label beside the wall at the height of the arc end farthest from the vertical axis,
        // on that side (on the right for a fan around the low or high side: the gravity arrow
        // is on the left, away from the right wall a rolling collar climbs), clear of the
        // wear bars, the side labels and the whirl arrow.
        let (d0, d1) = (screen_dir(a0), screen_dir(a1));
        let end = if d1.x.abs() > d0.x.abs() { d1 } else { d0 };
        let right = end.x > -0.2;
        let y = c.y + (radius_px * 0.85) * end.y.clamp(-1.0, 1.0);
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
    // Spin marker: a diameter line turning with φ, and the unbalance mass on it at angle φ
    // (the centrifugal force of the model points along (cos φ, sin φ)).
    let u = screen_dir(st.phi);
    p.line_segment(
        [rc - u * rr * 0.9, rc + u * rr * 0.9],
        Stroke::new(2.0, text.gamma_multiply(0.7)),
    );
    p.circle_filled(rc + u * rr * 0.6, (rr * 0.13).max(4.0), colors::BIT);
    p.circle_filled(rc, 3.0, colors::LATERAL);

    // Spin direction (the drilling rotation, a growing φ: clockwise in this view).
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
        let nrm = screen_dir(psi);
        let tan = screen_dir(psi + PI / 2.0); // direction of increasing ψ on screen
        let cp = c + nrm * radius_px;
        let scale_ref = d.gravity_load.max(0.05 * d.buoyed_weight).max(1.0);
        let len = |f: f64| 0.55 * radius_px * (f / (f + scale_ref)) as f32;
        arrow(&p, cp, -nrm * len(latest.normal_force), Stroke::new(3.0, colors::NORMAL));
        let fdir = -(latest.slip_velocity.signum() as f32);
        arrow(&p, cp, tan * fdir * len(latest.friction_force), Stroke::new(3.0, colors::WALL));
        p.circle_filled(cp, 5.0, text);
    }

    // Labels: high/low side, gravity. A vertical well (below the inclination at which the
    // model has a low side) has neither: the picture's up is only a reference there.
    let big = FontId::proportional(15.0);
    let has_low_side =
        d.sin_alpha >= downhole_model::LOW_SIDE_MIN_INCLINATION_DEG.to_radians().sin();
    if has_low_side {
        let (up, down) =
            (pos2(c.x, c.y - radius_px * 1.24 - 4.0), pos2(c.x, c.y + radius_px * 1.24 + 4.0));
        p.text(up, Align2::CENTER_BOTTOM, "HIGH SIDE", big.clone(), text);
        p.text(down, Align2::CENTER_TOP, "LOW SIDE", big.clone(), text);
    } else {
        let below = pos2(c.x, c.y + radius_px * 1.24 + 4.0);
        p.text(below, Align2::CENTER_TOP, "vertical well: no high or low side", big.clone(), text);
    }
    // Gravity's in-plane part, on the left (the fan label and the climbed wall are on the
    // right); in a vertical well gravity points along the hole, away from a viewer looking
    // downhole: the tail of an arrow, a circled cross.
    let g0 = pos2(rect.left() + 28.0, rect.bottom() - 110.0);
    let glen = 60.0 * d.sin_alpha as f32;
    if glen > 2.0 {
        arrow(&p, g0, vec2(0.0, glen), Stroke::new(3.0, text));
    } else {
        let gc = g0 + vec2(0.0, 10.0);
        p.circle_stroke(gc, 6.0, Stroke::new(2.0, text));
        for diag in [vec2(4.0, 4.0), vec2(4.0, -4.0)] {
            p.line_segment([gc - diag, gc + diag], Stroke::new(1.5, text));
        }
    }
    p.text(g0 + vec2(12.0, 0.0), Align2::LEFT_TOP, "g", big.clone(), text);

    let caption = if has_low_side { VIEW_CAPTION } else { "looking downhole" };
    let titles = [(6.0, "Cross-section", 16.0, text), (26.0, caption, 12.0, weak)];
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

/// The drawing as it is painted: the shapes of the real view function, read back. Screen y
/// points down, so a positive cross product `a × b = a.x b.y − a.y b.x` of two directions
/// from a centre means the turn from `a` to `b` is clockwise on screen.
#[cfg(test)]
mod drawing_tests {
    use super::*;
    use egui::epaint::{ColorMode, PathShape};
    use egui::{Pos2, Rect};

    /// A lab of preset `id` run for `seconds` of simulated time.
    fn lab_after(id: &str, seconds: f64) -> Lab {
        let params = downhole_model::preset(id).expect("preset").params();
        let (mut lab, _) = Lab::new(params);
        lab.advance_steps((seconds / params.dt).round() as u64);
        lab
    }

    /// Every shape the cross-section paints for `lab` in a 400 × 400 square (nested shapes
    /// flattened).
    fn painted(lab: &Lab) -> Vec<Shape> {
        let ctx = egui::Context::default();
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, vec2(600.0, 600.0))),
            ..Default::default()
        };
        let out = ctx.run_ui(input, |ui| {
            cross_section(ui, lab, &CrossOptions::default(), vec2(400.0, 400.0));
        });
        let mut shapes = Vec::new();
        let mut todo: Vec<Shape> = out.shapes.iter().map(|c| c.shape.clone()).collect();
        while let Some(shape) = todo.pop() {
            match shape {
                Shape::Vec(v) => todo.extend(v),
                other => shapes.push(other),
            }
        }
        out.drop_without_applying_deltas();
        shapes
    }

    fn cross(a: Vec2, b: Vec2) -> f32 {
        a.x * b.y - a.y * b.x
    }

    /// The centre of the one circle of `shapes` that `is` picks (named `what` in the failure).
    fn the_circle(
        shapes: &[Shape],
        what: &str,
        is: impl Fn(&egui::epaint::CircleShape) -> bool,
    ) -> Pos2 {
        let found: Vec<Pos2> = shapes
            .iter()
            .filter_map(|s| match s {
                Shape::Circle(c) if is(c) => Some(c.center),
                _ => None,
            })
            .collect();
        assert_eq!(found.len(), 1, "one {what}");
        found[0]
    }

    /// The centre of the hole: the wall, the one unfilled circle drawn 3 px wide.
    fn hole_centre(shapes: &[Shape]) -> Pos2 {
        the_circle(shapes, "wall circle", |c| {
            c.fill == Color32::TRANSPARENT && c.stroke.width == 3.0
        })
    }

    /// The centre of the collar (its circle, outlined in the lateral colour).
    fn collar_centre(shapes: &[Shape]) -> Pos2 {
        the_circle(shapes, "collar circle", |c| {
            c.stroke.color == colors::LATERAL && c.radius > 20.0
        })
    }

    /// The unbalance mass on the spin marker (the one circle filled in the bit colour).
    fn unbalance_dot(shapes: &[Shape]) -> Pos2 {
        the_circle(shapes, "unbalance dot", |c| c.fill == colors::BIT)
    }

    /// The open polylines stroked in `colour` (`width` px wide).
    fn lines(shapes: &[Shape], colour: Color32, width: f32) -> Vec<&PathShape> {
        shapes
            .iter()
            .filter_map(|s| match s {
                Shape::Path(p)
                    if !p.closed
                        && p.stroke.width == width
                        && p.stroke.color == ColorMode::Solid(colour) =>
                {
                    Some(p)
                }
                _ => None,
            })
            .collect()
    }

    /// Invariant: looking downhole, the drilling rotation is clockwise (MODEL.md section 1,
    /// "The view"). Between two frames 10 ms apart of a collar spinning at 150 rpm, the spin
    /// marker's unbalance dot turns clockwise about the collar's centre by the angle φ
    /// turned, and the spin arrow runs clockwise. (The old drawing, +x to the right, turned
    /// both counter-clockwise.)
    #[test]
    fn the_spin_marker_turns_clockwise() {
        let mut lab = lab_after("smooth", 3.0);
        let phi0 = lab.latest().state.phi;
        assert!(
            lab.latest().state.phi_dot > 5.0,
            "the collar spins: {}",
            lab.latest().state.phi_dot
        );
        let first = painted(&lab);
        lab.advance_steps(100);
        let second = painted(&lab);
        let turned_model = lab.latest().state.phi - phi0;
        assert!(turned_model > 0.05 && turned_model < 1.0, "φ turned {turned_model} rad");
        let a = unbalance_dot(&first) - collar_centre(&first);
        let b = unbalance_dot(&second) - collar_centre(&second);
        let turned_screen = cross(a, b).atan2(a.dot(b)) as f64;
        assert!(turned_screen > 0.0, "the spin marker turns counter-clockwise: {turned_screen}");
        assert!(
            (turned_screen - turned_model).abs() < 0.01,
            "the marker turns {turned_screen} rad on screen, φ {turned_model} rad"
        );
        // The spin arrow, from its tail to its head, about the collar's centre.
        let rc = collar_centre(&second);
        let arrows = lines(&second, colors::BIT, 2.5);
        assert_eq!(arrows.len(), 1, "one spin arrow");
        let pts = &arrows[0].points;
        let turn = cross(pts[0] - rc, pts[pts.len() - 1] - rc);
        assert!(turn > 0.0, "the spin arrow runs counter-clockwise: {turn}");
    }

    /// Invariant: a collar rolling on the wall climbs the β < 0 side, drawn as the right wall
    /// looking downhole. In the horizontal case after 15 s the fan arc (its points) has its
    /// centroid to the right of the low side, which is straight below the hole's centre, and
    /// below the centre. (The old drawing put it on the left.)
    #[test]
    fn the_horizontal_fan_is_right_of_the_low_side() {
        let lab = lab_after("horizontal", 15.0);
        let m = lab.metrics();
        assert!(m.fan_center_deg < 0.0, "the model's fan is on the β < 0 side: {m:?}");
        let shapes = painted(&lab);
        let c = hole_centre(&shapes);
        let fans = lines(&shapes, colors::FAN, FAN_WIDTH_PX);
        assert_eq!(fans.len(), 1, "one fan arc");
        let pts = &fans[0].points;
        let centroid = pts.iter().fold(Vec2::ZERO, |acc, p| acc + p.to_vec2()) / pts.len() as f32;
        let low_side_x = c.x;
        assert!(
            centroid.x > low_side_x + 2.0,
            "fan centroid at x = {}, the low side at x = {low_side_x}",
            centroid.x
        );
        assert!(centroid.y > c.y, "the fan is on the low side of the hole");
        // The collar is drawn on the side its β names: β < 0 right of the low side.
        let beta = lab.latest().beta;
        if beta.abs() > 1f64.to_radians() {
            let right = collar_centre(&shapes).x > c.x;
            assert_eq!(right, beta < 0.0, "collar at β = {beta} rad drawn on the wrong side");
        }
    }
}
