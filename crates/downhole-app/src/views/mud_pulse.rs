//! The downhole vibration readout as the rig floor receives it: the mud-pulse frames that
//! have arrived (the model's [`downhole_model::MudPulse`]), newest first, with their levels,
//! and when the next one is due. The values are the model's; this only lays them out.

use downhole_model::{Severity, TelemetryFrame};
use egui::{Color32, RichText, Ui};

use crate::colors;
use crate::lab::Lab;

/// Frames listed.
const ROWS: usize = 4;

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

/// The stick-slip column of a frame.
fn stick_slip_text(f: &TelemetryFrame) -> String {
    match f.stick_slip_level {
        Some(l) => format!("{} ({:.2})", l.as_str().to_uppercase(), f.stick_slip_severity),
        None => "bit not turning".to_owned(),
    }
}

/// The lateral column of a frame.
fn lateral_text(f: &TelemetryFrame) -> String {
    format!("{} ({:.2} g)", f.lateral_level.as_str().to_uppercase(), f.lateral_accel_rms_g)
}

/// The whirl column of a frame.
fn whirl_text(f: &TelemetryFrame) -> String {
    f.whirl_ratio.map_or_else(|| "—".to_owned(), |r| format!("{r:+.2}"))
}

/// Draw the readout of `lab`'s telemetry.
pub fn mud_pulse_readout(ui: &mut Ui, lab: &Lab, dark: bool) {
    let tool = lab.telemetry();
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Downhole vibration (mud-pulse telemetry)").strong());
        let note = match tool.next_arrival_s() {
            Some(t) if t > lab.time() => format!("next frame in {:.0} s", t - lab.time()),
            _ => String::new(),
        };
        ui.label(RichText::new(note).small().weak());
    });
    ui.label(
        RichText::new(format!(
            "each frame sums up {:.0} s downhole and reaches the surface {:.0} s after it ends",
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
    egui::Grid::new("mud_pulse").num_columns(4).striped(true).spacing([14.0, 3.0]).show(ui, |ui| {
        for h in ["measured", "stick-slip (severity)", "lateral (RMS accel.)", "whirl ratio"] {
            ui.label(RichText::new(h).small().strong());
        }
        ui.end_row();
        for f in tool.arrived().rev().take(ROWS) {
            ui.label(
                RichText::new(format!("{:.0}–{:.0} s", f.measured_from_s, f.measured_to_s))
                    .monospace(),
            );
            ui.label(
                RichText::new(stick_slip_text(f))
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
    ui.label(
        RichText::new(
            "stick-slip: HIGH the bit stopped, MEDIUM its speed swung ±20 % or more, LOW \
             steady · lateral: LOW under 0.3 g, HIGH from 2 g · whirl ratio: turns of the \
             collar's centre round the hole per turn of the collar (+1 forward whirl, about −3 \
             rolling backward whirl), sent when the lateral level is not low",
        )
        .small()
        .weak(),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_texts_quote_the_frame() {
        let f = TelemetryFrame {
            measured_from_s: 10.0,
            measured_to_s: 20.0,
            arrives_at_s: 24.0,
            mean_bit_speed: 6.0,
            min_bit_speed: 0.0,
            max_bit_speed: 14.0,
            stick_slip_severity: 1.17,
            stick_slip_level: Some(Severity::High),
            lateral_accel_rms_g: 17.04,
            lateral_level: Severity::High,
            whirl_ratio: Some(-2.97),
        };
        assert_eq!(stick_slip_text(&f), "HIGH (1.17)");
        assert_eq!(lateral_text(&f), "HIGH (17.04 g)");
        assert_eq!(whirl_text(&f), "-2.97");
        let still = TelemetryFrame { stick_slip_level: None, whirl_ratio: None, ..f };
        assert_eq!(stick_slip_text(&still), "bit not turning");
        assert_eq!(whirl_text(&still), "—");
    }
}
