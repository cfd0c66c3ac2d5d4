//! The control panel: the three operation sliders (ranges from the model's parameter table)
//! with the hole geometry, the well ([`crate::app::well_panel`]), the metrics readout ([`crate::app::readout`]), the view options
//! and the advanced parameters ([`crate::app::advanced`]).

use downhole_model::{CriticalSpeed, DriveTuning, Start, spec};
use egui::{RichText, Slider, Ui};

use crate::app::action::Action;
use crate::app::advanced::advanced;
use crate::app::lesson_panel::lesson_panel;
use crate::app::readout::metrics_readout;
use crate::app::screen::Screen;
use crate::app::well_panel::well_section;
use crate::colors;
use crate::views::CrossOptions;

/// How an operation slider shows its value.
#[derive(Clone, Copy, Debug)]
enum Shown {
    /// In the model's unit, with this suffix.
    Suffix(&'static str),
    /// In the display units (SI or Field), with the unit.
    InDisplayUnits,
}

/// The operation sliders: parameter, label, hover text, how the value is shown.
const OPERATION_SLIDERS: [(&str, &str, &str, Shown); 3] = [
    (
        "alpha_deg",
        "Inclination",
        "Well inclination: 0 vertical, 90 horizontal",
        Shown::Suffix(" °"),
    ),
    ("wob_kn", "WOB", "Weight on bit", Shown::InDisplayUnits),
    ("rpm", "Rotary speed", "Top-drive speed set point", Shown::Suffix(" rpm")),
];

/// Draw the control panel; returns what was asked for.
pub fn controls(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let d = s.settings;
    ui.add_space(4.0);
    // The sliders take what the value box and the label ("Rotary speed") leave, so
    // nothing is clipped in a narrower panel or at the projector's zoom.
    ui.spacing_mut().slider_width = (ui.available_width() - 200.0).clamp(90.0, 150.0);
    if !s.ui.touch {
        // Wide screens: the lesson heads the control panel (narrow ones show it first).
        actions.extend(lesson(ui, s));
    }
    actions.extend(operation_sliders(ui, s, &["alpha_deg", "wob_kn", "rpm"]));
    actions.extend(drive_and_start(ui, s));
    actions.extend(well_section(ui, s));
    ui.separator();
    metrics_readout(ui, s.lab, d.units, d.dark);
    ui.separator();
    actions.extend(view_options(ui, &d.cross));
    actions.extend(advanced(ui, s.lab.params(), d.units, &s.session.param_errors));
    ui.add_space(8.0);
    ui.label(RichText::new("Space: play/pause · R: reset").small().weak());
    actions
}

/// The driller's controls: WOB, rotary speed and the top drive (what the rig floor can
/// change; the inclination is the well's).
pub fn driller_controls(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    ui.spacing_mut().slider_width = (ui.available_width() - 200.0).clamp(90.0, 150.0);
    let mut actions = operation_sliders(ui, s, &["wob_kn", "rpm"]);
    actions.extend(drive_and_start(ui, s));
    actions
}

/// The lesson panel, when a lesson is being taken.
pub fn lesson(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    match (s.lesson.run(), s.lesson_vars) {
        (Some(run), Some(vars)) => {
            let a = lesson_panel(ui, run, vars, s.lesson, s.settings.dark);
            ui.add_space(6.0);
            a.into_iter().map(Action::Lesson).collect()
        }
        _ => Vec::new(),
    }
}

/// The operation sliders named in `which` (of inclination, WOB and rotary speed) over the
/// model's allowed ranges, the hole geometry line, and the errors of these parameters.
fn operation_sliders(ui: &mut Ui, s: &Screen<'_>, which: &[&str]) -> Vec<Action> {
    let (lab, units, errors) = (s.lab, s.settings.units, &s.session.param_errors);
    let mut actions = Vec::new();
    let p = lab.params();
    for (name, label, hover, shown) in OPERATION_SLIDERS {
        let Some(param) = spec(name).filter(|_| which.contains(&name)) else { continue };
        let mut v = param.get(p);
        let slider = Slider::new(&mut v, param.min..=param.max).text(label).step_by(1.0);
        let slider = match shown {
            Shown::Suffix(suffix) => slider.suffix(suffix),
            Shown::InDisplayUnits => {
                let conv = units.param(param.unit);
                slider
                    .custom_formatter(move |v, _| format!("{:.1} {}", conv.show(v), conv.unit))
                    .custom_parser(move |t| {
                        t.trim()
                            .trim_end_matches(conv.unit)
                            .trim()
                            .parse::<f64>()
                            .ok()
                            .map(|v| conv.back(v))
                    })
            }
        };
        if ui.add(slider).on_hover_text(hover).changed() {
            actions.push(Action::SetParam(param.name, v));
        }
    }
    let d = lab.sim().model().derived;
    let len = units.small_length();
    let digits = units.small_length_decimals();
    ui.label(
        RichText::new(format!(
            "hole {:.*} {u} · collar {:.*} {u} · clearance {:.*} {u}",
            digits,
            len.show(2.0 * d.hole_r),
            digits,
            len.show(2.0 * d.collar_r),
            digits,
            len.show(d.clearance),
            u = len.unit
        ))
        .small(),
    );
    if let Some(warning) = crate::teaching::near_buckling(lab.params(), &d, units) {
        ui.colored_label(colors::WALL, warning);
    }
    for (name, ..) in OPERATION_SLIDERS {
        if let Some(e) = errors.get(name) {
            ui.colored_label(colors::WALL, e);
        }
    }
    actions
}

/// The top drive's tuning (stiff or soft torque) with the critical speed of each, and where a
/// reset starts the run (rest or steady drilling).
fn drive_and_start(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let lab = s.lab;
    let mut actions = Vec::new();
    let tuning = DriveTuning::of_for(lab.params(), lab.well());
    ui.horizontal_wrapped(|ui| {
        ui.label("Top drive:");
        for t in DriveTuning::ALL {
            let hover = match t {
                DriveTuning::Stiff => {
                    "Holds the speed stiffly (kp 5000, ki 1000): reflects the \
                                       torsional waves back down the string"
                }
                DriveTuning::SoftTorque => {
                    "Tuned to absorb the torsional waves (kp = the pipe's \
                                            impedance, ki cancelling the drive's inertia at the \
                                            stick-slip frequency)"
                }
            };
            if ui.selectable_label(tuning == Some(t), t.label()).on_hover_text(hover).clicked() {
                actions.push(Action::SetDrive(t));
            }
        }
    });
    let line = |c: CriticalSpeed| match c {
        CriticalSpeed::Rpm(r) => format!("{r:.0} rpm"),
        CriticalSpeed::Never => "every speed".to_owned(),
        CriticalSpeed::AboveRange => "no speed up to 300 rpm".to_owned(),
    };
    let text = match tuning {
        Some(t) => {
            let other = match t {
                DriveTuning::Stiff => DriveTuning::SoftTorque,
                DriveTuning::SoftTorque => DriveTuning::Stiff,
            };
            format!(
                "steady drilling stable above {} ({}: {})",
                line(lab.critical_speed()),
                other.label(),
                line(lab.critical_speed_with(other))
            )
        }
        None => format!("steady drilling stable above {}", line(lab.critical_speed())),
    };
    ui.label(RichText::new(text).small()).on_hover_text(
        "The critical speed at this WOB (linear stability of steady drilling): below it any \
         disturbance grows into bit stick-slip. Above it steady drilling survives, but a run \
         that starts from rest can still stick-slip (hysteresis).",
    );
    ui.horizontal_wrapped(|ui| {
        ui.label("Reset to:");
        for (st, label) in [(Start::Rest, "rest"), (Start::SteadyDrilling, "steady drilling")] {
            let hover = match st {
                Start::Rest => "Start centred and at rest, as a bit going on bottom",
                Start::SteadyDrilling => {
                    "Start in steady drilling: the pipe already twisted, \
                                          the bit at the set speed"
                }
            };
            if ui.selectable_label(lab.start() == st, label).on_hover_text(hover).clicked() {
                actions.push(Action::SetStart(st));
            }
        }
    });
    actions
}

/// The cross-section's clearance exaggeration and wall-wear bars.
fn view_options(ui: &mut Ui, cross: &CrossOptions) -> Vec<Action> {
    let mut actions = Vec::new();
    ui.horizontal_wrapped(|ui| {
        ui.label("clearance ×");
        let mut e = cross.exaggeration;
        let r = ui
            .add(Slider::new(&mut e, 1.0..=3.0).step_by(0.5).fixed_decimals(1))
            .on_hover_text("Exaggerate the clearance so small motions show (1 = to scale)");
        if r.changed() {
            actions.push(Action::SetExaggeration(e));
        }
        let mut wear = cross.show_wear;
        if ui.checkbox(&mut wear, "wall wear").changed() {
            actions.push(Action::SetShowWear(wear));
        }
        if ui.small_button("reset wear").clicked() {
            actions.push(Action::ResetWear);
        }
    });
    actions
}
