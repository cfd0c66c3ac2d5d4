//! Batch runs: integrate a scenario for a fixed duration, hand every `every`-th sample to a
//! callback, and summarise the second half with the section-5 metrics.
//!
//! This is what the CLI's `run` and `sweep`, the regime map's cells and the integration
//! tests use, so they all agree on where the metrics window starts and how often it is
//! sampled. A batch run is a [`Simulation`] (any integrator) feeding a [`Recorder`], driven
//! by [`crate::drive`] like the live app's.

use crate::drive::{DriveEnd, Landings, Watch, drive};
use crate::dynamics::Sample;
use crate::error::RunError;
use crate::integrate::Integrator;
use crate::math::round;
use crate::metrics::{LateralState, Metrics, TorsionalState};
use crate::params::Params;
use crate::phase::MotionPhase;
use crate::record::Recorder;
use crate::settle::{SettleDetector, Settled};
use crate::simulation::Simulation;
use crate::state::State;

/// Interval between samples fed to the metrics window of a batch run (s).
pub const METRICS_INTERVAL_S: f64 = 1e-3;

/// Most samples the metrics window of one batch run holds (about 32 MB); runs whose second
/// half is longer than this many milliseconds are sampled more sparsely.
pub const MAX_WINDOW_SAMPLES: u64 = 1_000_000;

/// An output interval past the end of any run: no rows, only the summary (map cells and
/// sweep cells).
const NO_ROWS: u64 = u64::MAX / 2;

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
    /// Simulated duration (s): the run's full length, or less when it settled.
    pub duration_s: f64,
    /// When the run stopped early because its motion had settled ([`BatchRun::with_settle`]):
    /// the time it stopped (s) and the settled window. `None` for a run to full length.
    pub settled: Option<Settled>,
    /// How many steps of the whole run fell in each [`crate::MotionPhase`] (indexed by
    /// [`crate::MotionPhase::index`]); counted every metrics interval, up to the stop of a
    /// settled run.
    pub phase_counts: [u64; MotionPhase::COUNT],
    /// Largest penetration into the wall over the run, up to the stop of a settled run (m).
    pub max_penetration: f64,
    /// Right-hand-side evaluations (4 per RK4 step).
    pub rhs_evaluations: u64,
    /// Integrator steps accepted (equal to `steps` for RK4).
    pub accepted_steps: u64,
    /// Adaptive step attempts rejected by the error control (0 for RK4).
    pub rejected_steps: u64,
}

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

/// A batch run that can be advanced a piece at a time (for example a slice of each frame of
/// an interactive app) and gives the same result as [`run_with`].
#[derive(Clone, Debug)]
pub struct BatchRun {
    sim: Simulation,
    recorder: Recorder,
    every: u64,
    metrics_every: u64,
    steps: u64,
    half: u64,
    done: u64,
    started: bool,
    settle: Option<SettleDetector>,
}

impl BatchRun {
    /// Validate everything and set up the run from rest, the default initial state (nothing
    /// is integrated yet).
    pub fn new(
        params: &Params,
        duration_s: f64,
        every: u64,
        integrator: Integrator,
    ) -> Result<Self, RunError> {
        Self::with_start(params, duration_s, every, integrator, State::default())
    }

    /// [`BatchRun::new`] from the initial state `start` (for example
    /// [`crate::SteadyDrilling::state`]).
    pub fn with_start(
        params: &Params,
        duration_s: f64,
        every: u64,
        integrator: Integrator,
        start: State,
    ) -> Result<Self, RunError> {
        if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= 1e6) {
            return Err(RunError::BadOptions("duration must be a number of seconds in (0, 1e6]"));
        }
        if every == 0 {
            return Err(RunError::BadOptions(
                "the output interval `every` must be at least 1 step",
            ));
        }
        if !start.is_finite() {
            return Err(RunError::BadOptions("the initial state must be finite"));
        }
        let sim = Simulation::with_integrator(*params, integrator, start)?;
        let dt = params.dt;
        let steps = (round(duration_s / dt) as u64).max(1);
        let half = steps / 2;
        // Sample every 1 ms, or sparser for very long runs so the window never holds more
        // than MAX_WINDOW_SAMPLES (memory stays bounded whatever the duration).
        let metrics_every = (round(METRICS_INTERVAL_S / dt) as u64)
            .max(1)
            .max((steps - half).div_ceil(MAX_WINDOW_SAMPLES));
        let window_len = ((steps - half) / metrics_every + 2) as usize;
        let recorder = Recorder::new(sim.model(), window_len);
        Ok(Self {
            sim,
            recorder,
            every,
            metrics_every,
            steps,
            half,
            done: 0,
            started: false,
            settle: None,
        })
    }

    /// A run that gives only its summary, no rows: one cell of a regime map or a sweep.
    pub fn summary_only(
        params: &Params,
        duration_s: f64,
        integrator: Integrator,
    ) -> Result<Self, RunError> {
        Self::new(params, duration_s, NO_ROWS, integrator)
    }

    /// Stop the run early once its motion has settled (`on`), or always run to full length
    /// (`off`, the default). The test is [`crate::SettleDetector`]'s, on every metrics
    /// sample from t = 0. A settled run's summary has [`RunSummary::settled`] and the metrics
    /// of the longer of two windows: the settled window, or the run's own second-half window
    /// so far (when the run settles after more than a settled window past half its length:
    /// then the summary holds whatever transient the full-length window would hold).
    ///
    /// Invariant: settling never changes the trajectory; up to the time it stops, a run with
    /// it on gives the same samples and rows as the run with it off.
    pub fn with_settle(mut self, on: bool) -> Self {
        self.settle = on.then(|| {
            let dt = self.sim.params().dt;
            let interval = self.metrics_every as f64 * dt;
            // Half a step before the window's first step: sample times are sums of steps.
            let window_start_s = (self.half as f64 - 0.5) * dt;
            let end_s = self.steps as f64 * dt;
            SettleDetector::new(self.sim.model(), interval, window_start_s, end_s)
        });
        self
    }

    /// Share of the run done, 0 to 1 (1 once settled).
    pub fn progress(&self) -> f64 {
        if self.settled().is_some() { 1.0 } else { self.done as f64 / self.steps as f64 }
    }

    /// The settled state, once the run has settled.
    pub fn settled(&self) -> Option<&Settled> {
        self.settle.as_ref().and_then(SettleDetector::settled)
    }

    /// True when the whole duration has been integrated, or the run has settled.
    pub fn is_finished(&self) -> bool {
        self.done >= self.steps || self.settled().is_some()
    }

    /// Integrate until the run ends or `max_steps` more steps of `dt` (at least one) have been
    /// covered, calling `on_row` for every row due ([`crate::drive`]). Returns the summary
    /// once the run is finished, `None` while it is not.
    pub fn advance<F: FnMut(&Sample)>(
        &mut self,
        max_steps: u64,
        mut on_row: F,
    ) -> Result<Option<RunSummary>, RunError> {
        let dt = self.sim.params().dt;
        if !self.started {
            self.started = true;
            on_row(&self.sim.sample());
        }
        let at = Landings {
            record_every: self.metrics_every,
            look_every: self.every,
            window_from: self.half,
            last: Some(self.steps),
        };
        if !self.is_finished() {
            let n = max_steps.max(1).min(self.steps - self.done);
            let mut watch =
                Rows { every: self.every, settle: &mut self.settle, on_row: &mut on_row };
            let driven = drive(&mut self.sim, &mut self.recorder, at, n, &mut watch);
            self.done += driven.steps;
            if let DriveEnd::Failed { t, reason } = driven.end {
                return Err(RunError::Diverged { t, reason });
            }
        }
        if !self.is_finished() {
            return Ok(None);
        }
        let settled = self.settled().copied();
        let metrics = match &settled {
            // The run's own window covers more than the settled one: it holds everything
            // the full-length window would have seen so far.
            Some(st)
                if self.recorder.window().len() as f64 * self.metrics_every as f64 * dt
                    <= st.window.duration_s =>
            {
                st.window.metrics
            }
            _ => self.recorder.metrics(),
        };
        let stats = self.sim.stats();
        Ok(Some(RunSummary {
            metrics,
            lateral_state: metrics.lateral_state(),
            torsional_state: metrics.torsional_state(),
            steps: self.done,
            duration_s: self.done as f64 * dt,
            settled,
            phase_counts: self.recorder.phase_counts(),
            max_penetration: self.recorder.max_penetration(),
            rhs_evaluations: stats.rhs_evaluations,
            accepted_steps: stats.accepted,
            rejected_steps: stats.rejected,
        }))
    }

    /// Integrate to the end (calling `on_row` for every row) and return the summary.
    pub fn finish<F: FnMut(&Sample)>(mut self, mut on_row: F) -> Result<RunSummary, RunError> {
        loop {
            if let Some(summary) = self.advance(u64::MAX, &mut on_row)? {
                return Ok(summary);
            }
        }
    }
}

/// What a batch run does at each landing of its drive: settle on every metrics sample,
/// hand the rows due to the caller.
struct Rows<'a, F> {
    every: u64,
    settle: &'a mut Option<SettleDetector>,
    on_row: &'a mut F,
}

impl<F: FnMut(&Sample)> Watch for Rows<'_, F> {
    fn landed(
        &mut self,
        sim: &Simulation,
        recorder: &Recorder,
        sample: &Sample,
        recorded: Option<Result<MotionPhase, &'static str>>,
    ) -> Result<bool, &'static str> {
        if let Some(r) = recorded {
            r?;
            if let Some(settle) = self.settle {
                settle.push(sample, recorder.window());
            }
        }
        if sim.steps().is_multiple_of(self.every) {
            (self.on_row)(sample);
        }
        Ok(self.settle.as_ref().and_then(SettleDetector::settled).is_none())
    }
}

/// [`run`] with a choice of integrator. Rows and metrics samples are taken at the same
/// times, t = k · every · dt, whatever the integrator.
pub fn run_with<F: FnMut(&Sample)>(
    params: &Params,
    duration_s: f64,
    every: u64,
    integrator: Integrator,
    on_row: F,
) -> Result<RunSummary, RunError> {
    BatchRun::new(params, duration_s, every, integrator)?.finish(on_row)
}

/// The summary of a run without rows ([`BatchRun::summary_only`]): one cell of a regime map
/// or a sweep.
pub fn run_summary(
    params: &Params,
    duration_s: f64,
    integrator: Integrator,
) -> Result<RunSummary, RunError> {
    BatchRun::summary_only(params, duration_s, integrator)?.finish(|_| {})
}
