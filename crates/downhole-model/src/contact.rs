//! The wall-contact law: penalty normal force with contact damping, and regularised Stribeck
//! friction at the contact point (MODEL.md section 3). This is the only place it is written.

use crate::math::{exp_neg, sqrt, tanh_sat};
use glam::DVec2;

/// Constants of the wall-contact law, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallLaw {
    /// Radial clearance δ (m): contact when |r| > δ.
    pub clearance: f64,
    /// Collar radius R (m): lever arm of the friction torque.
    pub collar_r: f64,
    /// Contact stiffness (N/m).
    pub k_wall: f64,
    /// Contact damping (N·s/m).
    pub c_wall: f64,
    /// Static friction coefficient.
    pub mu_s: f64,
    /// Kinetic friction coefficient.
    pub mu_k: f64,
    /// Stribeck velocity (m/s).
    pub v_stribeck: f64,
    /// Regularisation velocity (m/s).
    pub v_reg: f64,
}

/// What the wall does to the rotor at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WallContact {
    /// Normal force magnitude F_n ≥ 0 (N); zero off the wall.
    pub normal_force: f64,
    /// Slip velocity of the rotor's contact point along the wall, t·v + R φ̇ (m/s).
    /// Zero off the wall.
    pub slip_velocity: f64,
    /// Friction coefficient in use, μ(v_slip) (signed like the slip).
    pub mu: f64,
    /// Force on the rotor (N): −F_n n − μ F_n t.
    pub force: DVec2,
    /// Friction torque on φ (N·m): −R μ F_n.
    pub torque: f64,
    /// Penetration d = r − δ (m); negative off the wall.
    pub penetration: f64,
}

impl WallLaw {
    /// Regularised Stribeck friction coefficient μ(v).
    #[inline]
    pub fn friction_coefficient(&self, v: f64) -> f64 {
        let stribeck = self.mu_k + (self.mu_s - self.mu_k) * exp_neg(-v.abs() / self.v_stribeck);
        stribeck * tanh_sat(v / self.v_reg)
    }

    /// The friction torque of a normal force sliding, R μ_k F_n (N·m): with the span's buoyed
    /// weight, the wall friction of a horizontal hole, the scale on which the wall friction's
    /// change with inclination is plain (the app's wall trace).
    pub fn sliding_friction_torque(&self, normal_force: f64) -> f64 {
        self.collar_r * self.mu_k * normal_force
    }

    /// Slope of the friction coefficient, dμ/dv (s/m): negative on the Stribeck branch.
    pub fn friction_slope(&self, v: f64) -> f64 {
        let decay = exp_neg(-v.abs() / self.v_stribeck);
        let stribeck = self.mu_k + (self.mu_s - self.mu_k) * decay;
        let d_stribeck = -(self.mu_s - self.mu_k) / self.v_stribeck * decay * v.signum();
        let t = tanh_sat(v / self.v_reg);
        d_stribeck * t + stribeck * (1.0 - t * t) / self.v_reg
    }

    /// Evaluate the contact at centre position `pos`, centre velocity `vel` and spin rate
    /// `phi_dot`.
    #[inline]
    pub fn evaluate(&self, pos: DVec2, vel: DVec2, phi_dot: f64) -> WallContact {
        let r2 = pos.length_squared();
        // Cheap rejection before the square root: most steps of a centred rotor are off-wall.
        if r2 <= self.clearance * self.clearance {
            let r = sqrt(r2);
            return WallContact { penetration: r - self.clearance, ..WallContact::default() };
        }
        let r = sqrt(r2);
        let n = pos * (1.0 / r);
        let t = n.perp();
        let d = r - self.clearance;
        let normal_force = (self.k_wall * d + self.c_wall * n.dot(vel)).max(0.0);
        let slip_velocity = t.dot(vel) + self.collar_r * phi_dot;
        if normal_force == 0.0 {
            return WallContact { slip_velocity, penetration: d, ..WallContact::default() };
        }
        let mu = self.friction_coefficient(slip_velocity);
        let friction = mu * normal_force;
        WallContact {
            normal_force,
            slip_velocity,
            mu,
            force: -normal_force * n - friction * t,
            torque: -self.collar_r * friction,
            penetration: d,
        }
    }
}
