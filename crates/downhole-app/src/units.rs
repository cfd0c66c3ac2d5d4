//! Display units: SI or oilfield ("Field"). Only what is *shown* is converted; the
//! simulation always runs on the model's own units.

/// The unit system of the display.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Units {
    /// SI (mm, kN, kN·m, kg/m³).
    #[default]
    Si,
    /// Oilfield units (in, klbf, kft·lbf, ppg).
    Field,
}

/// Metres to inches.
pub const IN_PER_M: f64 = 1.0 / 0.0254;
/// Kilonewtons to kilo-pounds-force.
pub const KLBF_PER_KN: f64 = 1.0 / 4.448_221_615_260_5;
/// Newton-metres to foot-pounds-force.
pub const FTLBF_PER_NM: f64 = 1.0 / 1.355_817_948_331_4;
/// kg/m³ to pounds per US gallon.
pub const PPG_PER_KGM3: f64 = 1.0 / 119.826_427_316_6;

/// A display conversion: shown = model value × factor, in `unit`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conv {
    /// Multiply the model value by this to get the shown value.
    pub factor: f64,
    /// The unit of the shown value.
    pub unit: &'static str,
}

impl Conv {
    /// Model value to shown value.
    pub fn show(&self, v: f64) -> f64 {
        v * self.factor
    }
    /// Shown value back to the model value.
    pub fn back(&self, v: f64) -> f64 {
        v / self.factor
    }
}

impl Units {
    /// Label for the switch.
    pub const fn label(self) -> &'static str {
        match self {
            Self::Si => "SI",
            Self::Field => "Field",
        }
    }

    /// Conversion of a parameter from its model unit (the unit string of the parameter
    /// table) to the display unit.
    pub fn param(self, model_unit: &'static str) -> Conv {
        match (self, model_unit) {
            (Self::Field, "m") => Conv { factor: IN_PER_M, unit: "in" },
            (Self::Field, "kN") => Conv { factor: KLBF_PER_KN, unit: "klbf" },
            (Self::Field, "kg/m3") => Conv { factor: PPG_PER_KGM3, unit: "ppg" },
            (Self::Field, "m/s") => Conv { factor: IN_PER_M / 12.0, unit: "ft/s" },
            (_, u) => Conv { factor: 1.0, unit: u },
        }
    }

    /// Small lengths (lateral displacement) from metres.
    pub fn small_length(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1000.0, unit: "mm" },
            Self::Field => Conv { factor: IN_PER_M, unit: "in" },
        }
    }

    /// Torque from N·m.
    pub fn torque(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1e-3, unit: "kN·m" },
            Self::Field => Conv { factor: FTLBF_PER_NM * 1e-3, unit: "kft·lbf" },
        }
    }

    /// Force from N.
    pub fn force(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1e-3, unit: "kN" },
            Self::Field => Conv { factor: KLBF_PER_KN * 1e-3, unit: "klbf" },
        }
    }

    /// Speed of a point (m/s) shown in mm/s or in/s.
    pub fn small_speed(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1000.0, unit: "mm/s" },
            Self::Field => Conv { factor: IN_PER_M, unit: "in/s" },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_round_trip_and_match_known_values() {
        let c = Units::Field.param("kN");
        assert!((c.show(100.0) - 22.480_894).abs() < 1e-5);
        assert!((c.back(c.show(123.0)) - 123.0).abs() < 1e-9);
        assert!((Units::Field.param("m").show(0.2159) - 8.5).abs() < 1e-9);
        assert_eq!(Units::Si.param("kN").factor, 1.0);
        assert_eq!(Units::Field.param("deg").unit, "deg");
        assert!((Units::Field.torque().show(1_355.817_948_331_4) - 1.0).abs() < 1e-12);
    }
}
