//! A running simulation: model + integrator + state + time, advanced on the time grid of
//! `dt`, with live parameter changes that keep the state.
//!
//! The state is always known at multiples of `dt` (since the last change of `dt`): RK4 steps
//! there exactly; an error-controlled integrator steps at its own pace and the state on the
//! grid is read from its dense output. So a run gives rows at the same times whatever the
//! integrator, and the live app can use any of them.

use crate::dynamics::{Model, Sample};
use crate::error::RunError;
use crate::integrate::{AnyStepper, Integrator, StepError, StepStats, Stepper};
use crate::params::{ParamError, Params};
use crate::state::State;

/// A simulation in progress. Parameters are always valid: every way in validates them.
#[derive(Clone, Debug)]
pub struct Simulation {
    model: Model,
    integrator: Integrator,
    stepper: AnyStepper,
    /// The state at [`Simulation::time`].
    state: State,
    steps: u64,
    /// Time at the last change of `dt`; time = t_offset + steps_since_dt · dt, so the clock
    /// stays exact (no accumulated rounding) while `dt` is unchanged.
    t_offset: f64,
    steps_since_dt: u64,
}

impl Simulation {
    /// Start from the default initial state (centred, at rest) with fixed-step RK4 after
    /// validating `params`.
    pub fn new(params: Params) -> Result<Self, ParamError> {
        Self::with_state(params, State::default())
    }

    /// Start from a given initial state with fixed-step RK4 after validating `params`.
    pub fn with_state(params: Params, state: State) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Self::start(Model::new(&params), Integrator::Rk4, state))
    }

    /// Start from `state` with `integrator` after validating both.
    pub fn with_integrator(
        params: Params,
        integrator: Integrator,
        state: State,
    ) -> Result<Self, RunError> {
        integrator.check().map_err(RunError::BadOptions)?;
        params.validate()?;
        Ok(Self::start(Model::new(&params), integrator, state))
    }

    fn start(model: Model, integrator: Integrator, state: State) -> Self {
        let stepper = AnyStepper::start(integrator, &model, 0.0, state);
        Self { model, integrator, stepper, state, steps: 0, t_offset: 0.0, steps_since_dt: 0 }
    }

    /// A fresh stepper at the current time and state (after a change of the state, the
    /// parameters or the integrator: the old one's history belongs to another system).
    fn restart_stepper(&mut self) {
        self.stepper = AnyStepper::start(self.integrator, &self.model, self.time(), self.state);
    }

    /// The model in use.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The parameters in use.
    pub fn params(&self) -> &Params {
        &self.model.params
    }

    /// The integrator in use.
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }

    /// Switch integrator live (checked first; on error nothing changes). The state and the
    /// time carry on.
    pub fn set_integrator(&mut self, integrator: Integrator) -> Result<(), &'static str> {
        integrator.check()?;
        self.integrator = integrator;
        self.restart_stepper();
        Ok(())
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Replace the current state (the time carries on).
    pub fn set_state(&mut self, state: State) {
        self.state = state;
        self.restart_stepper();
    }

    /// Simulated time (s): steps × dt, accumulated across live `dt` changes.
    pub fn time(&self) -> f64 {
        self.time_after(0)
    }

    /// Number of steps of `dt` taken since start.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The integrator's counters since its last (re)start.
    pub fn stats(&self) -> StepStats {
        self.stepper.stats()
    }

    /// Advance one step of `dt`.
    #[inline]
    pub fn step(&mut self) -> Result<(), StepError> {
        self.step_n(1)
    }

    /// Simulated time `n` steps of `dt` from now (s), on the same exact clock as
    /// [`Simulation::time`].
    pub fn time_after(&self, n: u64) -> f64 {
        self.t_offset + (self.steps_since_dt + n) as f64 * self.model.params.dt
    }

    /// Advance `n` steps of `dt`. On error the state and time stay where they were.
    pub fn step_n(&mut self, n: u64) -> Result<(), StepError> {
        let m = self.model;
        let f = |s: &State| m.rhs(s);
        self.state = self.stepper.advance_to(&f, self.time_after(n), n)?;
        self.steps += n;
        self.steps_since_dt += n;
        Ok(())
    }

    /// Observables at the current state.
    pub fn sample(&self) -> Sample {
        self.model.observe(self.time(), &self.state)
    }

    /// Change one parameter live, by public name. The state carries on; on error nothing
    /// changes.
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let mut p = self.model.params;
        p.set(name, value)?;
        self.apply(p);
        Ok(())
    }

    /// Replace all parameters live after validating them. The state carries on; on error
    /// nothing changes.
    pub fn set_params(&mut self, params: Params) -> Result<(), ParamError> {
        params.validate()?;
        self.apply(params);
        Ok(())
    }

    fn apply(&mut self, p: Params) {
        if p.dt != self.model.params.dt {
            self.t_offset = self.time();
            self.steps_since_dt = 0;
        }
        self.model = Model::new(&p);
        self.restart_stepper();
    }

    /// Back to the initial state at t = 0, keeping the parameters and the integrator.
    pub fn reset(&mut self) {
        self.state = State::default();
        self.steps = 0;
        self.steps_since_dt = 0;
        self.t_offset = 0.0;
        self.restart_stepper();
    }
}
