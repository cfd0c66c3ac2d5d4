//! The largest stable step `dt` of the parameters, checked before anything is integrated (not
//! the linear stability of steady drilling): the fastest rates of
//! the linearised model against the stability limit of classical RK4 (|λ h| < 2.78 on the
//! negative real axis, 2.83 on the imaginary axis).
//!
//! Three rates bound the step: the wall-contact oscillation `sqrt((k_wall + k_eff)/M_l)`
//! (plus its damping `c_w/M_l`), the regularised wall friction acting as a viscous damper of
//! slope `μ_s F/v_reg` on the lateral and spin motion (with the reference contact load `F`
//! equal to the span's buoyed weight `W_s`), and the regularised bit friction of slope
//! `WOB r_b μ_sb / w_reg` on the BHA's spin. The check keeps `λ dt ≤ 2.5`.

use crate::derived::Derived;
use crate::math::sqrt;
use crate::params::Params;

/// Largest allowed λ·dt.
pub const MAX_RATE_TIMES_DT: f64 = 2.5;

/// The fastest rate of the model and what causes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepLimit {
    /// Fastest rate λ (1/s).
    pub rate: f64,
    /// Largest stable step, [`MAX_RATE_TIMES_DT`] / λ (s).
    pub dt_max: f64,
    /// Which mode is the fastest.
    pub cause: &'static str,
}

/// The step limit of a (range-checked) parameter set.
pub fn step_limit(p: &Params) -> StepLimit {
    let d = Derived::new(p);
    let ml = d.lateral_mass;
    let contact_omega = sqrt((p.k_wall + d.k_eff) / ml) + d.c_wall / ml;
    let load = d.buoyed_weight.max(1.0);
    let friction_slope = p.mu_s * load / p.v_reg;
    let reduced_j = 1.0 / d.inv_reduced_j_phi;
    let wall_friction = friction_slope * (1.0 / ml + d.collar_r * d.collar_r / reduced_j);
    let bit = d.wob * p.bit_r * p.mu_sb / p.w_reg / reduced_j;
    let candidates = [
        (contact_omega, "the wall-contact stiffness k_wall (lower k_wall or dt)"),
        (wall_friction, "the wall-friction regularisation v_reg (raise v_reg or lower dt)"),
        (bit, "the bit-friction regularisation w_reg at this WOB (raise w_reg or lower dt)"),
    ];
    let (rate, cause) = candidates
        .iter()
        .copied()
        .fold((0.0, candidates[0].1), |a, b| if b.0 > a.0 { b } else { a });
    StepLimit { rate, dt_max: MAX_RATE_TIMES_DT / rate.max(1e-12), cause }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_well_inside_the_limit() {
        let l = step_limit(&Params::default());
        assert!(l.dt_max > 5.0 * Params::default().dt, "{l:?}");
    }

    #[test]
    fn a_tiny_regularisation_velocity_is_caught_and_named() {
        let p = Params { v_reg: 1e-6, ..Params::default() };
        let l = step_limit(&p);
        assert!(l.dt_max < p.dt, "{l:?}");
        assert!(l.cause.contains("v_reg"));
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("dt") && e.contains("v_reg"), "{e}");
    }
}
