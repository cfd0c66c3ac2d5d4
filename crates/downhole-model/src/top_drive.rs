//! Top drive: PI speed controller and the drill pipe as a torsional spring–damper, and the
//! two tunings of the controller the app offers (MODEL.md section 8).

/// Constants of the top drive and pipe, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TopDrive {
    /// Speed set point Ω (rad/s).
    pub omega: f64,
    /// Proportional gain (N·m·s/rad).
    pub kp: f64,
    /// Integral gain (N·m/rad).
    pub ki: f64,
    /// Pipe torsional stiffness (N·m/rad).
    pub k_tors: f64,
    /// Pipe internal damping (N·m·s/rad).
    pub c_tors: f64,
}

impl TopDrive {
    /// T_motor = kp (Ω − θ̇) + ki ξ.
    #[inline]
    pub fn motor_torque(&self, theta_dot: f64, xi: f64) -> f64 {
        self.kp * (self.omega - theta_dot) + self.ki * xi
    }

    /// T_string = k_t (θ − φ) + c_t (θ̇ − φ̇): torque the pipe applies to the BHA.
    #[inline]
    pub fn string_torque(&self, phi: f64, theta: f64, phi_dot: f64, theta_dot: f64) -> f64 {
        self.k_tors * (theta - phi) + self.c_tors * (theta_dot - phi_dot)
    }
}

/// Inertia of the drill pipe behind the default `k_tors` (kg·m²): 3 000 m of 5-in, 19.5 lb/ft
/// pipe (I_p = π/32 (0.1270⁴ − 0.1086⁴) m⁴ = 1.188e-5 m⁴, ρ = 7 850 kg/m³), ρ I_p L. The same
/// pipe gives `k_tors` = G I_p / L = 317 N·m/rad with G = 80 GPa. A third of it is lumped into
/// `j_bha`.
pub const PIPE_INERTIA: f64 = 279.8;

/// The stick-slip frequency ω_s of the default horizontal case (rad/s): 2π over the 5.78 s
/// period of its surface-torque cycle (60 s from rest, stick onsets 5.73–5.84 s apart).
pub const STICK_SLIP_FREQUENCY: f64 = 1.087;

/// How the top drive's PI speed controller is tuned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriveTuning {
    /// The defaults: a stiff speed controller (`kp` = 5 000, `ki` = 1 000) that holds the
    /// top-drive speed and reflects torsional waves back down the string.
    Stiff,
    /// Soft torque (Shell's STRS, Sananikone 1992; NOV SoftSpeed, Kyllingstad and Nessjøen
    /// 2009): `kp` = the pipe's characteristic impedance `Z = I_p sqrt(G ρ) = sqrt(k_tors ·
    /// J_pipe)`, and `ki = j_td ω_s²`, which cancels the top-drive inertia at the stick-slip
    /// frequency, so that there the drive is a pure damper of impedance `Z` and absorbs the
    /// torsional wave instead of reflecting it. See docs/MODEL-NOTES.md.
    SoftTorque,
}

impl DriveTuning {
    /// Every tuning.
    pub const ALL: [DriveTuning; 2] = [Self::Stiff, Self::SoftTorque];

    /// Name in the UI.
    pub const fn label(self) -> &'static str {
        match self {
            Self::Stiff => "stiff",
            Self::SoftTorque => "soft torque",
        }
    }

    /// The gains `(kp, ki)` of this tuning for a string with these parameters.
    pub fn gains(self, p: &crate::params::Params) -> (f64, f64) {
        match self {
            Self::Stiff => {
                let d = |name| crate::params::spec(name).map_or(0.0, |s| s.default);
                (d("kp"), d("ki"))
            }
            Self::SoftTorque => (
                crate::math::sqrt(p.k_tors * PIPE_INERTIA),
                p.j_td * STICK_SLIP_FREQUENCY * STICK_SLIP_FREQUENCY,
            ),
        }
    }

    /// The tuning `p` uses, if its gains are one of them (within 0.5 %).
    pub fn of(p: &crate::params::Params) -> Option<Self> {
        Self::ALL.into_iter().find(|t| {
            let (kp, ki) = t.gains(p);
            (p.kp - kp).abs() <= 5e-3 * kp && (p.ki - ki).abs() <= 5e-3 * ki
        })
    }
}
