//! Quantities derived from the parameters (MODEL.md section 2), in SI units.

use crate::math::{sin_cos, sqrt};
use crate::params::Params;
use core::f64::consts::PI;

/// Gravitational acceleration (m/s²).
pub const G: f64 = 9.81;

/// Derived model constants, all SI. Recompute with [`Derived::new`] after any parameter change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derived {
    /// Hole radius R_h (m).
    pub hole_r: f64,
    /// Collar outer radius R (m).
    pub collar_r: f64,
    /// Radial clearance δ = R_h − R (m).
    pub clearance: f64,
    /// Bending stiffness EI (N·m²).
    pub ei: f64,
    /// Modal steel mass m (kg).
    pub modal_mass: f64,
    /// Modal bending stiffness k0 (N/m), unloaded.
    pub k0: f64,
    /// Euler buckling load P_cr (N).
    pub euler_load: f64,
    /// WOB-softened lateral stiffness k_eff (N/m).
    pub k_eff: f64,
    /// True when WOB ≥ 0.95 P_cr: the span is near buckling and k_eff is floored.
    pub near_buckling: bool,
    /// Confined added-mass coefficient C_m.
    pub added_mass_coeff: f64,
    /// Lateral inertia M_l = m + m_f + m_i (kg).
    pub lateral_mass: f64,
    /// Modal buoyed weight of the span W_s (N).
    pub buoyed_weight: f64,
    /// In-plane gravity load W_s sin α (N), pointing to −y.
    pub gravity_load: f64,
    /// Lateral viscous damping c_l (N·s/m).
    pub c_lat: f64,
    /// Quadratic drag coefficient c_h (N·s²/m²).
    pub c_drag: f64,
    /// Contact damping c_w (N·s/m).
    pub c_wall: f64,
    /// Unbalance coupling m·e (kg·m).
    pub me: f64,
    /// BHA rotational inertia J_φ = j_bha + m e² (kg·m²).
    pub j_phi: f64,
    /// 1 / M_l (1/kg).
    pub inv_lateral_mass: f64,
    /// 1 / (J_φ − (m e)² / M_l): the BHA's inertia reduced by the unbalance coupling (1/(kg·m²)).
    pub inv_reduced_j_phi: f64,
    /// 1 / J_t (1/(kg·m²)).
    pub inv_j_td: f64,
    /// Speed set point Ω (rad/s).
    pub omega: f64,
    /// Weight on bit (N).
    pub wob: f64,
    /// sin α.
    pub sin_alpha: f64,
}

impl Derived {
    /// Compute the derived quantities. `p` is assumed valid (see [`Params::validate`]).
    pub fn new(p: &Params) -> Self {
        let hole_r = 0.5 * p.hole_d;
        let collar_r = 0.5 * p.collar_od;
        let bore_r = 0.5 * p.collar_id;
        let l = p.span;
        let area = PI * (collar_r * collar_r - bore_r * bore_r);
        let ei = p.youngs * PI / 4.0 * (pow4(collar_r) - pow4(bore_r));
        let m = p.rho_steel * area * l / 2.0;
        let k0 = pow4(PI) * ei / (2.0 * l * l * l);
        let euler_load = PI * PI * ei / (l * l);
        let wob = p.wob_kn * 1e3;
        let softening = 1.0 - wob / euler_load;
        let k_eff = k0 * softening.max(0.05);
        let cm = (hole_r * hole_r + collar_r * collar_r) / (hole_r * hole_r - collar_r * collar_r);
        let m_f = p.rho_mud * PI * collar_r * collar_r * (l / 2.0) * cm;
        let m_i = p.rho_mud * PI * bore_r * bore_r * (l / 2.0);
        let ml = m + m_f + m_i;
        let ws = (4.0 / PI) * m * G * (1.0 - p.rho_mud / p.rho_steel);
        let (sin_alpha, _) = sin_cos(p.alpha_deg.to_radians());
        Self {
            hole_r,
            collar_r,
            clearance: hole_r - collar_r,
            ei,
            modal_mass: m,
            k0,
            euler_load,
            k_eff,
            near_buckling: wob >= 0.95 * euler_load,
            added_mass_coeff: cm,
            lateral_mass: ml,
            buoyed_weight: ws,
            gravity_load: ws * sin_alpha,
            c_lat: 2.0 * p.zeta_lat * sqrt(k0 * ml),
            c_drag: (2.0 / (3.0 * PI)) * p.rho_mud * p.drag_cd * 2.0 * collar_r * l,
            c_wall: 2.0 * p.zeta_wall * sqrt(p.k_wall * ml),
            me: m * p.ecc,
            j_phi: p.j_bha + m * p.ecc * p.ecc,
            inv_lateral_mass: 1.0 / ml,
            inv_reduced_j_phi: 1.0 / (p.j_bha + m * p.ecc * p.ecc - (m * p.ecc) * (m * p.ecc) / ml),
            inv_j_td: 1.0 / p.j_td,
            omega: p.rpm * 2.0 * PI / 60.0,
            wob,
            sin_alpha,
        }
    }

    /// Static sag of the span under its own weight, W_s sin α / k_eff (m), ignoring the wall.
    pub fn free_sag(&self) -> f64 {
        self.gravity_load / self.k_eff
    }

    /// The inclination (°) above which the span's free sag exceeds the clearance, so that it
    /// lies on the low side at rest: `asin(k_eff δ / W_s)`; 90 when even a horizontal span
    /// hangs free.
    pub fn lift_off_inclination_deg(&self) -> f64 {
        let s = self.k_eff * self.clearance / self.buoyed_weight.max(1e-9);
        if s >= 1.0 { 90.0 } else { crate::math::asin(s).to_degrees() }
    }

    /// The span's lateral natural frequency off the wall, `sqrt(k_eff / M_l)` (rad/s): an
    /// unbalance spinning at it throws the collar into a synchronous whirl (MODEL.md 6.4).
    pub fn lateral_frequency(&self) -> f64 {
        sqrt(self.k_eff * self.inv_lateral_mass)
    }

    /// The spin (rad/s) above which a fluid swirl ratio `lambda` destabilises forward whirl,
    /// `sqrt(k_eff / M_l) / λ`: the cross-coupled force `λ c_l φ̇` then outgrows the damping
    /// `c_l` at the natural frequency (the Jeffcott rotor's threshold). Infinite without swirl.
    pub fn swirl_whirl_speed(&self, lambda: f64) -> f64 {
        if lambda > 0.0 { self.lateral_frequency() / lambda } else { f64::INFINITY }
    }
}

#[inline]
fn pow4(x: f64) -> f64 {
    let x2 = x * x;
    x2 * x2
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MODEL.md section 2 quotes these for the defaults.
    #[test]
    fn defaults_match_model_md() {
        let d = Derived::new(&Params::default());
        assert!((d.clearance - 0.0254).abs() < 1e-6);
        assert!((d.modal_mass - 820.0).abs() < 5.0, "m = {}", d.modal_mass);
        assert!((d.k0 - 2.08e5).abs() < 0.01e5, "k0 = {}", d.k0);
        assert!((d.lateral_mass - 1437.0).abs() < 5.0, "M_l = {}", d.lateral_mass);
        assert!((d.buoyed_weight - 8670.0).abs() < 20.0, "W_s = {}", d.buoyed_weight);
        let sag = d.free_sag();
        assert!((sag - 0.052).abs() < 0.002, "sag = {sag}");
        assert!(!d.near_buckling);
    }
}
