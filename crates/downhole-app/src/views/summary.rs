//! Text alternatives of the views: one line each saying what the picture shows now, given to
//! the view's node in the accessibility tree ([`describe`]) so a screen reader reads it where
//! a sighted user looks at the drawing.

use egui::accesskit::Role;

use downhole_model::LateralState;

use crate::lab::Lab;
use crate::units::{Conv, Units};
use crate::views::downhole_view::{from_low_side, wall_side};
use crate::views::{PORTRAIT_TAIL_S, Projection, portrait_axis_labels};

/// Make the node of `id` an image named `summary()` (computed only when the accessibility
/// tree is being built).
pub fn describe(ui: &egui::Ui, id: egui::Id, summary: impl FnOnce() -> String) {
    ui.ctx().accesskit_node_builder(id, |node| {
        node.set_role(Role::Image);
        node.set_label(summary());
    });
}

/// The lowest and highest of `values` (`None` when there are none or none is finite).
fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.filter(|v| v.is_finite()).fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

/// "name lo–hi unit" of a series shown through `conv` with `digits` decimals.
fn span(name: &str, r: Option<(f64, f64)>, conv: Conv, digits: usize) -> Option<String> {
    let (lo, hi) = r?;
    let (lo, hi) = (conv.show(lo), conv.show(hi));
    Some(format!("{name} {lo:.digits$}–{hi:.digits$} {}", conv.unit))
}

/// The traces: the bit and top-drive speeds, the string torque and the contact force over
/// the last `window_s`, and what the bit is doing, e.g. "Traces over the last 10 s: bit speed
/// 0–165 rpm, top drive 118–122 rpm, string torque 6.1–9.8 kN·m, contact force 0.0–3.2 kN;
/// bit: stick-slip".
pub fn traces_summary(lab: &Lab, units: Units, window_s: f64) -> String {
    let t1 = lab.latest().t;
    let recent = || lab.trace().iter().filter(move |r| t1 - r.s.t <= window_s).map(|r| r.s);
    let (speed, torque, force) = (units.rotary_speed(), units.torque(), units.force());
    let parts: Vec<String> = [
        span("bit speed", range(recent().map(|s| s.state.phi_dot)), speed, 0),
        span("top drive", range(recent().map(|s| s.state.theta_dot)), speed, 0),
        span("string torque", range(recent().map(|s| s.string_torque)), torque, 1),
        span("contact force", range(recent().map(|s| s.normal_force)), force, 1),
    ]
    .into_iter()
    .flatten()
    .collect();
    let what = if parts.is_empty() { "no samples yet".to_owned() } else { parts.join(", ") };
    format!("Traces over the last {window_s:.0} s: {what}; bit: {}", lab.torsional_state().as_str())
}

/// Fan centres closer than this to the low side (°) name no wall: the collar swings about the
/// low side, up neither wall more than the other.
const LOW_SIDE_FAN_DEG: f64 = 2.0;

/// Inclinations below this (°) have no low side for the collar to climb from.
const CLIMB_MIN_INCLINATION_DEG: f64 = 1.0;

/// Which wall the collar climbs over the metrics window, in words (with a leading ", "), or
/// nothing: ", climbing the right wall, looking downhole, up to 28° from the low side (fan 38°
/// around 4° right of the low side)", ", at the low side (fan 14°)", ", all round the wall
/// (fan 345°)". The wall climbed is the side of the fan's centre (β < 0: the right wall), its
/// height the fan's edge on that side. No wall is named without contact, without a low side
/// (a vertical well) or for an orbit round the hole.
fn wall_climbed(lab: &Lab) -> String {
    let m = lab.metrics();
    let span = m.fan_span_deg;
    if m.contact_fraction <= 0.0 {
        return String::new();
    }
    if span >= 180.0 {
        return format!(", all round the wall (fan {span:.0}°)");
    }
    let whirl =
        matches!(lab.lateral_state(), LateralState::ForwardWhirl | LateralState::BackwardWhirl);
    if whirl || lab.params().alpha_deg < CLIMB_MIN_INCLINATION_DEG {
        return String::new();
    }
    let centre = m.fan_center_deg;
    match wall_side(centre.to_radians()) {
        Some(side) if centre.abs() >= LOW_SIDE_FAN_DEG => {
            let up_to = if centre < 0.0 { -m.fan_low_deg } else { m.fan_high_deg };
            format!(
                ", climbing the {} wall, looking downhole, up to {up_to:.0}° from the low side \
                 (fan {span:.0}° around {})",
                side.as_str(),
                from_low_side(centre)
            )
        }
        _ => format!(", at the low side (fan {span:.0}°)"),
    }
}

/// The cross-section: where the collar is in the hole, how much it touches the wall and which
/// wall it climbs (looking downhole: β < 0 is the right wall), its whirl and the state, e.g.
/// "Cross-section looking downhole: collar centre at 101 % of the clearance, 11° right of the
/// low side (β -11°), on the wall 100 % of the last 5 s, climbing the right wall, looking
/// downhole, up to 28° from the low side (fan 38° around 4° right of the low side), whirl
/// +0.00 per turn; state: stick-slip".
pub fn cross_section_summary(lab: &Lab) -> String {
    let s = lab.latest();
    let m = lab.metrics();
    let clearance = lab.sim().model().derived.clearance.max(1e-12);
    let off = 100.0 * s.r / clearance;
    let where_ = if off < 2.0 {
        "centred".to_owned()
    } else {
        let beta = s.beta.to_degrees();
        format!("at {off:.0} % of the clearance, {} (β {beta:.0}°)", from_low_side(beta))
    };
    format!(
        "Cross-section looking downhole: collar centre {where_}, on the wall {:.0} % of the last \
         5 s{}, whirl {:+.2} per turn; state: {}",
        100.0 * m.contact_fraction,
        wall_climbed(lab),
        m.whirl_ratio,
        lab.lateral_state().as_str()
    )
}

/// The phase portrait: its projection and the range of each axis over its tail, e.g. "Phase
/// portrait, orbit of the centre over the last 3 s: x (mm) −4.1 to 3.9, y (mm) −6.0 to −2.2".
pub fn portrait_summary(lab: &Lab, proj: Projection, units: Units) -> String {
    let t1 = lab.latest().t;
    let recent = || lab.trace().iter().filter(move |r| t1 - r.s.t <= PORTRAIT_TAIL_S).map(|r| r.s);
    let (len, spd, angle) = (units.small_length(), units.velocity(), units.angle());
    let (xl, yl) = portrait_axis_labels(proj, units);
    let (x, y) = match proj {
        Projection::XVx => (
            range(recent().map(|s| len.show(s.state.x))),
            range(recent().map(|s| spd.show(s.state.vx))),
        ),
        Projection::YVy => (
            range(recent().map(|s| len.show(s.state.y))),
            range(recent().map(|s| spd.show(s.state.vy))),
        ),
        Projection::Orbit => (
            range(recent().map(|s| len.show(s.state.x))),
            range(recent().map(|s| len.show(s.state.y))),
        ),
        Projection::BetaSlip => (
            range(recent().map(|s| angle.show(s.beta))),
            range(recent().map(|s| spd.show(s.slip_velocity))),
        ),
    };
    let axis = |label: &str, r: Option<(f64, f64)>| match r {
        Some((lo, hi)) => format!("{label} {lo:.1} to {hi:.1}"),
        None => format!("{label} no samples yet"),
    };
    format!(
        "Phase portrait, {} over the last {PORTRAIT_TAIL_S:.0} s: {}, {}",
        proj.label(),
        axis(&xl, x),
        axis(&yl, y)
    )
}

/// The rig floor's surface trends over the last `window_s` (nothing downhole), e.g. "Surface
/// trends over the last 30 s: top-drive torque 2.1–9.8 kN·m, top-drive speed 52–71 rpm, set
/// point 60 rpm".
pub fn surface_trends_summary(lab: &Lab, units: Units, window_s: f64) -> String {
    let t1 = lab.latest().t;
    let recent = || lab.trace().iter().filter(move |r| t1 - r.s.t <= window_s).map(|r| r.s);
    let (speed, torque) = (units.rotary_speed(), units.torque());
    let parts: Vec<String> = [
        span("top-drive torque", range(recent().map(|s| s.motor_torque)), torque, 1),
        span("top-drive speed", range(recent().map(|s| s.state.theta_dot)), speed, 0),
    ]
    .into_iter()
    .flatten()
    .collect();
    let what = if parts.is_empty() { "no samples yet".to_owned() } else { parts.join(", ") };
    format!(
        "Surface trends over the last {window_s:.0} s: {what}, set point {:.0} rpm",
        lab.params().rpm
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use downhole_model::Params;

    #[test]
    fn summaries_say_what_the_views_show() {
        let (mut lab, _) = Lab::new(Params::default());
        let before = traces_summary(&lab, Units::Si, 10.0);
        assert!(before.starts_with("Traces over the last 10 s: "), "{before}");
        lab.advance_steps(50_000);
        let t = traces_summary(&lab, Units::Si, 10.0);
        assert!(t.contains("bit speed ") && t.contains(" rpm"), "{t}");
        assert!(t.ends_with(&format!("bit: {}", lab.torsional_state().as_str())), "{t}");
        let c = cross_section_summary(&lab);
        assert!(c.starts_with("Cross-section looking downhole: collar centre "), "{c}");
        assert!(c.ends_with(lab.lateral_state().as_str()), "{c}");
        for proj in [Projection::Orbit, Projection::XVx, Projection::YVy, Projection::BetaSlip] {
            let p = portrait_summary(&lab, proj, Units::Field);
            assert!(p.starts_with("Phase portrait, "), "{p}");
            assert!(!p.contains("no samples"), "{p}");
        }
        assert_eq!(range([f64::NAN, 2.0, -1.0].into_iter()), Some((-1.0, 2.0)));
        assert_eq!(range(std::iter::empty()), None);
    }

    /// A lab of preset `id` run for `seconds` of simulated time.
    fn lab_after(id: &str, seconds: f64) -> Lab {
        let params = downhole_model::preset(id).expect("preset").params();
        let (mut lab, _) = Lab::new(params);
        lab.advance_steps((seconds / params.dt).round() as u64);
        lab
    }

    /// Invariant: the summary names the wall the collar climbs as the picture shows it,
    /// looking downhole: in the horizontal case (fan centred on the β < 0 side, MODEL.md
    /// section 1) that is the right wall; no wall is named where the collar climbs none.
    #[test]
    fn the_summary_names_the_wall_the_collar_climbs() {
        let lab = lab_after("horizontal", 15.0);
        let m = lab.metrics();
        assert!(m.fan_center_deg <= -LOW_SIDE_FAN_DEG, "the fan leans to β < 0: {m:?}");
        let c = cross_section_summary(&lab);
        assert!(c.contains("climbing the right wall, looking downhole"), "{c}");
        assert!(!c.contains("left wall"), "{c}");
        let around = format!(
            "up to {:.0}° from the low side (fan {:.0}° around {:.0}° right of the low side)",
            -m.fan_low_deg, m.fan_span_deg, -m.fan_center_deg
        );
        assert!(c.contains(&around), "{c} ({m:?})");

        // A vertical well: off the wall, no wall named.
        let vertical = cross_section_summary(&lab_after("vertical", 6.0));
        assert!(vertical.contains(", on the wall 0 % of the last 5 s, whirl"), "{vertical}");
        assert!(!vertical.contains("right wall") && !vertical.contains("left wall"), "{vertical}");

        // A whirl round the whole hole climbs no one wall.
        let whirl = lab_after("backward_whirl", 10.0);
        assert!(whirl.metrics().fan_span_deg >= 180.0, "{:?}", whirl.metrics());
        let w = cross_section_summary(&whirl);
        assert!(w.contains("all round the wall") && !w.contains(" wall, looking downhole"), "{w}");
        assert!(!w.contains("right wall") && !w.contains("left wall"), "{w}");
    }

    /// The words for a point β from the low side follow the mapping: β < 0 right.
    #[test]
    fn angles_from_the_low_side_in_words() {
        assert_eq!(from_low_side(-20.4), "20° right of the low side");
        assert_eq!(from_low_side(35.0), "35° left of the low side");
        assert_eq!(from_low_side(0.2), "at the low side");
        assert_eq!(from_low_side(-179.9), "at the high side");
    }
}
