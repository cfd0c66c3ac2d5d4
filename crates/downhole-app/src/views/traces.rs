//! The torque and speed traces (egui_plot): string, bit, wall-friction and motor torque
//! above, bit and top-drive speed below, on a linked time axis that scrolls with the
//! simulation, each series decimated to the plot width ([`crate::views::decimate`]).

use egui::{Ui, Vec2};
use egui_plot::{Legend, Line, Plot, PlotPoints};

use crate::colors;
use crate::lab::Lab;
use crate::units::Units;
use crate::views::decimate::decimate;

/// The y-axis label of the torque trace, in the display units.
pub fn torque_axis_label(units: Units) -> String {
    format!("torque ({})", units.torque().unit)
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
        decimate(it, t0, t1, cols)
    };
    let speed = units.rotary_speed();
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
        .y_axis_label(if h_bot < 110.0 {
            speed.unit.to_owned()
        } else {
            format!("speed ({})", speed.unit)
        })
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
            let bit = series(&|s| speed.show(s.state.phi_dot));
            let td = series(&|s| speed.show(s.state.theta_dot));
            pu.line(Line::new("bit", PlotPoints::from(bit)).color(colors::BIT).width(1.8));
            pu.line(
                Line::new("top drive", PlotPoints::from(td)).color(colors::TOP_DRIVE).width(1.8),
            );
        });
}
