//! The maps the app offers and `downhole sweep --map` computes: which two parameters span
//! them, at what resolution, and how long each cell runs. One definition, so the app's map
//! window, its Web Workers and desktop threads, and the CLI compute the same cells.
//!
//! The standard map is inclination 0–90° in 5° steps × rotary speed 0–160 rpm in 10 rpm
//! steps, 20 s per cell: 19 × 17 cells, the same as `downhole sweep --x alpha_deg=0:90:5
//! --y rpm=0:160:10`.

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use downhole_model::{Integrator, Params};

/// Relative tolerance of the cells' adaptive integrator (the CLI's default too).
pub const MAP_RTOL: f64 = Integrator::DEFAULT_RTOL;
/// Simulated time per cell offered in the UI (s); the default is [`DEFAULT_CELL_S`].
pub const CELL_TIMES_S: [f64; 5] = [4.0, 10.0, 20.0, 30.0, 60.0];
/// Default simulated time per cell (s), the standard map's.
pub const DEFAULT_CELL_S: f64 = 20.0;

/// Which two parameters span the map (x to the right, y upward).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapAxes {
    /// Inclination `alpha_deg` (x) × rotary speed `rpm` (y), at the current WOB.
    AlphaRpm,
    /// Weight on bit `wob_kn` (x) × rotary speed `rpm` (y), at the current inclination.
    WobRpm,
    /// "Bit stick-slip vs whirl": WOB (x) × rotary speed up to 300 rpm (y) in a vertical well
    /// with a swirling mud flow (swirl ratio 0.5), the other parameters live. Raising the
    /// speed cures the bit's stick-slip, and past the swirl threshold the fluid drives a
    /// whirl (docs/MODEL-NOTES.md, "Bit stick-slip against whirl").
    StickSlipWhirl,
}

impl MapAxes {
    /// Every choice.
    pub const ALL: [MapAxes; 3] = [Self::AlphaRpm, Self::WobRpm, Self::StickSlipWhirl];

    /// Label for the UI.
    pub const fn label(self) -> &'static str {
        match self {
            Self::AlphaRpm => "inclination × rotary speed",
            Self::WobRpm => "WOB × rotary speed",
            Self::StickSlipWhirl => "bit stick-slip vs whirl",
        }
    }

    /// The parameters this map sets whatever the live ones are (public name, value).
    pub const fn overrides(self) -> &'static [(&'static str, f64)] {
        match self {
            Self::AlphaRpm | Self::WobRpm => &[],
            Self::StickSlipWhirl => &[("alpha_deg", 0.0), ("fluid_swirl", 0.5)],
        }
    }

    /// Name in the JS API and the CLI (`alpha_rpm`, `wob_rpm`).
    pub const fn name(self) -> &'static str {
        match self {
            Self::AlphaRpm => "alpha_rpm",
            Self::WobRpm => "wob_rpm",
            Self::StickSlipWhirl => "stick_slip_whirl",
        }
    }

    /// The axes called `name` ([`MapAxes::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|a| a.name() == name)
    }
}

/// Grid resolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    /// Half the standard's values per axis (10° or 40 kN × 20 rpm).
    Coarse,
    /// The standard map (5° or 20 kN × 10 rpm).
    Standard,
    /// Twice the standard's density (2.5° or 10 kN × 5 rpm).
    Fine,
}

impl Resolution {
    /// Every choice.
    pub const ALL: [Resolution; 3] = [Self::Coarse, Self::Standard, Self::Fine];

    /// Label for the UI, and the name in the JS API and the CLI.
    pub const fn label(self) -> &'static str {
        match self {
            Self::Coarse => "coarse",
            Self::Standard => "standard",
            Self::Fine => "fine",
        }
    }

    /// The resolution called `name` ([`Resolution::label`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|r| r.label() == name)
    }

    fn factor(self) -> f64 {
        match self {
            Self::Coarse => 2.0,
            Self::Standard => 1.0,
            Self::Fine => 0.5,
        }
    }
}

/// One axis of the map: a parameter and its values, ascending, both ends included.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Public parameter name (`alpha_deg`, `wob_kn`, `rpm`).
    pub name: &'static str,
    /// Axis title with the unit.
    pub title: &'static str,
    /// Unit, for ticks and tooltips.
    pub unit: &'static str,
    /// The values.
    pub values: Vec<f64>,
}

impl Axis {
    /// `start, start + step, …, end` ([`downhole_model::inclusive_values`], the CLI's rule,
    /// so float rounding does not drop the last value).
    pub fn range(
        name: &'static str,
        title: &'static str,
        unit: &'static str,
        (start, end, step): (f64, f64, f64),
    ) -> Self {
        let values = downhole_model::inclusive_values(start, end, step).collect();
        Self { name, title, unit, values }
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True when the axis has no values (never for the built-in axes).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

/// What a map computes: axes, resolution and simulated time per cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapSpec {
    /// The two parameters.
    pub axes: MapAxes,
    /// Grid resolution.
    pub resolution: Resolution,
    /// Simulated time per cell (s).
    pub cell_s: f64,
}

impl Default for MapSpec {
    fn default() -> Self {
        Self { axes: MapAxes::AlphaRpm, resolution: Resolution::Standard, cell_s: DEFAULT_CELL_S }
    }
}

impl MapSpec {
    /// The x and y axes.
    pub fn grid(&self) -> (Axis, Axis) {
        let f = self.resolution.factor();
        let rpm = |top: f64, step: f64| {
            Axis::range("rpm", "rotary speed (rpm)", "rpm", (0.0, top, step * f))
        };
        let wob = || Axis::range("wob_kn", "weight on bit (kN)", "kN", (0.0, 200.0, 20.0 * f));
        match self.axes {
            MapAxes::AlphaRpm => (
                Axis::range("alpha_deg", "inclination (deg)", "deg", (0.0, 90.0, 5.0 * f)),
                rpm(160.0, 10.0),
            ),
            MapAxes::WobRpm => (wob(), rpm(160.0, 10.0)),
            MapAxes::StickSlipWhirl => (wob(), rpm(300.0, 20.0)),
        }
    }

    /// The parameters off the axes: `live` with this map's [`MapAxes::overrides`]. The error
    /// is the model's text.
    pub fn base(&self, live: &Params) -> Result<Params, String> {
        let mut p = *live;
        for &(name, value) in self.axes.overrides() {
            p.set_unchecked_relations(name, value).map_err(|e| e.to_string())?;
        }
        p.validate().map_err(|e| e.to_string())?;
        Ok(p)
    }

    /// The spec named by the JS API's `map_start(resolution, cell_s, axes)`: each argument
    /// optional (`None` keeps the default); `resolution` is `coarse`, `standard` or `fine`,
    /// `cell_s` one of [`CELL_TIMES_S`], `axes` `alpha_rpm`, `wob_rpm` or `stick_slip_whirl`.
    /// The error names the
    /// key, the value and what is allowed.
    pub fn from_names(
        resolution: Option<&str>,
        cell_s: Option<f64>,
        axes: Option<&str>,
    ) -> Result<Self, String> {
        let mut spec = Self::default();
        if let Some(r) = resolution {
            spec.resolution = Resolution::from_name(r).ok_or_else(|| {
                format!("map resolution '{r}' is not one of coarse, standard, fine")
            })?;
        }
        if let Some(t) = cell_s {
            if !CELL_TIMES_S.contains(&t) {
                let allowed: Vec<String> = CELL_TIMES_S.iter().map(|t| format!("{t}")).collect();
                return Err(format!("map cell_s = {t} s is not one of {} s", allowed.join(", ")));
            }
            spec.cell_s = t;
        }
        if let Some(a) = axes {
            spec.axes = MapAxes::from_name(a).ok_or_else(|| {
                format!("map axes '{a}' is not one of alpha_rpm, wob_rpm, stick_slip_whirl")
            })?;
        }
        Ok(spec)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standard_grids_and_their_resolutions() {
        let (x, y) = MapSpec::default().grid();
        assert_eq!((x.name, x.len(), y.name, y.len()), ("alpha_deg", 19, "rpm", 17));
        assert_eq!((x.values[0], x.values[18], y.values[16]), (0.0, 90.0, 160.0));
        let coarse = MapSpec { resolution: Resolution::Coarse, ..MapSpec::default() };
        let (x, y) = coarse.grid();
        assert_eq!((x.len(), y.len()), (10, 9));
        let fine = MapSpec { resolution: Resolution::Fine, ..MapSpec::default() };
        let (x, y) = fine.grid();
        assert_eq!((x.len(), y.len()), (37, 33));
        assert_eq!(*x.values.last().expect("values"), 90.0);
        let wob = MapSpec { axes: MapAxes::WobRpm, ..MapSpec::default() };
        let (x, _) = wob.grid();
        assert_eq!((x.name, x.len(), x.values[1]), ("wob_kn", 11, 20.0));
        // The named map: WOB × 0–300 rpm, vertical, mud swirl 0.5, the rest live.
        let named = MapSpec { axes: MapAxes::StickSlipWhirl, ..MapSpec::default() };
        let (x, y) = named.grid();
        assert_eq!((x.name, x.len(), y.len(), y.values[15]), ("wob_kn", 11, 16, 300.0));
        let live = Params { rpm: 90.0, mu_k: 0.25, ..Params::default() };
        let base = named.base(&live).expect("valid");
        assert_eq!((base.alpha_deg, base.fluid_swirl, base.mu_k), (0.0, 0.5, 0.25));
        assert_eq!(MapSpec::default().base(&live), Ok(live), "no overrides");
    }

    #[test]
    fn the_js_names_pick_a_spec_or_say_what_is_allowed() {
        assert_eq!(MapSpec::from_names(None, None, None), Ok(MapSpec::default()));
        let s = MapSpec::from_names(Some("coarse"), Some(4.0), Some("wob_rpm")).expect("valid");
        assert_eq!(
            s,
            MapSpec { axes: MapAxes::WobRpm, resolution: Resolution::Coarse, cell_s: 4.0 }
        );
        let e = MapSpec::from_names(Some("huge"), None, None).unwrap_err();
        assert_eq!(e, "map resolution 'huge' is not one of coarse, standard, fine");
        let e = MapSpec::from_names(None, Some(7.0), None).unwrap_err();
        assert_eq!(e, "map cell_s = 7 s is not one of 4, 10, 20, 30, 60 s");
        assert!(MapSpec::from_names(None, Some(f64::NAN), None).is_err());
        let e = MapSpec::from_names(None, None, Some("x")).unwrap_err();
        assert!(e.contains("'x'") && e.contains("alpha_rpm, wob_rpm, stick_slip_whirl"), "{e}");
    }
}
