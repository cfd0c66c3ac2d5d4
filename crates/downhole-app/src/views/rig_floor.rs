//! What the rig floor shows: the surface readings strip (WOB, rotary speed set point and
//! actual, surface torque) and the surface trends, top-drive torque and top-drive speed with
//! its set point, over the recorded trace. Nothing downhole is drawn here.

use egui::{RichText, Ui, Vec2};
use egui_plot::{HLine, Line, Plot, PlotPoints};

use crate::colors;
use crate::lab::{Lab, TRACE_S};
use crate::units::Units;
use crate::views::decimate::decimate;

/// The trend window of the driller's view (s): all that the trace keeps.
pub const TREND_WINDOW_S: f64 = TRACE_S;

/// The surface readings, large: WOB, rotary speed (set and actual), surface torque.
pub fn surface_readings(ui: &mut Ui, lab: &Lab, units: Units) {
    let p = lab.params();
    let now = lab.latest();
    let (force, torque, speed) = (units.force(), units.torque(), units.rotary_speed());
    ui.horizontal_wrapped(|ui| {
        let big = |ui: &mut Ui, name: &str, value: String| {
            ui.vertical(|ui| {
                ui.label(RichText::new(name).small().weak());
                ui.label(RichText::new(value).size(24.0).monospace().strong());
            });
            ui.add_space(14.0);
        };
        big(ui, "WOB (set)", format!("{:.1} {}", force.show(p.wob_kn * 1e3), force.unit));
        big(ui, "rotary set point", format!("{:.0} rpm", p.rpm));
        big(
            ui,
            "top-drive speed",
            format!("{:.0} {}", speed.show(now.state.theta_dot), speed.unit),
        );
        big(ui, "surface torque", format!("{:.2} {}", torque.show(now.motor_torque), torque.unit));
    });
}

/// The surface trends in `size`: top-drive torque above, top-drive speed with the set point
/// below, on one linked time axis over the last [`TREND_WINDOW_S`].
pub fn surface_trends(ui: &mut Ui, lab: &Lab, units: Units, size: Vec2) {
    let t1 = lab.latest().t.max(TREND_WINDOW_S);
    let t0 = t1 - TREND_WINDOW_S;
    let cols = (size.x as usize).max(50);
    let series = |get: &dyn Fn(&downhole_model::Sample) -> f64| -> Vec<[f64; 2]> {
        decimate(lab.trace().iter().map(|r| (r.s.t, get(&r.s))), t0, t1, cols)
    };
    let group = egui::Id::unique("rig_floor_time_axis");
    let h = ((size.y - 8.0) * 0.5).max(60.0);
    let plot = |id: &str, label: String, last: bool| {
        Plot::new(id.to_owned())
            .width(size.x)
            .height(h)
            .legend(egui_plot::Legend::default().position(egui_plot::Corner::LeftTop))
            .y_axis_label(label)
            .link_axis(group, [true, false])
            .show_x(last)
            .show_axes([last, true])
            .allow_scroll(false)
            .allow_drag(false)
            .allow_zoom(false)
            .include_y(0.0)
            .default_x_bounds(t0, t1)
    };
    let tq = units.torque();
    plot("surface_torque_trend", tq.unit.to_owned(), false).show(ui, |pu| {
        pu.set_plot_bounds_x(t0..=t1);
        let pts = PlotPoints::from(series(&|s| tq.show(s.motor_torque)));
        pu.line(Line::new("top-drive torque", pts).color(colors::TOP_DRIVE).width(2.0));
    });
    let speed = units.rotary_speed();
    plot("surface_speed_trend", speed.unit.to_owned(), true)
        .x_axis_label("simulated time (s)")
        .include_y(lab.params().rpm * 1.2)
        .show(ui, |pu| {
            pu.set_plot_bounds_x(t0..=t1);
            pu.hline(HLine::new("set point", lab.params().rpm).color(colors::FAN).width(1.5));
            let pts = PlotPoints::from(series(&|s| speed.show(s.state.theta_dot)));
            pu.line(Line::new("top-drive speed", pts).color(colors::TOP_DRIVE).width(2.0));
        });
}
