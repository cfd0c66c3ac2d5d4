//! Scenario files and parameter assembly: the CLI's layers over the case file
//! ([`downhole_settings::case_file`], shared with the app).
//!
//! A run's parameters are built in layers, later layers winning: defaults, `--preset`, the
//! scenario file (its `preset` key first, then its values and its `[well]`), `--set` in the
//! order given (a parameter or a well key: `--set depth_m=4500`), then the shorthands
//! `--alpha`, `--rpm`, `--wob`. Every value is range-checked as it arrives; the relations
//! between parameters are checked once at the end ([`finish`]), so a file may change `hole_d`
//! and `collar_od` together. Scenario files are TOML (`.toml`) or JSON (`.json`), chosen by
//! extension; the format, the well's derivation and the rule that one file or one command
//! line sets `k_tors` / `j_bha` by hand or by a well, not both, are in
//! [`downhole_settings::case_file`] and `docs/CASES.md`.

use crate::cli::ParamSources;
use crate::error::{CliError, CliResult};
use std::path::Path;

pub use downhole_settings::case_file::{
    Case, CaseBuilder, CaseError, CaseFile as Scenario, Format, Key, Layer, PRESET_KEY, WELL_KEY,
    lookup, lookup_preset, range_text,
};

impl From<CaseError> for CliError {
    fn from(e: CaseError) -> Self {
        CliError::Input(e.0)
    }
}

/// Parse a number for parameter `s` and check it against the parameter's range.
pub fn parse_value(s: &downhole_model::ParamSpec, text: &str, context: &str) -> CliResult<f64> {
    Ok(downhole_settings::case_file::parse_value(s, text, context)?)
}

/// Parse a `name=value` assignment (the argument of `--set`): a parameter or a well key.
pub fn parse_assignment(arg: &str) -> CliResult<(Key, f64)> {
    Ok(downhole_settings::case_file::parse_assignment(arg)?)
}

/// Parse the text of a TOML scenario.
pub fn parse_toml(text: &str, context: &str) -> CliResult<Scenario> {
    Ok(downhole_settings::case_file::parse_toml(text, context)?)
}

/// Parse the text of a JSON scenario.
pub fn parse_json(text: &str, context: &str) -> CliResult<Scenario> {
    Ok(downhole_settings::case_file::parse_json(text, context)?)
}

/// Read and parse a scenario file, TOML or JSON by extension.
pub fn load(path: &Path) -> CliResult<Scenario> {
    let context = format!("scenario file '{}'", path.display());
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let format = Format::of_name(&name, &context)?;
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("{context}: cannot read it: {e}")))?;
    Ok(downhole_settings::case_file::parse(&text, format, &context)?)
}

/// Check the relations between parameters once every layer is in.
pub fn finish(p: downhole_model::Params) -> CliResult<downhole_model::Params> {
    Ok(downhole_settings::case_file::finish(p)?)
}

/// Build the parameters of a scenario from its sources, in precedence order: defaults,
/// `--preset`, scenario file, `--set`, then `shorthands` (name, text) in the order given.
/// Relations are *not* checked yet (see [`finish`]), so a sweep can add its axes first.
pub fn assemble(
    sources: &ParamSources,
    shorthands: &[(&str, &str, &str)],
) -> CliResult<downhole_model::Params> {
    assemble_case(sources, shorthands).map(|c| c.params)
}

/// [`assemble`], keeping the well the parameters were derived from.
pub fn assemble_case(sources: &ParamSources, shorthands: &[(&str, &str, &str)]) -> CliResult<Case> {
    let mut b = CaseBuilder::new();
    if let Some(id) = &sources.preset {
        b.preset(lookup_preset(id, "--preset")?, "--preset")?;
    }
    if let Some(path) = &sources.scenario {
        let sc = load(path)?;
        b.file(&sc, &format!("scenario file '{}'", path.display()))?;
    }
    let mut layer = Layer::default();
    for arg in &sources.set {
        let (key, v) = parse_assignment(arg)?;
        b.key(&mut layer, key, v, "the command line", &format!("--set {arg}"))?;
    }
    b.end_layer(layer);
    for &(flag, name, text) in shorthands {
        let s = lookup(name, flag)?;
        let v = parse_value(s, text, &format!("{flag} {text}"))?;
        b.value(name, v, flag)?;
    }
    Ok(b.build()?)
}
