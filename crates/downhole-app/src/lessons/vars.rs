//! The names a lesson's checks and texts may use, and their values now: every model
//! parameter, the window metrics, the two states, and a few quantities of the model at the
//! current parameters. All of them come from the model; none is computed here.

use downhole_model::{
    CriticalSpeed, Derived, DriveTuning, LateralState, Metrics, PARAM_SPECS, Params, Start,
    TorsionalState, WELL_SPECS, Well, torsional_period_s,
};

use crate::units::{Quantity, Units};

/// A value a lesson can read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// A number, in the unit its name says (SI unless `_deg`, `_kn`, `rpm`, `_mm`).
    Num(f64),
    /// A state's name (`lateral_state`, `torsional_state`).
    Text(&'static str),
}

/// Everything a lesson reads at one instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Vars {
    values: Vec<(&'static str, Value)>,
    /// The display units a text shows its quantities in (`{name:u}`, `{80 kN}`).
    units: Units,
}

/// What [`Vars::new`] is made from.
#[derive(Clone, Copy, Debug)]
pub struct Sources<'a> {
    /// Simulated time (s).
    pub t: f64,
    /// Window metrics.
    pub metrics: &'a Metrics,
    /// Parameters in use.
    pub params: &'a Params,
    /// Their derived quantities.
    pub derived: &'a Derived,
    /// Critical speed now, and with the stiff drive.
    pub critical: (CriticalSpeed, CriticalSpeed),
    /// Where a reset starts the run.
    pub start: Start,
    /// The well shown (the default well for the presets' or a custom string).
    pub well: Well,
    /// The well the string comes from, if it does (the soft-torque tuning follows it).
    pub string_well: Option<Well>,
    /// The bit's stick-slip period measured in the run (s), if it stick-slips.
    pub stick_slip_period_s: Option<f64>,
}

fn rpm(rad_s: f64) -> f64 {
    rad_s * 60.0 / core::f64::consts::TAU
}

impl Vars {
    /// The values of `s`.
    pub fn new(s: &Sources<'_>) -> Self {
        let m = s.metrics;
        let mut v: Vec<(&'static str, Value)> = Vec::with_capacity(PARAM_SPECS.len() + 40);
        v.extend(PARAM_SPECS.iter().map(|p| (p.name, Value::Num(p.get(s.params)))));
        v.extend(WELL_SPECS.iter().map(|w| (w.name, Value::Num(w.get(&s.well)))));
        let num = |name: &'static str, x: f64| (name, Value::Num(x));
        v.extend([
            num("t", s.t),
            num("contact_fraction", m.contact_fraction),
            num("roll_fraction", m.roll_fraction),
            num("turning_roll_fraction", m.turning_roll_fraction),
            num("fan_span_deg", m.fan_span_deg),
            num("fan_center_deg", m.fan_center_deg),
            num("whirl_revs", m.whirl_revs),
            num("whirl_ratio", m.whirl_ratio),
            num("orbit_mean", m.orbit_mean),
            num("bit_stick_fraction", m.bit_stick_fraction),
            num("ssi", m.ssi),
            num("mean_abs_wall_torque", m.mean_abs_wall_torque),
            num("mean_bit_rpm", rpm(m.mean_phi_dot)),
            num("min_bit_rpm", rpm(m.min_phi_dot)),
            num("max_bit_rpm", rpm(m.max_phi_dot)),
            num("critical_rpm", s.critical.0.rpm().unwrap_or(f64::NAN)),
            num("critical_stiff_rpm", s.critical.1.rpm().unwrap_or(f64::NAN)),
            num("sag_mm", 1e3 * s.derived.free_sag()),
            num("clearance_mm", 1e3 * s.derived.clearance),
            num("lift_off_deg", s.derived.lift_off_inclination_deg()),
            num("lateral_rpm", rpm(s.derived.lateral_frequency())),
            num("swirl_whirl_rpm", rpm(s.derived.swirl_whirl_speed(s.params.fluid_swirl))),
            num(
                "soft_torque",
                f64::from(
                    DriveTuning::of_for(s.params, s.string_well.as_ref())
                        == Some(DriveTuning::SoftTorque),
                ),
            ),
            num("start_steady", f64::from(s.start == Start::SteadyDrilling)),
            num("torsional_period_s", torsional_period_s(s.params)),
            // 0 while the bit does not stick-slip (a check "> 0" waits for a measurement).
            num("stick_slip_period_s", s.stick_slip_period_s.unwrap_or(0.0)),
        ]);
        v.push(("lateral_state", Value::Text(LateralState::classify(m).as_str())));
        v.push(("torsional_state", Value::Text(TorsionalState::classify(m).as_str())));
        Self { values: v, units: Units::Si }
    }

    /// The same values, quoted in `units` by the texts.
    pub fn with_units(self, units: Units) -> Self {
        Self { units, ..self }
    }

    /// The display units of the texts.
    pub fn units(&self) -> Units {
        self.units
    }

    /// The quantity of the number called `name`, and the factor from its unit to the model
    /// unit, when it is a length, force or torque (`sag_mm` is a small length in mm).
    pub fn quantity(name: &str) -> Option<(Quantity, f64)> {
        match name {
            "sag_mm" | "clearance_mm" => Some((Quantity::SmallLength, 1e-3)),
            "mean_abs_wall_torque" => Some((Quantity::Torque, 1.0)),
            "span" | "depth_m" | "bha_length_m" => Some((Quantity::Length, 1.0)),
            _ => {
                let spec = PARAM_SPECS.iter().find(|p| p.name == name)?;
                match Quantity::of_unit(spec.unit)? {
                    // Diameters and the unbalance are small lengths; the span is the only
                    // parameter in metres that is not.
                    (Quantity::Length, f) => Some((Quantity::SmallLength, f)),
                    q => Some(q),
                }
            }
        }
    }

    /// The value called `name`.
    pub fn get(&self, name: &str) -> Option<Value> {
        self.values.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
    }

    /// Every name, in order.
    pub fn names(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.values.iter().map(|(n, _)| *n)
    }

    /// The values of the live run of `lab`, quoted in `units`.
    pub fn of_lab(lab: &crate::lab::Lab, units: Units) -> Self {
        let model = lab.sim().model();
        Self::new(&Sources {
            t: lab.time(),
            metrics: lab.metrics(),
            params: &model.params,
            derived: &model.derived,
            critical: (lab.critical_speed(), lab.critical_speed_with(DriveTuning::Stiff)),
            start: lab.start(),
            well: lab.string().shown_well(),
            string_well: lab.well().copied(),
            stick_slip_period_s: lab.stick_slip_period_s(),
        })
        .with_units(units)
    }

    /// Set the number `name` (tests: a value no default run gives).
    #[cfg(test)]
    pub fn set_num(&mut self, name: &'static str, x: f64) {
        match self.values.iter_mut().find(|(n, _)| *n == name) {
            Some((_, v)) => *v = Value::Num(x),
            None => self.values.push((name, Value::Num(x))),
        }
    }

    /// The values of a default run at t = 0 (for checking the names a lesson uses).
    pub fn example() -> Self {
        let params = Params::default();
        let derived = Derived::new(&params);
        Self::new(&Sources {
            t: 0.0,
            metrics: &Metrics::default(),
            params: &params,
            derived: &derived,
            critical: (CriticalSpeed::Never, CriticalSpeed::Never),
            start: Start::Rest,
            well: Well::default(),
            string_well: None,
            stick_slip_period_s: None,
        })
    }
}
