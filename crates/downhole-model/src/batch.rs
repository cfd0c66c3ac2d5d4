//! Batch runs: integrate a scenario for a fixed duration, hand every `every`-th sample to a
//! callback, and summarise the second half with the section-5 metrics.
//!
//! This is what the CLI's `run` and `sweep` and the integration tests use, so they all agree
//! on where the metrics window starts and how often it is sampled.

use crate::adaptive::Dopri5;
#[cfg(feature = "bdf")]
use crate::bdf::Bdf;
use crate::dynamics::{Model, Sample};
use crate::math::round;
use crate::metrics::{LateralState, Metrics, MetricsWindow, TorsionalState};
use crate::params::{ParamError, Params};
use crate::phase::{MotionPhase, PhaseTracker};
use crate::simulation::Simulation;
use crate::state::{STATE_LEN, State};
use alloc::boxed::Box;
use core::fmt;

/// Interval between samples fed to the metrics window of a batch run (s).
pub const METRICS_INTERVAL_S: f64 = 1e-3;

/// Most samples the metrics window of one batch run holds (about 32 MB); runs whose second
/// half is longer than this many milliseconds are sampled more sparsely.
pub const MAX_WINDOW_SAMPLES: u64 = 1_000_000;

/// Why a run stopped early.
#[derive(Clone, Debug, PartialEq)]
pub enum RunError {
    /// The parameters are invalid; nothing was integrated.
    Param(ParamError),
    /// The duration or output interval is unusable.
    BadOptions(&'static str),
    /// The integration failed at time `t`.
    Diverged {
        /// Simulated time of the failure (s).
        t: f64,
        /// What went wrong and the likely cause.
        reason: &'static str,
    },
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Param(e) => e.fmt(f),
            Self::BadOptions(why) => f.write_str(why),
            Self::Diverged { t, reason } => {
                write!(f, "integration failed at t = {t:.4} s: {reason}")
            }
        }
    }
}

impl core::error::Error for RunError {}

impl From<ParamError> for RunError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

/// Result of a batch run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSummary {
    /// Metrics over the second half of the run.
    pub metrics: Metrics,
    /// Lateral state over the second half.
    pub lateral_state: LateralState,
    /// Torsional state over the second half.
    pub torsional_state: TorsionalState,
    /// Output steps of size dt covered (duration / dt).
    pub steps: u64,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// How many steps of the whole run fell in each [`MotionPhase`] (indexed by
    /// [`MotionPhase::index`]); counted every metrics interval.
    pub phase_counts: [u64; 5],
    /// Largest penetration into the wall over the run (m).
    pub max_penetration: f64,
    /// Right-hand-side evaluations (4 per RK4 step).
    pub rhs_evaluations: u64,
    /// Integrator steps accepted (equal to `steps` for RK4).
    pub accepted_steps: u64,
    /// Adaptive step attempts rejected by the error control (0 for RK4).
    pub rejected_steps: u64,
}

/// Check a sample for numerical failure: a non-finite state, or a penetration deeper than the
/// clearance (the contact stiffness is too low for the load, or the step too large for it).
pub fn health_check(s: &Sample, clearance: f64) -> Result<(), &'static str> {
    if !s.state.is_finite() {
        return Err("the state became non-finite; the step dt is probably too large for the \
                    contact stiffness k_wall, or a parameter is extreme");
    }
    if s.penetration > clearance {
        return Err("the collar penetrated the wall deeper than the clearance; raise k_wall or \
                    lower the load (WOB near buckling, extreme speed)");
    }
    Ok(())
}

/// Which integrator a batch run uses.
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

/// Integrate `params` from the default initial state for `duration_s` with fixed-step RK4,
/// calling `on_row` with the sample at t = 0 and after every `every` steps. Returns the
/// second-half summary.
pub fn run<F: FnMut(&Sample)>(
    params: &Params,
    duration_s: f64,
    every: u64,
    on_row: F,
) -> Result<RunSummary, RunError> {
    run_with(params, duration_s, every, Integrator::Rk4, on_row)
}

/// Advances the state to given step indices n (time n·dt) with either integrator.
#[derive(Clone, Debug)]
enum Driver {
    Fixed {
        sim: Simulation,
        n: u64,
    },
    Adaptive {
        model: Model,
        stepper: Box<Dopri5>,
        dt: f64,
    },
    #[cfg(feature = "bdf")]
    Bdf {
        model: Model,
        stepper: Box<Bdf>,
        dt: f64,
    },
}

/// What the driver needs of an error-controlled stepper with dense output.
trait DenseStepper {
    fn t(&self) -> f64;
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), &'static str>;
    fn interpolate(&self, t: f64) -> State;
}

impl DenseStepper for Dopri5 {
    fn t(&self) -> f64 {
        Dopri5::t(self)
    }
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), &'static str> {
        Dopri5::step(self, f)
    }
    fn interpolate(&self, t: f64) -> State {
        Dopri5::interpolate(self, t)
    }
}

#[cfg(feature = "bdf")]
impl DenseStepper for Bdf {
    fn t(&self) -> f64 {
        Bdf::t(self)
    }
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), &'static str> {
        Bdf::step(self, f)
    }
    fn interpolate(&self, t: f64) -> State {
        Bdf::interpolate(self, t)
    }
}

/// Step past `t`, then read the state at `t` from the dense output.
fn advance_dense<S: DenseStepper>(
    model: &Model,
    stepper: &mut S,
    t: f64,
) -> Result<State, &'static str> {
    let f = |s: &State| model.rhs(s);
    while stepper.t() < t {
        stepper.step(&f)?;
    }
    Ok(stepper.interpolate(t))
}

impl Driver {
    fn advance_to(&mut self, n: u64) -> Result<State, &'static str> {
        match self {
            Self::Fixed { sim, n: done } => {
                sim.step_n(n - *done);
                *done = n;
                Ok(*sim.state())
            }
            Self::Adaptive { model, stepper, dt } => {
                advance_dense(model, &mut **stepper, n as f64 * *dt)
            }
            #[cfg(feature = "bdf")]
            Self::Bdf { model, stepper, dt } => {
                advance_dense(model, &mut **stepper, n as f64 * *dt)
            }
        }
    }

    fn rhs_evaluations(&self) -> (u64, u64, u64) {
        match self {
            Self::Fixed { n, .. } => (4 * n, *n, 0),
            Self::Adaptive { stepper, .. } => {
                let s = stepper.stats();
                (s.rhs_evaluations, s.accepted, s.rejected)
            }
            #[cfg(feature = "bdf")]
            Self::Bdf { stepper, .. } => {
                let s = stepper.stats().steps;
                (s.rhs_evaluations, s.accepted, s.rejected)
            }
        }
    }
}

/// A batch run that can be advanced a piece at a time (for example a slice of each frame of
/// an interactive app) and gives the same result as [`run_with`].
#[derive(Clone, Debug)]
pub struct BatchRun {
    model: Model,
    driver: Driver,
    window: MetricsWindow,
    tracker: PhaseTracker,
    phase_counts: [u64; 5],
    max_penetration: f64,
    every: u64,
    metrics_every: u64,
    steps: u64,
    half: u64,
    done: u64,
    started: bool,
}

impl BatchRun {
    /// Validate everything and set up the run (nothing is integrated yet).
    pub fn new(
        params: &Params,
        duration_s: f64,
        every: u64,
        integrator: Integrator,
    ) -> Result<Self, RunError> {
        if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= 1e6) {
            return Err(RunError::BadOptions("duration must be a number of seconds in (0, 1e6]"));
        }
        if every == 0 {
            return Err(RunError::BadOptions(
                "the output interval `every` must be at least 1 step",
            ));
        }
        if let Some(rtol) = integrator.rtol() {
            let (lo, hi) = Integrator::RTOL_RANGE;
            if !(rtol.is_finite() && (lo..=hi).contains(&rtol)) {
                return Err(RunError::BadOptions("rtol must be in the range 1e-10 to 1e-2"));
            }
        }
        params.validate()?;
        let model = Model::new(params);
        let dt = params.dt;
        let steps = (round(duration_s / dt) as u64).max(1);
        let half = steps / 2;
        // Sample every 1 ms, or sparser for very long runs so the window never holds more
        // than MAX_WINDOW_SAMPLES (memory stays bounded whatever the duration).
        let metrics_every = (round(METRICS_INTERVAL_S / dt) as u64)
            .max(1)
            .max((steps - half).div_ceil(MAX_WINDOW_SAMPLES));
        let window_len = ((steps - half) / metrics_every + 2) as usize;
        let start = State::default();
        let driver = match integrator {
            Integrator::Rk4 => Driver::Fixed { sim: Simulation::with_state(*params, start)?, n: 0 },
            Integrator::Adaptive { rtol } => {
                let f = |s: &State| model.rhs(s);
                let atol = adaptive_atol(rtol, model.derived.clearance);
                let stepper =
                    Box::new(Dopri5::new(&f, 0.0, start, rtol, atol, ADAPTIVE_MAX_STEP_S));
                Driver::Adaptive { model, stepper, dt }
            }
            #[cfg(feature = "bdf")]
            Integrator::Bdf { rtol } => {
                let f = |s: &State| model.rhs(s);
                let atol = adaptive_atol(rtol, model.derived.clearance);
                let stepper = Box::new(Bdf::new(&f, 0.0, start, rtol, atol, BDF_MAX_STEP_S));
                Driver::Bdf { model, stepper, dt }
            }
        };
        Ok(Self {
            model,
            driver,
            window: MetricsWindow::new(window_len),
            tracker: PhaseTracker::new(model.derived.gravity_load),
            phase_counts: [0; 5],
            max_penetration: f64::NEG_INFINITY,
            every,
            metrics_every,
            steps,
            half,
            done: 0,
            started: false,
        })
    }

    /// Share of the run done, 0 to 1.
    pub fn progress(&self) -> f64 {
        self.done as f64 / self.steps as f64
    }

    /// True when the whole duration has been integrated.
    pub fn is_finished(&self) -> bool {
        self.done >= self.steps
    }

    /// Integrate until the run ends or about `max_steps` more output steps of `dt` have been
    /// covered (at least one sampling interval), calling `on_row` for every row due. Returns
    /// the summary once the run is finished, `None` while it is not.
    pub fn advance<F: FnMut(&Sample)>(
        &mut self,
        max_steps: u64,
        mut on_row: F,
    ) -> Result<Option<RunSummary>, RunError> {
        let dt = self.model.params.dt;
        let clearance = self.model.derived.clearance;
        if !self.started {
            self.started = true;
            on_row(&self.model.observe(0.0, &State::default()));
        }
        let stop_at = self.done.saturating_add(max_steps.max(1));
        while self.done < self.steps && self.done < stop_at {
            // Advance to the next step where something has to look at the state.
            let next_row = (self.done / self.every + 1) * self.every;
            let next_metric = (self.done / self.metrics_every + 1) * self.metrics_every;
            let next = next_row.min(next_metric).min(self.steps);
            let state = self
                .driver
                .advance_to(next)
                .map_err(|reason| RunError::Diverged { t: next as f64 * dt, reason })?;
            self.done = next;
            let s = self.model.observe(next as f64 * dt, &state);
            if next.is_multiple_of(self.metrics_every) || next == self.steps {
                health_check(&s, clearance)
                    .map_err(|reason| RunError::Diverged { t: s.t, reason })?;
                self.max_penetration = self.max_penetration.max(s.penetration);
                let phase: MotionPhase = self.tracker.update(&s);
                self.phase_counts[phase.index()] += self.metrics_every;
                if next >= self.half {
                    self.window.push(&s);
                }
            }
            if next.is_multiple_of(self.every) {
                on_row(&s);
            }
        }
        if !self.is_finished() {
            return Ok(None);
        }
        let metrics = self.window.metrics();
        let (rhs_evaluations, accepted_steps, rejected_steps) = self.driver.rhs_evaluations();
        Ok(Some(RunSummary {
            metrics,
            lateral_state: metrics.lateral_state(),
            torsional_state: metrics.torsional_state(),
            steps: self.steps,
            duration_s: self.steps as f64 * dt,
            phase_counts: self.phase_counts,
            max_penetration: self.max_penetration,
            rhs_evaluations,
            accepted_steps,
            rejected_steps,
        }))
    }
}

/// [`run`] with a choice of integrator. Rows and metrics samples are taken at the same
/// times, t = k · every · dt, whatever the integrator.
pub fn run_with<F: FnMut(&Sample)>(
    params: &Params,
    duration_s: f64,
    every: u64,
    integrator: Integrator,
    mut on_row: F,
) -> Result<RunSummary, RunError> {
    let mut run = BatchRun::new(params, duration_s, every, integrator)?;
    loop {
        if let Some(summary) = run.advance(u64::MAX, &mut on_row)? {
            return Ok(summary);
        }
    }
}
