//! Named scenarios that teach something. Each preset is a set of overrides on the defaults.

use crate::params::Params;

/// A named scenario.
#[derive(Clone, Copy, Debug)]
pub struct Preset {
    /// Short machine name (CLI `--preset`, URL `preset=`).
    pub id: &'static str,
    /// Display title.
    pub title: &'static str,
    /// What it shows, in a sentence or two.
    pub description: &'static str,
    /// Parameter overrides on the defaults: (public name, value).
    pub overrides: &'static [(&'static str, f64)],
}

impl Preset {
    /// The full parameter set of this preset.
    pub fn params(&self) -> Params {
        let mut p = Params::default();
        for &(name, value) in self.overrides {
            // Presets are checked by a unit test; a bad entry is skipped rather than panicking.
            let _ = p.set_unchecked_relations(name, value);
        }
        p
    }
}

/// Every preset, the default first.
pub static PRESETS: &[Preset] = &[
    Preset {
        id: "horizontal",
        title: "Horizontal section",
        description: "90 deg, 60 rpm, 100 kN: the collar lies on the low side, creeps up the wall \
                      while the bit sticks, slips back when gravity wins; the bit stick-slips.",
        overrides: &[("alpha_deg", 90.0), ("rpm", 60.0), ("wob_kn", 100.0)],
    },
    Preset {
        id: "build60",
        title: "Build section, 60 deg",
        description: "60 deg: less of the weight presses on the wall, so less wall friction.",
        overrides: &[("alpha_deg", 60.0), ("rpm", 60.0), ("wob_kn", 100.0)],
    },
    Preset {
        id: "build30",
        title: "Build section, 30 deg",
        description: "30 deg: close to the inclination where the span lifts off the low side.",
        overrides: &[("alpha_deg", 30.0), ("rpm", 60.0), ("wob_kn", 100.0)],
    },
    Preset {
        id: "vertical",
        title: "Vertical well",
        description: "0 deg: no weight presses the collar on the wall; it rotates centred \
                      (pure rotation) while the bit still stick-slips.",
        overrides: &[("alpha_deg", 0.0), ("rpm", 60.0), ("wob_kn", 100.0)],
    },
    Preset {
        id: "smooth",
        title: "Smooth drilling",
        description: "90 deg, 150 rpm, 60 kN: faster rotation and less WOB cure bit stick-slip; \
                      the collar slides on the low side.",
        overrides: &[("alpha_deg", 90.0), ("rpm", 150.0), ("wob_kn", 60.0)],
    },
    Preset {
        id: "swirl_whirl",
        title: "Forward whirl (fluid swirl)",
        description: "Vertical well near the span's lateral resonance, with a swirling mud \
                      flow: the unbalance drives a forward whirl, and the swirl, cancelling part \
                      of the damping, grows it until the collar rubs round the wall.",
        overrides: &[
            ("alpha_deg", 0.0),
            ("rpm", 120.0),
            ("wob_kn", 60.0),
            ("fluid_swirl", 0.5),
            ("zeta_lat", 0.02),
            ("mu_s", 0.1),
            ("mu_k", 0.05),
            // MODEL.md's default unbalance: with the 2 mm of this code's default the orbit
            // stays off the wall (docs/MODEL-NOTES.md, "Fan span").
            ("ecc", 0.003),
        ],
    },
    Preset {
        id: "backward_whirl",
        title: "Backward whirl",
        description: "Vertical well, 250 rpm, light WOB, an unbalanced collar in a stiff (rock) \
                      wall and light lateral damping: the collar rolls round the hole against \
                      the rotation, about three times per turn, pressed hard into the wall. \
                      The set of docs/MODEL-NOTES.md (wall friction 0.5 / 0.45, in the field's \
                      range; the unbalance and damping are the least extreme that whirl).",
        overrides: &[
            ("alpha_deg", 0.0),
            ("rpm", 250.0),
            ("wob_kn", 50.0),
            ("ecc", 0.016),
            ("zeta_lat", 0.01),
            ("mu_s", 0.5),
            ("mu_k", 0.45),
            ("k_wall", 1e8),
            ("dt", 2e-5),
        ],
    },
    Preset {
        id: "soft_torque",
        title: "Soft-torque top drive",
        description: "The horizontal case with the top drive tuned as a soft-torque system \
                      (kp = the pipe's impedance, ki cancelling the drive's inertia at the \
                      stick-slip frequency): at the same WOB and speed the bit no longer sticks.",
        overrides: &[
            ("alpha_deg", 90.0),
            ("rpm", 60.0),
            ("wob_kn", 100.0),
            ("kp", 297.8),
            ("ki", 1181.6),
        ],
    },
    Preset {
        id: "near_buckling",
        title: "High WOB near buckling",
        description: "A 15 m span at 315 kN, 97 % of its Euler load (324 kN): the lateral \
                      stiffness collapses to its floor and the collar is pressed hard into the \
                      wall.",
        // P_cr = π² EI / L² scales as 1/L²: 507 kN for the default 12 m span, out of the WOB
        // range (at most 400 kN) at 0.95 P_cr = 481 kN; 324 kN at 15 m.
        overrides: &[("alpha_deg", 90.0), ("rpm", 60.0), ("wob_kn", 315.0), ("span", 15.0)],
    },
];

/// Look up a preset by id.
pub fn preset(id: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.id == id)
}
