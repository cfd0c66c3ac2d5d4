//! The running experiment behind the screen: the model's [`Simulation`], its [`Recorder`]
//! (health check, motion phase, the 5-second metrics window, wall wear), the mud-pulse
//! telemetry the driller's view reads ([`MudPulse`]) and a bounded trace of recorded samples. No drawing here, and no physics either: everything shown comes from
//! the model.

use std::collections::VecDeque;

pub use downhole_model::WEAR_SECTORS;
use downhole_model::drive::{DriveEnd, Landings, Watch, drive};
use downhole_model::{
    CriticalSpeed, DriveTuning, Integrator, LateralState, Metrics, MotionPhase, MudPulse, Params,
    Recorder, Sample, Simulation, Start, State, TorsionalState, Well, critical_speed, health_check,
};

/// The states are named once the metrics window covers this much simulated time (s); until
/// then the screen says the run is starting (a window of a few samples at rest would read
/// "bit stick-slip" at t = 0).
pub const STATES_NAMED_AFTER_S: f64 = 1.0;

/// Simulated time between two recorded samples (s).
pub const RECORD_INTERVAL_S: f64 = 1e-3;
/// Length of the metrics window (s of simulated time), MODEL.md's default for the app.
pub const METRICS_WINDOW_S: f64 = 5.0;
/// How far back the stick-slip period is measured (s of simulated time): two or three
/// cycles of a deep well's.
pub const STICK_SLIP_PERIOD_WINDOW_S: f64 = 30.0;
/// Length of the recorded trace (s of simulated time).
pub const TRACE_S: f64 = 40.0;
/// Simulated time advanced by one press of "Step" (s).
pub const STEP_S: f64 = 0.01;
/// The simulation speeds offered (simulated seconds per second of wall time): the top bar's
/// choices and the JS API's `speed(x)`.
pub const SPEEDS: [f64; 7] = [0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 5.0];
/// Longest wall-clock frame that is made up for (s): after a stall the simulation
/// continues instead of racing to catch up.
pub const MAX_FRAME_S: f64 = 0.25;

/// One recorded sample: the CSV columns plus what the views need.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rec {
    /// The model's observables.
    pub s: Sample,
    /// Motion phase at this sample.
    pub phase: Option<MotionPhase>,
}

/// How a frame's stepping went.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Advance {
    /// Model steps taken.
    pub steps: u64,
    /// Simulated time advanced (s).
    pub sim_s: f64,
    /// True when the time budget ran out before the simulation caught up.
    pub budget_hit: bool,
}

/// Where the live string's `k_tors` and `j_bha` come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StringCase {
    /// Derived from this well (MODEL.md section 9).
    Well(Well),
    /// The presets' own values, which the default well describes to 0.2 %: shown as that
    /// well, run with the exact values.
    Presets,
    /// Set by hand (advanced parameters, a file or a link with `k_tors` or `j_bha`): a
    /// "custom string".
    Custom,
}

impl StringCase {
    /// The well to show and to start a change from: this well, else the default well.
    pub fn shown_well(&self) -> Well {
        match self {
            Self::Well(w) => *w,
            Self::Presets | Self::Custom => Well::default(),
        }
    }
}

/// The experiment. Cloning it forks the run: both copies carry on from the same state (the
/// quiz's pool test answers one question several ways from the same decision).
#[derive(Clone)]
pub struct Lab {
    sim: Simulation,
    recorder: Recorder,
    trace: VecDeque<Rec>,
    trace_cap: usize,
    metrics: Metrics,
    /// Simulated time still owed to the wall clock (s).
    debt: f64,
    /// Whether time runs.
    pub paused: bool,
    /// Simulation speed: simulated seconds per wall-clock second.
    pub speed: f64,
    /// Numerical failure that stopped the run (the model's text naming the likely cause).
    failure: Option<String>,
    /// The critical speed of steady drilling at the current parameters, and with the stiff
    /// and the soft-torque tuning of the drive.
    critical: [CriticalSpeed; 3],
    /// Where [`Lab::reset`] starts the run.
    start: Start,
    /// The downhole tool and the mud column.
    telemetry: MudPulse,
    /// Simulated time at which running stops and the lab pauses (an exercise's fixed time).
    stop_at: Option<f64>,
    /// A change of the parameters being ramped ([`Lab::ramp_params`]).
    ramp: Option<Ramp>,
    /// When the string (`k_tors`, `j_bha`) last changed, or the run was reset (s): the
    /// stick-slip period is measured from there.
    string_since: f64,
    /// The well the string's `k_tors` and `j_bha` come from, if the case was given as one
    /// ([`Lab::set_well`]); `None` for a string given by its parameters.
    well: Option<Well>,
}

/// Parameters moving linearly from `from` (at `t0`) to `to` (at `t1`), as a driller's hands
/// move the throttle and the brake: the lab moves them on at every recorded sample.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Ramp {
    from: Params,
    to: Params,
    t0: f64,
    t1: f64,
}

impl Ramp {
    /// The parameters at time `t` (every one of them linear between its two values; the
    /// step `dt` is the same in both).
    fn at(&self, t: f64) -> Params {
        let frac = ((t - self.t0) / (self.t1 - self.t0)).clamp(0.0, 1.0);
        if frac >= 1.0 {
            return self.to;
        }
        let mut p = self.from;
        for spec in downhole_model::PARAM_SPECS {
            let (a, b) = (spec.get(&self.from), spec.get(&self.to));
            if a != b {
                spec.write_unchecked(&mut p, a + (b - a) * frac);
            }
        }
        p
    }
}

/// What the lab does at the landings of its drive: ramps move on and samples go to the
/// telemetry and the trace at the record grid, the health of the state is checked between,
/// and the frame's deadline is asked at every landing.
struct LabWatch<'a> {
    ramp: &'a mut Option<Ramp>,
    critical: &'a mut [CriticalSpeed; 3],
    telemetry: &'a mut MudPulse,
    trace: &'a mut VecDeque<Rec>,
    trace_cap: usize,
    /// The well of the string (the soft-torque tuning's critical speed follows it).
    well: Option<Well>,
    deadline: Option<&'a dyn Fn() -> bool>,
}

impl Watch for LabWatch<'_> {
    /// Move the parameters on along the ramp to the current time; at its end, take its
    /// target and the critical speeds of it (not recomputed on the way: the screen reads
    /// them of the parameters where the ramp ends). At the record grid only, so a ramp does
    /// not depend on the frames.
    fn before_record(&mut self, sim: &mut Simulation, recorder: &mut Recorder) {
        let Some(ramp) = *self.ramp else { return };
        let t = sim.time();
        let done = t + 0.5 * sim.params().dt >= ramp.t1;
        let p = if done { ramp.to } else { ramp.at(t) };
        // Every parameter lies between two valid sets, in its range; a relation broken on
        // the way (none of the quiz's) would end the ramp at its start's parameters.
        if sim.set_params(p).is_err() {
            let _ = sim.set_params(ramp.from);
            *self.ramp = None;
        }
        recorder.set_model(sim.model());
        if done {
            *self.ramp = None;
            *self.critical = critical_speeds(sim.params(), self.well.as_ref());
        }
    }

    fn landed(
        &mut self,
        sim: &Simulation,
        recorder: &Recorder,
        s: &Sample,
        recorded: Option<Result<MotionPhase, &'static str>>,
    ) -> Result<bool, &'static str> {
        match recorded {
            Some(result) => {
                self.telemetry.push(sim.model(), s);
                if s.state.is_finite() {
                    if self.trace.len() >= self.trace_cap {
                        self.trace.pop_front();
                    }
                    self.trace.push_back(Rec { s: *s, phase: Some(recorder.phase()) });
                }
                result?;
            }
            None => health_check(s, sim.model().derived.clearance)?,
        }
        Ok(!self.deadline.is_some_and(|over| over()))
    }
}

/// Model steps between two recorded samples: [`RECORD_INTERVAL_S`] rounded to whole steps.
fn record_steps(p: &Params) -> u64 {
    ((RECORD_INTERVAL_S / p.dt).round() as u64).max(1)
}

/// Samples in the metrics window and in the trace, so that they span [`METRICS_WINDOW_S`]
/// and [`TRACE_S`] at the actual record interval (which is 1 ms only when it is a whole
/// number of steps, e.g. 0.7 ms at `dt = 7e-4`).
fn buffer_caps(p: &Params) -> (usize, usize) {
    let interval = record_steps(p) as f64 * p.dt;
    ((METRICS_WINDOW_S / interval).round() as usize, (TRACE_S / interval).round() as usize)
}

impl Lab {
    /// A lab for these parameters. Invalid parameters fall back to the defaults (and the
    /// error is returned alongside so it can be shown).
    pub fn new(params: Params) -> (Self, Option<String>) {
        let (sim, err) = match Simulation::new(params) {
            Ok(s) => (s, None),
            Err(e) => (
                Simulation::new(Params::default()).unwrap_or_else(|_| unreachable_default()),
                Some(e.to_string()),
            ),
        };
        let (window_cap, trace_cap) = buffer_caps(sim.params());
        let mut lab = Self {
            recorder: Recorder::new(sim.model(), window_cap),
            sim,
            trace: VecDeque::with_capacity(trace_cap),
            trace_cap,
            metrics: Metrics::default(),
            debt: 0.0,
            paused: false,
            speed: 1.0,
            failure: None,
            critical: [CriticalSpeed::Never; 3],
            start: Start::Rest,
            telemetry: MudPulse::default(),
            stop_at: None,
            ramp: None,
            string_since: 0.0,
            well: None,
        };
        lab.critical = critical_speeds(lab.sim.params(), lab.well.as_ref());
        lab.record_now(); // the initial state is at rest: healthy
        (lab, err)
    }

    /// The simulation.
    pub fn sim(&self) -> &Simulation {
        &self.sim
    }

    /// The parameters in use.
    pub fn params(&self) -> &Params {
        self.sim.params()
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// The critical speed of steady drilling at the current parameters (MODEL.md section 7):
    /// below it any disturbance grows into stick-slip.
    pub fn critical_speed(&self) -> CriticalSpeed {
        self.critical[0]
    }

    /// The critical speed at the current parameters with the drive tuned `tuning`.
    pub fn critical_speed_with(&self, tuning: DriveTuning) -> CriticalSpeed {
        match tuning {
            DriveTuning::Stiff => self.critical[1],
            DriveTuning::SoftTorque => self.critical[2],
        }
    }

    /// Where a reset starts the run.
    pub fn start(&self) -> Start {
        self.start
    }

    /// Start runs from `start` from now on, and reset to it. On error (no steady drilling at
    /// these parameters) nothing changes and the model's text is returned.
    pub fn set_start(&mut self, start: Start) -> Result<(), String> {
        start.state(self.params()).map_err(|e| e.to_string())?;
        self.start = start;
        self.reset();
        Ok(())
    }

    /// Metrics over the last [`METRICS_WINDOW_S`].
    pub fn metrics(&self) -> &Metrics {
        &self.metrics
    }

    /// Lateral state over the window.
    pub fn lateral_state(&self) -> LateralState {
        self.metrics.lateral_state()
    }

    /// Torsional state over the window.
    pub fn torsional_state(&self) -> TorsionalState {
        self.metrics.torsional_state()
    }

    /// Current motion phase.
    pub fn phase(&self) -> MotionPhase {
        self.recorder.phase()
    }

    /// The bit's stick-slip period measured in the trace (s): over the last
    /// [`STICK_SLIP_PERIOD_WINDOW_S`], since the string last changed or the run was reset;
    /// `None` before two sticks have started in that time.
    pub fn stick_slip_period_s(&self) -> Option<f64> {
        let from = self.string_since.max(self.time() - STICK_SLIP_PERIOD_WINDOW_S);
        let samples = self.trace.iter().filter(|r| r.s.t > from);
        downhole_model::stick_slip_period_s(samples.map(|r| (r.s.t, r.s.state.phi_dot)))
    }

    /// The recorded trace, oldest first.
    pub fn trace(&self) -> &VecDeque<Rec> {
        &self.trace
    }

    /// The latest sample.
    pub fn latest(&self) -> Sample {
        self.trace.back().map(|r| r.s).unwrap_or_else(|| self.sim.sample())
    }

    /// Friction work done on the wall per angular sector (J); sector `i` covers whirl angles
    /// ψ from `i·360°/N − 180°` upward.
    pub fn wear(&self) -> &[f64; WEAR_SECTORS] {
        self.recorder.wear().sectors()
    }

    /// Forget the wall-wear histogram.
    pub fn reset_wear(&mut self) {
        self.recorder.clear_wear();
    }

    /// The numerical failure that stopped the run, if any: the model's
    /// [`health_check`] text naming the likely cause. While it is set the lab does not step
    /// (it stays paused); [`Lab::reset`] clears it.
    pub fn failure(&self) -> Option<&str> {
        self.failure.as_deref()
    }

    /// The mud-pulse telemetry: the frames that have reached the surface.
    pub fn telemetry(&self) -> &MudPulse {
        &self.telemetry
    }

    /// The telemetry frame length in use (s); [`downhole_model::TELEMETRY_FRAME_S`] unless
    /// set.
    pub fn telemetry_frame_s(&self) -> f64 {
        self.telemetry.frame_s()
    }

    /// Measure telemetry frames of `frame_s` from now on (the frame being measured is
    /// dropped; resets keep the length). See [`MudPulse::set_frame_s`].
    pub fn set_telemetry_frame_s(&mut self, frame_s: f64) {
        self.telemetry.set_frame_s(frame_s, self.sim.time());
    }

    /// Stop running at simulated time `t` (and pause there), or never (`None`). Frame
    /// advances, [`Lab::advance_steps`] and [`Lab::single_step`] never step past it, so what
    /// happens at `t` does not depend on the frame rate or on when someone clicks.
    pub fn set_stop_at(&mut self, t: Option<f64>) {
        self.stop_at = t;
    }

    /// The time set by [`Lab::set_stop_at`].
    pub fn stop_at(&self) -> Option<f64> {
        self.stop_at
    }

    /// True when the lab stands at its stop time.
    pub fn at_stop(&self) -> bool {
        self.stop_at.is_some_and(|t| self.steps_to(t) == 0)
    }

    /// Pause when standing at the stop time.
    fn pause_at_stop(&mut self) {
        if self.at_stop() {
            self.paused = true;
            self.debt = 0.0;
        }
    }

    /// Whole model steps from now to simulated time `t` (0 when `t` is not ahead).
    fn steps_to(&self, t: f64) -> u64 {
        let ahead = (t - self.sim.time()) / self.sim.params().dt;
        // Half a step of slack: time is a sum of steps and carries rounding.
        if ahead > 0.5 { (ahead + 0.5).floor() as u64 } else { 0 }
    }

    /// `n` steps, fewer when the stop time comes first.
    fn capped(&self, n: u64) -> u64 {
        self.stop_at.map_or(n, |t| n.min(self.steps_to(t)))
    }

    /// Replace the simulation state (the time carries on): for tests and the failure
    /// paths, e.g. a state pushed deep into the wall.
    pub fn set_state(&mut self, state: State) {
        self.sim.set_state(state);
    }

    /// Bytes reserved by the trace buffer (its capacity, not its length). The metrics
    /// window is a fixed ring of [`Lab::window_capacity`] samples allocated at start.
    pub fn buffer_bytes(&self) -> usize {
        self.trace.capacity() * size_of::<Rec>()
    }

    /// Samples in the trace buffer and its capacity.
    pub fn trace_len_capacity(&self) -> (usize, usize) {
        (self.trace.len(), self.trace.capacity())
    }

    /// Simulated time the metrics window covers now (s): [`METRICS_WINDOW_S`] once the run
    /// is that long, less just after a start, a reset or a parameter change that restarts it.
    pub fn window_covered_s(&self) -> f64 {
        self.recorder.window().len() as f64 * self.record_steps() as f64 * self.sim.params().dt
    }

    /// Whether the window covers enough to name the states ([`STATES_NAMED_AFTER_S`]).
    pub fn states_named(&self) -> bool {
        self.window_covered_s() >= STATES_NAMED_AFTER_S - 1e-9
    }

    /// Capacity of the metrics window ring (samples).
    pub fn window_capacity(&self) -> usize {
        self.recorder.window().capacity()
    }

    /// Stop the run at a numerical failure (paused, no more stepping), keeping the reason.
    fn fail(&mut self, why: &'static str) {
        log::warn!("numerical failure at t = {:.4} s: {why}", self.sim.time());
        self.failure = Some(why.to_owned());
        self.paused = true;
        self.debt = 0.0;
    }

    /// Model steps between two recorded samples.
    fn record_steps(&self) -> u64 {
        record_steps(self.sim.params())
    }

    /// Take `n` model steps ([`downhole_model::drive`]): a ramp moves on and the sample is
    /// recorded every [`RECORD_INTERVAL_S`] (into the telemetry and the trace too), the
    /// health of the state is checked at every other landing, and `deadline` is asked after
    /// each. Stops early (not counted as a budget hit) at a numerical failure.
    fn run_steps(&mut self, n: u64, deadline: Option<&dyn Fn() -> bool>) -> (u64, bool) {
        if self.failure.is_some() {
            return (0, false);
        }
        let every = self.record_steps();
        let at = Landings { record_every: every, look_every: every, window_from: 0, last: None };
        let (sim, recorder, mut watch) = self.split(deadline);
        let driven = drive(sim, recorder, at, n, &mut watch);
        match driven.end {
            DriveEnd::Done => (driven.steps, false),
            DriveEnd::Stopped => (driven.steps, driven.steps < n),
            DriveEnd::Failed { reason, .. } => {
                self.fail(reason);
                (driven.steps, false)
            }
        }
    }

    /// Record the current sample as a landing on the record grid does (the start of a run).
    fn record_now(&mut self) {
        let every = self.record_steps();
        let (sim, recorder, mut watch) = self.split(None);
        let s = sim.sample();
        let recorded = recorder.record(&s, every, true);
        let _ = watch.landed(sim, recorder, &s, Some(recorded));
    }

    /// The simulation, its recorder and what the lab does at the landings of a drive.
    fn split<'a>(
        &'a mut self,
        deadline: Option<&'a dyn Fn() -> bool>,
    ) -> (&'a mut Simulation, &'a mut Recorder, LabWatch<'a>) {
        let watch = LabWatch {
            ramp: &mut self.ramp,
            critical: &mut self.critical,
            telemetry: &mut self.telemetry,
            trace: &mut self.trace,
            trace_cap: self.trace_cap,
            well: self.well,
            deadline,
        };
        (&mut self.sim, &mut self.recorder, watch)
    }

    /// Recompute the window metrics (call once per frame).
    pub fn refresh_metrics(&mut self) {
        self.metrics = self.recorder.metrics();
    }

    /// Advance for one frame of `wall_dt` seconds: `speed × wall_dt` of simulated time,
    /// unless `over_budget()` says the frame's time budget is spent; the time not simulated
    /// then is dropped (the simulation slows down instead of freezing the page).
    pub fn advance(&mut self, wall_dt: f64, over_budget: &dyn Fn() -> bool) -> Advance {
        if self.failure.is_some() {
            self.paused = true;
        }
        if self.paused {
            self.debt = 0.0;
            return Advance::default();
        }
        let dt = self.sim.params().dt;
        self.debt += self.speed * wall_dt.clamp(0.0, MAX_FRAME_S);
        let wanted = (self.debt / dt).floor().max(0.0) as u64;
        let n = self.capped(wanted);
        let t0 = self.sim.time();
        let (steps, hit) = self.run_steps(n, Some(over_budget));
        self.debt = if hit { 0.0 } else { (self.debt - steps as f64 * dt).max(0.0) };
        self.pause_at_stop();
        self.refresh_metrics();
        Advance { steps, sim_s: self.sim.time() - t0, budget_hit: hit }
    }

    /// Advance exactly `n` model steps, whatever the clock says (tests, single step).
    pub fn advance_steps(&mut self, n: u64) -> Advance {
        let t0 = self.sim.time();
        let n = self.capped(n);
        let (steps, _) = self.run_steps(n, None);
        self.pause_at_stop();
        self.refresh_metrics();
        Advance { steps, sim_s: self.sim.time() - t0, budget_hit: false }
    }

    /// One press of "Step": [`STEP_S`] of simulated time.
    pub fn single_step(&mut self) -> Advance {
        let n = (STEP_S / self.sim.params().dt).round().max(1.0) as u64;
        self.advance_steps(n)
    }

    /// Change one parameter live by public name (the model validates it); the state
    /// carries on. On error nothing changes and the model's message is returned.
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), String> {
        let old = *self.params();
        self.sim.set_param(name, value).map_err(|e| e.to_string())?;
        self.ramp = None;
        self.after_params_change(old);
        Ok(())
    }

    /// Replace every parameter live (e.g. a preset); the state carries on. A ramp in
    /// progress stops where it is.
    pub fn set_params(&mut self, params: Params) -> Result<(), String> {
        let old = *self.params();
        self.sim.set_params(params).map_err(|e| e.to_string())?;
        self.ramp = None;
        self.after_params_change(old);
        Ok(())
    }

    /// Take the string of well `w` (its `k_tors` and `j_bha`, MODEL.md section 9, with the
    /// live collars and steel); the state carries on. On error nothing changes.
    pub fn set_well(&mut self, w: Well) -> Result<(), String> {
        let p = w.apply(self.params()).map_err(|e| e.to_string())?;
        self.set_params(p)?;
        self.well = Some(w);
        self.critical = critical_speeds(self.sim.params(), self.well.as_ref());
        Ok(())
    }

    /// Take a whole case: `params`, whose `k_tors` and `j_bha` are `well`'s when there is one
    /// (as a case file gives them); the state carries on. On error nothing changes.
    pub fn set_case(&mut self, params: Params, well: Option<Well>) -> Result<(), String> {
        self.set_params(params)?;
        self.well = well;
        self.critical = critical_speeds(self.sim.params(), self.well.as_ref());
        Ok(())
    }

    /// The well the string comes from, if the case was given as one.
    pub fn well(&self) -> Option<&Well> {
        self.well.as_ref()
    }

    /// The string as the Well section shows it: from a well, the presets' own (which the
    /// default well describes, MODEL.md section 9), or set by hand.
    pub fn string(&self) -> StringCase {
        let (p, d) = (self.params(), Params::default());
        match self.well {
            Some(w) => StringCase::Well(w),
            None if p.k_tors == d.k_tors && p.j_bha == d.j_bha => StringCase::Presets,
            None => StringCase::Custom,
        }
    }

    /// Move the parameters linearly to `to` over the next `over_s` of simulated time (at
    /// once when `over_s` is not positive): every parameter that differs moves on at every
    /// recorded sample, so a ramp of the rotary speed or the WOB is as smooth as a driller's
    /// hands and lands on the same simulated times whatever the frames. `to` must be valid
    /// and keep the step `dt`; on error nothing changes. [`Lab::set_params`],
    /// [`Lab::set_param`] and [`Lab::reset`] end a ramp where it is.
    pub fn ramp_params(&mut self, to: Params, over_s: f64) -> Result<(), String> {
        to.validate().map_err(|e| e.to_string())?;
        if to.dt != self.params().dt {
            return Err(format!(
                "a ramp keeps the step: dt {} cannot ramp to {}",
                self.params().dt,
                to.dt
            ));
        }
        if over_s.is_nan() || over_s <= 0.0 {
            return self.set_params(to);
        }
        let t0 = self.time();
        self.ramp = Some(Ramp { from: *self.params(), to, t0, t1: t0 + over_s });
        Ok(())
    }

    /// True while a ramp of [`Lab::ramp_params`] is in progress.
    pub fn ramping(&self) -> bool {
        self.ramp.is_some()
    }

    /// The integrator stepping the live simulation.
    pub fn integrator(&self) -> Integrator {
        self.sim.integrator()
    }

    /// Switch the live simulation to another integrator of this build (RK4 is the
    /// reference; the error-controlled ones give the state on the same record grid from
    /// their dense output). The state and the clock carry on.
    pub fn set_integrator(&mut self, integrator: Integrator) -> Result<(), String> {
        self.sim.set_integrator(integrator).map_err(str::to_owned)
    }

    /// After a live change: the phase tracker's reference load, and, when the step changed,
    /// buffers re-sized so they still span [`METRICS_WINDOW_S`] and [`TRACE_S`] (the
    /// metrics window starts afresh; the trace keeps its newest samples).
    fn after_params_change(&mut self, old: Params) {
        // The well stays while the string is the one it gave: then a new collar or steel
        // changes the string with it. A string set otherwise (by hand, a preset, a lesson)
        // is a custom one.
        if let Some(w) = self.well {
            let p = *self.params();
            let same_string = p.k_tors == old.k_tors && p.j_bha == old.j_bha;
            self.well = None;
            if same_string && let Ok(derived) = w.apply(&p) {
                if derived != p {
                    let _ = self.sim.set_params(derived);
                }
                self.well = Some(w);
            }
        }
        if self.params().k_tors != old.k_tors || self.params().j_bha != old.j_bha {
            self.string_since = self.time();
        }
        let old_dt = old.dt;
        self.recorder.set_model(self.sim.model());
        self.critical = critical_speeds(self.sim.params(), self.well.as_ref());
        if self.params().dt != old_dt {
            let (window_cap, trace_cap) = buffer_caps(self.sim.params());
            self.recorder.resize_window(window_cap);
            self.trace_cap = trace_cap;
            while self.trace.len() > trace_cap {
                self.trace.pop_front();
            }
        }
    }

    /// Back to t = 0 and the initial state, keeping the parameters; clears the trace, the
    /// metrics window and the wall-wear histogram. Clears a numerical failure too (the lab
    /// then stays paused, so the parameters can be changed before pressing Play).
    /// Starts from [`Lab::start`]; when there is no steady drilling at the parameters any
    /// more, from rest, and the returned note says so.
    pub fn reset(&mut self) -> Option<String> {
        self.failure = None;
        self.string_since = 0.0;
        self.ramp = None;
        self.sim.reset();
        let mut note = None;
        match self.start.state(self.sim.params()) {
            Ok(s) => self.sim.set_state(s),
            Err(e) => {
                note = Some(format!("reset from rest: {e}"));
                self.start = Start::Rest;
            }
        }
        self.recorder.reset();
        self.telemetry.reset();
        self.trace.clear();
        self.debt = 0.0;
        self.record_now(); // the initial state (rest or steady drilling) is healthy
        self.refresh_metrics();
        note
    }

    /// The recorded trace as CSV, the CLI's columns.
    pub fn trace_csv(&self) -> String {
        let mut out = String::with_capacity(self.trace.len() * 200);
        out.push_str(&downhole_model::TRACE_COLUMNS.join(","));
        out.push('\n');
        for r in &self.trace {
            let cols = r.s.trace_row();
            let line: Vec<String> = cols.iter().map(|v| format!("{v}")).collect();
            out.push_str(&line.join(","));
            out.push('\n');
        }
        out
    }
}

/// The critical speed of `p` as it is, with the stiff and with the soft-torque drive.
fn critical_speeds(p: &Params, well: Option<&Well>) -> [CriticalSpeed; 3] {
    let with = |t: DriveTuning| {
        let (kp, ki) = t.gains_for(p, well);
        critical_speed(&Params { kp, ki, ..*p })
    };
    [critical_speed(p), with(DriveTuning::Stiff), with(DriveTuning::SoftTorque)]
}

/// The defaults are valid (the model crate tests this); never reached.
fn unreachable_default() -> Simulation {
    match Simulation::new(Params::default()) {
        Ok(s) => s,
        Err(e) => panic!("model defaults rejected: {e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_well_follows_the_collars_and_a_hand_set_string_is_custom() {
        let (mut lab, _) = Lab::new(Params::default());
        let mut w = Well::default();
        w.set("depth_m", 4500.0).unwrap();
        lab.set_well(w).unwrap();
        let t = w.torsion(lab.params());
        assert_eq!((lab.params().k_tors, lab.params().j_bha), (t.k_tors, t.j_bha));
        // Bigger collars: the well stays and j_bha follows them.
        lab.set_param("collar_od", 0.178).unwrap();
        assert_eq!(lab.well(), Some(&w));
        assert_eq!(lab.params().j_bha, w.torsion(lab.params()).j_bha);
        // The top drive's tuning does not touch the string.
        lab.set_param("kp", 4000.0).unwrap();
        assert_eq!(lab.well(), Some(&w));
        // k_tors by hand: a custom string, kept as set.
        lab.set_param("k_tors", 250.0).unwrap();
        assert_eq!((lab.well(), lab.params().k_tors), (None, 250.0));
        // A well the model cannot take changes nothing.
        let mut stiff = Well::default();
        for (k, v) in
            [("pipe_od_m", 0.2), ("pipe_id_m", 0.1), ("depth_m", 600.0), ("bha_length_m", 599.0)]
        {
            stiff.set(k, v).unwrap();
        }
        let before = *lab.params();
        assert!(lab.set_well(stiff).unwrap_err().contains("'k_tors'"));
        assert_eq!((*lab.params(), lab.well()), (before, None));
    }

    #[test]
    fn stepping_records_on_a_fixed_grid_and_reset_clears() {
        let (mut lab, err) = Lab::new(Params::default());
        assert!(err.is_none());
        let a = lab.advance_steps(1000);
        assert_eq!(a.steps, 1000);
        assert!((lab.time() - 0.1).abs() < 1e-12);
        assert_eq!(lab.trace().len(), 101, "t = 0 plus one sample per ms");
        assert!(lab.metrics().samples > 0);
        lab.reset();
        assert_eq!(lab.time(), 0.0);
        assert_eq!(lab.trace().len(), 1);
    }

    #[test]
    fn the_window_and_trace_span_5_s_and_40_s_whatever_the_step() {
        // dt = 3e-4: a record every 3 steps (0.9 ms), not every 1 ms.
        let p = Params { dt: 3e-4, ..Params::default() };
        let (mut lab, err) = Lab::new(p);
        assert!(err.is_none(), "{err:?}");
        let span = |lab: &Lab| lab.window_capacity() as f64 * 9e-4;
        assert!((span(&lab) - METRICS_WINDOW_S).abs() < 1e-3, "window spans {} s", span(&lab));
        lab.advance_steps(140_000); // 42 s
        let tr = lab.trace();
        let covered = tr[tr.len() - 1].s.t - tr[0].s.t;
        assert!((covered - TRACE_S).abs() < 0.01, "trace spans {covered} s");
        // A live change of dt re-sizes both to the new interval (1 ms at dt = 1e-4).
        lab.set_param("dt", 1e-4).expect("valid");
        assert_eq!(lab.window_capacity(), 5000);
        lab.advance_steps(410_000); // 41 s: the trace is all new samples
        let tr = lab.trace();
        let covered = tr[tr.len() - 1].s.t - tr[0].s.t;
        assert!((covered - TRACE_S).abs() < 0.01, "trace spans {covered} s after the change");
    }

    #[test]
    fn a_stop_time_is_reached_exactly_whatever_the_frames_and_pauses_the_lab() {
        // Invariant: where the run stands at the stop time does not depend on how the time
        // was cut into frames (an exercise's action lands at a fixed simulated time).
        let end = |frames: &[f64]| {
            let (mut lab, _) = Lab::new(Params::default());
            lab.speed = 4.0;
            lab.set_stop_at(Some(0.5));
            for &f in frames.iter().cycle().take(200) {
                lab.advance(f, &|| false);
            }
            (lab.time(), lab.paused, lab.at_stop(), *lab.sim().state())
        };
        let a = end(&[1.0 / 60.0]);
        let b = end(&[0.013, 0.2, 0.05]);
        assert!((a.0 - 0.5).abs() < 1e-9, "stopped at {}", a.0);
        assert!(a.1 && a.2, "paused at the stop");
        assert_eq!(a, b, "same state at the stop time, whatever the frame lengths");
        // Stepping by hand does not pass it either; lifting the stop lets time run on.
        let (mut lab, _) = Lab::new(Params::default());
        lab.set_stop_at(Some(0.02));
        lab.advance_steps(1000);
        assert!((lab.time() - 0.02).abs() < 1e-9);
        lab.set_stop_at(None);
        lab.advance_steps(100);
        assert!((lab.time() - 0.03).abs() < 1e-9);
    }

    /// Invariant: a ramp moves every parameter that differs linearly, sample by sample, lands
    /// on its target at its end time whatever the chunks the time is cut into, and a new
    /// set of parameters or a reset ends it.
    #[test]
    fn a_ramp_moves_the_parameters_every_sample_and_lands_on_its_target_at_its_time() {
        let to = Params { rpm: 100.0, wob_kn: 60.0, ..Params::default() };
        let run = |chunks: &[u64]| {
            let (mut lab, _) = Lab::new(Params::default());
            lab.ramp_params(to, 2.0).expect("valid");
            lab.set_stop_at(Some(2.5));
            let mut seen = Vec::new();
            for &n in chunks.iter().cycle() {
                lab.advance_steps(n);
                seen.push((lab.time(), lab.params().rpm));
                if lab.at_stop() {
                    break;
                }
            }
            (lab, seen)
        };
        let (lab, seen) = run(&[100]);
        for &(t, rpm) in &seen {
            let expect = 60.0 + 40.0 * (t / 2.0).min(1.0); // chunks of 100 steps: on the grid
            assert!((rpm - expect).abs() < 1e-9, "{rpm} rpm at {t} s, not {expect}");
        }
        assert_eq!(*lab.params(), to);
        assert!(!lab.ramping());
        assert_eq!(lab.critical_speed(), critical_speed(&to), "the critical speed of the end");
        let (other, _) = run(&[37, 1000, 3]);
        assert_eq!(lab.sim().state(), other.sim().state(), "the same run whatever the chunks");
        // A ramp keeps the step; a set of parameters ends it where it is.
        let (mut lab, _) = Lab::new(Params::default());
        assert!(lab.ramp_params(Params { dt: 5e-5, ..to }, 1.0).unwrap_err().contains("dt"));
        assert!(lab.ramp_params(Params { rpm: 1e9, ..to }, 1.0).is_err());
        lab.ramp_params(to, 2.0).unwrap();
        lab.advance_steps(5_000);
        lab.set_param("alpha_deg", 45.0).unwrap();
        assert!(!lab.ramping());
        let rpm = lab.params().rpm;
        lab.advance_steps(5_000);
        assert_eq!(lab.params().rpm, rpm, "no more ramp");
    }

    #[test]
    fn telemetry_reaches_the_lab_late_and_reset_clears_it() {
        let (mut lab, _) = Lab::new(Params::default());
        lab.advance_steps(239_000); // 23.9 s: the first frame (0–20 s) is still on its way
        assert!(lab.telemetry().latest().is_none());
        lab.advance_steps(2_000);
        let f = lab.telemetry().latest().expect("the 0–20 s frame arrives at 24 s");
        assert_eq!(f.measured_to_s, 20.0);
        assert_eq!(f.stick_slip_level, Some(downhole_model::Severity::High), "{f:?}");
        assert!(f.startup, "the run starts from rest");
        lab.reset();
        assert!(lab.telemetry().latest().is_none());
        // A frame length set at t = 0 counts from 0 and outlives a reset.
        lab.set_telemetry_frame_s(30.0);
        lab.reset();
        assert_eq!(lab.telemetry_frame_s(), 30.0);
        lab.advance_steps(341_000);
        let f = lab.telemetry().latest().expect("the 0–30 s frame arrives at 34 s");
        assert_eq!((f.measured_from_s, f.measured_to_s), (0.0, 30.0));
    }

    #[test]
    fn paused_lab_does_not_advance_and_budget_slows_down() {
        let (mut lab, _) = Lab::new(Params::default());
        lab.paused = true;
        assert_eq!(lab.advance(0.05, &|| false).steps, 0);
        lab.paused = false;
        let a = lab.advance(0.05, &|| false);
        assert_eq!(a.steps, 500);
        // A budget that is always spent: one record chunk per frame, the rest is dropped.
        let a = lab.advance(0.05, &|| true);
        assert!(a.budget_hit && a.steps == 10, "{a:?}");
        // Huge stalls are clamped.
        let a = lab.advance(100.0, &|| false);
        assert_eq!(a.steps, 2500);
    }

    #[test]
    fn set_param_validates_with_the_model_text() {
        let (mut lab, _) = Lab::new(Params::default());
        assert!(lab.set_param("rpm", 150.0).is_ok());
        assert_eq!(lab.params().rpm, 150.0);
        let e = lab.set_param("rpm", 1e9).unwrap_err();
        assert!(e.contains("0 to 300"), "{e}");
        assert!(lab.set_param("bogus", 1.0).is_err());
        assert_eq!(lab.params().rpm, 150.0);
    }

    #[test]
    fn csv_has_the_cli_columns() {
        let (mut lab, _) = Lab::new(Params::default());
        lab.advance_steps(50);
        let csv = lab.trace_csv();
        let mut lines = csv.lines();
        let header = lines.next().unwrap();
        assert_eq!(header.split(',').count(), 16);
        assert!(header.starts_with("t,x,y,phi,theta,vx,vy"));
        assert_eq!(lines.count(), lab.trace().len());
    }

    #[test]
    fn deep_penetration_stops_the_run_with_the_model_text_and_reset_clears_it() {
        let (mut lab, _) = Lab::new(Params::default());
        lab.advance_steps(100);
        let drawn = lab.trace().len();
        let clearance = lab.sim().model().derived.clearance;
        lab.set_state(State { x: 20.0 * clearance, ..State::default() });
        let a = lab.advance_steps(1000);
        assert!(a.steps <= 10, "stepping stops at the failure: {a:?}");
        assert!(lab.paused, "a failure pauses the lab");
        let why = lab.failure().expect("a failure is reported").to_owned();
        assert!(why.contains("penetrated") && why.contains("k_wall"), "{why}");
        assert!(lab.trace().len() >= drawn, "what was recorded is kept");
        // No more stepping, whatever is asked, and Play does not restart it.
        lab.paused = false;
        assert_eq!(lab.advance(0.05, &|| false).steps, 0);
        assert!(lab.paused);
        assert_eq!(lab.single_step().steps, 0);
        // Parameters still change.
        assert!(lab.set_param("rpm", 80.0).is_ok());
        lab.reset();
        assert_eq!(lab.failure(), None);
        assert_eq!(lab.time(), 0.0);
        assert_eq!(lab.params().rpm, 80.0, "reset keeps the parameters");
        lab.paused = false;
        assert_eq!(lab.advance(0.01, &|| false).steps, 100);
        assert_eq!(lab.failure(), None);
    }

    #[test]
    fn non_finite_state_is_a_failure_naming_the_step_size() {
        let (mut lab, _) = Lab::new(Params::default());
        lab.set_state(State { vx: f64::NAN, ..State::default() });
        lab.advance_steps(20);
        let why = lab.failure().expect("a failure is reported");
        assert!(why.contains("non-finite") && why.contains("dt"), "{why}");
        assert!(lab.latest().state.is_finite(), "the last drawn sample stays finite");
    }

    /// The states are named only once the window covers STATES_NAMED_AFTER_S: at 0.5 s
    /// it does not, at 1.2 s it does, and a reset starts the count again.
    #[test]
    fn states_are_named_after_a_second_of_motion() {
        let (mut lab, _) = Lab::new(Params::default());
        lab.advance_steps(5_000);
        assert!((lab.window_covered_s() - 0.5).abs() < 0.01, "{}", lab.window_covered_s());
        assert!(!lab.states_named());
        lab.advance_steps(7_000);
        assert!(lab.states_named());
        lab.reset();
        assert!(!lab.states_named(), "a reset starts the window again");
    }

    /// Golden run of the live lab (the invariant: a refactor changes no bit of what the
    /// screen is drawn from): FNV-1a over every recorded sample, the wall-wear histogram and
    /// the window metrics after 3 s of the horizontal and the vertical preset, stepped in
    /// uneven frames. Update the pinned values only with a deliberate physics change (see
    /// `crates/downhole-model/tests/golden_trajectories.rs`). Re-pinned for the resting
    /// motion phase (the horizontal start rests 0.5 s; the samples did not change), and for
    /// the vertical preset when an off-wall window's whirl came to be counted about its mean
    /// centre (its `whirl_revs`; the samples did not change).
    #[test]
    fn golden_live_lab() {
        let hash = |params: Params| {
            let (mut lab, _) = Lab::new(params);
            for n in [7u64, 130, 999, 3, 28_861] {
                lab.advance_steps(n);
            }
            let mut h: u64 = 0xcbf2_9ce4_8422_2325;
            let mut eat = |v: f64| {
                for b in v.to_bits().to_le_bytes() {
                    h ^= u64::from(b);
                    h = h.wrapping_mul(0x0100_0000_01b3);
                }
            };
            for r in lab.trace() {
                r.s.trace_row().into_iter().for_each(&mut eat);
                eat(r.phase.map_or(-1.0, |p| p.index() as f64));
            }
            lab.wear().iter().copied().for_each(&mut eat);
            lab.metrics().model_values().into_iter().for_each(&mut eat);
            h
        };
        let horizontal = hash(downhole_model::preset("horizontal").unwrap().params());
        let vertical = hash(downhole_model::preset("vertical").unwrap().params());
        println!("golden live lab: horizontal 0x{horizontal:016x}, vertical 0x{vertical:016x}");
        assert_eq!((horizontal, vertical), (0xa569_b1ac_169d_6474, 0x3437_d000_4086_bb4c));
    }

    #[test]
    fn the_live_lab_runs_any_integrator_on_the_same_record_grid() {
        let (mut rk4, _) = Lab::new(Params::default());
        let (mut dp, _) = Lab::new(Params::default());
        dp.set_integrator(Integrator::Adaptive { rtol: 1e-8 }).expect("valid rtol");
        assert!(dp.set_integrator(Integrator::Adaptive { rtol: 1.0 }).is_err());
        assert_eq!(dp.integrator(), Integrator::Adaptive { rtol: 1e-8 });
        rk4.advance_steps(3_000);
        dp.advance_steps(3_000);
        assert_eq!(rk4.trace().len(), dp.trace().len());
        for (a, b) in rk4.trace().iter().zip(dp.trace()) {
            assert_eq!(a.s.t, b.s.t, "samples at the same times");
            assert!((a.s.state.y - b.s.state.y).abs() < 5e-5, "{} vs {}", a.s.state.y, b.s.state.y);
        }
        assert!(dp.sim().stats().rhs_evaluations < rk4.sim().stats().rhs_evaluations);
    }

    #[test]
    fn buffers_are_bounded() {
        let (mut lab, _) = Lab::new(Params::default());
        let bytes = lab.buffer_bytes();
        lab.advance_steps(((TRACE_S + 5.0) / lab.params().dt) as u64);
        let (len, cap) = lab.trace_len_capacity();
        assert_eq!(len, (TRACE_S / RECORD_INTERVAL_S) as usize);
        assert!(cap < 2 * len, "{cap}");
        assert_eq!(lab.buffer_bytes(), bytes, "capacity reserved at start is not exceeded");
    }
}
