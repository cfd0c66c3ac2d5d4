//! Steady drilling and its linear stability (MODEL.md section 7): the torsional chain alone
//! (no unbalance, the lateral motion frozen at its rest position), its equilibrium at the set
//! speed, the eigenvalues of the chain linearised about it (top-drive controller included)
//! and the critical speed `Ω_c(WOB)` below which any disturbance grows into stick-slip.
//!
//! Not to be confused with [`crate::step_limit`], the largest stable *integration step*.
//!
//! ## The linearised chain
//!
//! With `ε = θ − φ` (the pipe's twist), bit speed `w` and the slopes of the friction laws at
//! the equilibrium, `d = WOB r_b μ_b'(w)` (bit, negative on the velocity-weakening branch:
//! Brett's "negative damping") and `g = −R² μ'(R w) F_n0` (wall friction at the rest
//! position's normal force `F_n0`), deviations obey
//!
//! ```text
//! ε'      = θ̇ − φ̇
//! J_t θ̈   = −(kp + c_t) θ̇ + c_t φ̇ − k_t ε + ki ξ
//! J_b φ̈   =  c_t θ̇ − (c_t + c_visc + d − g) φ̇ + k_t ε
//! ξ'      = −θ̇                                   (dropped when ki = 0)
//! ```
//!
//! Steady drilling is stable while every root of the characteristic polynomial of that
//! matrix has a negative real part (Routh–Hurwitz). With `ki > 0` the equilibrium bit speed
//! is the set speed Ω; with `ki = 0` the proportional drive settles below it, at the speed
//! where `kp (Ω − w)` balances the resisting torque.

use crate::derived::Derived;
use crate::dynamics::Model;
use crate::error::RunError;
use crate::params::Params;
use crate::poly::{Complex, MAX_N, characteristic, hurwitz_stable, roots};
use crate::state::State;

/// Steady drilling: the equilibrium of the torsional chain at the set point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyDrilling {
    /// Bit (and top-drive) speed w (rad/s).
    pub bit_speed: f64,
    /// Twist of the pipe θ − φ (rad).
    pub twist: f64,
    /// The controller's integral state ξ (rad·s/s = rad; 0 when `ki = 0`).
    pub controller_integral: f64,
    /// Lateral rest position y of the centre (m; the span lies at x = 0).
    pub rest_y: f64,
    /// Wall normal force at the rest position (N; 0 off the wall).
    pub normal_force: f64,
    /// Bit torque at the equilibrium (N·m).
    pub bit_torque: f64,
}

/// The lateral rest position y (m) and its wall normal force (N), no rotation: lying on the
/// low side when the free sag exceeds the clearance (MODEL.md section 6.4).
fn rest_position(d: &Derived, k_wall: f64) -> (f64, f64) {
    let sag = d.free_sag();
    if sag <= d.clearance {
        (-sag, 0.0)
    } else {
        let y = -(d.gravity_load + k_wall * d.clearance) / (d.k_eff + k_wall);
        (y, k_wall * (-y - d.clearance))
    }
}

impl SteadyDrilling {
    /// The equilibrium of `params`, or `None` when there is none turning forward (a drive
    /// with `kp = ki = 0`, or one too weak for the resisting torque).
    pub fn of(params: &Params) -> Option<Self> {
        let model = Model::new(params);
        let (rest_y, normal_force) = rest_position(&model.derived, params.k_wall);
        let resisting = |w: f64| {
            params.c_visc * w
                + model.bit.torque(w)
                + model.wall.collar_r
                    * model.wall.friction_coefficient(model.wall.collar_r * w)
                    * normal_force
        };
        let omega = model.derived.omega;
        let w = if params.ki > 0.0 {
            omega
        } else if params.kp > 0.0 && omega > 0.0 {
            // kp (Ω − w) = resisting(w): the root nearest Ω (the highest), by bisection.
            let g = |w: f64| params.kp * (omega - w) - resisting(w);
            let mut hi = omega;
            let mut lo = hi;
            let steps = 400;
            let mut found = false;
            for k in 1..=steps {
                lo = omega * (1.0 - k as f64 / steps as f64);
                if g(lo) > 0.0 {
                    found = true;
                    break;
                }
                hi = lo;
            }
            if !found {
                return None;
            }
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if g(mid) > 0.0 { lo = mid } else { hi = mid }
            }
            0.5 * (lo + hi)
        } else {
            return (omega == 0.0).then_some(Self {
                bit_speed: 0.0,
                twist: 0.0,
                controller_integral: 0.0,
                rest_y,
                normal_force,
                bit_torque: 0.0,
            });
        };
        let twist = resisting(w) / params.k_tors;
        let controller_integral =
            if params.ki > 0.0 { params.k_tors * twist / params.ki } else { 0.0 };
        Some(Self {
            bit_speed: w,
            twist,
            controller_integral,
            rest_y,
            normal_force,
            bit_torque: model.bit.torque(w),
        })
    }

    /// The state of steady drilling: centre at the rest position, bit and top drive at the
    /// steady speed, the pipe twisted by [`SteadyDrilling::twist`] (θ = twist, φ = 0).
    pub fn state(&self) -> State {
        State {
            y: self.rest_y,
            theta: self.twist,
            phi_dot: self.bit_speed,
            theta_dot: self.bit_speed,
            xi: self.controller_integral,
            ..State::default()
        }
    }
}

/// The linear stability of steady drilling at one set of parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrillingStability {
    /// The equilibrium.
    pub steady: SteadyDrilling,
    /// The bit law's damping `WOB r_b μ_b'(w)` (N·m·s/rad): negative on the weakening branch.
    pub bit_damping: f64,
    /// Eigenvalues of the linearised chain (1/s); the first `order` are used.
    pub eigenvalues: [Complex; MAX_N],
    /// Order of the chain: 4 with the controller's integral, 3 without.
    pub order: usize,
    /// Largest real part of the eigenvalues (1/s): a disturbance grows as `exp(rate · t)`.
    pub growth_rate: f64,
    /// True when every eigenvalue has a negative real part (Routh–Hurwitz).
    pub stable: bool,
}

/// The linearised chain about steady drilling: the equilibrium, the bit damping and the
/// characteristic polynomial of order 3 or 4.
fn linearise(params: &Params) -> Option<(SteadyDrilling, f64, [f64; MAX_N + 1], usize)> {
    let steady = SteadyDrilling::of(params)?;
    let model = Model::new(params);
    let w = steady.bit_speed;
    let r = model.wall.collar_r;
    let bit_damping = model.derived.wob * params.bit_r * model.bit.coefficient_slope(w);
    let wall_slope = -r * r * model.wall.friction_slope(r * w) * steady.normal_force;
    let (jt, jb, k, ct) = (params.j_td, params.j_bha, params.k_tors, params.c_tors);
    let cb = ct + params.c_visc + bit_damping - wall_slope;
    // Rows: ε, θ̇, φ̇, ξ.
    let a = [
        [0.0, 1.0, -1.0, 0.0],
        [-k / jt, -(params.kp + ct) / jt, ct / jt, params.ki / jt],
        [k / jb, ct / jb, -cb / jb, 0.0],
        [0.0, -1.0, 0.0, 0.0],
    ];
    let order = if params.ki > 0.0 { 4 } else { 3 };
    Some((steady, bit_damping, characteristic(&a, order), order))
}

/// Linearise the torsional chain about steady drilling (`None` without an equilibrium).
pub fn drilling_stability(params: &Params) -> Option<DrillingStability> {
    let (steady, bit_damping, c, order) = linearise(params)?;
    let eigenvalues = roots(&c, order);
    let growth_rate = eigenvalues.iter().take(order).map(|z| z.re).fold(f64::MIN, f64::max);
    Some(DrillingStability {
        steady,
        bit_damping,
        eigenvalues,
        order,
        growth_rate,
        stable: hurwitz_stable(&c, order),
    })
}

/// Where steady drilling stops being stable as the set speed falls, at these parameters'
/// WOB, inclination and drive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CriticalSpeed {
    /// Stable above this set speed (rpm), unstable just below: the critical speed Ω_c.
    Rpm(f64),
    /// Unstable even at the highest set speed allowed (300 rpm).
    AboveRange,
    /// Stable at every set speed from 0.5 rpm up.
    Never,
}

impl CriticalSpeed {
    /// The critical speed in rpm, when there is one in range.
    pub fn rpm(self) -> Option<f64> {
        match self {
            Self::Rpm(r) => Some(r),
            _ => None,
        }
    }
}

/// The critical speed Ω_c of `params` (all but `rpm` held): the highest set speed at which
/// steady drilling is unstable, scanned down from the top of the `rpm` range in 0.5 rpm
/// steps and refined by bisection to 1e-6 rpm.
pub fn critical_speed(params: &Params) -> CriticalSpeed {
    let max_rpm = crate::params::spec("rpm").map_or(300.0, |s| s.max);
    let unstable = |rpm: f64| {
        let p = Params { rpm, ..*params };
        linearise(&p).is_some_and(|(_, _, c, order)| !hurwitz_stable(&c, order))
    };
    if unstable(max_rpm) {
        return CriticalSpeed::AboveRange;
    }
    let mut hi = max_rpm;
    let mut k = 1;
    loop {
        let lo = max_rpm - 0.5 * f64::from(k);
        if lo < 0.5 {
            return CriticalSpeed::Never;
        }
        if unstable(lo) {
            let (mut lo, mut hi) = (lo, hi);
            while hi - lo > 1e-6 {
                let mid = 0.5 * (lo + hi);
                if unstable(mid) { lo = mid } else { hi = mid }
            }
            return CriticalSpeed::Rpm(hi);
        }
        hi = lo;
        k += 1;
    }
}

/// Where a run starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Start {
    /// Centred and at rest (the default initial state).
    #[default]
    Rest,
    /// In steady drilling ([`SteadyDrilling::state`]): the equilibrium twist and speeds.
    SteadyDrilling,
}

impl Start {
    /// Every choice.
    pub const ALL: [Start; 2] = [Self::Rest, Self::SteadyDrilling];

    /// Name in the CLI (`--start`) and the URL: `rest` or `steady`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Rest => "rest",
            Self::SteadyDrilling => "steady",
        }
    }

    /// The start called `name` ([`Start::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The initial state for `params`.
    pub fn state(self, params: &Params) -> Result<State, RunError> {
        match self {
            Self::Rest => Ok(State::default()),
            Self::SteadyDrilling => {
                SteadyDrilling::of(params).map(|s| s.state()).ok_or(RunError::BadOptions(
                    "there is no steady drilling at these parameters: the top drive has no \
                     gain (kp = ki = 0) or cannot overcome the resisting torque",
                ))
            }
        }
    }
}
