//! The one loop that steps a [`Simulation`] and records it: the live app's lab and the batch
//! runs both drive theirs with [`drive`].
//!
//! Steps are counted from t = 0 ([`Simulation::steps`]). A drive lands on every multiple of
//! the record interval, where the sample is handed to the [`Recorder`], on every multiple of
//! the caller's own interval (output rows), on the run's last step and where the steps asked
//! for run out; the caller's [`Watch`] looks at every landing. Where a stretch ends never
//! changes the trajectory (RK4's batched steps give the bits of single steps; the others
//! read the grid from their dense output), only where the caller may look.

use crate::dynamics::Sample;
use crate::phase::MotionPhase;
use crate::record::Recorder;
use crate::simulation::Simulation;

/// Where a drive lands, in steps of `dt` counted from t = 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Landings {
    /// Steps between two recorded samples (at least 1).
    pub record_every: u64,
    /// Steps between two of the caller's own landings (output rows; at least 1).
    pub look_every: u64,
    /// Recorded samples go into the metrics window from this step on.
    pub window_from: u64,
    /// The run's last step, if it has one: landed on and recorded even off the record grid.
    pub last: Option<u64>,
}

/// What the caller does at the landings of a drive.
pub trait Watch {
    /// At a landing on the record grid, before its sample is taken: a change the caller
    /// schedules on that grid (the lab's parameter ramps). Nothing by default.
    fn before_record(&mut self, _sim: &mut Simulation, _recorder: &mut Recorder) {}

    /// After each landing, with its sample and, where it was recorded, what the recorder
    /// said (its phase, or [`crate::health_check`]'s text). `Ok(true)` goes on, `Ok(false)`
    /// ends the drive there, an error ends it as a numerical failure.
    fn landed(
        &mut self,
        sim: &Simulation,
        recorder: &Recorder,
        sample: &Sample,
        recorded: Option<Result<MotionPhase, &'static str>>,
    ) -> Result<bool, &'static str>;
}

/// How a drive ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DriveEnd {
    /// Every step asked for was taken.
    Done,
    /// The watch ended it at a landing.
    Stopped,
    /// A numerical failure: the integrator failed to reach the landing at `t` (the state
    /// stays at the landing before), or the watch or the recorder refused the sample at `t`.
    Failed {
        /// Simulated time of the landing (s).
        t: f64,
        /// What went wrong, in one sentence.
        reason: &'static str,
    },
}

/// The outcome of a drive: the steps taken and how it ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Driven {
    /// Steps of `dt` taken.
    pub steps: u64,
    /// How it ended.
    pub end: DriveEnd,
}

/// Step `sim` forward by up to `n` steps of `dt`, landing as `at` says: the sample of a
/// landing on the record grid (or on the run's last step) is recorded with `recorder`
/// (standing for `record_every` steps in its phase counts), and `watch` looks at every
/// landing.
pub fn drive(
    sim: &mut Simulation,
    recorder: &mut Recorder,
    at: Landings,
    n: u64,
    watch: &mut impl Watch,
) -> Driven {
    let (record_every, look_every) = (at.record_every.max(1), at.look_every.max(1));
    let mut done = 0;
    while done < n {
        let now = sim.steps();
        let next_record = (now / record_every + 1) * record_every;
        let next_look = (now / look_every + 1) * look_every;
        let mut next = next_record.min(next_look).min(now + (n - done));
        if let Some(last) = at.last.filter(|&l| l > now) {
            next = next.min(last);
        }
        if let Err(e) = sim.step_n(next - now) {
            let t = sim.time_after(next - now);
            return Driven { steps: done, end: DriveEnd::Failed { t, reason: e.reason() } };
        }
        done += next - now;
        let recording = next.is_multiple_of(record_every) || at.last == Some(next);
        if recording {
            watch.before_record(sim, recorder);
        }
        let s = sim.sample();
        let recorded = recording.then(|| recorder.record(&s, record_every, next >= at.window_from));
        match watch.landed(sim, recorder, &s, recorded) {
            Ok(true) => {}
            Ok(false) => return Driven { steps: done, end: DriveEnd::Stopped },
            Err(reason) => {
                return Driven { steps: done, end: DriveEnd::Failed { t: s.t, reason } };
            }
        }
    }
    Driven { steps: done, end: DriveEnd::Done }
}
