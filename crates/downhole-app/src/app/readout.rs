//! The metrics readout of the control panel: the lateral and torsional state, the window
//! metrics with what each means, the motion phase now, and the teaching paragraphs that
//! explain the states.

use egui::{RichText, Ui};

use crate::colors;
use crate::lab::{Lab, METRICS_WINDOW_S, STATES_NAMED_AFTER_S};
use crate::teaching;
use crate::units::Units;

/// Draw the readout of `lab` in `units` (on the `dark` theme or not).
pub fn metrics_readout(ui: &mut Ui, lab: &Lab, units: Units, dark: bool) {
    let lat = lab.lateral_state();
    let tor = lab.torsional_state();
    let named = lab.states_named();
    let (lat_name, tor_name) =
        if named { (lat.as_str(), tor.as_str()) } else { ("starting", "starting") };
    ui.label(RichText::new(format!("STATE: {lat_name}")).size(22.0).strong());
    ui.label(
        RichText::new(format!("bit: {tor_name}"))
            .size(18.0)
            .strong()
            .color(colors::text(colors::BIT, dark)),
    );
    let m = *lab.metrics();
    let now = lab.latest();
    let (force, torque) = (units.force(), units.torque());
    // No fan without contact; no side of a low side that a vertical well does not have.
    let fan = if m.contact_fraction <= 0.0 {
        "— (no contact)".to_owned()
    } else if lab.params().alpha_deg < downhole_model::LOW_SIDE_MIN_INCLINATION_DEG {
        format!("{:.0}°", m.fan_span_deg)
    } else {
        format!(
            "{:.0}° · {}",
            m.fan_span_deg,
            crate::views::downhole_view::side_of_low_side(m.fan_center_deg)
        )
    };
    egui::Grid::new("metrics").num_columns(2).spacing([16.0, 2.0]).show(ui, |ui| {
        let rows: [(&str, String, &str); 9] = [
            (
                "contact",
                format!("{:.0} %", 100.0 * m.contact_fraction),
                "share of the last 5 s on the wall",
            ),
            (
                "fan",
                fan,
                "2nd–98th percentile span of the wall points touched in the last 5 s, and where \
                 their median is: degrees right or left of the low side, looking downhole",
            ),
            (
                "roll",
                format!("{:.2}", m.roll_fraction),
                "share of contact time rolling without slip",
            ),
            ("SSI", format!("{:.2}", m.ssi), "stick-slip index of the bit speed"),
            (
                "whirl",
                format!("{:+.2} per turn", m.whirl_ratio),
                "whirl revolutions of the centre per spin revolution of the collar, + with the \
                 spin (1: synchronous forward whirl; rolling backward whirl about -R/clearance); \
                 off the wall counted round the centre's mean position, on it round the hole",
            ),
            (
                "orbit",
                format!("{:.0} %", 100.0 * m.orbit_mean),
                "mean distance of the centre from its mean position, in % of the clearance",
            ),
            (
                "bit stuck",
                format!("{:.0} %", 100.0 * m.bit_stick_fraction),
                "share of time the bit is stopped",
            ),
            (
                "wall force",
                format!("{:.2} {}", force.show(now.normal_force), force.unit),
                "normal force of the wall on the collar, now",
            ),
            (
                "string torque",
                format!("{:.2} {}", torque.show(now.string_torque), torque.unit),
                "torque in the drill pipe, now",
            ),
        ];
        for (k, v, tip) in rows {
            ui.label(k).on_hover_text(tip);
            ui.label(RichText::new(v).monospace());
            ui.end_row();
        }
    });
    let (phase, meaning) = teaching::phase(lab.phase(), m.lateral_state());
    ui.label(
        RichText::new(format!(
            "metrics over the last {METRICS_WINDOW_S} s · now: {phase} ({meaning})"
        ))
        .small(),
    );
    let model = lab.sim().model();
    let context = teaching::Context {
        metrics: &m,
        params: &model.params,
        derived: &model.derived,
        static_bit_torque: model.bit.static_torque(),
        critical: lab.critical_speed(),
        critical_stiff: lab.critical_speed_with(downhole_model::DriveTuning::Stiff),
        tuning: downhole_model::DriveTuning::of_for(&model.params, lab.well()),
        units,
    };
    ui.add_space(4.0);
    if !named {
        ui.label(format!(
            "The states are named from the last {METRICS_WINDOW_S} s of motion: {:.1} s \
             recorded so far. They appear after {STATES_NAMED_AFTER_S} s.",
            lab.window_covered_s()
        ));
        return;
    }
    ui.label(teaching::lateral(lat, &context));
    ui.add_space(2.0);
    ui.label(teaching::torsional(tor, &context));
}
