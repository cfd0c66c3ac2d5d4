//! The well and the drill string in a driller's words (MODEL.md section 9): the bit's
//! measured depth, the drill pipe's outer diameter and bore, and the length of the BHA
//! (collars). With the collar size, the steel and the rest of [`Params`] they give the two
//! torsional parameters no driller knows, `k_tors` and `j_bha`.
//!
//! Units: metres, as the names say (`_m`); the app shows them in feet and inches. The table
//! [`WELL_SPECS`] is the one list of names, defaults, ranges and meanings, checked the way
//! [`crate::PARAM_SPECS`] is (the same [`ParamError`] texts).

use core::f64::consts::PI;

use crate::math::sqrt;
use crate::params::{ParamError, ParamSpec, Params, spec_table};
use crate::top_drive::{DriveTuning, STICK_SLIP_FREQUENCY};

/// Poisson's ratio of the steel, for the shear modulus `G = youngs / (2 (1 + ν))`.
pub const POISSON_RATIO: f64 = 0.3;

/// Description of one key of a well: its name, default, unit, range and meaning.
pub type WellSpec = ParamSpec<Well>;

spec_table! {
    /// The well and string above the modelled span: what a driller gives instead of
    /// `k_tors` and `j_bha`. Metres; the defaults are MODEL.md section 9's default well, the
    /// description of [`Params::default`]'s string.
    struct Well;
    /// Every key of a [`Well`], with its default, unit and range.
    table WELL_SPECS;
    /// Measured depth of the bit (m).
    depth_m: 3220.0, "m", [500.0, 8000.0], Well, "measured depth of the bit";
    /// Drill-pipe outer diameter (m): 5 in.
    pipe_od_m: 5.0 * INCH, "m", [0.06, 0.2], Well, "drill-pipe outer diameter (5 in)";
    /// Drill-pipe bore (m): 4.276 in.
    pipe_id_m: 4.276 * INCH, "m", [0.02, 0.19], Well, "drill-pipe bore (4.276 in)";
    /// Length of the BHA, the collars above the bit (m).
    bha_length_m: 192.0, "m", [10.0, 1000.0], Well, "length of the BHA (collars) above the bit";
}

/// One inch (m).
const INCH: f64 = 0.0254;

/// The key `name` of a well, if there is one.
pub fn well_spec(name: &str) -> Option<&'static WellSpec> {
    WELL_SPECS.iter().find(|s| s.name == name)
}

/// The torsional parameters a well gives, and what they mean on the rig.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WellTorsion {
    /// Torsional stiffness of the drill pipe (N·m/rad).
    pub k_tors: f64,
    /// Torsional inertia of the BHA plus a third of the pipe (kg·m²).
    pub j_bha: f64,
}

/// Polar second moment of area of a tube (m⁴).
fn polar_moment(od: f64, id: f64) -> f64 {
    PI * (od * od * od * od - id * id * id * id) / 32.0
}

/// The first torsional period of the string with the top drive held, `2π √(j_bha / k_tors)`
/// (s): the period of stick-slip's swing.
pub fn torsional_period_s(p: &Params) -> f64 {
    2.0 * PI * sqrt(p.j_bha / p.k_tors)
}

impl Well {
    /// Set key `name` after checking its range (the relations are checked by
    /// [`Well::validate`]). On error nothing changes.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let s = well_spec(name)
            .ok_or(ParamError::Unknown { name: crate::params::NameBuf::new(name) })?;
        s.check(value)?;
        (s.set)(self, value);
        Ok(())
    }

    /// Check every key against its range and the relations: the BHA shorter than the well,
    /// the bore narrower than the pipe.
    pub fn validate(&self) -> Result<(), ParamError> {
        for s in WELL_SPECS {
            s.check(s.get(self))?;
        }
        if self.bha_length_m >= self.depth_m {
            return Err(ParamError::Inconsistent {
                name: "bha_length_m",
                value: self.bha_length_m,
                rule: "bha_length_m < depth_m",
                other: self.depth_m,
            });
        }
        if self.pipe_id_m >= self.pipe_od_m {
            return Err(ParamError::Inconsistent {
                name: "pipe_id_m",
                value: self.pipe_id_m,
                rule: "pipe_id_m < pipe_od_m",
                other: self.pipe_od_m,
            });
        }
        Ok(())
    }

    /// Length of drill pipe above the BHA (m).
    pub fn pipe_length_m(&self) -> f64 {
        self.depth_m - self.bha_length_m
    }

    /// `k_tors` and `j_bha` of this well with the collars, steel and modulus of `p`
    /// (MODEL.md section 9). The well should be valid ([`Well::validate`]).
    pub fn torsion(&self, p: &Params) -> WellTorsion {
        let shear_modulus = p.youngs / (2.0 * (1.0 + POISSON_RATIO));
        let pipe = polar_moment(self.pipe_od_m, self.pipe_id_m);
        let pipe_length = self.pipe_length_m();
        let collars = polar_moment(p.collar_od, p.collar_id);
        WellTorsion {
            k_tors: shear_modulus * pipe / pipe_length,
            j_bha: p.rho_steel * collars * self.bha_length_m
                + p.rho_steel * pipe * pipe_length / 3.0,
        }
    }

    /// The drill pipe's characteristic torsional impedance `Z = I_p sqrt(G ρ)` (N·m·s/rad),
    /// with the steel of `p`: what a soft-torque drive matches to absorb the torsional wave.
    /// It depends on the pipe's size and steel, not on its length.
    pub fn pipe_impedance(&self, p: &Params) -> f64 {
        let shear_modulus = p.youngs / (2.0 * (1.0 + POISSON_RATIO));
        polar_moment(self.pipe_od_m, self.pipe_id_m) * sqrt(shear_modulus * p.rho_steel)
    }

    /// `p` with the `k_tors` and `j_bha` of this well, checked: the well's own keys and
    /// relations first, then the parameter set (a string whose stiffness is outside
    /// `k_tors`'s range, or too stiff for the step, is refused with the model's error).
    pub fn apply(&self, p: &Params) -> Result<Params, ParamError> {
        self.validate()?;
        let t = self.torsion(p);
        let mut out = *p;
        out.set_unchecked_relations("k_tors", t.k_tors)?;
        out.set_unchecked_relations("j_bha", t.j_bha)?;
        out.validate()?;
        Ok(out)
    }
}

/// The stick-slip frequency of the string of `p` (rad/s): [`STICK_SLIP_FREQUENCY`], the
/// default string's, scaled by the ratio of the torsional periods (the stick-slip cycle is
/// 1.1 to 1.16 times the string's first torsional period at 2 000, 3 220 and 6 000 m:
/// docs/MODEL-NOTES.md, "Soft torque on your well"); exactly [`STICK_SLIP_FREQUENCY`] for
/// the default string.
pub fn stick_slip_frequency(p: &Params) -> f64 {
    STICK_SLIP_FREQUENCY * torsional_period_s(&Params::default()) / torsional_period_s(p)
}

/// The top drive's tunings on a well's string (MODEL.md sections 8 and 9). Here, not in
/// `top_drive.rs`, because they need the well: [`DriveTuning::gains`] knows only the
/// parameters, and its `PIPE_INERTIA` and `STICK_SLIP_FREQUENCY` are the default string's.
impl DriveTuning {
    /// The gains `(kp, ki)` of this tuning for the string of `p`, taken from `well` when the
    /// string is that well's: the soft-torque drive then matches that pipe's own
    /// characteristic impedance ([`Well::pipe_impedance`], which the pipe's length does not
    /// change) and the string's own stick-slip frequency ([`stick_slip_frequency`]). Without
    /// a well (the presets' string, or one set by hand) these are [`DriveTuning::gains`].
    pub fn gains_for(self, p: &Params, well: Option<&Well>) -> (f64, f64) {
        match (self, well) {
            (Self::SoftTorque, Some(w)) => {
                let ws = stick_slip_frequency(p);
                (w.pipe_impedance(p), p.j_td * ws * ws)
            }
            _ => self.gains(p),
        }
    }

    /// The tuning `p` uses on the string of `well` ([`DriveTuning::gains_for`]), if its gains
    /// are one of them (within 0.5 %, as [`DriveTuning::of`]).
    pub fn of_for(p: &Params, well: Option<&Well>) -> Option<Self> {
        Self::ALL.into_iter().find(|t| {
            let (kp, ki) = t.gains_for(p, well);
            (p.kp - kp).abs() <= 5e-3 * kp && (p.ki - ki).abs() <= 5e-3 * ki
        })
    }
}

/// A tube from a table of standard oilfield sizes (drill pipe or drill collars), named as
/// the rig names it: nominal size in inches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TubeSize {
    /// Nominal outer diameter, as the rig says it ("5", "6½").
    pub od_in: &'static str,
    /// What tells two bores of one size apart: the pipe's nominal weight ("19.50 lb/ft"), or
    /// the collar's bore ("2 13/16").
    pub grade: &'static str,
    /// Outer diameter (m).
    pub od_m: f64,
    /// Bore (m).
    pub id_m: f64,
}

/// A bit (and so the hole it drills) from the table of standard sizes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BitSize {
    /// Nominal diameter, as the rig says it ("8½").
    pub name_in: &'static str,
    /// Diameter (m): the hole's diameter, and twice the bit's radius.
    pub d_m: f64,
}

const fn pipe(od_in: &'static str, grade: &'static str, od: f64, id: f64) -> TubeSize {
    TubeSize { od_in, grade, od_m: od * INCH, id_m: id * INCH }
}

/// Drill pipe, API 5DP sizes with their common nominal weights and bores (in).
pub const DRILL_PIPE_SIZES: [TubeSize; 13] = [
    pipe("3½", "13.30 lb/ft", 3.5, 2.764),
    pipe("3½", "15.50 lb/ft", 3.5, 2.602),
    pipe("4", "14.00 lb/ft", 4.0, 3.340),
    pipe("4½", "16.60 lb/ft", 4.5, 3.826),
    pipe("4½", "20.00 lb/ft", 4.5, 3.640),
    pipe("5", "19.50 lb/ft", 5.0, 4.276),
    pipe("5", "25.60 lb/ft", 5.0, 4.000),
    pipe("5½", "21.90 lb/ft", 5.5, 4.778),
    pipe("5½", "24.70 lb/ft", 5.5, 4.670),
    pipe("5⅞", "23.40 lb/ft", 5.875, 5.153),
    pipe("5⅞", "26.30 lb/ft", 5.875, 5.045),
    pipe("6⅝", "25.20 lb/ft", 6.625, 5.965),
    pipe("6⅝", "27.70 lb/ft", 6.625, 5.901),
];

/// Drill collars, common OD × bore (in). The 6½ × 2 13/16 in collar is the default's
/// (`collar_od` 0.1651 m, `collar_id` 0.0714 m).
pub const COLLAR_SIZES: [TubeSize; 7] = [
    pipe("4¾", "2¼", 4.75, 2.25),
    pipe("6¼", "2 13/16", 6.25, 2.8125),
    TubeSize { od_in: "6½", grade: "2 13/16", od_m: 0.1651, id_m: 0.0714 },
    pipe("6¾", "2 13/16", 6.75, 2.8125),
    pipe("8", "2 13/16", 8.0, 2.8125),
    pipe("9½", "3", 9.5, 3.0),
    pipe("11", "3", 11.0, 3.0),
];

const fn bit(name_in: &'static str, d: f64) -> BitSize {
    BitSize { name_in, d_m: d * INCH }
}

/// Bits, and the holes they drill (in). The 8½ in bit is the default's (`hole_d` 0.2159 m).
pub const BIT_SIZES: [BitSize; 6] = [
    bit("6", 6.0),
    bit("6⅛", 6.125),
    bit("8½", 8.5),
    bit("9⅞", 9.875),
    bit("12¼", 12.25),
    bit("17½", 17.5),
];

/// The entry of `sizes` with this outer diameter and bore (to 0.1 mm), if there is one.
pub fn tube_size(sizes: &[TubeSize], od_m: f64, id_m: f64) -> Option<&TubeSize> {
    sizes.iter().find(|s| (s.od_m - od_m).abs() < 1e-4 && (s.id_m - id_m).abs() < 1e-4)
}

/// The bit of this diameter (to 0.1 mm), if it is a standard size.
pub fn bit_size(d_m: f64) -> Option<&'static BitSize> {
    BIT_SIZES.iter().find(|b| (b.d_m - d_m).abs() < 1e-4)
}

/// `p` drilled with bit `d_m`: the hole's diameter and the bit's radius together.
pub fn with_bit(p: &Params, d_m: f64) -> Params {
    Params { hole_d: d_m, bit_r: d_m / 2.0, ..*p }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_relations_name_both_keys() {
        let mut w = Well::default();
        w.set("bha_length_m", 600.0).unwrap();
        w.set("depth_m", 550.0).unwrap();
        let e = w.validate().unwrap_err().to_string();
        assert!(e.contains("'bha_length_m'") && e.contains("depth_m"), "{e}");
        let mut w = Well::default();
        w.set("pipe_id_m", 0.13).unwrap();
        let e = w.validate().unwrap_err().to_string();
        assert!(e.contains("pipe_id_m < pipe_od_m"), "{e}");
        let e = Well::default().set("depth_m", 9000.0).unwrap_err().to_string();
        assert_eq!(e, "parameter 'depth_m' = 9000 is outside the allowed range 500 to 8000 m");
        assert!(Well::default().set("depth_m", f64::NAN).is_err());
        assert!(Well::default().set("depth", 1000.0).is_err(), "unknown key");
    }

    /// The tables hold the defaults, and every size fits its key's range.
    #[test]
    fn the_size_tables_hold_the_defaults() {
        let (p, w) = (Params::default(), Well::default());
        assert!(tube_size(&DRILL_PIPE_SIZES, w.pipe_od_m, w.pipe_id_m).is_some());
        assert!(tube_size(&COLLAR_SIZES, p.collar_od, p.collar_id).is_some());
        assert_eq!(bit_size(p.hole_d).map(|b| b.name_in), Some("8½"));
        for s in DRILL_PIPE_SIZES {
            let mut w = Well::default();
            w.set("pipe_od_m", s.od_m).unwrap();
            w.set("pipe_id_m", s.id_m).unwrap();
            w.validate().unwrap();
        }
        for s in COLLAR_SIZES {
            assert!(s.id_m < s.od_m && s.od_m > 0.05 && s.od_m < 0.65, "{s:?}");
        }
        let b = with_bit(&p, BIT_SIZES[5].d_m);
        assert_eq!((b.hole_d, b.bit_r), (17.5 * INCH, 17.5 * INCH / 2.0));
    }
}
