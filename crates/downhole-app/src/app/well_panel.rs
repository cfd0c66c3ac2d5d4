//! The Well section of the control panel: the well and string in a driller's words (depth,
//! drill pipe, BHA length, collars, bit, mud) in the display units, from the tables of
//! standard sizes or any value; what the string does with them (its torsional period, the
//! critical speed, the lateral frequency); opening and saving the case as a file. The
//! formulas are the model's (`downhole_model::Well`, MODEL.md section 9).

use downhole_model::{
    BIT_SIZES, COLLAR_SIZES, CriticalSpeed, DRILL_PIPE_SIZES, Params, TubeSize, bit_size,
    torsional_period_s, tube_size, well_spec,
};
use egui::{ComboBox, DragValue, RichText, Slider, Ui};

use crate::app::action::Action;
use crate::app::screen::Screen;
use crate::colors;
use crate::lab::StringCase;
use crate::units::{Conv, Units};

/// The case in a driller's words: "3 220 m, horizontal, 5 in pipe, 6½ in collars, 8½ in
/// hole" (a string set by hand says so instead of the pipe).
pub fn case_description(p: &Params, string: &StringCase, units: Units) -> String {
    let depth = units.depth();
    let w = string.shown_well();
    let well = match string {
        StringCase::Custom => "custom string".to_owned(),
        _ => format!(
            "{} {}, {} pipe",
            thousands(depth.show(w.depth_m)),
            depth.unit,
            tube_size(&DRILL_PIPE_SIZES, w.pipe_od_m, w.pipe_id_m)
                .map_or_else(|| size_text(units, w.pipe_od_m), |s| format!("{} in", s.od_in))
        ),
    };
    let angle = match p.alpha_deg {
        0.0 => "vertical".to_owned(),
        90.0 => "horizontal".to_owned(),
        a => format!("{a:.0}° inclination"),
    };
    let collars = tube_size(&COLLAR_SIZES, p.collar_od, p.collar_id)
        .map_or_else(|| size_text(units, p.collar_od), |s| format!("{} in", s.od_in));
    let hole = bit_size(p.hole_d)
        .map_or_else(|| size_text(units, p.hole_d), |b| format!("{} in", b.name_in));
    match string {
        StringCase::Custom => format!("{well}, {angle}, {collars} collars, {hole} hole"),
        _ => {
            let (depth_part, pipe_part) = well.split_once(", ").unwrap_or((&well, ""));
            format!("{depth_part}, {angle}, {pipe_part}, {collars} collars, {hole} hole")
        }
    }
}

/// A whole number with thin-space thousands, as the screen writes depths: 3 220.
fn thousands(v: f64) -> String {
    let n = v.round() as i64;
    let digits = n.abs().to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    if n < 0 { format!("-{out}") } else { out }
}

/// A diameter that is not a standard size, in the small-length unit: "127.0 mm".
fn size_text(units: Units, d_m: f64) -> String {
    let c = units.small_length();
    format!("{:.*} {}", units.small_length_decimals(), c.show(d_m), c.unit)
}

/// A tube's entry in a size menu: "5 in, 19.50 lb/ft" or "6½ × 2 13/16 in".
fn tube_label(s: &TubeSize, collar: bool) -> String {
    if collar {
        format!("{} × {} in", s.od_in, s.grade)
    } else {
        format!("{} in, {}", s.od_in, s.grade)
    }
}

/// A value in display units edited in place: returns the new model value when changed.
fn drag_in(
    ui: &mut Ui,
    v_model: f64,
    conv: Conv,
    range: (f64, f64),
    decimals: usize,
) -> Option<f64> {
    let mut v = conv.show(v_model);
    let (lo, hi) = (conv.show(range.0), conv.show(range.1));
    let r = ui.add(
        DragValue::new(&mut v)
            .range(lo..=hi)
            .speed((hi - lo) / 400.0)
            .fixed_decimals(decimals)
            .suffix(format!(" {}", conv.unit)),
    );
    r.changed().then(|| conv.back(v))
}

/// Draw the Well section; returns what was asked for.
pub fn well_section(ui: &mut Ui, s: &Screen<'_>) -> Vec<Action> {
    let mut actions = Vec::new();
    let (lab, units, errors) = (s.lab, s.settings.units, &s.session.param_errors);
    let p = lab.params();
    let string = lab.string();
    let w = string.shown_well();
    // The case in words is always on screen; the header opens the controls.
    ui.label(RichText::new(case_description(p, &string, units)).small());
    egui::CollapsingHeader::new("Well and string").id_salt("well").show(ui, |ui| {
        let (depth, small) = (units.depth(), units.small_length());
        let small_dp = units.small_length_decimals();
        // Depth: a slider over the table's range, in m or ft.
        if let Some(spec) = well_spec("depth_m") {
            let mut d = w.depth_m;
            let slider = Slider::new(&mut d, spec.min..=spec.max)
                .text("Depth")
                .step_by(10.0 / depth.factor)
                .custom_formatter(move |v, _| {
                    format!("{} {}", thousands(depth.show(v)), depth.unit)
                })
                .custom_parser(move |t| {
                    let t = t.replace([' ', ','], "");
                    t.trim_end_matches(depth.unit).parse::<f64>().ok().map(|v| depth.back(v))
                });
            let r = ui
                .add(slider)
                .on_hover_text("Measured depth of the bit: the drill pipe is this less the BHA");
            if r.changed() {
                actions.push(Action::SetWellKey("depth_m", d));
            }
        }
        // Drill pipe: the table, or any OD and bore.
        ui.horizontal_wrapped(|ui| {
            let current = tube_size(&DRILL_PIPE_SIZES, w.pipe_od_m, w.pipe_id_m);
            let shown = current.map_or_else(|| "custom".to_owned(), |c| tube_label(c, false));
            ComboBox::from_label("Drill pipe").selected_text(shown).show_ui(ui, |ui| {
                for size in &DRILL_PIPE_SIZES {
                    let r = ui.selectable_label(current == Some(size), tube_label(size, false));
                    if r.clicked() {
                        actions.push(Action::SetPipe(size.od_m, size.id_m));
                    }
                }
            });
        });
        ui.horizontal_wrapped(|ui| {
            let (od, id) = (w.pipe_od_m, w.pipe_id_m);
            let range = |k: &str| well_spec(k).map_or((0.02, 0.2), |s| (s.min, s.max));
            ui.label("OD × bore").on_hover_text("The pipe's outer diameter and bore: any value");
            if let Some(v) = drag_in(ui, od, small, range("pipe_od_m"), small_dp) {
                actions.push(Action::SetPipe(v, id));
            }
            if let Some(v) = drag_in(ui, id, small, range("pipe_id_m"), small_dp) {
                actions.push(Action::SetPipe(od, v));
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("BHA length").on_hover_text("Length of the collars above the bit");
            let bha = well_spec("bha_length_m").map_or((10.0, 1000.0), |s| (s.min, s.max));
            if let Some(v) = drag_in(ui, w.bha_length_m, depth, bha, 0) {
                actions.push(Action::SetWellKey("bha_length_m", v));
            }
        });
        // Collars and bit: parameters of the span, from their tables.
        ui.horizontal_wrapped(|ui| {
            let current = tube_size(&COLLAR_SIZES, p.collar_od, p.collar_id);
            let shown = current.map_or_else(
                || {
                    format!(
                        "custom ({} × {})",
                        size_text(units, p.collar_od),
                        size_text(units, p.collar_id)
                    )
                },
                |c| tube_label(c, true),
            );
            ComboBox::from_label("Collars").selected_text(shown).show_ui(ui, |ui| {
                for size in &COLLAR_SIZES {
                    if ui.selectable_label(current == Some(size), tube_label(size, true)).clicked()
                    {
                        actions.push(Action::SetCollars(size.od_m, size.id_m));
                    }
                }
            });
        });
        ui.horizontal_wrapped(|ui| {
            let current = bit_size(p.hole_d);
            let shown = current.map_or_else(
                || format!("custom ({})", size_text(units, p.hole_d)),
                |b| format!("{} in", b.name_in),
            );
            ComboBox::from_label("Bit").selected_text(shown).show_ui(ui, |ui| {
                for b in &BIT_SIZES {
                    if ui
                        .selectable_label(current == Some(b), format!("{} in", b.name_in))
                        .clicked()
                    {
                        actions.push(Action::SetBit(b.d_m));
                    }
                }
            });
            ui.label("Mud").on_hover_text("Mud density");
            let mud = units.mud_density();
            let rho = downhole_model::spec("rho_mud").map_or((0.0, 2500.0), |s| (s.min, s.max));
            if let Some(v) = drag_in(ui, p.rho_mud, mud, rho, 2) {
                actions.push(Action::SetParam("rho_mud", v));
            }
        });
        for key in
            ["depth_m", "pipe_od_m", "pipe_id_m", "bha_length_m", "collar_od", "hole_d", "rho_mud"]
        {
            if let Some(e) = errors.get(key) {
                ui.colored_label(colors::WALL, e);
            }
        }
        string_readout(ui, s, &string);
        ui.horizontal_wrapped(|ui| {
            let open = ui.button("Open case…").on_hover_text(
                "Open a case file (.toml or .json, as `downhole run --scenario` takes), or drop \
                 one on the window",
            );
            if open.clicked() {
                actions.push(Action::OpenCaseFile);
            }
            let save = ui.button("Save case").on_hover_text(
                "Save the parameters and the well as a case file: `downhole run --scenario` runs \
                 it unchanged",
            );
            if save.clicked() {
                actions.push(Action::SaveCase);
            }
        });
    });
    actions
}

/// What the string does: its torsional period, the critical speed (and why depth hardly
/// moves it here), the lateral frequency; "custom string" when set by hand.
fn string_readout(ui: &mut Ui, s: &Screen<'_>, string: &StringCase) {
    let (lab, units) = (s.lab, s.settings.units);
    let p = lab.params();
    if *string == StringCase::Custom {
        ui.colored_label(
            colors::WALL,
            "custom string: k_tors and j_bha were set by hand (Advanced parameters); a change \
             of depth or pipe starts again from the default well",
        );
    }
    let (k, j) = (units.param("N m/rad"), units.param("kg m2"));
    let from = if *string == StringCase::Custom { "set by hand" } else { "from the well" };
    ui.label(
        RichText::new(format!(
            "string {from}: k_tors {:.1} {} · j_bha {:.1} {}",
            k.show(p.k_tors),
            k.unit,
            j.show(p.j_bha),
            j.unit
        ))
        .small(),
    )
    .on_hover_text(
        "The model's torsional stiffness and inertia of the string (MODEL.md section 9)",
    );
    let lateral_hz = lab.sim().model().derived.lateral_frequency() / core::f64::consts::TAU;
    let critical = match lab.critical_speed() {
        CriticalSpeed::Rpm(r) => format!("{r:.0} rpm"),
        CriticalSpeed::Never => "none (every speed is stable)".to_owned(),
        CriticalSpeed::AboveRange => "above 300 rpm".to_owned(),
    };
    ui.label(RichText::new(format!("torsional period {:.2} s (stick-slip's swing)", torsional_period_s(p))).small())
        .on_hover_text("The string's first torsional period with the top drive held, 2π √(j_bha / k_tors): a deeper well swings more slowly");
    ui.label(
        RichText::new(format!(
            "critical speed {critical}: hardly changes with depth in this model"
        ))
        .small(),
    )
    .on_hover_text(
        "Steady drilling is stable above it. In this model it is set by the bit law and the \
             damping, not the string's length (c_visc does not grow with depth); a deeper \
             well's stick-slip started from rest survives to a higher rpm all the same.",
    );
    ui.label(RichText::new(format!("lateral natural frequency {lateral_hz:.2} Hz ({:.0} rpm)", lateral_hz * 60.0)).small())
        .on_hover_text("The span between stabilisers off the wall: spinning near it, the unbalance throws the collar into whirl");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_preset_reads_as_a_well_case() {
        let p = downhole_model::preset("horizontal").unwrap().params();
        assert_eq!(
            case_description(&p, &StringCase::Presets, Units::Si),
            "3 220 m, horizontal, 5 in pipe, 6½ in collars, 8½ in hole"
        );
        assert_eq!(
            case_description(&p, &StringCase::Presets, Units::Field),
            "10 564 ft, horizontal, 5 in pipe, 6½ in collars, 8½ in hole"
        );
        let custom =
            case_description(&Params { alpha_deg: 60.0, ..p }, &StringCase::Custom, Units::Si);
        assert_eq!(custom, "custom string, 60° inclination, 6½ in collars, 8½ in hole");
    }
}
