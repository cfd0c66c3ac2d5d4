//! Model parameters: public names, defaults, units, valid ranges and validation.
//!
//! The table [`PARAM_SPECS`] is the single source of truth: the CLI (`--set`, `downhole
//! params`), scenario files, URL query keys and the app's fields all go through
//! [`Params::set`] / [`Params::validate`], so every front end reports the same error text.

use core::fmt;

/// Which group a parameter belongs to (used to lay out the app's advanced panel and the
/// parameter table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum ParamGroup {
    /// Inclination, WOB, rotary speed: what the driller moves.
    Operation,
    /// Hole and collar geometry, material.
    Geometry,
    /// Drilling fluid: density, drag, damping, swirl.
    Fluid,
    /// Borehole wall contact and friction.
    Wall,
    /// Torsional chain: BHA, pipe, top drive and its controller.
    Torsion,
    /// Bit–rock interaction.
    Bit,
    /// Numerical integration.
    Numerics,
    /// The well and drill string above the span ([`crate::Well`]): not parameters of the
    /// model, they derive `k_tors` and `j_bha`.
    Well,
}

impl ParamGroup {
    /// Human-readable group title.
    pub const fn title(self) -> &'static str {
        match self {
            Self::Operation => "Operation",
            Self::Geometry => "Geometry and material",
            Self::Fluid => "Drilling fluid",
            Self::Wall => "Wall contact and friction",
            Self::Torsion => "Torsional chain and top drive",
            Self::Bit => "Bit-rock interaction",
            Self::Numerics => "Numerics",
            Self::Well => "Well",
        }
    }
}

/// Description of one public parameter of a `T`: of the model's [`Params`] (the default),
/// or of a [`crate::Well`] ([`crate::WellSpec`]).
#[derive(Clone, Copy, Debug)]
pub struct ParamSpec<T: 'static = Params> {
    /// Public name (CLI `--set name=value`, URL query key, scenario file key).
    pub name: &'static str,
    /// Default value, in the unit of [`ParamSpec::unit`].
    pub default: f64,
    /// Unit of the value as entered (SI unless the name says otherwise: `_deg`, `_kn`, `rpm`).
    pub unit: &'static str,
    /// Smallest allowed value (inclusive).
    pub min: f64,
    /// Largest allowed value (inclusive).
    pub max: f64,
    /// One-line meaning.
    pub meaning: &'static str,
    /// Group for display.
    pub group: ParamGroup,
    pub(crate) get: fn(&T) -> f64,
    pub(crate) set: fn(&mut T, f64),
}

impl<T> ParamSpec<T> {
    /// Read this parameter from a parameter set.
    pub fn get(&self, p: &T) -> f64 {
        (self.get)(p)
    }

    /// Write this parameter without any check. Whatever is built this way must pass
    /// [`Params::validate`] before it is used ([`crate::Simulation`] and [`crate::run`] do so).
    pub fn write_unchecked(&self, p: &mut T, value: f64) {
        (self.set)(p, value);
    }

    /// The allowed range as text, e.g. `0 to 300 rpm` (the form every error message uses).
    pub fn range_text(&self) -> RangeText {
        RangeText { min: self.min, max: self.max, unit: self.unit }
    }

    /// Parse a value typed by a person (CLI, scenario file, URL, app field): surrounding
    /// white space is ignored; the number must parse as an `f64` and lie in the range.
    /// This is the one parsing path of every front end.
    pub fn parse(&self, text: &str) -> Result<f64, ParamError> {
        let t = text.trim();
        let value: f64 = t.parse().map_err(|_| ParamError::NotANumber {
            name: self.name,
            text: NameBuf::new(t),
            range: self.range_text(),
        })?;
        self.check(value)?;
        Ok(value)
    }

    /// Check a value against this parameter's range (not against cross-parameter constraints).
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() || value < self.min || value > self.max {
            return Err(ParamError::OutOfRange {
                name: self.name,
                value,
                min: self.min,
                max: self.max,
                unit: self.unit,
            });
        }
        Ok(())
    }
}

/// Why a parameter value was rejected.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// No parameter has this name.
    Unknown {
        /// The name that was given (truncated to 48 bytes).
        name: NameBuf,
    },
    /// The value is non-finite or outside the allowed range.
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// Rejected value.
        value: f64,
        /// Allowed minimum.
        min: f64,
        /// Allowed maximum.
        max: f64,
        /// Unit of the value.
        unit: &'static str,
    },
    /// The text given for a parameter is not a number.
    NotANumber {
        /// Parameter name.
        name: &'static str,
        /// The text that was given (truncated to 48 bytes).
        text: NameBuf,
        /// The parameter's allowed range.
        range: RangeText,
    },
    /// The integration step is too large for the fastest mode of the model.
    StepTooLarge {
        /// The step requested (s).
        dt: f64,
        /// The largest stable step for these parameters (s).
        dt_max: f64,
        /// What makes the model fast, and what to change.
        cause: &'static str,
    },
    /// A value that is in its own range but violates a relation with another parameter.
    Inconsistent {
        /// Parameter name.
        name: &'static str,
        /// Rejected value.
        value: f64,
        /// The relation that must hold, e.g. `collar_od < hole_d = 0.2159`.
        rule: &'static str,
        /// The other parameter's value.
        other: f64,
    },
    /// A whole parameter set was given as a list of values ([`Params::from_values`]) with
    /// the wrong number of entries.
    WrongValueCount {
        /// Values given.
        count: usize,
        /// Values needed: one per entry of [`PARAM_SPECS`].
        expected: usize,
    },
}

/// A short, fixed-capacity copy of a user-supplied name (no allocation needed in `no_std`).
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct NameBuf {
    len: u8,
    bytes: [u8; 48],
}

impl NameBuf {
    /// Copy (and if needed truncate on a char boundary) a name.
    pub fn new(s: &str) -> Self {
        let mut end = s.len().min(48);
        while !s.is_char_boundary(end) {
            end -= 1;
        }
        let mut bytes = [0u8; 48];
        bytes[..end].copy_from_slice(&s.as_bytes()[..end]);
        Self { len: end as u8, bytes }
    }

    /// The stored name.
    pub fn as_str(&self) -> &str {
        core::str::from_utf8(&self.bytes[..self.len as usize]).unwrap_or("?")
    }
}

impl fmt::Debug for NameBuf {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

/// A number as a person would type it: plain for ordinary magnitudes, scientific notation for
/// very small or very large ones (`1e-6`, `2.1e11`).
#[derive(Clone, Copy, Debug)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let a = v.abs();
        if v.is_finite() && a != 0.0 && !(1e-3..1e6).contains(&a) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

/// A parameter's allowed range, displayed as `min to max unit`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeText {
    min: f64,
    max: f64,
    unit: &'static str,
}

impl fmt::Display for RangeText {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} to {} {}", Num(self.min), Num(self.max), self.unit)
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unknown { name } => write!(f, "unknown parameter '{}'", name.as_str()),
            Self::NotANumber { name, text, range } => write!(
                f,
                "parameter '{name}' = '{}' is not a number (allowed range {range})",
                text.as_str()
            ),
            Self::OutOfRange { name, value, min, max, unit } => write!(
                f,
                "parameter '{name}' = {} is outside the allowed range {} to {} {unit}",
                Num(*value),
                Num(*min),
                Num(*max)
            ),
            Self::StepTooLarge { dt, dt_max, cause } => write!(
                f,
                "parameter 'dt' = {} is too large for these parameters: the largest stable \
                 step is {dt_max:.3e} s, set by {cause}",
                Num(*dt)
            ),
            Self::Inconsistent { name, value, rule, other } => write!(
                f,
                "parameter '{name}' = {} is not allowed: needs {rule} (= {})",
                Num(*value),
                Num(*other)
            ),
            Self::WrongValueCount { count, expected } => write!(
                f,
                "a parameter set needs {expected} values, one per parameter, but {count} were given"
            ),
        }
    }
}

impl core::error::Error for ParamError {}

/// A struct of named `f64` values, its `Default` and its table of [`ParamSpec`]s, from one
/// list of `name: default, unit, [min, max], group, meaning;`.
macro_rules! spec_table {
    ($(#[doc = $sdoc:expr])* struct $struct:ident; $(#[doc = $tdoc:expr])* table $table:ident;
     $( $(#[doc = $doc:expr])* $name:ident : $default:expr, $unit:expr, [$min:expr, $max:expr], $group:ident, $meaning:expr; )*) => {
        $(#[doc = $sdoc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
        #[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
        pub struct $struct {
            $( $(#[doc = $doc])* pub $name: f64, )*
        }

        impl Default for $struct {
            fn default() -> Self {
                Self { $( $name: $default, )* }
            }
        }

        $(#[doc = $tdoc])*
        pub static $table: &[$crate::params::ParamSpec<$struct>] = &[
            $( $crate::params::ParamSpec {
                name: stringify!($name),
                default: $default,
                unit: $unit,
                min: $min,
                max: $max,
                meaning: $meaning,
                group: $crate::params::ParamGroup::$group,
                get: |p| p.$name,
                set: |p, v| p.$name = v,
            }, )*
        ];
    };
}
pub(crate) use spec_table;

spec_table! {
    /// Every model parameter, in the unit its public name implies (SI unless the name
    /// ends in `_deg`, `_kn` or is `rpm`). Defaults are those of MODEL.md section 2.
    struct Params;
    /// The parameter table: name, default, unit, range, meaning, group, in MODEL.md order.
    table PARAM_SPECS;
    /// Well inclination (°): 0 vertical, 90 horizontal.
    alpha_deg: 90.0, "deg", [0.0, 90.0], Operation, "well inclination (0 vertical, 90 horizontal)";
    /// Weight on bit (kN).
    wob_kn: 100.0, "kN", [0.0, 400.0], Operation, "weight on bit";
    /// Top-drive speed set point (rev/min).
    rpm: 60.0, "rpm", [0.0, 300.0], Operation, "top-drive speed set point";
    /// Hole diameter (m).
    hole_d: 0.2159, "m", [0.1, 0.7], Geometry, "hole diameter (8.5 in)";
    /// Collar outer diameter (m).
    collar_od: 0.1651, "m", [0.05, 0.65], Geometry, "collar outer diameter (6.5 in)";
    /// Collar bore (m).
    collar_id: 0.0714, "m", [0.0, 0.3], Geometry, "collar bore (2.8125 in)";
    /// Span length between stabilisers, L (m).
    span: 12.0, "m", [2.0, 40.0], Geometry, "span length between stabilisers";
    /// Young's modulus (Pa).
    youngs: 210e9, "Pa", [1e10, 5e11], Geometry, "Young's modulus of the collar";
    /// Steel density (kg/m³).
    rho_steel: 7850.0, "kg/m3", [2000.0, 20000.0], Geometry, "steel density";
    /// Mud density (kg/m³).
    rho_mud: 1200.0, "kg/m3", [0.0, 2500.0], Fluid, "mud density";
    /// Drag coefficient of the quadratic fluid drag.
    drag_cd: 1.0, "-", [0.0, 5.0], Fluid, "drag coefficient of the quadratic fluid drag";
    /// Lateral viscous damping ratio (structural + fluid).
    zeta_lat: 0.05, "-", [0.0, 1.0], Fluid, "lateral viscous damping ratio (structural + fluid)";
    /// Fluid swirl ratio λ of the cross-coupled fluid force.
    fluid_swirl: 0.0, "-", [0.0, 0.5], Fluid, "fluid swirl ratio of the cross-coupled fluid force";
    /// Mass eccentricity (unbalance) e (m). 2 mm, not MODEL.md's 3 mm: the fan of the
    /// horizontal case is then 32°, the source paper's "about 30°" (docs/MODEL-NOTES.md).
    ecc: 0.002, "m", [0.0, 0.02], Geometry, "mass eccentricity (unbalance)";
    /// Wall contact stiffness (N/m).
    k_wall: 2e7, "N/m", [1e5, 1e9], Wall, "wall contact stiffness";
    /// Contact damping ratio.
    zeta_wall: 0.2, "-", [0.0, 1.0], Wall, "wall contact damping ratio";
    /// Static wall friction coefficient.
    mu_s: 0.5, "-", [0.0, 1.5], Wall, "static wall friction coefficient";
    /// Kinetic wall friction coefficient (at most `mu_s`).
    mu_k: 0.3, "-", [0.0, 1.5], Wall, "kinetic wall friction coefficient (at most mu_s)";
    /// Stribeck velocity of wall friction (m/s).
    v_stribeck: 0.05, "m/s", [1e-4, 1.0], Wall, "Stribeck velocity of wall friction";
    /// Regularisation velocity of wall friction (m/s).
    v_reg: 1e-3, "m/s", [1e-6, 0.1], Wall, "regularisation velocity of wall friction";
    /// Torsional inertia of the BHA plus one third of the pipe, J_b (kg·m²).
    j_bha: 200.0, "kg m2", [1.0, 1e4], Torsion, "torsional inertia of BHA plus a third of the pipe";
    /// Torsional stiffness of the drill pipe, k_t (N·m/rad).
    k_tors: 317.0, "N m/rad", [1.0, 1e6], Torsion, "torsional stiffness of the drill pipe";
    /// Internal torsional damping of the pipe, c_t (N·m·s/rad).
    c_tors: 5.0, "N m s/rad", [0.0, 1e5], Torsion, "internal torsional damping of the pipe";
    /// Viscous torque coefficient on the rotating string, c_phi (N·m·s/rad).
    c_visc: 60.0, "N m s/rad", [0.0, 1e5], Torsion, "viscous torque on the rotating string";
    /// Top-drive inertia J_t (kg·m²).
    j_td: 1000.0, "kg m2", [1.0, 1e5], Torsion, "top-drive inertia";
    /// Top-drive PI proportional gain (N·m·s/rad).
    kp: 5000.0, "N m s/rad", [0.0, 1e6], Torsion, "top-drive PI proportional gain";
    /// Top-drive PI integral gain (N·m/rad).
    ki: 1000.0, "N m/rad", [0.0, 1e6], Torsion, "top-drive PI integral gain";
    /// Bit radius (m).
    bit_r: 0.108, "m", [0.02, 0.5], Bit, "bit radius (8.5 in bit)";
    /// Static bit-rock friction coefficient.
    mu_sb: 0.8, "-", [0.0, 2.0], Bit, "static bit-rock friction coefficient";
    /// Coulomb bit-rock friction coefficient (at most `mu_sb`).
    mu_cb: 0.5, "-", [0.0, 2.0], Bit, "Coulomb bit-rock friction coefficient (at most mu_sb)";
    /// Velocity-decrease constant of bit friction (s/rad).
    gamma_b: 0.9, "s/rad", [0.0, 20.0], Bit, "velocity-decrease constant of bit friction";
    /// Regularisation speed of bit friction (rad/s).
    w_reg: 0.01, "rad/s", [1e-4, 1.0], Bit, "regularisation speed of bit friction";
    /// Integration step (s).
    dt: 1e-4, "s", [1e-6, 1e-3], Numerics, "integration step";
}

/// Look up a parameter's specification by its public name.
pub fn spec(name: &str) -> Option<&'static ParamSpec> {
    PARAM_SPECS.iter().find(|s| s.name == name)
}

impl Params {
    /// Read a parameter by public name.
    pub fn get(&self, name: &str) -> Result<f64, ParamError> {
        spec(name).map(|s| s.get(self)).ok_or(ParamError::Unknown { name: NameBuf::new(name) })
    }

    /// Set a parameter from text, by public name: [`ParamSpec::parse`] then [`Params::set`].
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<f64, ParamError> {
        let s = spec(name).ok_or(ParamError::Unknown { name: NameBuf::new(name) })?;
        let v = s.parse(text)?;
        self.set(s.name, v)?;
        Ok(v)
    }

    /// Set a parameter by public name, checking only its own range; relations between
    /// parameters are checked by [`Params::validate`] once all values are in (use this when
    /// several related values arrive together, e.g. from a scenario file).
    pub fn set_unchecked_relations(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let s = spec(name).ok_or(ParamError::Unknown { name: NameBuf::new(name) })?;
        s.check(value)?;
        (s.set)(self, value);
        Ok(())
    }

    /// Every parameter's value, in the order of [`PARAM_SPECS`]: a flat form for passing a
    /// parameter set between threads or to a Web Worker ([`Params::from_values`] reverses it).
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        PARAM_SPECS.iter().map(|s| s.get(self))
    }

    /// The parameter set whose [`Params::values`] are `values` (one per entry of
    /// [`PARAM_SPECS`], in order), checked with [`Params::validate`].
    pub fn from_values(values: &[f64]) -> Result<Params, ParamError> {
        if values.len() != PARAM_SPECS.len() {
            return Err(ParamError::WrongValueCount {
                count: values.len(),
                expected: PARAM_SPECS.len(),
            });
        }
        let mut p = Params::default();
        for (s, &v) in PARAM_SPECS.iter().zip(values) {
            s.check(v)?;
            (s.set)(&mut p, v);
        }
        p.validate()?;
        Ok(p)
    }

    /// Relations between parameters. `changed` names the parameter just set, so the error
    /// blames it rather than its partner.
    pub(crate) fn check_relations(&self, changed: Option<&'static str>) -> Result<(), ParamError> {
        // (a, b, rule): a must be less than b (strictly when `strict`).
        let rules: [(&'static str, f64, &'static str, f64, &'static str, bool); 4] = [
            ("collar_od", self.collar_od, "hole_d", self.hole_d, "collar_od < hole_d", true),
            (
                "collar_id",
                self.collar_id,
                "collar_od",
                self.collar_od,
                "collar_id < collar_od",
                true,
            ),
            ("mu_k", self.mu_k, "mu_s", self.mu_s, "mu_k <= mu_s", false),
            ("mu_cb", self.mu_cb, "mu_sb", self.mu_sb, "mu_cb <= mu_sb", false),
        ];
        for (a, va, b, vb, rule, strict) in rules {
            let ok = if strict { va < vb } else { va <= vb };
            if !ok {
                return Err(if changed == Some(b) {
                    ParamError::Inconsistent { name: b, value: vb, rule, other: va }
                } else {
                    ParamError::Inconsistent { name: a, value: va, rule, other: vb }
                });
            }
        }
        // Unbalance must stay well inside the clearance.
        let clearance = 0.5 * (self.hole_d - self.collar_od);
        if self.ecc >= clearance {
            return Err(ParamError::Inconsistent {
                name: "ecc",
                value: self.ecc,
                rule: "ecc < radial clearance (hole_d - collar_od)/2",
                other: clearance,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The parameter table of MODEL.md section 2 (`| name | default | meaning |` rows), read
    /// from `$DOWNHOLE_MODEL_MD` or else `../shared/MODEL.md` beside the repository: (name,
    /// default) in table order.
    fn model_md_parameter_table() -> Vec<(String, f64)> {
        let path = std::env::var("DOWNHOLE_MODEL_MD").unwrap_or_else(|_| {
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/MODEL.md").into()
        });
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!("cannot read MODEL.md at {path} ({e}); set DOWNHOLE_MODEL_MD to its path")
        });
        let start = text.find("\n## 2.").expect("MODEL.md has a section 2");
        let section = &text[start + 1..];
        let section = &section[..section.find("\n## ").unwrap_or(section.len())];
        section
            .lines()
            .filter_map(|line| {
                let cells: Vec<&str> = line.split('|').map(str::trim).collect();
                // "| `name` | default | meaning |" splits into ["", name, default, meaning, ""].
                let name = cells.get(1)?.strip_prefix('`')?.strip_suffix('`')?;
                let default = cells.get(2)?.parse::<f64>().ok()?;
                Some((name.into(), default))
            })
            .collect()
    }

    /// Defaults that differ from MODEL.md section 2 on purpose: (name, this code's default,
    /// MODEL.md's default, where the reason is written).
    const DOCUMENTED_DEVIATIONS: [(&str, f64, f64, &str); 1] = [(
        "ecc",
        0.002,
        0.003,
        "docs/MODEL-NOTES.md, \"Fan span: what sets it, and the default unbalance\"",
    )];

    /// Every parameter of MODEL.md section 2 exists under its name, in the table's order,
    /// with the table's default, except the documented deviations (each of which still
    /// differs from the table, so a deviation that is no longer one fails); there is no
    /// other; the defaults are in range and valid.
    #[test]
    fn defaults_are_valid_and_match_the_model_md_table() {
        let table = model_md_parameter_table();
        assert_eq!(table.len(), 33, "rows read from MODEL.md section 2: {table:?}");
        let names: Vec<&str> = PARAM_SPECS.iter().map(|s| s.name).collect();
        let md_names: Vec<&str> = table.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, md_names, "parameter names and order");
        let p = Params::default();
        for (s, (name, md_default)) in PARAM_SPECS.iter().zip(&table) {
            let default = match DOCUMENTED_DEVIATIONS.iter().find(|d| d.0 == name) {
                Some(&(_, ours, theirs, why)) => {
                    assert_eq!(*md_default, theirs, "{name}: MODEL.md's default ({why})");
                    ours
                }
                None => *md_default,
            };
            assert_eq!(s.default, default, "{name}: spec default vs MODEL.md");
            assert_eq!(s.get(&p), default, "{name}: Params::default() vs MODEL.md");
            assert!(s.min <= s.default && s.default <= s.max, "{name} default out of its range");
        }
        p.validate().expect("defaults valid");
    }

    #[test]
    fn set_rejects_out_of_range_and_leaves_params_unchanged() {
        let mut p = Params::default();
        let e = p.set("rpm", 900.0).unwrap_err();
        assert!(matches!(e, ParamError::OutOfRange { name: "rpm", .. }));
        assert_eq!(p, Params::default());
        assert!(p.set("rpm", f64::NAN).is_err());
        assert!(p.set("rpm", f64::INFINITY).is_err());
        assert!(matches!(p.set("nope", 1.0), Err(ParamError::Unknown { .. })));
        p.set("rpm", 120.0).unwrap();
        assert_eq!(p.rpm, 120.0);
    }

    #[test]
    fn error_text_names_key_value_and_range() {
        let mut p = Params::default();
        let e = p.set("dt", 0.5).unwrap_err().to_string();
        assert_eq!(e, "parameter 'dt' = 0.5 is outside the allowed range 1e-6 to 0.001 s");
        let e = p.set("youngs", f64::NAN).unwrap_err().to_string();
        assert_eq!(e, "parameter 'youngs' = NaN is outside the allowed range 1e10 to 5e11 Pa");
    }

    #[test]
    fn text_is_parsed_the_same_way_everywhere() {
        let s = spec("wob_kn").unwrap();
        assert_eq!(s.parse(" 120 "), Ok(120.0));
        assert_eq!(s.parse("1.2e2"), Ok(120.0));
        let e = s.parse("zz").unwrap_err().to_string();
        assert_eq!(e, "parameter 'wob_kn' = 'zz' is not a number (allowed range 0 to 400 kN)");
        assert!(s.parse("nan").is_err() && s.parse("inf").is_err() && s.parse("").is_err());
        let mut p = Params::default();
        assert_eq!(p.set_text("rpm", "90"), Ok(90.0));
        assert_eq!(p.rpm, 90.0);
        assert!(p.set_text("bogus", "1").is_err());
    }

    #[test]
    fn values_round_trip_exactly_and_are_validated() {
        let p = Params { rpm: 87.25, wob_kn: 1.0 / 3.0, alpha_deg: 61.0, ..Params::default() };
        let v: Vec<f64> = p.values().collect();
        assert_eq!(v.len(), PARAM_SPECS.len());
        assert_eq!(Params::from_values(&v), Ok(p));
        let short = Params::from_values(&v[1..]);
        let want = ParamError::WrongValueCount { count: v.len() - 1, expected: v.len() };
        assert_eq!(short, Err(want.clone()));
        let text = want.to_string();
        assert!(text.contains(&format!("needs {} values", v.len())), "{text}");
        assert!(text.contains(&format!("{} were given", v.len() - 1)), "{text}");
        let mut bad = v.clone();
        let k = PARAM_SPECS.iter().position(|s| s.name == "rpm").unwrap();
        bad[k] = f64::NAN;
        assert!(matches!(
            Params::from_values(&bad),
            Err(ParamError::OutOfRange { name: "rpm", .. })
        ));
    }

    #[test]
    fn relations_blame_the_changed_parameter() {
        let mut p = Params::default();
        let e = p.set("hole_d", 0.15).unwrap_err();
        assert!(matches!(e, ParamError::Inconsistent { name: "hole_d", .. }), "{e:?}");
        let e = p.set("mu_k", 0.9).unwrap_err();
        assert!(matches!(e, ParamError::Inconsistent { name: "mu_k", .. }), "{e:?}");
    }
}
