//! The case file: a run's parameters, preset and well as TOML or JSON, read and written in
//! this one place for the CLI (`--scenario`, `--set`) and the app (open and save a case).
//!
//! A file is one table / object whose keys are public parameter names with numeric values,
//! plus an optional `preset` key naming a preset and an optional `well` table / object
//! (`depth_m`, `pipe_od_m`, `pipe_id_m`, `bha_length_m`: [`downhole_model::Well`]). Every
//! value is range-checked as it arrives ([`Params::set_unchecked_relations`]); the relations
//! between parameters are checked once at the end ([`finish`]), so a file may change `hole_d`
//! and `collar_od` together. A well gives `k_tors` and `j_bha` (MODEL.md section 9), derived
//! once every layer is in ([`CaseBuilder::build`]), with the final collar and steel; one file,
//! or one command line, may not set `k_tors` or `j_bha` by hand *and* a well key (a later
//! layer's hand value wins over an earlier layer's well: a preset or file followed by
//! `--set k_tors=…`). [`case_toml`] writes a case so that reading it back gives the same
//! parameters, bit for bit. The format is documented in `docs/CASES.md`.
//!
//! Every error is one line that names the key, the value and the allowed range
//! ([`CaseError`]); the CLI prints it, the app shows it as a notice.

use core::fmt;

use downhole_model::{
    PARAM_SPECS, ParamSpec, Params, Preset, WELL_SPECS, Well, WellSpec, preset, spec, well_spec,
};

/// Why a case file or a `--set` was refused: one line naming the key, the value and the
/// allowed range, prefixed with where it came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CaseError(pub String);

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CaseError {}

/// The result of reading a case.
pub type Result<T> = core::result::Result<T, CaseError>;

/// The key of a scenario file that names a preset instead of a parameter.
pub const PRESET_KEY: &str = "preset";

/// The key of a scenario file's table of well keys.
pub const WELL_KEY: &str = "well";

/// The parameters a well derives: a file or a command line sets them by hand or sets a well,
/// not both.
const WELL_DERIVED: [&str; 2] = ["k_tors", "j_bha"];

/// A case file, parsed and checked key by key (relations are checked later).
#[derive(Debug, Clone, Default)]
pub struct CaseFile {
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
    /// The parameters (relations checked by [`finish`]).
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
pub fn lookup(name: &str, context: &str) -> Result<&'static ParamSpec> {
    spec(name).ok_or_else(|| {
        let well: Vec<&str> = WELL_SPECS.iter().map(|s| s.name).collect();
        CaseError(format!(
            "{context}: unknown parameter '{name}' (known parameters: {}; the well's keys, in a \
             [well] table or with --set: {})",
            known_params(),
            well.join(", ")
        ))
    })
}

/// Look up a well key by name; `context` says where the name came from.
fn lookup_well(name: &str, context: &str) -> Result<&'static WellSpec> {
    well_spec(name).ok_or_else(|| {
        let known: Vec<&str> = WELL_SPECS.iter().map(|s| s.name).collect();
        CaseError(format!(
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
pub fn lookup_preset(id: &str, context: &str) -> Result<&'static Preset> {
    preset(id).ok_or_else(|| {
        CaseError(format!("{context}: unknown preset '{id}' (known presets: {})", known_presets()))
    })
}

/// Parse a number for parameter `s` and check it against the parameter's range (the
/// model's one parsing path, [`ParamSpec::parse`]).
pub fn parse_value(s: &ParamSpec, text: &str, context: &str) -> Result<f64> {
    s.parse(text).map_err(|e| CaseError(format!("{context}: {e}")))
}

/// Parse a `name=value` assignment (the argument of `--set`): a parameter or a well key.
pub fn parse_assignment(arg: &str) -> Result<(Key, f64)> {
    let context = format!("--set {arg}");
    let Some((name, value)) = arg.split_once('=') else {
        return Err(CaseError(format!(
            "--set '{arg}' is malformed: expected NAME=VALUE, e.g. --set rpm=120"
        )));
    };
    let name = name.trim();
    if let Some(w) = well_spec(name) {
        let v = w.parse(value).map_err(|e| CaseError(format!("{context}: {e}")))?;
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

/// Check the entries of a scenario file and build a [`CaseFile`].
fn check_entries(entries: Vec<(String, RawValue)>, context: &str) -> Result<CaseFile> {
    let mut file = CaseFile::default();
    for (key, value) in entries {
        if key == PRESET_KEY {
            match value {
                RawValue::Text(id) => file.preset = Some(lookup_preset(&id, context)?),
                RawValue::Number(v) => {
                    return Err(CaseError(format!(
                        "{context}: key 'preset' = {v} must be a preset name (known presets: {})",
                        known_presets()
                    )));
                }
                RawValue::Other(v) => {
                    return Err(CaseError(format!(
                        "{context}: key 'preset' = {} must be a preset name (known presets: {})",
                        short(&v),
                        known_presets()
                    )));
                }
                RawValue::Table(_) => {
                    return Err(CaseError(format!(
                        "{context}: key 'preset' is a table, it must be a preset name (known \
                         presets: {})",
                        known_presets()
                    )));
                }
            }
            continue;
        }
        if key == WELL_KEY {
            file.well = check_well(value, context)?;
            continue;
        }
        let s = lookup(&key, context)?;
        match value {
            RawValue::Number(v) => {
                s.check(v).map_err(|e| CaseError(format!("{context}: {e}")))?;
                file.values.push((s.name, v));
            }
            RawValue::Text(v) => {
                return Err(CaseError(format!(
                    "{context}: parameter '{key}' = \"{}\" is a string, expected a number (allowed range {})",
                    short(&v),
                    range_text(s)
                )));
            }
            RawValue::Other(v) => {
                return Err(CaseError(format!(
                    "{context}: parameter '{key}' = {} is not a number (allowed range {})",
                    short(&v),
                    range_text(s)
                )));
            }
            RawValue::Table(_) => {
                return Err(CaseError(format!(
                    "{context}: parameter '{key}' is a table, expected a number (allowed range {})",
                    range_text(s)
                )));
            }
        }
    }
    Ok(file)
}

/// Check a scenario file's `well` table: each key a well key with a number in its range.
fn check_well(value: RawValue, context: &str) -> Result<Vec<(&'static str, f64)>> {
    let known = || WELL_SPECS.iter().map(|s| s.name).collect::<Vec<_>>().join(", ");
    let RawValue::Table(entries) = value else {
        let given = match value {
            RawValue::Number(v) => v.to_string(),
            RawValue::Text(t) => format!("\"{}\"", short(&t)),
            RawValue::Other(o) => short(&o),
            RawValue::Table(_) => String::new(),
        };
        return Err(CaseError(format!(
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
            return Err(CaseError(format!(
                "{context}: well key '{key}' = {given} is not a number (allowed range {})",
                s.range_text()
            )));
        };
        s.check(v).map_err(|e| CaseError(format!("{context}: {e}")))?;
        out.push((s.name, v));
    }
    Ok(out)
}

/// 1-based line of a byte offset in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text.get(..offset.min(text.len())).map_or(1, |t| t.matches('\n').count() + 1)
}

/// Parse the text of a TOML scenario.
pub fn parse_toml(text: &str, context: &str) -> Result<CaseFile> {
    let table: toml::Table = toml::from_str(text).map_err(|e| {
        let line =
            e.span().map(|s| format!(" at line {}", line_of(text, s.start))).unwrap_or_default();
        CaseError(format!("{context}: TOML syntax error{line}: {}", short(e.message())))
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
pub fn parse_json(text: &str, context: &str) -> Result<CaseFile> {
    let value: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| CaseError(format!("{context}: JSON syntax error: {e}")))?;
    let serde_json::Value::Object(map) = value else {
        return Err(CaseError(format!(
            "{context}: a JSON scenario must be one object of parameter names to numbers, got {}",
            short(&value.to_string())
        )));
    };
    check_entries(map.into_iter().map(|(k, v)| (k, json_raw(v))).collect(), context)
}

/// The format of a case file, from its name's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// `.toml`
    Toml,
    /// `.json`
    Json,
}

impl Format {
    /// The format of a file called `name` (`.toml` or `.json`, any case); `context` says
    /// where the name came from.
    pub fn of_name(name: &str, context: &str) -> Result<Self> {
        let ext = name.rsplit_once('.').map(|(_, e)| e.to_ascii_lowercase());
        match ext.as_deref() {
            Some("toml") => Ok(Self::Toml),
            Some("json") => Ok(Self::Json),
            _ => Err(CaseError(format!("{context}: unsupported extension (use .toml or .json)"))),
        }
    }
}

/// Parse the text of a case file in `format`.
pub fn parse(text: &str, format: Format, context: &str) -> Result<CaseFile> {
    match format {
        Format::Toml => parse_toml(text, context),
        Format::Json => parse_json(text, context),
    }
}

/// Set a range-checked value; relations are checked by [`finish`].
fn put(p: &mut Params, name: &str, value: f64, context: &str) -> Result<()> {
    p.set_unchecked_relations(name, value).map_err(|e| CaseError(format!("{context}: {e}")))
}

/// Check the relations between parameters once every layer is in.
pub fn finish(p: Params) -> Result<Params> {
    p.validate().map_err(|e| CaseError(format!("invalid parameter combination: {e}")))?;
    Ok(p)
}

/// One source's keys (a file, or the command line): refuses a well key and a hand-set
/// `k_tors` or `j_bha` together, naming both with their values.
#[derive(Default)]
pub struct Layer {
    well_key: Option<(&'static str, f64)>,
    hand: Vec<(&'static str, f64)>,
}

impl Layer {
    fn saw(&mut self, key: Key, value: f64, context: &str) -> Result<()> {
        match key {
            Key::Well(w) => self.well_key = self.well_key.or(Some((w.name, value))),
            Key::Param(s) if WELL_DERIVED.contains(&s.name) => self.hand.push((s.name, value)),
            Key::Param(_) => {}
        }
        match (self.hand.first(), self.well_key) {
            (Some((hand, hv)), Some((well, wv))) => Err(CaseError(format!(
                "{context}: '{hand}' = {hv} and the well's '{well}' = {wv} both set the string's \
                 torsion; give one or the other (a well derives k_tors and j_bha)"
            ))),
            _ => Ok(()),
        }
    }
}

/// A case built in layers, later layers winning: defaults, a preset, a case file (its
/// `preset` key first, then its values and its well), the command line's keys, then single
/// values. Each value is range-checked as it arrives; [`CaseBuilder::build`] derives the well's
/// string; [`finish`] checks the relations.
pub struct CaseBuilder {
    p: Params,
    well: Option<Well>,
    /// Where the well was last set, for its errors.
    well_from: String,
    /// The hand values of `k_tors` and `j_bha` that come after the last layer with a well
    /// key: the layers' own, in order, kept only past the last well.
    hand_after_well: Vec<(&'static str, f64)>,
}

impl Default for CaseBuilder {
    fn default() -> Self {
        Self::new()
    }
}

impl CaseBuilder {
    /// From the defaults, no well.
    pub fn new() -> Self {
        Self {
            p: Params::default(),
            well: None,
            well_from: String::new(),
            hand_after_well: Vec::new(),
        }
    }

    /// Apply a preset's overrides.
    pub fn preset(&mut self, preset: &Preset, context: &str) -> Result<()> {
        for &(name, value) in preset.overrides {
            put(&mut self.p, name, value, context)?;
        }
        Ok(())
    }

    /// Apply a case file: its preset, its values, its well (one layer).
    pub fn file(&mut self, file: &CaseFile, context: &str) -> Result<()> {
        if let Some(pr) = file.preset {
            self.preset(pr, context)?;
        }
        let mut layer = Layer::default();
        for &(name, value) in &file.values {
            self.key(&mut layer, Key::Param(lookup(name, context)?), value, context, context)?;
        }
        let well_context = format!("{context} [well]");
        for &(name, value) in &file.well {
            let key = Key::Well(lookup_well(name, context)?);
            self.key(&mut layer, key, value, context, &well_context)?;
        }
        self.end_layer(layer);
        Ok(())
    }

    /// Set `key` within `layer`: `layer_context` names the layer in a conflict's error,
    /// `context` the key's own source.
    pub fn key(
        &mut self,
        layer: &mut Layer,
        key: Key,
        value: f64,
        layer_context: &str,
        context: &str,
    ) -> Result<()> {
        layer.saw(key, value, layer_context)?;
        match key {
            Key::Param(s) => put(&mut self.p, s.name, value, context),
            Key::Well(w) => {
                self.well
                    .get_or_insert_with(Well::default)
                    .set(w.name, value)
                    .map_err(|e| CaseError(format!("{context}: {e}")))?;
                self.well_from = context.to_owned();
                Ok(())
            }
        }
    }

    /// Close a layer opened with [`Layer::default`] and filled with [`CaseBuilder::key`].
    pub fn end_layer(&mut self, layer: Layer) {
        if layer.well_key.is_some() {
            self.hand_after_well.clear();
        }
        self.hand_after_well.extend_from_slice(&layer.hand);
    }

    /// Set one parameter outside any layer (the CLI's shorthands `--rpm` …).
    pub fn value(&mut self, name: &str, value: f64, context: &str) -> Result<()> {
        put(&mut self.p, name, value, context)
    }

    /// The case: the well's string derived with the final collars and steel, then any hand
    /// value of a later layer (the string is then a custom one: no well). Relations are not
    /// checked yet ([`finish`]).
    pub fn build(self) -> Result<Case> {
        let Self { mut p, well, well_from, hand_after_well } = self;
        let Some(w) = well else { return Ok(Case { params: p, well: None }) };
        w.validate().map_err(|e| CaseError(format!("{well_from}: {e}")))?;
        let t = w.torsion(&p);
        for (name, value) in [("k_tors", t.k_tors), ("j_bha", t.j_bha)] {
            p.set_unchecked_relations(name, value).map_err(|e| {
                CaseError(format!(
                    "{well_from}: the well (depth_m = {}, pipe_od_m = {}, pipe_id_m = {}, \
                     bha_length_m = {}) gives a string the model cannot take: {e}",
                    w.depth_m, w.pipe_od_m, w.pipe_id_m, w.bha_length_m
                ))
            })?;
        }
        for &(name, value) in &hand_after_well {
            put(&mut p, name, value, "a hand-set value after the well")?;
        }
        Ok(Case { params: p, well: hand_after_well.is_empty().then_some(w) })
    }
}

/// Read a whole case file called `name` (its extension gives the format) as the app opens
/// one: defaults, the file, its well, the relations checked. On error nothing is returned,
/// so nothing of a bad file is applied.
pub fn read_case(text: &str, name: &str) -> Result<Case> {
    let context = format!("case file '{name}'");
    let file = parse(text, Format::of_name(name, &context)?, &context)?;
    let mut b = CaseBuilder::new();
    b.file(&file, &context)?;
    let case = b.build()?;
    Ok(Case { params: finish(case.params)?, ..case })
}

/// A number as TOML writes it and reads it back to the same `f64` (the shortest text that
/// round-trips, always with a `.` or an exponent, so that it reads as a float).
fn toml_number(v: f64) -> String {
    format!("{v:?}")
}

/// The case as a TOML case file: every parameter (so that the file runs the same whatever
/// the defaults of the reader), with its unit and meaning as a comment; a well as a `[well]`
/// table, and then not `k_tors` and `j_bha` (the reader derives them). A string given by its
/// parameters (a custom string, or the presets' own) keeps its `k_tors` and `j_bha`.
pub fn case_toml(case: &Case) -> String {
    let mut out = String::from(
        "# A Downhole case: run it with `downhole run --scenario FILE --summary`, or open it in\n\
         # the app. SI units, as each comment says (docs/CASES.md, docs/PARAMETERS.md).\n",
    );
    for s in PARAM_SPECS {
        if case.well.is_some() && WELL_DERIVED.contains(&s.name) {
            continue;
        }
        out.push_str(&format!(
            "{} = {}  # {}, {}\n",
            s.name,
            toml_number(s.get(&case.params)),
            s.unit,
            s.meaning
        ));
    }
    if let Some(w) = &case.well {
        out.push_str(
            "\n# The well: k_tors and j_bha follow from it (MODEL.md section 9).\n[well]\n",
        );
        for s in WELL_SPECS {
            out.push_str(&format!(
                "{} = {}  # {}, {}\n",
                s.name,
                toml_number(s.get(w)),
                s.unit,
                s.meaning
            ));
        }
    }
    out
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
            assert!(!e.to_string().contains('\n'), "{bad}: {e}");
        }
    }

    #[test]
    fn toml_and_json_case_files() {
        let f = parse_toml("preset = \"smooth\"\nalpha_deg = 60\nrpm = 120.5\n", "t").unwrap();
        assert_eq!(f.preset.map(|p| p.id), Some("smooth"));
        assert_eq!(f.values, vec![("alpha_deg", 60.0), ("rpm", 120.5)]);
        let f = parse_json(r#"{"wob_kn": 50, "preset": "vertical"}"#, "j").unwrap();
        assert_eq!(f.preset.map(|p| p.id), Some("vertical"));
        assert_eq!(f.values, vec![("wob_kn", 50.0)]);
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

    /// Invariant: a written case reads back to the same parameters and well, bit for bit,
    /// for a well case, a custom string and odd numbers (tiny, huge, many digits).
    #[test]
    fn a_written_case_reads_back_bit_for_bit() {
        let mut p = preset("horizontal").unwrap().params();
        p.rpm = 87.123_456_789_012_34;
        p.dt = 1e-4;
        let mut w = Well::default();
        w.set("depth_m", 4_567.891).unwrap();
        let with_well = Case { params: w.apply(&p).unwrap(), well: Some(w) };
        let custom = Case { params: Params { k_tors: 250.5, ..p }, well: None };
        for case in [with_well, custom, Case { params: Params::default(), well: None }] {
            let text = case_toml(&case);
            let back = read_case(&text, "c.toml").unwrap_or_else(|e| panic!("{e}\n{text}"));
            assert_eq!(back, case, "{text}");
        }
        assert!(!case_toml(&with_well).contains("\nk_tors ="), "a well's string is derived");
        assert!(case_toml(&custom).contains("\nk_tors = 250.5"));
    }

    /// A bad file is refused as a whole, with the key, the value and the range.
    #[test]
    fn a_bad_file_names_what_is_wrong() {
        let e = read_case("rpm = 900\n", "a.toml").unwrap_err().0;
        assert!(e.starts_with("case file 'a.toml': ") && e.contains("'rpm' = 900"), "{e}");
        let e = read_case("k_tors = 300\n[well]\ndepth_m = 4000\n", "b.toml").unwrap_err().0;
        assert!(e.contains("'k_tors' = 300") && e.contains("'depth_m' = 4000"), "{e}");
        let e = read_case("[well]\nbha_length_m = 900\ndepth_m = 800\n", "c.toml").unwrap_err().0;
        assert!(e.contains("bha_length_m < depth_m"), "{e}");
        let e = read_case("rpm = 60", "d.txt").unwrap_err().0;
        assert!(e.contains("unsupported extension"), "{e}");
        let e = read_case(r#"{"hole_d": 0.1}"#, "e.json").unwrap_err().0;
        assert!(e.starts_with("invalid parameter combination"), "{e}");
    }
}
