//! Time integration of `ṡ = f(s)`: one [`Stepper`] trait that every integrator implements,
//! the choice of integrator ([`Integrator`]) and one enum over the steppers
//! ([`AnyStepper`]) that the live [`crate::Simulation`], batch runs and map cells drive.
//!
//! - [`Rk4`]: classical fixed-step fourth-order Runge–Kutta at `dt`, the reference.
//! - [`Dopri5`]: Dormand–Prince 5(4) with error control and dense output (sweeps, maps).
//! - `Bdf` (feature `bdf`): variable-order BDF with Newton iterations, the stiff integrator.
//!
//! A new method is one file here with a `Stepper` impl, one [`Integrator`] variant and one
//! [`AnyStepper`] variant. Stepping never allocates.

#[cfg(feature = "bdf")]
mod bdf;
mod dopri5;
#[cfg(feature = "bdf")]
mod linalg;
mod rk4;
mod step_control;

use alloc::boxed::Box;
use core::fmt;

#[cfg(feature = "bdf")]
pub use bdf::Bdf;
pub use dopri5::Dopri5;
pub use rk4::Rk4;
pub use step_control::ErrorControl;

use crate::dynamics::Model;
use crate::state::{STATE_LEN, State};

/// Counters of an integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StepStats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected step attempts (0 for fixed-step RK4).
    pub rejected: u64,
    /// Right-hand-side evaluations (4 per RK4 step; for BDF including those of the
    /// finite-difference Jacobians).
    pub rhs_evaluations: u64,
    /// Finite-difference Jacobians formed (BDF only).
    pub jacobians: u64,
    /// LU factorisations of the Newton matrix (BDF only).
    pub factorizations: u64,
}

/// Why a step could not be taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepError {
    /// The error control shrank the step to nothing (Dormand–Prince): the problem is too
    /// stiff for the tolerance.
    ErrorControlUnderflow,
    /// Newton's method did not converge down to the smallest step (BDF).
    NewtonUnderflow,
    /// A step produced a non-finite state (BDF).
    NonFinite,
}

impl StepError {
    /// What went wrong and the likely cause, in one sentence.
    pub const fn reason(self) -> &'static str {
        match self {
            Self::ErrorControlUnderflow => {
                "the adaptive step size underflowed: the problem is too stiff for the \
                 tolerance (check k_wall, v_reg, w_reg)"
            }
            Self::NewtonUnderflow => {
                "the BDF step size underflowed: Newton's method did not converge (check \
                 k_wall, v_reg, w_reg)"
            }
            Self::NonFinite => "the state became non-finite in a BDF step",
        }
    }
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.reason())
    }
}

impl core::error::Error for StepError {}

/// An integrator of the autonomous system `ṡ = f(s)`, stepping from its current time and
/// state. `f` is passed to every step, so one stepper can follow a model whose parameters
/// stay fixed; after a change of the system, start a new stepper.
pub trait Stepper {
    /// Time of the current state (s).
    fn time(&self) -> f64;

    /// The current state.
    fn state(&self) -> State;

    /// Take one accepted step (an error-controlled method rejects and retries as needed).
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), StepError>;

    /// The state at `t` inside the last step, `t` in `[time − last step, time]` (the dense
    /// output; the current state before the first step).
    fn state_at(&self, t: f64) -> State;

    /// Counters so far.
    fn stats(&self) -> StepStats;

    /// Advance to time `t`, `n` steps of the caller's grid ahead, and give the state there:
    /// by default, steps until the current step reaches `t` and reads the dense output. A
    /// method whose own steps are the grid's overrides this (RK4: `n` steps at once).
    #[inline]
    fn advance_to<F: Fn(&State) -> State>(
        &mut self,
        f: &F,
        t: f64,
        n: u64,
    ) -> Result<State, StepError> {
        let _ = n;
        while self.time() < t {
            self.step(f)?;
        }
        Ok(self.state_at(t))
    }
}

/// Which integrator a run uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classical RK4 at the fixed step `dt` (the reference).
    Rk4,
    /// Dormand–Prince 5(4) with error control at relative tolerance `rtol`; samples are taken
    /// from its dense output at the same times as RK4's (multiples of `dt`).
    Adaptive {
        /// Relative tolerance (absolute tolerances are `rtol` times the component scales
        /// of [`adaptive_atol`]).
        rtol: f64,
    },
    /// Variable-order BDF with Newton iterations (`Bdf`; feature `bdf`) at relative tolerance `rtol`: the
    /// stiff integrator, fewest right-hand-side evaluations on stick-slip; samples from its
    /// dense output as for `Adaptive`.
    #[cfg(feature = "bdf")]
    Bdf {
        /// Relative tolerance (absolute tolerances as for `Adaptive`).
        rtol: f64,
    },
}

impl Integrator {
    /// Allowed range of `rtol`.
    pub const RTOL_RANGE: (f64, f64) = (1e-10, 1e-2);
    /// The relative tolerance used when none is given (CLI `--rtol`, the regime map's cells).
    pub const DEFAULT_RTOL: f64 = 1e-6;

    /// Name for output: `rk4`, `adaptive` or `bdf`.
    pub const fn name(&self) -> &'static str {
        match self {
            Self::Rk4 => "rk4",
            Self::Adaptive { .. } => "adaptive",
            #[cfg(feature = "bdf")]
            Self::Bdf { .. } => "bdf",
        }
    }

    /// The relative tolerance, for the integrators that have one.
    pub const fn rtol(&self) -> Option<f64> {
        match self {
            Self::Rk4 => None,
            Self::Adaptive { rtol } => Some(*rtol),
            #[cfg(feature = "bdf")]
            Self::Bdf { rtol } => Some(*rtol),
        }
    }

    /// Check the tolerance against [`Integrator::RTOL_RANGE`].
    pub fn check(&self) -> Result<(), &'static str> {
        match self.rtol() {
            Some(rtol) => {
                let (lo, hi) = Self::RTOL_RANGE;
                if rtol.is_finite() && (lo..=hi).contains(&rtol) {
                    Ok(())
                } else {
                    Err("rtol must be in the range 1e-10 to 1e-2")
                }
            }
            None => Ok(()),
        }
    }
}

/// Absolute tolerances of the adaptive integrator: `rtol` times a scale per state component
/// (the clearance for x, y; 1 rad for angles; 0.1 m/s for lateral speeds; 1 rad/s for
/// rotary speeds).
pub fn adaptive_atol(rtol: f64, clearance: f64) -> [f64; STATE_LEN] {
    let s = [clearance, clearance, 1.0, 1.0, 0.1, 0.1, 1.0, 1.0, 1.0];
    s.map(|x| x * rtol)
}

/// Largest adaptive step (s): short enough not to step over a brief wall contact.
pub const ADAPTIVE_MAX_STEP_S: f64 = 2e-3;

/// Largest BDF step (s). Longer than the adaptive cap: the point of BDF is to step over the
/// stiff modes, and its steps on stick-slip average 3 to 7 ms at rtol 1e-8 to 1e-6; 10 ms
/// still bounds how long a brief wall contact can go unseen in off-wall whirl.
#[cfg(feature = "bdf")]
pub const BDF_MAX_STEP_S: f64 = 1e-2;

/// One of the steppers, chosen by an [`Integrator`] (the error-controlled ones boxed: they
/// carry their tableau or difference tables; the box is made once, at the start).
#[derive(Clone, Debug)]
#[allow(
    clippy::large_enum_variant,
    reason = "RK4 stays inline: the reference path steps without an indirection, and there is \
              one AnyStepper per simulation"
)]
pub enum AnyStepper {
    /// Fixed-step RK4.
    Rk4(Rk4),
    /// Dormand–Prince 5(4).
    Adaptive(Box<Dopri5>),
    /// Variable-order BDF.
    #[cfg(feature = "bdf")]
    Bdf(Box<Bdf>),
}

impl AnyStepper {
    /// Start `integrator` for `model` at `(t0, y0)`: RK4 at the model's `dt`, the
    /// error-controlled ones with the tolerances of [`adaptive_atol`] and their step caps.
    pub fn start(integrator: Integrator, model: &Model, t0: f64, y0: State) -> Self {
        let f = |s: &State| model.rhs(s);
        let control = |rtol: f64, h_max: f64| ErrorControl {
            rtol,
            atol: adaptive_atol(rtol, model.derived.clearance),
            h_max,
        };
        match integrator {
            Integrator::Rk4 => Self::Rk4(Rk4::new(t0, y0, model.params.dt)),
            Integrator::Adaptive { rtol } => Self::Adaptive(Box::new(Dopri5::new(
                &f,
                t0,
                y0,
                &control(rtol, ADAPTIVE_MAX_STEP_S),
            ))),
            #[cfg(feature = "bdf")]
            Integrator::Bdf { rtol } => {
                Self::Bdf(Box::new(Bdf::new(&f, t0, y0, &control(rtol, BDF_MAX_STEP_S))))
            }
        }
    }
}

/// `match` over the steppers of an [`AnyStepper`], binding each as `$s`.
macro_rules! each_stepper {
    ($any:expr, $s:ident => $e:expr) => {
        match $any {
            AnyStepper::Rk4($s) => $e,
            AnyStepper::Adaptive($s) => $e,
            #[cfg(feature = "bdf")]
            AnyStepper::Bdf($s) => $e,
        }
    };
}

impl Stepper for AnyStepper {
    fn time(&self) -> f64 {
        each_stepper!(self, s => s.time())
    }

    fn state(&self) -> State {
        each_stepper!(self, s => s.state())
    }

    #[inline]
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), StepError> {
        each_stepper!(self, s => s.step(f))
    }

    fn state_at(&self, t: f64) -> State {
        each_stepper!(self, s => s.state_at(t))
    }

    fn stats(&self) -> StepStats {
        each_stepper!(self, s => s.stats())
    }

    #[inline]
    fn advance_to<F: Fn(&State) -> State>(
        &mut self,
        f: &F,
        t: f64,
        n: u64,
    ) -> Result<State, StepError> {
        each_stepper!(self, s => s.advance_to(f, t, n))
    }
}
