//! The arrows and arcs the cross-section is drawn with (screen points; angles as in the
//! model, counter-clockwise from +x toward +y in the model's frame, put on screen by
//! [`screen_dir`]: looking downhole, so a growing angle turns clockwise on screen).

use std::f64::consts::TAU;

use egui::{Pos2, Shape, Stroke, Vec2, vec2};

use crate::views::downhole_view::screen_dir;

/// Points of an arc of radius `r` (px) around `c` from model angle `a0` to `a1` (rad).
pub fn arc(c: Pos2, r: f32, a0: f64, a1: f64) -> Vec<Pos2> {
    let n = (((a1 - a0).abs() / TAU) * 96.0).ceil().max(4.0) as usize;
    (0..=n)
        .map(|i| {
            let a = a0 + (a1 - a0) * i as f64 / n as f64;
            c + screen_dir(a) * r
        })
        .collect()
}

/// An arc with an arrow head at its end.
pub fn arc_arrow(p: &egui::Painter, c: Pos2, r: f32, a0: f64, a1: f64, stroke: Stroke) {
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
pub fn arrow(p: &egui::Painter, from: Pos2, vecv: Vec2, stroke: Stroke) {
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
