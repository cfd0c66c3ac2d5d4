//! The phase portrait (egui_plot): one of four projections of the lateral motion, with a
//! fading tail of the last [`PORTRAIT_TAIL_S`] seconds and the current point. The orbit
//! (x against y) is drawn like the cross-section, looking downhole with the high side up
//! ([`crate::views::downhole_view`]): its x axis is inverted, +x to the left.

use std::f64::consts::TAU;

use egui::{Color32, Ui, Vec2};
use egui_plot::{Line, Plot, PlotPoints, Points};

use crate::colors;
use crate::lab::Lab;
use crate::units::Units;
use crate::views::downhole_view::x_points_left;
use crate::views::{reduced_motion, summary};

/// Projection of the phase portrait.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Projection {
    /// Lateral x against its velocity.
    XVx,
    /// Lateral y (toward the high side) against its velocity.
    YVy,
    /// The orbit of the centre, x against y, looking downhole (+x to the left, high side up).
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
    let (len, spd, angle) = (units.small_length(), units.velocity(), units.angle());
    match proj {
        Projection::XVx => (format!("x ({})", len.unit), format!("vx ({})", spd.unit)),
        Projection::YVy => (format!("y ({})", len.unit), format!("vy ({})", spd.unit)),
        Projection::Orbit => {
            let x_dir = if x_points_left() { "left" } else { "right" };
            (
                format!("x ({}, + to the {x_dir}, looking downhole)", len.unit),
                format!("y ({}, + to the high side)", len.unit),
            )
        }
        Projection::BetaSlip => {
            (format!("β from low side ({})", angle.unit), format!("slip velocity ({})", spd.unit))
        }
    }
}

/// Seconds of tail in the phase portrait.
pub const PORTRAIT_TAIL_S: f64 = 3.0;

/// Draw the phase portrait with a fading tail.
pub fn phase_portrait(ui: &mut Ui, lab: &Lab, proj: Projection, units: Units, size: Vec2) {
    let len = units.small_length();
    let spd = units.velocity();
    let angle = units.angle();
    let latest = lab.latest();
    let f = |r: &downhole_model::Sample| -> [f64; 2] {
        let s = &r.state;
        match proj {
            Projection::XVx => [len.show(s.x), spd.show(s.vx)],
            Projection::YVy => [len.show(s.y), spd.show(s.vy)],
            Projection::Orbit => [len.show(s.x), len.show(s.y)],
            Projection::BetaSlip => [angle.show(r.beta), spd.show(r.slip_velocity)],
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
        plot = plot
            .data_aspect(1.0)
            .include_x(-c)
            .include_x(c)
            .include_y(-c)
            .include_y(c)
            .invert_x(x_points_left());
    }
    let still = reduced_motion(ui.ctx());
    let out = plot.show(ui, |pu| {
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
        // Fading tail: newest chunk opaque, oldest faint (one even shade for less motion).
        const CHUNKS: usize = 8;
        let n = tail.len();
        if n >= 2 {
            let step = n.div_ceil(CHUNKS);
            for (ci, chunk_start) in (0..n - 1).step_by(step).enumerate() {
                let end = (chunk_start + step + 1).min(n);
                let a = if still { 0.5 } else { 1.0 - ci as f32 / CHUNKS as f32 };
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
    summary::describe(ui, out.response.id, || summary::portrait_summary(lab, proj, units));
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::{Pos2, Rect, Shape, vec2};

    /// Invariant: the orbit is drawn like the cross-section, looking downhole with the high
    /// side up (+x to the left). In the horizontal case, once the collar has crept 5 mm up
    /// the β < 0 side of the wall (x < −5 mm, y < 0) after 5 s, the current point is painted
    /// right of and below the centre of the clearance circle. (The old plot, +x to the
    /// right, painted it left.)
    #[test]
    fn the_orbit_is_drawn_looking_downhole() {
        let params = downhole_model::preset("horizontal").expect("preset").params();
        let (mut lab, _) = Lab::new(params);
        lab.advance_steps((5.0 / params.dt).round() as u64);
        while lab.latest().state.x > -5e-3 && lab.time() < 20.0 {
            lab.advance_steps(10);
        }
        let s = lab.latest().state;
        assert!(s.x < -5e-3 && s.y < 0.0, "the centre is toward −x on the low side: {s:?}");
        let ctx = egui::Context::default();
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, vec2(500.0, 500.0))),
            ..Default::default()
        };
        let out = ctx.run_ui(input, |ui| {
            phase_portrait(ui, &lab, Projection::Orbit, Units::Si, vec2(400.0, 400.0));
        });
        let shapes: Vec<Shape> = out.shapes.iter().map(|c| c.shape.clone()).collect();
        out.drop_without_applying_deltas();
        let now: Vec<Pos2> = shapes
            .iter()
            .filter_map(|s| match s {
                Shape::Circle(c) if c.fill == colors::LATERAL => Some(c.center),
                _ => None,
            })
            .collect();
        assert_eq!(now.len(), 1, "one current point");
        let circle: Vec<Pos2> = shapes
            .iter()
            .filter_map(|s| match s {
                Shape::Path(p)
                    if p.stroke.color == egui::epaint::ColorMode::Solid(Color32::GRAY) =>
                {
                    Some(p.points.clone())
                }
                _ => None,
            })
            .flatten()
            .collect();
        assert!(circle.len() > 100, "the clearance circle");
        let (lo, hi) =
            circle.iter().fold((circle[0], circle[0]), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let centre = lo + (hi - lo) / 2.0;
        assert!(now[0].x > centre.x + 5.0, "current point {:?}, circle centre {centre:?}", now[0]);
        assert!(now[0].y > centre.y, "the low side is down");
    }
}
