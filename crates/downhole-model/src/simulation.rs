//! A running simulation: model + state + time, stepped with fixed-step RK4, with live
//! parameter changes that keep the state.

use crate::dynamics::{Model, Sample};
use crate::integrator::rk4_step;
use crate::params::{ParamError, Params};
use crate::state::State;

/// A simulation in progress. Parameters are always valid: every way in validates them.
#[derive(Clone, Debug)]
pub struct Simulation {
    model: Model,
    state: State,
    steps: u64,
    /// Time at the last change of `dt`; time = t_offset + steps_since_dt · dt, so the clock
    /// stays exact (no accumulated rounding) while `dt` is unchanged.
    t_offset: f64,
    steps_since_dt: u64,
}

impl Simulation {
    /// Start from the default initial state (centred, at rest) after validating `params`.
    pub fn new(params: Params) -> Result<Self, ParamError> {
        Self::with_state(params, State::default())
    }

    /// Start from a given initial state after validating `params`.
    pub fn with_state(params: Params, state: State) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Self { model: Model::new(&params), state, steps: 0, t_offset: 0.0, steps_since_dt: 0 })
    }

    /// The model in use.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The parameters in use.
    pub fn params(&self) -> &Params {
        &self.model.params
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Replace the current state (the time carries on).
    pub fn set_state(&mut self, state: State) {
        self.state = state;
    }

    /// Simulated time (s): steps × dt, accumulated across live `dt` changes.
    pub fn time(&self) -> f64 {
        self.t_offset + self.steps_since_dt as f64 * self.model.params.dt
    }

    /// Number of steps taken since start.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Advance one fixed RK4 step of `dt`.
    #[inline]
    pub fn step(&mut self) {
        let m = &self.model;
        self.state = rk4_step(&|s: &State| m.rhs(s), &self.state, m.params.dt);
        self.steps += 1;
        self.steps_since_dt += 1;
    }

    /// Advance `n` steps.
    pub fn step_n(&mut self, n: u64) {
        let m = self.model;
        let h = m.params.dt;
        let f = |s: &State| m.rhs(s);
        let mut s = self.state;
        for _ in 0..n {
            s = rk4_step(&f, &s, h);
        }
        self.state = s;
        self.steps += n;
        self.steps_since_dt += n;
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
    }

    /// Back to the initial state at t = 0, keeping the parameters.
    pub fn reset(&mut self) {
        self.state = State::default();
        self.steps = 0;
        self.steps_since_dt = 0;
        self.t_offset = 0.0;
    }
}
