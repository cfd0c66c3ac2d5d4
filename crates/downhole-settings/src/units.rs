//! Display units: SI or oilfield ("Field"). Only what is *shown* is converted; the
//! simulation always runs on the model's own units. Every conversion of the app lives here:
//! the views and panels ask for a [`Conv`] and never multiply by a unit factor themselves.

/// The unit system of the display.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Units {
    /// SI (mm, kN, kN·m, m/s, kg/m³).
    #[default]
    Si,
    /// Oilfield units (in, klbf, kft·lbf, ft/s, ppg).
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
/// Metres to feet.
pub const FT_PER_M: f64 = IN_PER_M / 12.0;
/// Newtons to pounds-force.
pub const LBF_PER_N: f64 = 1.0 / 4.448_221_615_260_5;
/// Pascals to pounds-force per square inch.
pub const PSI_PER_PA: f64 = 1.0 / 6_894.757_293_168;
/// kg·m² to lb·ft² (pound-mass).
pub const LBFT2_PER_KGM2: f64 = 1.0 / (0.453_592_37 * 0.3048 * 0.3048);
/// Radians per second to revolutions per minute.
pub const RPM_PER_RAD_S: f64 = 60.0 / std::f64::consts::TAU;
/// Radians to degrees (the factor of `f64::to_degrees`).
pub const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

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
            (Self::Field, "m/s") => Conv { factor: FT_PER_M, unit: "ft/s" },
            (Self::Field, "N/m") => Conv { factor: LBF_PER_N / IN_PER_M, unit: "lbf/in" },
            (Self::Field, "Pa") => Conv { factor: PSI_PER_PA, unit: "psi" },
            (Self::Field, "kg m2") => Conv { factor: LBFT2_PER_KGM2, unit: "lb ft2" },
            (Self::Field, "N m/rad") => Conv { factor: FTLBF_PER_NM, unit: "ft lbf/rad" },
            (Self::Field, "N m s/rad") => Conv { factor: FTLBF_PER_NM, unit: "ft lbf s/rad" },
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

    /// Depths and lengths along the hole (measured depth, BHA length) from metres: m or ft.
    pub fn depth(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1.0, unit: "m" },
            Self::Field => Conv { factor: FT_PER_M, unit: "ft" },
        }
    }

    /// Mud density from kg/m³: specific gravity (SG) or pounds per gallon (ppg), as crews
    /// weigh mud.
    pub fn mud_density(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1e-3, unit: "SG" },
            Self::Field => Conv { factor: PPG_PER_KGM3, unit: "ppg" },
        }
    }

    /// Torque from N·m.
    pub fn torque(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1e-3, unit: "kN·m" },
            Self::Field => Conv { factor: FTLBF_PER_NM * 1e-3, unit: "kft·lbf" },
        }
    }

    /// Small torques (the wall friction's) from N·m: N·m or ft·lbf.
    pub fn small_torque(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1.0, unit: "N·m" },
            Self::Field => Conv { factor: FTLBF_PER_NM, unit: "ft·lbf" },
        }
    }

    /// Force from N.
    pub fn force(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1e-3, unit: "kN" },
            Self::Field => Conv { factor: KLBF_PER_KN * 1e-3, unit: "klbf" },
        }
    }

    /// Velocity of a point (lateral velocities, slip velocity) from m/s.
    pub fn velocity(self) -> Conv {
        match self {
            Self::Si => Conv { factor: 1.0, unit: "m/s" },
            Self::Field => Conv { factor: FT_PER_M, unit: "ft/s" },
        }
    }

    /// Rotary speed (bit, top drive) from rad/s: rpm in both systems.
    pub fn rotary_speed(self) -> Conv {
        Conv { factor: RPM_PER_RAD_S, unit: "rpm" }
    }

    /// Angles (β from the low side) from radians: degrees in both systems.
    pub fn angle(self) -> Conv {
        Conv { factor: DEG_PER_RAD, unit: "°" }
    }

    /// Decimals that show a small length (geometry line, readout) to about 0.1 mm.
    pub const fn small_length_decimals(self) -> usize {
        match self {
            Self::Si => 1,
            Self::Field => 2,
        }
    }
}

/// A quantity that sentences quote (lesson texts, state explanations, quiz verdicts), so that
/// every sentence words it in the display units through [`Units::text`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// A lateral displacement or a diameter (model unit: m): mm or in.
    SmallLength,
    /// A length along the string (model unit: m): m or ft.
    Length,
    /// A force (model unit: N): kN or klbf.
    Force,
    /// A torque (model unit: N·m): N·m under 1 kN·m, else kN·m; ft·lbf under 1 kft·lbf,
    /// else kft·lbf.
    Torque,
}

impl Quantity {
    /// The quantity a unit written in a text stands for, and the factor from that unit to the
    /// model unit (`"kN"` is a force, 1000 N per kN); `None` for a unit sentences need not
    /// convert (rpm, °, %, s).
    pub fn of_unit(unit: &str) -> Option<(Self, f64)> {
        Some(match unit {
            "mm" => (Self::SmallLength, 1e-3),
            "in" => (Self::SmallLength, 0.0254),
            "m" => (Self::Length, 1.0),
            "ft" => (Self::Length, 0.3048),
            "N" => (Self::Force, 1.0),
            "kN" => (Self::Force, 1e3),
            "klbf" => (Self::Force, 1e3 / KLBF_PER_KN),
            "N·m" | "N m" => (Self::Torque, 1.0),
            "kN·m" | "kN m" => (Self::Torque, 1e3),
            "ft·lbf" | "ft lbf" => (Self::Torque, 1.0 / FTLBF_PER_NM),
            _ => return None,
        })
    }
}

impl Units {
    /// `value` (in the model unit of `q`) as a sentence quotes it: the number in the display
    /// unit, with sensible decimals, a space and the unit ("25.4 mm", "1.00 in", "850 N·m",
    /// "1.2 kN·m", "22 klbf"). A small torque keeps its digits: 0.1 kN·m reads "100 N·m".
    pub fn text(self, q: Quantity, value: f64) -> String {
        let (c, decimals) = match q {
            Quantity::SmallLength => (self.small_length(), self.small_length_decimals()),
            Quantity::Length => match self {
                Self::Si => (Conv { factor: 1.0, unit: "m" }, 0),
                Self::Field => (Conv { factor: FT_PER_M, unit: "ft" }, 0),
            },
            Quantity::Force => {
                let c = self.force();
                (c, if c.show(value).abs() < 10.0 { 1 } else { 0 })
            }
            Quantity::Torque => {
                let big = self.torque();
                if big.show(value).abs() < 1.0 { (self.small_torque(), 0) } else { (big, 1) }
            }
        };
        format!("{:.*} {}", decimals, c.show(value), c.unit)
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
        assert!((Units::Field.velocity().show(0.3048) - 1.0).abs() < 1e-12);
        assert!((Units::Si.small_length().show(0.2159) - 215.9).abs() < 1e-9);
        assert!((Units::Field.param("Pa").show(210e9) - 30.457_8e6).abs() < 1e3);
        assert!((Units::Field.param("kg m2").show(1.0) - 23.730_36).abs() < 1e-4);
        assert!((Units::Field.param("N/m").show(175.126_8) - 1.0).abs() < 1e-6);
        for u in [Units::Si, Units::Field] {
            let rpm = u.rotary_speed();
            assert!((rpm.show(std::f64::consts::TAU) - 60.0).abs() < 1e-12);
            assert_eq!(rpm.unit, "rpm");
            assert_eq!(u.angle().show(0.75).to_bits(), 0.75_f64.to_degrees().to_bits());
        }
        // Every parameter unit of the model has a Field conversion or is unit-free.
        for s in downhole_model::PARAM_SPECS {
            let c = Units::Field.param(s.unit);
            let same = ["deg", "rpm", "-", "s", "s/rad", "rad/s"];
            assert!(c.factor != 1.0 || same.contains(&s.unit), "{}: {}", s.name, s.unit);
        }
    }

    #[test]
    fn sentences_quote_quantities_in_the_display_units() {
        use Quantity as Q;
        assert_eq!(Units::Si.text(Q::SmallLength, 0.0254), "25.4 mm");
        assert_eq!(Units::Field.text(Q::SmallLength, 0.0254), "1.00 in");
        assert_eq!(Units::Si.text(Q::Length, 12.0), "12 m");
        assert_eq!(Units::Field.text(Q::Length, 12.0), "39 ft");
        assert_eq!(Units::Si.text(Q::Force, 100e3), "100 kN");
        assert_eq!(Units::Si.text(Q::Force, 8.67e3), "8.7 kN");
        assert_eq!(Units::Field.text(Q::Force, 100e3), "22 klbf");
        // A small torque is not rounded away: 0.1 kN·m reads in N·m.
        assert_eq!(Units::Si.text(Q::Torque, 100.0), "100 N·m");
        assert_eq!(Units::Si.text(Q::Torque, 1_234.0), "1.2 kN·m");
        assert_eq!(Units::Field.text(Q::Torque, 100.0), "74 ft·lbf");
        assert_eq!(Units::Field.text(Q::Torque, 13_558.18), "10.0 kft·lbf");
        assert_eq!(Quantity::of_unit("kN"), Some((Q::Force, 1e3)));
        assert_eq!(Quantity::of_unit("rpm"), None);
    }
}
