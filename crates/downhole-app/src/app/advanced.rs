//! The advanced parameters: every parameter of the model's table, by group, in the display
//! units, with its meaning, its allowed range and its last error; and "All to defaults".

use std::collections::BTreeMap;

use downhole_model::{PARAM_SPECS, ParamGroup, Params};
use egui::Ui;

use crate::app::action::Action;
use crate::colors;
use crate::units::Units;

/// The groups, in the order shown.
const GROUPS: [ParamGroup; 7] = [
    ParamGroup::Operation,
    ParamGroup::Geometry,
    ParamGroup::Fluid,
    ParamGroup::Wall,
    ParamGroup::Torsion,
    ParamGroup::Bit,
    ParamGroup::Numerics,
];

/// Draw the advanced parameters of `params` in `units`, with `errors` per parameter;
/// returns what was asked for.
pub fn advanced(
    ui: &mut Ui,
    params: &Params,
    units: Units,
    errors: &BTreeMap<&'static str, String>,
) -> Vec<Action> {
    let mut actions = Vec::new();
    egui::CollapsingHeader::new("Advanced parameters").default_open(false).show(ui, |ui| {
        if ui.button("All to defaults").clicked() {
            actions.push(Action::AllParamsToDefaults);
        }
        for g in GROUPS {
            egui::CollapsingHeader::new(g.title()).id_salt(g.title()).show(ui, |ui| {
                egui::Grid::new(g.title()).num_columns(3).show(ui, |ui| {
                    for s in PARAM_SPECS.iter().filter(|s| s.group == g) {
                        let conv = units.param(s.unit);
                        ui.label(s.name).on_hover_text(s.meaning);
                        let mut v = conv.show(s.get(params));
                        let speed = (conv.show(s.max) - conv.show(s.min)).abs() / 500.0;
                        let r = ui.add(egui::DragValue::new(&mut v).speed(speed).max_decimals(6));
                        let r = r.on_hover_text(format!(
                            "{} (allowed {} to {} {})",
                            s.meaning,
                            conv.show(s.min),
                            conv.show(s.max),
                            conv.unit
                        ));
                        if r.changed() {
                            actions.push(Action::SetParam(s.name, conv.back(v)));
                        }
                        ui.label(conv.unit);
                        ui.end_row();
                        if let Some(e) = errors.get(s.name) {
                            ui.label("");
                            ui.colored_label(colors::WALL, e);
                            ui.end_row();
                        }
                    }
                });
            });
        }
    });
    actions
}
