//! Text alternatives of the views: one line each saying what the picture shows now, given to
//! the view's node in the accessibility tree ([`describe`]) so a screen reader reads it where
//! a sighted user looks at the drawing.

use egui::accesskit::Role;

use crate::lab::Lab;
use crate::units::{Conv, Units};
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

/// The cross-section: where the collar is in the hole, how much it touches the wall, its
/// whirl and the state, e.g. "Cross-section looking downhole: collar centre at 95 % of the
/// clearance, 20° from the low side, on the wall 100 % of the last 5 s, whirl +0.01 per turn;
/// state: sliding on the low side".
pub fn cross_section_summary(lab: &Lab) -> String {
    let s = lab.latest();
    let m = lab.metrics();
    let clearance = lab.sim().model().derived.clearance.max(1e-12);
    let off = 100.0 * s.r / clearance;
    let where_ = if off < 2.0 {
        "centred".to_owned()
    } else {
        format!("at {off:.0} % of the clearance, {:.0}° from the low side", s.beta.to_degrees())
    };
    format!(
        "Cross-section looking downhole: collar centre {where_}, on the wall {:.0} % of the last \
         5 s, whirl {:+.2} per turn; state: {}",
        100.0 * m.contact_fraction,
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
}
