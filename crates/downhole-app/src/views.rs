//! The three views of the play area: the cross-section (custom painter), the phase portrait
//! and the torque / speed trace (egui_plot).
//!
//! **View convention** (also written in the UI): the cross-section is seen *looking
//! downhole*, with the high side up (+y of the model up) and +x to the right. The drilling
//! rotation (positive φ) then turns counter-clockwise on screen.

use std::f64::consts::{PI, TAU};

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, Ui, Vec2, pos2, vec2};
use egui_plot::{Legend, Line, Plot, PlotPoints, Points};

use crate::colors;
use crate::lab::{Lab, WEAR_SECTORS};
use crate::units::Units;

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

/// Points of an arc (model angles, counter-clockwise from +x) around `c`.
fn arc(c: Pos2, r: f32, a0: f64, a1: f64) -> Vec<Pos2> {
    let n = (((a1 - a0).abs() / TAU) * 96.0).ceil().max(4.0) as usize;
    (0..=n)
        .map(|i| {
            let a = a0 + (a1 - a0) * i as f64 / n as f64;
            c + vec2(r * a.cos() as f32, -r * a.sin() as f32)
        })
        .collect()
}

/// An arc with an arrow head at its end.
fn arc_arrow(p: &egui::Painter, c: Pos2, r: f32, a0: f64, a1: f64, stroke: Stroke) {
    let pts = arc(c, r, a0, a1);
    let n = pts.len();
    if n >= 2 {
        let tip = pts[n - 1];
        let dir = (tip - pts[n - 2]).normalized();
        let side = vec2(-dir.y, dir.x);
        let h = 4.0 + 2.5 * stroke.width;
        p.add(Shape::line(pts, stroke));
        p.add(Shape::convex_polygon(
            vec![
                tip + dir * h * 0.6,
                tip - dir * h * 0.6 + side * h * 0.6,
                tip - dir * h * 0.6 - side * h * 0.6,
            ],
            stroke.color,
            Stroke::NONE,
        ));
    }
}

/// A straight arrow with a filled head.
fn arrow(p: &egui::Painter, from: Pos2, vecv: Vec2, stroke: Stroke) {
    if vecv.length() < 1.0 {
        return;
    }
    let tip = from + vecv;
    let dir = vecv.normalized();
    let side = vec2(-dir.y, dir.x);
    let h = 4.0 + 2.5 * stroke.width;
    p.line_segment([from, tip - dir * h * 0.8], stroke);
    p.add(Shape::convex_polygon(
        vec![tip, tip - dir * h * 1.4 + side * h * 0.6, tip - dir * h * 1.4 - side * h * 0.6],
        stroke.color,
        Stroke::NONE,
    ));
}

/// Draw the cross-section in a square of side `size`.
pub fn cross_section(ui: &mut Ui, lab: &Lab, opts: &CrossOptions, size: Vec2) {
    let (resp, p) = ui.allocate_painter(size, Sense::hover());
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

    // Fading trail of the centre.
    let latest = lab.latest();
    let trail: Vec<_> =
        lab.trace().iter().rev().take_while(|r| latest.t - r.s.t <= opts.trail_s).collect();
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
            let kind = if w > 0.0 { "whirl: with the spin" } else { "whirl: against the spin" };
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

    p.text(
        rect.left_top() + vec2(8.0, 6.0),
        Align2::LEFT_TOP,
        "Cross-section",
        FontId::proportional(16.0),
        text,
    );
    p.text(
        rect.left_top() + vec2(8.0, 26.0),
        Align2::LEFT_TOP,
        "looking downhole, high side up",
        FontId::proportional(12.0),
        weak,
    );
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

/// Projection of the phase portrait.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Projection {
    /// Lateral x against its velocity.
    XVx,
    /// Lateral y (toward the high side) against its velocity.
    YVy,
    /// The orbit of the centre, x against y.
    #[default]
    Orbit,
    /// Angle from the low side against the contact slip velocity.
    BetaSlip,
}

impl Projection {
    /// All projections.
    pub const ALL: [Projection; 4] = [Self::XVx, Self::YVy, Self::Orbit, Self::BetaSlip];

    /// Menu label.
    pub const fn label(self) -> &'static str {
        match self {
            Self::XVx => "x – vx",
            Self::YVy => "y – vy",
            Self::Orbit => "orbit x – y",
            Self::BetaSlip => "β – slip velocity",
        }
    }
}

/// The axis labels (x, y) of the phase portrait in a projection, in the display units.
pub fn portrait_axis_labels(proj: Projection, units: Units) -> (String, String) {
    let (len, spd) = (units.small_length(), units.velocity());
    match proj {
        Projection::XVx => (format!("x ({})", len.unit), format!("vx ({})", spd.unit)),
        Projection::YVy => (format!("y ({})", len.unit), format!("vy ({})", spd.unit)),
        Projection::Orbit => (format!("x ({})", len.unit), format!("y ({})", len.unit)),
        Projection::BetaSlip => {
            ("β from low side (°)".to_owned(), format!("slip velocity ({})", spd.unit))
        }
    }
}

/// The y-axis label of the torque trace, in the display units.
pub fn torque_axis_label(units: Units) -> String {
    format!("torque ({})", units.torque().unit)
}

/// Seconds of tail in the phase portrait.
pub const PORTRAIT_TAIL_S: f64 = 3.0;

/// Draw the phase portrait with a fading tail.
pub fn phase_portrait(ui: &mut Ui, lab: &Lab, proj: Projection, units: Units, size: Vec2) {
    let len = units.small_length();
    let spd = units.velocity();
    let latest = lab.latest();
    let f = |r: &downhole_model::Sample| -> [f64; 2] {
        let s = &r.state;
        match proj {
            Projection::XVx => [len.show(s.x), spd.show(s.vx)],
            Projection::YVy => [len.show(s.y), spd.show(s.vy)],
            Projection::Orbit => [len.show(s.x), len.show(s.y)],
            Projection::BetaSlip => [r.beta.to_degrees(), spd.show(r.slip_velocity)],
        }
    };
    let (xl, yl) = portrait_axis_labels(proj, units);
    let tail: Vec<[f64; 2]> = lab
        .trace()
        .iter()
        .rev()
        .take_while(|r| latest.t - r.s.t <= PORTRAIT_TAIL_S)
        .map(|r| f(&r.s))
        .collect();
    let clearance = lab.sim().model().derived.clearance;
    let mut plot = Plot::new("phase_portrait")
        .width(size.x)
        .height(size.y)
        .x_axis_label(xl)
        .y_axis_label(yl)
        .allow_scroll(false)
        .allow_drag(false)
        .allow_zoom(false);
    if proj == Projection::Orbit {
        let c = len.show(clearance) * 1.1;
        plot = plot.data_aspect(1.0).include_x(-c).include_x(c).include_y(-c).include_y(c);
    }
    plot.show(ui, |pu| {
        if proj == Projection::Orbit {
            let c = len.show(clearance);
            let circle: PlotPoints<'_> = (0..=128)
                .map(|i| {
                    let a = TAU * i as f64 / 128.0;
                    [c * a.cos(), c * a.sin()]
                })
                .collect();
            pu.line(Line::new("clearance", circle).color(Color32::GRAY).width(1.5));
        }
        // Fading tail: newest chunk opaque, oldest faint.
        const CHUNKS: usize = 8;
        let n = tail.len();
        if n >= 2 {
            let step = n.div_ceil(CHUNKS);
            for (ci, chunk_start) in (0..n - 1).step_by(step).enumerate() {
                let end = (chunk_start + step + 1).min(n);
                let a = 1.0 - ci as f32 / CHUNKS as f32;
                let pts: Vec<[f64; 2]> = tail[chunk_start..end].to_vec();
                pu.line(
                    Line::new("tail", PlotPoints::from(pts))
                        .color(colors::LATERAL.gamma_multiply(a.max(0.1)))
                        .width(2.0),
                );
            }
        }
        pu.points(Points::new("now", vec![f(&latest)]).radius(6.0).color(colors::LATERAL));
    });
}

/// The legend of the traces: small text in the top-left corner, so it hides little of a
/// short plot (projector mode).
fn legend() -> Legend {
    Legend::default().position(egui_plot::Corner::LeftTop).text_style(egui::TextStyle::Small)
}

/// Which time window the trace shows (s).
pub const TRACE_WINDOWS: [f64; 4] = [2.0, 5.0, 10.0, 30.0];

/// Draw the torque trace and, below it, bit and top-drive speed, on a linked time axis,
/// scrolling with the simulation and decimated to the plot width.
pub fn torque_trace(ui: &mut Ui, lab: &Lab, units: Units, window_s: f64, size: Vec2) {
    let t1 = lab.latest().t.max(window_s);
    let t0 = t1 - window_s;
    let cols = (size.x as usize).max(50);
    let tq = units.torque();
    let group = egui::Id::unique("trace_time_axis");
    let h_top = (size.y * 0.58).max(60.0);
    let h_bot = (size.y - h_top - 6.0).max(50.0);
    let series = |get: &dyn Fn(&downhole_model::Sample) -> f64| -> Vec<[f64; 2]> {
        let it = lab.trace().iter().map(|r| (r.s.t, get(&r.s)));
        crate::lab::decimate(it, t0, t1, cols)
    };
    let to_rpm = 60.0 / TAU;
    Plot::new("torque_trace")
        .width(size.x)
        .height(h_top)
        .legend(legend())
        .y_axis_label(if h_top < 120.0 { tq.unit.to_owned() } else { torque_axis_label(units) })
        .link_axis(group, [true, false])
        .link_cursor(group, [true, false])
        .show_x(false)
        .allow_scroll(false)
        .allow_drag(false)
        .allow_zoom(false)
        .default_x_bounds(t0, t1)
        .show(ui, |pu| {
            pu.set_plot_bounds_x(t0..=t1);
            for (name, col, get) in [
                (
                    "string",
                    colors::STRING,
                    &(|s: &downhole_model::Sample| s.string_torque)
                        as &dyn Fn(&downhole_model::Sample) -> f64,
                ),
                ("bit", colors::BIT, &|s: &downhole_model::Sample| s.bit_torque),
                ("wall friction", colors::WALL, &|s: &downhole_model::Sample| s.wall_torque),
                ("motor", colors::TOP_DRIVE, &|s: &downhole_model::Sample| s.motor_torque),
            ] {
                let pts = series(&|s| tq.show(get(s)));
                pu.line(Line::new(name, PlotPoints::from(pts)).color(col).width(1.8));
            }
        });
    ui.add_space(6.0);
    Plot::new("speed_trace")
        .width(size.x)
        .height(h_bot)
        .legend(legend())
        .y_axis_label(if h_bot < 110.0 { "rpm" } else { "speed (rpm)" })
        .x_axis_label("simulated time (s)")
        .link_axis(group, [true, false])
        .link_cursor(group, [true, false])
        .allow_scroll(false)
        .allow_drag(false)
        .allow_zoom(false)
        .include_y(0.0)
        .default_x_bounds(t0, t1)
        .show(ui, |pu| {
            pu.set_plot_bounds_x(t0..=t1);
            let bit = series(&|s| s.state.phi_dot * to_rpm);
            let td = series(&|s| s.state.theta_dot * to_rpm);
            pu.line(Line::new("bit", PlotPoints::from(bit)).color(colors::BIT).width(1.8));
            pu.line(
                Line::new("top drive", PlotPoints::from(td)).color(colors::TOP_DRIVE).width(1.8),
            );
        });
}

/// Unused helper kept private: rectangle of a given size centred in another.
#[allow(dead_code)]
fn centred(outer: Rect, size: Vec2) -> Rect {
    Rect::from_center_size(outer.center(), size)
}
