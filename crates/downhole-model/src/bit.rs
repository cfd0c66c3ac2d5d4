//! Bit–rock torque: regularised velocity-weakening friction (MODEL.md section 3). This
//! weakening is what drives torsional stick-slip.

use crate::math::{exp_neg, tanh_sat};

/// Constants of the bit–rock law, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BitLaw {
    /// WOB × bit radius (N·m).
    pub wob_times_radius: f64,
    /// Static coefficient.
    pub mu_sb: f64,
    /// Coulomb coefficient.
    pub mu_cb: f64,
    /// Velocity-decrease constant (s/rad).
    pub gamma_b: f64,
    /// Regularisation speed (rad/s).
    pub w_reg: f64,
}

impl BitLaw {
    /// Friction coefficient μ_b(ω).
    #[inline]
    pub fn coefficient(&self, w: f64) -> f64 {
        (self.mu_cb + (self.mu_sb - self.mu_cb) * exp_neg(-self.gamma_b * w.abs()))
            * tanh_sat(w / self.w_reg)
    }

    /// Slope of the friction coefficient, dμ_b/dω (s/rad): negative on the velocity-weakening
    /// branch, which is the negative damping of the linearised chain (MODEL.md section 7).
    pub fn coefficient_slope(&self, w: f64) -> f64 {
        let decay = exp_neg(-self.gamma_b * w.abs());
        let stribeck = self.mu_cb + (self.mu_sb - self.mu_cb) * decay;
        let d_stribeck = -self.gamma_b * (self.mu_sb - self.mu_cb) * decay * w.signum();
        let t = tanh_sat(w / self.w_reg);
        d_stribeck * t + stribeck * (1.0 - t * t) / self.w_reg
    }

    /// The largest torque the bit's static friction holds, WOB · r_b · μ_sb (N·m): a stuck
    /// bit breaks free once the pipe's torque beats it.
    pub fn static_torque(&self) -> f64 {
        self.wob_times_radius * self.mu_sb
    }

    /// Torque resisting the bit's rotation, T_bit = WOB · r_b · μ_b(φ̇) (N·m).
    #[inline]
    pub fn torque(&self, phi_dot: f64) -> f64 {
        if self.wob_times_radius == 0.0 {
            return 0.0;
        }
        self.wob_times_radius * self.coefficient(phi_dot)
    }
}
