//! The one mapping from the model's cross-section frame to the picture: **looking downhole,
//! high side up**, as a crew pictures the hole from the rig floor (MODEL.md section 1, "The
//! view").
//!
//! The model's `y` points to the high side and its `x` completes the frame so that the
//! drilling rotation turns +x toward +y. Seen looking downhole, that rotation is clockwise, so
//! with the high side up **+x points to the viewer's left**, and a collar that climbs the wall
//! on the β < 0 side climbs the **right** wall. Every view that draws model `x` goes through
//! [`view_xy`] (the cross-section through [`screen_offset`] and [`screen_dir`], the phase
//! portrait's orbit through [`x_points_left`]); the words that name a side come from
//! [`wall_side`]. The model's frame and every number it reports (x, ψ, β, the fan) are as they
//! are: only the drawing and the words depend on this module.

use std::f64::consts::FRAC_PI_2;

use egui::{Vec2, vec2};

/// The caption of every picture drawn through this mapping.
pub const VIEW_CAPTION: &str = "looking downhole, high side up";

/// Where a model offset `(x, y)` (m, or any length) lies in the picture, as (to the viewer's
/// right, up): the high side (+y) is up and +x points to the viewer's left.
pub fn view_xy(x: f64, y: f64) -> (f64, f64) {
    (-x, y)
}

/// A model offset `(x, y)` in metres as an egui screen offset (x right, y down) at `px_per_m`
/// pixels per metre.
pub fn screen_offset(x: f64, y: f64, px_per_m: f64) -> Vec2 {
    let (right, up) = view_xy(x, y);
    vec2((right * px_per_m) as f32, -(up * px_per_m) as f32)
}

/// The unit screen direction (x right, y down) of the model angle `a` (rad, counter-clockwise
/// from +x toward +y in the model's frame: ψ, φ, β − 90°). A growing `a` (the drilling
/// rotation) turns clockwise on screen.
pub fn screen_dir(a: f64) -> Vec2 {
    screen_offset(a.cos(), a.sin(), 1.0)
}

/// Whether model +x points to the viewer's left (a plot of model x inverts its axis then).
pub fn x_points_left() -> bool {
    view_xy(1.0, 0.0).0 < 0.0
}

/// A side of the picture, as the viewer looking downhole sees it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallSide {
    /// The viewer's left (model +x).
    Left,
    /// The viewer's right (model −x).
    Right,
}

impl WallSide {
    /// "left" or "right".
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }
}

/// The side of the picture on which the wall point `beta` (rad from the low side, the
/// model's β) is drawn, or `None` on the vertical line through the low and high sides
/// (within 1e-6 of a radius). β < 0 is the right wall, β > 0 the left one.
pub fn wall_side(beta: f64) -> Option<WallSide> {
    let right = screen_dir(beta - FRAC_PI_2).x;
    if right > 1e-6 {
        Some(WallSide::Right)
    } else if right < -1e-6 {
        Some(WallSide::Left)
    } else {
        None
    }
}

/// Where the wall point `beta_deg` (° from the low side, the model's β) is drawn, in words:
/// "at the low side", "at the high side", or "20° right of the low side" (looking downhole,
/// [`wall_side`]).
pub fn from_low_side(beta_deg: f64) -> String {
    match side_of_low_side(beta_deg) {
        s if s.ends_with("side") => format!("at the {s}"),
        s => format!("{s} of the low side"),
    }
}

/// [`from_low_side`] for a narrow column: "20° right", "20° left", "low side" or "high
/// side".
pub fn side_of_low_side(beta_deg: f64) -> String {
    let a = beta_deg.abs();
    match wall_side(beta_deg.to_radians()) {
        Some(side) if (0.5..179.5).contains(&a) => format!("{a:.0}° {}", side.as_str()),
        _ if a < 90.0 => "low side".to_owned(),
        _ => "high side".to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The frame of MODEL.md section 1 on screen: high side (+y) up, +x to the viewer's left,
    /// the low side (ψ = −90°) down.
    #[test]
    fn high_side_up_and_plus_x_to_the_left() {
        assert_eq!(screen_offset(0.0, 1.0, 10.0), vec2(0.0, -10.0), "+y is up");
        assert_eq!(screen_offset(1.0, 0.0, 10.0), vec2(-10.0, 0.0), "+x is to the left");
        assert!(x_points_left());
        let low = screen_dir(-FRAC_PI_2);
        assert!(low.y > 0.999 && low.x.abs() < 1e-6, "the low side is down: {low:?}");
    }

    /// The drilling rotation (growing model angle) is clockwise on screen: with screen y
    /// down, the cross product of two successive directions is positive.
    #[test]
    fn the_drilling_rotation_turns_clockwise_on_screen() {
        for i in 0..36 {
            let a = i as f64 * PI / 18.0;
            let (d0, d1) = (screen_dir(a), screen_dir(a + 0.1));
            let cross = d0.x * d1.y - d0.y * d1.x;
            assert!(cross > 0.09, "at {a} rad the rotation turns counter-clockwise: {cross}");
        }
    }

    /// β < 0 (where a rolling collar climbs) is the right wall; β > 0 the left; the low and
    /// high sides are neither.
    #[test]
    fn negative_beta_is_the_right_wall() {
        assert_eq!(wall_side(-20f64.to_radians()), Some(WallSide::Right));
        assert_eq!(wall_side(-170f64.to_radians()), Some(WallSide::Right));
        assert_eq!(wall_side(20f64.to_radians()), Some(WallSide::Left));
        assert_eq!(wall_side(0.0), None);
        assert_eq!(wall_side(PI), None);
    }
}
