//! The traces (egui_plot), four plots on one linked time axis that scrolls with the
//! simulation, each series decimated to the plot width ([`crate::views::decimate`]):
//! - torque: string, bit and motor (the large torques of the chain);
//! - wall: the wall friction's torque resisting the rotation, as its 1 s running mean (the
//!   raw torque spikes at every impact), on a fixed scale, the torque of the span's whole
//!   buoyed weight sliding (`R μ_k W_s`, [`wall_torque_scale`]), so that its growth with
//!   inclination shows as the source paper reports it instead of being rescaled away;
//! - contact force: the wall's normal force, so impacts show as spikes;
//! - speed: bit and top drive.

use egui::{Ui, Vec2};
use egui_plot::{Legend, Line, Plot, PlotPoints};

use crate::colors;
use crate::lab::Lab;
use crate::units::Units;
use crate::views::decimate::decimate;
use crate::views::summary;

/// The y-axis label of the torque trace, in the display units.
pub fn torque_axis_label(units: Units) -> String {
    format!("torque ({})", units.torque().unit)
}

/// The y-axis label of the wall trace, in the display units.
pub fn wall_axis_label(units: Units) -> String {
    format!("wall friction ({})", units.small_torque().unit)
}

/// The top of the wall trace's axis (N·m): the friction torque of the span's whole buoyed
/// weight sliding, the same at every inclination.
pub fn wall_torque_scale(lab: &Lab) -> f64 {
    let m = lab.sim().model();
    m.wall.sliding_friction_torque(m.derived.buoyed_weight)
}

/// Span of the wall trace's running mean (s).
pub const WALL_MEAN_S: f64 = 1.0;

/// The plotted wall series between `t0` and `t1` on `columns` columns: the wall friction's
/// torque resisting the rotation (N·m, positive while the collar turns forward), averaged
/// over the [`WALL_MEAN_S`] before each sample.
pub fn wall_torque_series(lab: &Lab, t0: f64, t1: f64, columns: usize) -> Vec<[f64; 2]> {
    let trace = lab.trace();
    let mut sum = 0.0;
    let mut first = 0;
    let means = trace.iter().enumerate().map(move |(i, r)| {
        sum += -r.s.wall_torque;
        while trace[first].s.t < r.s.t - WALL_MEAN_S {
            sum -= -trace[first].s.wall_torque;
            first += 1;
        }
        (r.s.t, sum / (i + 1 - first) as f64)
    });
    decimate(means, t0, t1, columns)
}

/// The legend of the traces: small text in the top-left corner, so it hides little of a
/// short plot (projector mode).
fn legend() -> Legend {
    Legend::default().position(egui_plot::Corner::RightTop).text_style(egui::TextStyle::Small)
}

/// Which of the traces are drawn (the ones drawn share the height).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TraceSet {
    /// All four: torque, wall, contact force, speed.
    #[default]
    All,
    /// Torque and speed.
    TorqueSpeed,
    /// Wall friction and contact force (with speed for the time axis).
    WallContact,
}

impl TraceSet {
    /// Every choice.
    pub const ALL: [TraceSet; 3] = [Self::All, Self::TorqueSpeed, Self::WallContact];

    /// Label for the UI.
    pub const fn label(self) -> &'static str {
        match self {
            Self::All => "all",
            Self::TorqueSpeed => "torque & speed",
            Self::WallContact => "wall & contact",
        }
    }

    /// Shares of the height of the torque, wall, contact force and speed plots (0: hidden;
    /// the speed plot carries the time axis, so it is always drawn).
    const fn shares(self) -> [f32; 4] {
        match self {
            Self::All => [0.26, 0.22, 0.22, 0.3],
            Self::TorqueSpeed => [0.55, 0.0, 0.0, 0.45],
            Self::WallContact => [0.0, 0.38, 0.38, 0.24],
        }
    }
}

/// Which time window the trace shows (s).
pub const TRACE_WINDOWS: [f64; 4] = [2.0, 5.0, 10.0, 30.0];

/// One plot of the stack: linked time axis, no pan or zoom, the time axis shown on the last
/// only.
fn plot(
    id: &str,
    width: f32,
    height: f32,
    label: String,
    last: bool,
    t0: f64,
    t1: f64,
) -> Plot<'static> {
    let group = egui::Id::unique("trace_time_axis");
    Plot::new(id.to_owned())
        .width(width)
        .height(height)
        .legend(legend())
        .y_axis_label(label)
        .link_axis(group, [true, false])
        .link_cursor(group, [true, false])
        .show_x(last)
        .show_axes([last, true])
        .allow_scroll(false)
        .allow_drag(false)
        .allow_zoom(false)
        .default_x_bounds(t0, t1)
}

/// Draw the traces of `set` in `size`.
pub fn torque_trace(
    ui: &mut Ui,
    lab: &Lab,
    units: Units,
    window_s: f64,
    set: TraceSet,
    size: Vec2,
) {
    let t1 = lab.latest().t.max(window_s);
    let t0 = t1 - window_s;
    let cols = (size.x as usize).max(50);
    let heights = set.shares().map(|f| (size.y * f - 4.0).max(44.0));
    let [show_torque, show_wall, show_contact, _] = set.shares().map(|f| f > 0.0);
    let short = |h: f32| h < 110.0;
    let series = |get: &dyn Fn(&downhole_model::Sample) -> f64| -> Vec<[f64; 2]> {
        decimate(lab.trace().iter().map(|r| (r.s.t, get(&r.s))), t0, t1, cols)
    };
    let line = |name: &str, pts: Vec<[f64; 2]>, c| {
        Line::new(name.to_owned(), PlotPoints::from(pts)).color(c).width(1.8)
    };

    if show_torque {
        let tq = units.torque();
        let label = if short(heights[0]) { tq.unit.to_owned() } else { torque_axis_label(units) };
        plot("torque_trace", size.x, heights[0], label, false, t0, t1).show(ui, |pu| {
            pu.set_plot_bounds_x(t0..=t1);
            pu.line(line("string", series(&|s| tq.show(s.string_torque)), colors::STRING));
            pu.line(line("bit", series(&|s| tq.show(s.bit_torque)), colors::BIT));
            pu.line(line("motor", series(&|s| tq.show(s.motor_torque)), colors::TOP_DRIVE));
        });
    }

    if show_wall {
        let small = units.small_torque();
        let scale = small.show(wall_torque_scale(lab));
        let label = if short(heights[1]) { small.unit.to_owned() } else { wall_axis_label(units) };
        let wall: Vec<[f64; 2]> = wall_torque_series(lab, t0, t1, cols)
            .into_iter()
            .map(|[t, v]| [t, small.show(v)])
            .collect();
        plot("wall_trace", size.x, heights[1], label, false, t0, t1)
            .include_y(0.0)
            .include_y(scale)
            .show(ui, |pu| {
                pu.set_plot_bounds_x(t0..=t1);
                pu.line(line("wall friction, 1 s mean", wall, colors::WALL));
            });
    }
    if show_contact {
        let force = units.force();
        let weight = force.show(lab.sim().model().derived.buoyed_weight);
        let label = if short(heights[2]) {
            force.unit.to_owned()
        } else {
            format!("contact ({})", force.unit)
        };
        plot("contact_trace", size.x, heights[2], label, false, t0, t1)
            .include_y(0.0)
            .include_y(weight)
            .show(ui, |pu| {
                pu.set_plot_bounds_x(t0..=t1);
                pu.line(line(
                    "contact force",
                    series(&|s| force.show(s.normal_force)),
                    colors::NORMAL,
                ));
            });
    }
    let speed = units.rotary_speed();
    let label =
        if short(heights[3]) { speed.unit.to_owned() } else { format!("speed ({})", speed.unit) };
    let out = plot("speed_trace", size.x, heights[3], label, true, t0, t1)
        .x_axis_label("simulated time (s)")
        .include_y(0.0)
        .show(ui, |pu| {
            pu.set_plot_bounds_x(t0..=t1);
            pu.line(line("bit", series(&|s| speed.show(s.state.phi_dot)), colors::BIT));
            pu.line(line(
                "top drive",
                series(&|s| speed.show(s.state.theta_dot)),
                colors::TOP_DRIVE,
            ));
        });
    summary::describe(ui, out.response.id, || summary::traces_summary(lab, units, window_s));
}

#[cfg(test)]
mod tests {
    use super::*;
    use downhole_model::Params;

    /// The wall trace's curve over the last 10 s of a 30 s run at `alpha_deg`: (its top over
    /// the axis scale, its top in N·m, the model's mean |wall torque| over 5 s).
    fn wall_curve(alpha_deg: f64) -> (f64, f64, f64) {
        let (mut lab, _) = Lab::new(Params { alpha_deg, ..Params::default() });
        lab.advance_steps(300_000);
        let t1 = lab.time();
        let pts = wall_torque_series(&lab, t1 - 10.0, t1, 600);
        let (lo, hi) =
            pts.iter().fold((0.0_f64, 0.0_f64), |(lo, hi), p| (lo.min(p[1]), hi.max(p[1])));
        ((hi - lo) / wall_torque_scale(&lab), hi - lo, lab.metrics().mean_abs_wall_torque)
    }

    /// The paper's central claim on screen: at 90° the wall friction fills at least a third of
    /// its axis, and its plotted range at 30° and 90° differs as the model's mean wall torque
    /// does (the axis is the same at every inclination).
    #[test]
    fn the_wall_trace_shows_the_growth_with_inclination() {
        let (fill90, range90, mean90) = wall_curve(90.0);
        let (fill30, range30, mean30) = wall_curve(30.0);
        eprintln!(
            "90°: fills {fill90:.2} of the axis, top {range90:.1} N m, mean {mean90:.1} N m; \
             30°: fills {fill30:.2}, top {range30:.1} N m, mean {mean30:.1} N m"
        );
        assert!(fill90 >= 1.0 / 3.0, "at 90° the curve fills {fill90:.2} of its axis");
        assert!(mean90 > 5.0 * mean30, "the model: {mean90} vs {mean30}");
        let (plotted, model) = (range90 / range30, mean90 / mean30);
        assert!((plotted / model - 1.0).abs() < 0.5, "the plot shows it too: {plotted} vs {model}");
    }
}
