//! Scenario files and parameter assembly.
//!
//! A run's parameters are built in layers, later layers winning: defaults, `--preset`, the
//! scenario file (its `preset` key first, then its values), `--set` in the order given, then
//! the shorthands `--alpha`, `--rpm`, `--wob`. Every value is range-checked as it arrives
//! ([`Params::set_unchecked_relations`]); the relations between parameters are checked once at
//! the end ([`Params::validate`]), so a file may change `hole_d` and `collar_od` together.
//!
//! Scenario files are TOML (`.toml`) or JSON (`.json`), chosen by extension: one table /
//! object whose keys are public parameter names with numeric values, plus an optional
//! `preset` key naming a preset and an optional `well` table / object (`depth_m`,
//! `pipe_od_m`, `pipe_id_m`, `bha_length_m`: [`downhole_model::Well`]). `--set depth_m=4500`
//! sets a well key like a parameter. A well gives `k_tors` and `j_bha` (MODEL.md section 9),
//! derived once every layer is in, with the final collar and steel; one file, or the command
//! line, may not set `k_tors` or `j_bha` by hand *and* a well key (a later layer's hand value
//! wins over an earlier layer's well: a preset or file followed by `--set k_tors=…`).

use crate::cli::ParamSources;
use crate::error::{CliError, CliResult};
use downhole_model::{
    PARAM_SPECS, ParamSpec, Params, Preset, WELL_SPECS, Well, WellSpec, preset, spec, well_spec,
};
use std::path::Path;

/// The key of a scenario file that names a preset instead of a parameter.
pub const PRESET_KEY: &str = "preset";

/// The key of a scenario file's table of well keys.
pub const WELL_KEY: &str = "well";

/// The parameters a well derives: a file or a command line sets them by hand or sets a well,
/// not both.
const WELL_DERIVED: [&str; 2] = ["k_tors", "j_bha"];

/// A scenario file, parsed and checked key by key (relations are checked later).
#[derive(Debug, Clone, Default)]
pub struct Scenario {
    /// The preset named by the file's `preset` key, if any.
    pub preset: Option<&'static Preset>,
    /// Parameter values in file order: (public name, value).
    pub values: Vec<(&'static str, f64)>,
    /// The `well` table's values in file order: (well key, value).
    pub well: Vec<(&'static str, f64)>,
}

/// A run's case: its parameters and, when one was given, the well they were derived from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The parameters (relations not yet checked: [`finish`]).
    pub params: Params,
    /// The well, when a file or `--set` gave one (`k_tors` and `j_bha` are then its).
    pub well: Option<Well>,
}

/// "0 to 300 rpm": the allowed range of a parameter, as the model's errors write it.
pub fn range_text(s: &ParamSpec) -> String {
    s.range_text().to_string()
}

/// Comma-separated list of every parameter name.
fn known_params() -> String {
    PARAM_SPECS.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
}

/// Comma-separated list of every preset id.
fn known_presets() -> String {
    downhole_model::PRESETS.iter().map(|p| p.id).collect::<Vec<_>>().join(", ")
}

/// Look up a parameter by name; `context` says where the name came from.
pub fn lookup(name: &str, context: &str) -> CliResult<&'static ParamSpec> {
    spec(name).ok_or_else(|| {
        let well: Vec<&str> = WELL_SPECS.iter().map(|s| s.name).collect();
        CliError::Input(format!(
            "{context}: unknown parameter '{name}' (known parameters: {}; the well's keys, in a \
             [well] table or with --set: {})",
            known_params(),
            well.join(", ")
        ))
    })
}

/// Look up a well key by name; `context` says where the name came from.
fn lookup_well(name: &str, context: &str) -> CliResult<&'static WellSpec> {
    well_spec(name).ok_or_else(|| {
        let known: Vec<&str> = WELL_SPECS.iter().map(|s| s.name).collect();
        CliError::Input(format!(
            "{context}: unknown well key '{name}' (the well's keys: {})",
            known.join(", ")
        ))
    })
}

/// A `--set` or scenario key: a parameter or a key of the well.
#[derive(Clone, Copy, Debug)]
pub enum Key {
    /// A model parameter.
    Param(&'static ParamSpec),
    /// A key of the well.
    Well(&'static WellSpec),
}

impl Key {
    /// Its public name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Param(s) => s.name,
            Self::Well(s) => s.name,
        }
    }
}

/// Look up a preset by id; `context` says where the id came from.
pub fn lookup_preset(id: &str, context: &str) -> CliResult<&'static Preset> {
    preset(id).ok_or_else(|| {
        CliError::Input(format!(
            "{context}: unknown preset '{id}' (known presets: {})",
            known_presets()
        ))
    })
}

/// Parse a number for parameter `s` and check it against the parameter's range (the
/// model's one parsing path, [`ParamSpec::parse`]).
pub fn parse_value(s: &ParamSpec, text: &str, context: &str) -> CliResult<f64> {
    s.parse(text).map_err(|e| CliError::Input(format!("{context}: {e}")))
}

/// Parse a `name=value` assignment (the argument of `--set`): a parameter or a well key.
pub fn parse_assignment(arg: &str) -> CliResult<(Key, f64)> {
    let context = format!("--set {arg}");
    let Some((name, value)) = arg.split_once('=') else {
        return Err(CliError::Input(format!(
            "--set '{arg}' is malformed: expected NAME=VALUE, e.g. --set rpm=120"
        )));
    };
    let name = name.trim();
    if let Some(w) = well_spec(name) {
        let v = w.parse(value).map_err(|e| CliError::Input(format!("{context}: {e}")))?;
        return Ok((Key::Well(w), v));
    }
    let s = lookup(name, &context)?;
    let v = parse_value(s, value, &context)?;
    Ok((Key::Param(s), v))
}

/// A value of a scenario file, in one line of at most 60 characters, for error messages.
fn short(text: &str) -> String {
    let one_line: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    if one_line.chars().count() > 60 {
        format!("{}...", one_line.chars().take(57).collect::<String>())
    } else {
        one_line
    }
}

/// One entry of a scenario file, before it is checked.
enum RawValue {
    Number(f64),
    Text(String),
    /// A table (TOML) or object (JSON): only the `well` key holds one.
    Table(Vec<(String, RawValue)>),
    Other(String),
}

/// Check the entries of a scenario file and build a [`Scenario`].
fn check_entries(entries: Vec<(String, RawValue)>, context: &str) -> CliResult<Scenario> {
    let mut scenario = Scenario::default();
    for (key, value) in entries {
        if key == PRESET_KEY {
            match value {
                RawValue::Text(id) => scenario.preset = Some(lookup_preset(&id, context)?),
                RawValue::Number(v) => {
                    return Err(CliError::Input(format!(
                        "{context}: key 'preset' = {v} must be a preset name (known presets: {})",
                        known_presets()
                    )));
                }
                RawValue::Other(v) => {
                    return Err(CliError::Input(format!(
                        "{context}: key 'preset' = {} must be a preset name (known presets: {})",
                        short(&v),
                        known_presets()
                    )));
                }
                RawValue::Table(_) => {
                    return Err(CliError::Input(format!(
                        "{context}: key 'preset' is a table, it must be a preset name (known \
                         presets: {})",
                        known_presets()
                    )));
                }
            }
            continue;
        }
        if key == WELL_KEY {
            scenario.well = check_well(value, context)?;
            continue;
        }
        let s = lookup(&key, context)?;
        match value {
            RawValue::Number(v) => {
                s.check(v).map_err(|e| CliError::Input(format!("{context}: {e}")))?;
                scenario.values.push((s.name, v));
            }
            RawValue::Text(v) => {
                return Err(CliError::Input(format!(
                    "{context}: parameter '{key}' = \"{}\" is a string, expected a number (allowed range {})",
                    short(&v),
                    range_text(s)
                )));
            }
            RawValue::Other(v) => {
                return Err(CliError::Input(format!(
                    "{context}: parameter '{key}' = {} is not a number (allowed range {})",
                    short(&v),
                    range_text(s)
                )));
            }
            RawValue::Table(_) => {
                return Err(CliError::Input(format!(
                    "{context}: parameter '{key}' is a table, expected a number (allowed range {})",
                    range_text(s)
                )));
            }
        }
    }
    Ok(scenario)
}

/// Check a scenario file's `well` table: each key a well key with a number in its range.
fn check_well(value: RawValue, context: &str) -> CliResult<Vec<(&'static str, f64)>> {
    let known = || WELL_SPECS.iter().map(|s| s.name).collect::<Vec<_>>().join(", ");
    let RawValue::Table(entries) = value else {
        let given = match value {
            RawValue::Number(v) => v.to_string(),
            RawValue::Text(t) => format!("\"{}\"", short(&t)),
            RawValue::Other(o) => short(&o),
            RawValue::Table(_) => String::new(),
        };
        return Err(CliError::Input(format!(
            "{context}: key 'well' = {given} must be a table of the well's keys ({})",
            known()
        )));
    };
    let context = format!("{context} [well]");
    let mut out = Vec::new();
    for (key, v) in entries {
        let s = lookup_well(&key, &context)?;
        let RawValue::Number(v) = v else {
            let given = match v {
                RawValue::Text(t) => format!("\"{}\"", short(&t)),
                RawValue::Other(o) => short(&o),
                _ => "a table".to_owned(),
            };
            return Err(CliError::Input(format!(
                "{context}: well key '{key}' = {given} is not a number (allowed range {})",
                s.range_text()
            )));
        };
        s.check(v).map_err(|e| CliError::Input(format!("{context}: {e}")))?;
        out.push((s.name, v));
    }
    Ok(out)
}

/// 1-based line of a byte offset in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text.get(..offset.min(text.len())).map_or(1, |t| t.matches('\n').count() + 1)
}

/// Parse the text of a TOML scenario.
pub fn parse_toml(text: &str, context: &str) -> CliResult<Scenario> {
    let table: toml::Table = toml::from_str(text).map_err(|e| {
        let line =
            e.span().map(|s| format!(" at line {}", line_of(text, s.start))).unwrap_or_default();
        CliError::Input(format!("{context}: TOML syntax error{line}: {}", short(e.message())))
    })?;
    check_entries(table.into_iter().map(|(k, v)| (k, toml_raw(v))).collect(), context)
}

/// A TOML value as an entry of a scenario file.
fn toml_raw(v: toml::Value) -> RawValue {
    match v {
        toml::Value::Integer(i) => RawValue::Number(i as f64),
        toml::Value::Float(f) => RawValue::Number(f),
        toml::Value::String(s) => RawValue::Text(s),
        toml::Value::Table(t) => {
            RawValue::Table(t.into_iter().map(|(k, v)| (k, toml_raw(v))).collect())
        }
        other => RawValue::Other(other.to_string()),
    }
}

/// A JSON value as an entry of a scenario file.
fn json_raw(v: serde_json::Value) -> RawValue {
    match v {
        serde_json::Value::Number(n) => match n.as_f64() {
            Some(f) => RawValue::Number(f),
            None => RawValue::Other(n.to_string()),
        },
        serde_json::Value::String(s) => RawValue::Text(s),
        serde_json::Value::Object(m) => {
            RawValue::Table(m.into_iter().map(|(k, v)| (k, json_raw(v))).collect())
        }
        other => RawValue::Other(other.to_string()),
    }
}

/// Parse the text of a JSON scenario.
pub fn parse_json(text: &str, context: &str) -> CliResult<Scenario> {
    let value: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| CliError::Input(format!("{context}: JSON syntax error: {e}")))?;
    let serde_json::Value::Object(map) = value else {
        return Err(CliError::Input(format!(
            "{context}: a JSON scenario must be one object of parameter names to numbers, got {}",
            short(&value.to_string())
        )));
    };
    check_entries(map.into_iter().map(|(k, v)| (k, json_raw(v))).collect(), context)
}

/// Read and parse a scenario file, TOML or JSON by extension.
pub fn load(path: &Path) -> CliResult<Scenario> {
    let context = format!("scenario file '{}'", path.display());
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let is_toml = match ext.as_deref() {
        Some("toml") => true,
        Some("json") => false,
        _ => {
            return Err(CliError::Input(format!(
                "{context}: unsupported extension (use .toml or .json)"
            )));
        }
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("{context}: cannot read it: {e}")))?;
    if is_toml { parse_toml(&text, &context) } else { parse_json(&text, &context) }
}

/// Set a range-checked value; relations are checked by [`finish`].
fn put(p: &mut Params, name: &str, value: f64, context: &str) -> CliResult<()> {
    p.set_unchecked_relations(name, value).map_err(|e| CliError::Input(format!("{context}: {e}")))
}

/// Apply a preset's overrides.
fn apply_preset(p: &mut Params, preset: &Preset, context: &str) -> CliResult<()> {
    for &(name, value) in preset.overrides {
        put(p, name, value, context)?;
    }
    Ok(())
}

/// Check the relations between parameters once every layer is in.
pub fn finish(p: Params) -> CliResult<Params> {
    p.validate().map_err(|e| CliError::Input(format!("invalid parameter combination: {e}")))?;
    Ok(p)
}

/// Build the parameters of a scenario from its sources, in precedence order: defaults,
/// `--preset`, scenario file, `--set`, then `shorthands` (name, text) in the order given.
/// Relations are *not* checked yet (see [`finish`]), so a sweep can add its axes first.
pub fn assemble(sources: &ParamSources, shorthands: &[(&str, &str, &str)]) -> CliResult<Params> {
    assemble_case(sources, shorthands).map(|c| c.params)
}

/// One source's keys (a file, or the command line): refuses a well key and a hand-set
/// `k_tors` or `j_bha` together, naming both with their values.
#[derive(Default)]
struct Layer {
    well_key: Option<(&'static str, f64)>,
    hand: Vec<(&'static str, f64)>,
}

impl Layer {
    fn saw(&mut self, key: Key, value: f64, context: &str) -> CliResult<()> {
        match key {
            Key::Well(w) => self.well_key = self.well_key.or(Some((w.name, value))),
            Key::Param(s) if WELL_DERIVED.contains(&s.name) => self.hand.push((s.name, value)),
            Key::Param(_) => {}
        }
        match (self.hand.first(), self.well_key) {
            (Some((hand, hv)), Some((well, wv))) => Err(CliError::Input(format!(
                "{context}: '{hand}' = {hv} and the well's '{well}' = {wv} both set the string's \
                 torsion; give one or the other (a well derives k_tors and j_bha)"
            ))),
            _ => Ok(()),
        }
    }
}

/// The hand values of `k_tors` and `j_bha` that come after the last layer with a well key:
/// the layers' own, in order, kept only past the last well.
#[derive(Default)]
struct HandAfterWell(Vec<(&'static str, f64)>);

impl HandAfterWell {
    fn after(&mut self, layer: &Layer) {
        if layer.well_key.is_some() {
            self.0.clear();
        }
        self.0.extend_from_slice(&layer.hand);
    }
}

/// [`assemble`], keeping the well the parameters were derived from.
pub fn assemble_case(sources: &ParamSources, shorthands: &[(&str, &str, &str)]) -> CliResult<Case> {
    let mut p = Params::default();
    let mut well: Option<Well> = None;
    // Where the well was last set, for its errors.
    let mut well_from = String::new();
    let mut hand = HandAfterWell::default();
    if let Some(id) = &sources.preset {
        let pr = lookup_preset(id, "--preset")?;
        apply_preset(&mut p, pr, "--preset")?;
    }
    if let Some(path) = &sources.scenario {
        let sc = load(path)?;
        let context = format!("scenario file '{}'", path.display());
        if let Some(pr) = sc.preset {
            apply_preset(&mut p, pr, &context)?;
        }
        let mut layer = Layer::default();
        for (name, value) in sc.values {
            layer.saw(Key::Param(lookup(name, &context)?), value, &context)?;
            put(&mut p, name, value, &context)?;
        }
        for (name, value) in sc.well {
            layer.saw(Key::Well(lookup_well(name, &context)?), value, &context)?;
            set_well(&mut well, name, value, &context)?;
            well_from = format!("{context} [well]");
        }
        hand.after(&layer);
    }
    let mut layer = Layer::default();
    for arg in &sources.set {
        let context = format!("--set {arg}");
        let (key, v) = parse_assignment(arg)?;
        layer.saw(key, v, "the command line")?;
        match key {
            Key::Param(s) => put(&mut p, s.name, v, &context)?,
            Key::Well(w) => {
                set_well(&mut well, w.name, v, &context)?;
                well_from = "the command line (--set)".to_owned();
            }
        }
    }
    hand.after(&layer);
    for &(flag, name, text) in shorthands {
        let s = lookup(name, flag)?;
        let v = parse_value(s, text, &format!("{flag} {text}"))?;
        put(&mut p, name, v, flag)?;
    }
    let Some(w) = well else { return Ok(Case { params: p, well: None }) };
    w.validate().map_err(|e| CliError::Input(format!("{well_from}: {e}")))?;
    let t = w.torsion(&p);
    for (name, value) in [("k_tors", t.k_tors), ("j_bha", t.j_bha)] {
        p.set_unchecked_relations(name, value).map_err(|e| {
            CliError::Input(format!(
                "{well_from}: the well (depth_m = {}, pipe_od_m = {}, pipe_id_m = {}, \
                 bha_length_m = {}) gives a string the model cannot take: {e}",
                w.depth_m, w.pipe_od_m, w.pipe_id_m, w.bha_length_m
            ))
        })?;
    }
    // A later hand value overrides the well's: the string is then a custom one.
    for &(name, value) in &hand.0 {
        put(&mut p, name, value, "a hand-set value after the well")?;
    }
    Ok(Case { params: p, well: hand.0.is_empty().then_some(w) })
}

/// Set a well key, starting from the default well.
fn set_well(well: &mut Option<Well>, name: &str, value: f64, context: &str) -> CliResult<()> {
    well.get_or_insert_with(Well::default)
        .set(name, value)
        .map_err(|e| CliError::Input(format!("{context}: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assignment_parses_and_checks() {
        let (s, v) = parse_assignment("rpm=120").unwrap();
        assert_eq!((s.name(), v), ("rpm", 120.0));
        let (s, v) = parse_assignment("depth_m=4500").unwrap();
        assert_eq!((s.name(), v), ("depth_m", 4500.0));
        for bad in ["rpm", "rpm=nan", "rpm=inf", "rpm=-1", "rpm=abc", "bogus=1", "=1", "depth_m=99"]
        {
            let e = parse_assignment(bad).unwrap_err();
            assert_eq!(e.exit_code(), 2, "{bad}");
            assert!(!e.to_string().contains('\n'), "{bad}: {e}");
        }
    }

    #[test]
    fn toml_and_json_scenarios() {
        let sc = parse_toml("preset = \"smooth\"\nalpha_deg = 60\nrpm = 120.5\n", "t").unwrap();
        assert_eq!(sc.preset.map(|p| p.id), Some("smooth"));
        assert_eq!(sc.values, vec![("alpha_deg", 60.0), ("rpm", 120.5)]);
        let sc = parse_json(r#"{"wob_kn": 50, "preset": "vertical"}"#, "j").unwrap();
        assert_eq!(sc.preset.map(|p| p.id), Some("vertical"));
        assert_eq!(sc.values, vec![("wob_kn", 50.0)]);
        for bad in ["rpm = \"fast\"", "rpm = 999", "bogus = 1", "rpm = nan", "[a]\nb = 1", "rpm ="]
        {
            let e = parse_toml(bad, "t").unwrap_err();
            assert!(!e.to_string().contains('\n'), "{bad}: {e}");
        }
        for bad in [r#"{"rpm": "x"}"#, "[1]", r#"{"rpm": 1e9}"#, "{", r#"{"preset": "nope"}"#] {
            let e = parse_json(bad, "j").unwrap_err();
            assert!(!e.to_string().contains('\n'), "{bad}: {e}");
        }
    }
}
