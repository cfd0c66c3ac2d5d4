//! The downhole vibration readout as the rig floor receives it: the mud-pulse frames that
//! have arrived (the model's [`downhole_model::MudPulse`]), newest first, with their levels,
//! the frames measured during a start-up marked, and when the next one is due; or, on a rig
//! without vibration MWD (the harder level), only the note that nothing downhole arrives.
//! The values are the model's; this only lays them out. No legend here turns a number into
//! a dysfunction's name: the crew quiz asks exactly that, and the lab view and the lessons
//! teach it.

use downhole_model::{
    DRILLING_STARTUP_S, LATERAL_HIGH_G, LATERAL_MEDIUM_G, SSI_SMOOTH, Severity, TelemetryFrame,
};
use egui::{Color32, RichText, Ui};

use crate::colors;
use crate::lab::Lab;
use crate::units::{Conv, Units};
use downhole_settings::url::Mwd;

/// Frames listed.
const ROWS: usize = 4;

/// The title of the readout, and of the note in its place without vibration MWD.
pub const TITLE: &str = "Downhole vibration (mud-pulse telemetry)";
/// The note in place of the readout on a rig without vibration MWD.
pub const NO_MWD: &str = "No vibration MWD on this rig";

/// The colour of a level.
fn level_colour(level: Option<Severity>, dark: bool) -> Color32 {
    let c = match level {
        Some(Severity::Low) => colors::LATERAL,
        Some(Severity::Medium) => colors::NOTICE,
        Some(Severity::High) => colors::WALL,
        None => colors::TOP_DRIVE,
    };
    colors::text(c, dark)
}

/// The measured column of a frame: its time span.
fn measured_text(f: &TelemetryFrame) -> String {
    format!("{:.0}–{:.0} s", f.measured_from_s, f.measured_to_s)
}

/// The mark of a frame measured during a start-up.
fn startup_text(f: &TelemetryFrame) -> Option<&'static str> {
    f.startup.then_some("start-up")
}

/// `v` to whole units, without the sign of a negative zero (a bit at rest reads "0", not
/// "-0").
fn whole(v: f64) -> f64 {
    v.round() + 0.0
}

/// The downhole rpm column of a frame: its lowest and highest bit speed, in `speed` units.
fn downhole_rpm_text(f: &TelemetryFrame, speed: Conv) -> String {
    let (lo, hi) = (whole(speed.show(f.min_bit_speed)), whole(speed.show(f.max_bit_speed)));
    format!("{lo:.0}–{hi:.0} {}", speed.unit)
}

/// The stick-slip column of a frame: the level, the peak-to-peak downhole speed and the
/// stick-slip index.
fn stick_slip_text(f: &TelemetryFrame, speed: Conv) -> String {
    match f.stick_slip_level {
        Some(l) => format!(
            "{} {:.0} {} p-p · SSI {:.2}",
            l.as_str().to_uppercase(),
            speed.show(f.bit_speed_peak_to_peak()),
            speed.unit,
            f.stick_slip_index
        ),
        None => "bit not turning".to_owned(),
    }
}

/// The lateral column of a frame.
fn lateral_text(f: &TelemetryFrame) -> String {
    format!("{} {:.2} g", f.lateral_level.as_str().to_uppercase(), f.lateral_accel_rms_g)
}

/// The whirl column of a frame.
fn whirl_text(f: &TelemetryFrame) -> String {
    f.whirl_ratio.map_or_else(|| "—".to_owned(), |r| format!("{r:+.2}"))
}

/// What the start-up mark means (its hover text and the legend's last line).
fn startup_meaning() -> String {
    format!(
        "start-up: the frame overlaps the first {:.0} s after the rotary started turning or \
         the bit tagged bottom; it is not drilling data",
        DRILLING_STARTUP_S
    )
}

/// What each column means and the levels' rules, one line each: definitions only, no
/// reading of a number as a dysfunction.
fn legend() -> [String; 3] {
    [
        format!(
            "downhole rpm: lowest–highest bit speed over the frame · stick-slip: peak-to-peak \
             downhole rpm (p-p = highest − lowest) and SSI = (max − min) / (2 · mean); HIGH \
             the bit stopped, MEDIUM it did not and SSI ≥ {SSI_SMOOTH:.2}, LOW otherwise"
        ),
        format!(
            "lateral: RMS lateral acceleration of the collar, LOW under {LATERAL_MEDIUM_G} g, \
             MEDIUM to {LATERAL_HIGH_G} g, HIGH from {LATERAL_HIGH_G} g · whirl ratio: turns \
             of the collar's centre (on the wall round the hole, off it round its mean \
             position) ÷ turns of the collar, + with the rotation, sent when the lateral \
             level is not LOW"
        ),
        startup_meaning(),
    ]
}

/// Draw the readout of `lab`'s telemetry as a rig with `mwd` receives it, speeds in
/// `units`.
pub fn mud_pulse_readout(ui: &mut Ui, lab: &Lab, units: Units, dark: bool, mwd: Mwd) {
    if mwd == Mwd::NoVibration {
        ui.label(RichText::new(NO_MWD).strong());
        ui.label(
            RichText::new(
                "nothing measured downhole reaches the surface: read the surface torque, the \
                 rotary speed and the WOB",
            )
            .small()
            .weak(),
        );
        return;
    }
    let tool = lab.telemetry();
    let speed = units.rotary_speed();
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(TITLE).strong());
        let note = match tool.next_arrival_s() {
            Some(t) if t > lab.time() => format!("next frame in {:.0} s", t - lab.time()),
            _ => String::new(),
        };
        ui.label(RichText::new(note).small().weak());
    });
    ui.label(
        RichText::new(format!(
            "a frame every {:.0} s: each sums up {:.0} s downhole and reaches the surface {:.0} \
             s after it ends",
            tool.frame_s(),
            tool.frame_s(),
            tool.delay_s()
        ))
        .small()
        .weak(),
    );
    if tool.latest().is_none() {
        ui.label("no frame has arrived yet");
        return;
    }
    egui::Grid::new("mud_pulse").num_columns(5).striped(true).spacing([14.0, 3.0]).show(ui, |ui| {
        for h in ["measured", "downhole rpm", "stick-slip", "lateral (RMS)", "whirl ratio"] {
            ui.label(RichText::new(h).small().strong());
        }
        ui.end_row();
        for f in tool.arrived().rev().take(ROWS) {
            ui.horizontal(|ui| {
                ui.label(RichText::new(measured_text(f)).monospace());
                if let Some(mark) = startup_text(f) {
                    ui.label(
                        RichText::new(mark)
                            .monospace()
                            .strong()
                            .color(colors::text(colors::NOTICE, dark)),
                    )
                    .on_hover_text(startup_meaning());
                }
            });
            ui.label(RichText::new(downhole_rpm_text(f, speed)).monospace());
            ui.label(
                RichText::new(stick_slip_text(f, speed))
                    .monospace()
                    .strong()
                    .color(level_colour(f.stick_slip_level, dark)),
            );
            ui.label(
                RichText::new(lateral_text(f))
                    .monospace()
                    .strong()
                    .color(level_colour(Some(f.lateral_level), dark)),
            );
            ui.label(RichText::new(whirl_text(f)).monospace());
            ui.end_row();
        }
    });
    for line in legend() {
        ui.label(RichText::new(line).small().weak());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use downhole_model::Dysfunction;

    fn frame() -> TelemetryFrame {
        TelemetryFrame {
            measured_from_s: 20.0,
            measured_to_s: 40.0,
            arrives_at_s: 44.0,
            mean_bit_speed: 6.0,
            min_bit_speed: 0.0,
            max_bit_speed: 14.0,
            stick_slip_index: 1.17,
            stick_slip_level: Some(Severity::High),
            lateral_accel_rms_g: 17.04,
            lateral_level: Severity::High,
            whirl_ratio: Some(-2.97),
            startup: true,
        }
    }

    #[test]
    fn the_texts_quote_the_frame() {
        let f = frame();
        let rpm = Units::Field.rotary_speed();
        assert_eq!(measured_text(&f), "20–40 s");
        assert_eq!(startup_text(&f), Some("start-up"));
        assert_eq!(downhole_rpm_text(&f, rpm), "0–134 rpm");
        assert_eq!(stick_slip_text(&f, rpm), "HIGH 134 rpm p-p · SSI 1.17");
        assert_eq!(lateral_text(&f), "HIGH 17.04 g");
        assert_eq!(whirl_text(&f), "-2.97");
        let still = TelemetryFrame {
            stick_slip_level: None,
            whirl_ratio: None,
            startup: false,
            min_bit_speed: -1e-4,
            max_bit_speed: 0.0,
            ..f
        };
        assert_eq!(downhole_rpm_text(&still, rpm), "0–0 rpm", "no '-0'");
        assert_eq!(stick_slip_text(&still, rpm), "bit not turning");
        assert_eq!(whirl_text(&still), "—");
        assert_eq!(startup_text(&still), None);
    }

    /// Invariant: the quiz asks the trainee to name the dysfunction from this readout, so no
    /// line of it names one (nor a whirl's direction). "Stick-slip" is the exception: it is
    /// the name of the measurement on a rig's display (the stick-slip index, PLAYBOOK.md).
    #[test]
    fn the_legend_names_no_dysfunction() {
        let lines = legend().join("\n").to_lowercase();
        for d in Dysfunction::ALL {
            if matches!(d, Dysfunction::None | Dysfunction::StickSlip) {
                continue;
            }
            assert!(!lines.contains(d.as_str()), "the legend names {}: {lines}", d.as_str());
        }
        for word in ["forward", "backward", "rolling", "tumbling", "oscillation"] {
            assert!(!lines.contains(word), "{word}: {lines}");
        }
        assert!(lines.contains("ssi = (max − min) / (2 · mean)"), "{lines}");
        assert!(lines.contains("start-up"), "{lines}");
    }
}
