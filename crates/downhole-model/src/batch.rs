//! Batch runs: integrate a scenario for a fixed duration, hand every `every`-th sample to a
//! callback, and summarise the second half with the section-5 metrics.
//!
//! This is what the CLI's `run` and `sweep` and the integration tests use, so they all agree
//! on where the metrics window starts and how often it is sampled.

use crate::dynamics::Sample;
use crate::math::round;
use crate::metrics::{LateralState, Metrics, MetricsWindow, TorsionalState};
use crate::params::{ParamError, Params};
use crate::phase::{MotionPhase, PhaseTracker};
use crate::simulation::Simulation;
use core::fmt;

/// Interval between samples fed to the metrics window of a batch run (s).
pub const METRICS_INTERVAL_S: f64 = 1e-3;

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
    /// Steps integrated.
    pub steps: u64,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// How many steps of the whole run fell in each [`MotionPhase`] (indexed by
    /// [`MotionPhase::index`]); counted every metrics interval.
    pub phase_counts: [u64; 5],
    /// Largest penetration into the wall over the run (m).
    pub max_penetration: f64,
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

/// Integrate `params` from the default initial state for `duration_s`, calling `on_row` with
/// the sample at t = 0 and after every `every` steps. Returns the second-half summary.
pub fn run<F: FnMut(&Sample)>(
    params: &Params,
    duration_s: f64,
    every: u64,
    mut on_row: F,
) -> Result<RunSummary, RunError> {
    if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= 1e6) {
        return Err(RunError::BadOptions("duration must be a number of seconds in (0, 1e6]"));
    }
    if every == 0 {
        return Err(RunError::BadOptions("the output interval `every` must be at least 1 step"));
    }
    let mut sim = Simulation::new(*params)?;
    let dt = params.dt;
    let steps = round(duration_s / dt) as u64;
    let half = steps / 2;
    let metrics_every = (round(METRICS_INTERVAL_S / dt) as u64).max(1);
    let window_len = ((steps - half) / metrics_every + 1) as usize;
    let mut window = MetricsWindow::new(window_len);
    let clearance = sim.model().derived.clearance;
    let mut tracker = PhaseTracker::new(sim.model().derived.gravity_load);
    let mut phase_counts = [0u64; 5];
    let mut max_penetration = f64::NEG_INFINITY;

    on_row(&sim.sample());
    let mut done = 0u64;
    while done < steps {
        // Advance to the next step where something has to look at the state.
        let next_row = (done / every + 1) * every;
        let next_metric = (done / metrics_every + 1) * metrics_every;
        let next = next_row.min(next_metric).min(steps);
        sim.step_n(next - done);
        done = next;
        let s = sim.sample();
        if done.is_multiple_of(metrics_every) || done == steps {
            health_check(&s, clearance).map_err(|reason| RunError::Diverged { t: s.t, reason })?;
            max_penetration = max_penetration.max(s.penetration);
            let phase: MotionPhase = tracker.update(&s);
            phase_counts[phase.index()] += metrics_every;
            if done >= half {
                window.push(&s);
            }
        }
        if done.is_multiple_of(every) {
            on_row(&s);
        }
    }
    let metrics = window.metrics();
    Ok(RunSummary {
        metrics,
        lateral_state: metrics.lateral_state(),
        torsional_state: metrics.torsional_state(),
        steps,
        duration_s: steps as f64 * dt,
        phase_counts,
        max_penetration,
    })
}
