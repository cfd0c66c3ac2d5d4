//! Scenario files and parameter assembly.
//!
//! A run's parameters are built in layers, later layers winning: defaults, `--preset`, the
//! scenario file (its `preset` key first, then its values), `--set` in the order given, then
//! the shorthands `--alpha`, `--rpm`, `--wob`. Every value is range-checked as it arrives
//! ([`Params::set_unchecked_relations`]); the relations between parameters are checked once at
//! the end ([`Params::validate`]), so a file may change `hole_d` and `collar_od` together.
//!
//! Scenario files are TOML (`.toml`) or JSON (`.json`), chosen by extension: one flat table /
//! object whose keys are public parameter names with numeric values, plus an optional
//! `preset` key naming a preset.

use crate::cli::ParamSources;
use crate::error::{CliError, CliResult};
use downhole_model::{PARAM_SPECS, ParamSpec, Params, Preset, preset, spec};
use std::path::Path;

/// The key of a scenario file that names a preset instead of a parameter.
pub const PRESET_KEY: &str = "preset";

/// A scenario file, parsed and checked key by key (relations are checked later).
#[derive(Debug, Clone, Default)]
pub struct Scenario {
    /// The preset named by the file's `preset` key, if any.
    pub preset: Option<&'static Preset>,
    /// Parameter values in file order: (public name, value).
    pub values: Vec<(&'static str, f64)>,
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
        CliError::Input(format!(
            "{context}: unknown parameter '{name}' (known parameters: {})",
            known_params()
        ))
    })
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

/// Parse a `name=value` assignment (the argument of `--set`).
pub fn parse_assignment(arg: &str) -> CliResult<(&'static ParamSpec, f64)> {
    let context = format!("--set {arg}");
    let Some((name, value)) = arg.split_once('=') else {
        return Err(CliError::Input(format!(
            "--set '{arg}' is malformed: expected NAME=VALUE, e.g. --set rpm=120"
        )));
    };
    let s = lookup(name.trim(), &context)?;
    let v = parse_value(s, value, &context)?;
    Ok((s, v))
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
            }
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
        }
    }
    Ok(scenario)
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
    let entries = table
        .into_iter()
        .map(|(k, v)| {
            let raw = match v {
                toml::Value::Integer(i) => RawValue::Number(i as f64),
                toml::Value::Float(f) => RawValue::Number(f),
                toml::Value::String(s) => RawValue::Text(s),
                other => RawValue::Other(other.to_string()),
            };
            (k, raw)
        })
        .collect();
    check_entries(entries, context)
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
    let entries = map
        .into_iter()
        .map(|(k, v)| {
            let raw = match v {
                serde_json::Value::Number(n) => match n.as_f64() {
                    Some(f) => RawValue::Number(f),
                    None => RawValue::Other(n.to_string()),
                },
                serde_json::Value::String(s) => RawValue::Text(s),
                other => RawValue::Other(other.to_string()),
            };
            (k, raw)
        })
        .collect();
    check_entries(entries, context)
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
    let mut p = Params::default();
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
        for (name, value) in sc.values {
            put(&mut p, name, value, &context)?;
        }
    }
    for arg in &sources.set {
        let (s, v) = parse_assignment(arg)?;
        put(&mut p, s.name, v, &format!("--set {arg}"))?;
    }
    for &(flag, name, text) in shorthands {
        let s = lookup(name, flag)?;
        let v = parse_value(s, text, &format!("{flag} {text}"))?;
        put(&mut p, name, v, flag)?;
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assignment_parses_and_checks() {
        let (s, v) = parse_assignment("rpm=120").unwrap();
        assert_eq!((s.name, v), ("rpm", 120.0));
        for bad in ["rpm", "rpm=nan", "rpm=inf", "rpm=-1", "rpm=abc", "bogus=1", "=1"] {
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
