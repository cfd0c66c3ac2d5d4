//! What happens to every sample a run keeps, in batch runs and in the app alike: the health
//! check, the motion phase, the metrics window and the wall wear. One [`Recorder`], so a
//! batch run and the live screen see the same numbers for the same samples.

use crate::dynamics::{Model, Sample};
use crate::metrics::{Metrics, MetricsWindow};
use crate::phase::{MotionPhase, PhaseTracker};
use core::f64::consts::{PI, TAU};

/// Number of angular sectors of the wall-wear histogram.
pub const WEAR_SECTORS: usize = 36;

/// Check a sample for numerical failure: a non-finite state, or a penetration deeper than the
/// clearance (the contact stiffness is too low for the load, or the step too large for it).
pub fn health_check(s: &Sample, clearance: f64) -> Result<(), &'static str> {
    if !s.state.is_finite() {
        return Err(NON_FINITE);
    }
    check_penetration(s, clearance)
}

const NON_FINITE: &str = "the state became non-finite; the step dt is probably too large for \
                          the contact stiffness k_wall, or a parameter is extreme";

fn check_penetration(s: &Sample, clearance: f64) -> Result<(), &'static str> {
    if s.penetration > clearance {
        return Err("the collar penetrated the wall deeper than the clearance; raise k_wall or \
                    lower the load (WOB near buckling, extreme speed)");
    }
    Ok(())
}

/// Friction work done on the wall per angular sector (J): where the wall wears and key seats
/// form. Sector `i` covers whirl angles ψ from `i·360°/N − 180°` upward.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallWear {
    sectors: [f64; WEAR_SECTORS],
}

impl Default for WallWear {
    fn default() -> Self {
        Self { sectors: [0.0; WEAR_SECTORS] }
    }
}

impl WallWear {
    /// The work per sector (J).
    pub fn sectors(&self) -> &[f64; WEAR_SECTORS] {
        &self.sectors
    }

    /// Forget all wear.
    pub fn clear(&mut self) {
        self.sectors = [0.0; WEAR_SECTORS];
    }

    /// Add the friction power `|F_f · v_slip|` of `s` over `dt` seconds to its sector.
    pub fn add(&mut self, s: &Sample, dt: f64) {
        if dt > 0.0 && s.friction_force > 0.0 {
            let a = (s.psi + PI) / TAU;
            let i = ((a * WEAR_SECTORS as f64) as usize).min(WEAR_SECTORS - 1);
            self.sectors[i] += s.friction_force * s.slip_velocity.abs() * dt;
        }
    }
}

/// A metrics window measuring orbits in `model`'s clearance and reporting its set point.
fn window_for(model: &Model, capacity: usize) -> MetricsWindow {
    let mut w = MetricsWindow::new(capacity);
    w.set_scales(model.derived.clearance, model.derived.omega);
    w
}

/// Observables → health check → motion phase → metrics window → wall wear, for every sample
/// a run keeps.
#[derive(Clone, Debug)]
pub struct Recorder {
    model: Model,
    tracker: PhaseTracker,
    window: MetricsWindow,
    phase: MotionPhase,
    phase_counts: [u64; MotionPhase::COUNT],
    max_penetration: f64,
    wear: WallWear,
    /// Time of the last sample recorded (the wear's interval starts there).
    last_t: Option<f64>,
}

impl Recorder {
    /// A recorder for `model` whose metrics window holds `window_capacity` samples.
    pub fn new(model: &Model, window_capacity: usize) -> Self {
        Self {
            model: *model,
            tracker: PhaseTracker::for_model(&model.derived),
            window: window_for(model, window_capacity),
            phase: MotionPhase::OffWall,
            phase_counts: [0; MotionPhase::COUNT],
            max_penetration: f64::NEG_INFINITY,
            wear: WallWear::default(),
            last_t: None,
        }
    }

    /// Record sample `s`, which stands for `weight` steps of the run (for the phase counts),
    /// and push it into the metrics window when `into_window`. A non-finite sample is not
    /// recorded; a sample deeper in the wall than the clearance is recorded and then
    /// reported. Either way the error is [`health_check`]'s text and the run should stop.
    pub fn record(
        &mut self,
        s: &Sample,
        weight: u64,
        into_window: bool,
    ) -> Result<MotionPhase, &'static str> {
        if !s.state.is_finite() {
            return Err(NON_FINITE);
        }
        self.phase = self.tracker.update(s);
        self.phase_counts[self.phase.index()] += weight;
        if into_window {
            self.window.push(s);
        }
        if let Some(last) = self.last_t {
            self.wear.add(s, s.t - last);
        }
        self.last_t = Some(s.t);
        self.max_penetration = self.max_penetration.max(s.penetration);
        check_penetration(s, self.model.derived.clearance)?;
        Ok(self.phase)
    }

    /// Follow a live parameter change: the clearance of the health check and the orbit, the
    /// phase tracker's reference load and the set point the metrics report.
    pub fn set_model(&mut self, model: &Model) {
        self.model = *model;
        self.tracker.set_model(&model.derived);
        self.window.set_scales(model.derived.clearance, model.derived.omega);
    }

    /// A new, empty metrics window of `capacity` samples (after a change of the sampling
    /// interval, so that it still spans the same time).
    pub fn resize_window(&mut self, capacity: usize) {
        if capacity != self.window.capacity() {
            self.window = window_for(&self.model, capacity);
        }
    }

    /// Forget everything recorded (back to t = 0).
    pub fn reset(&mut self) {
        self.tracker.reset();
        self.window.clear();
        self.phase = MotionPhase::OffWall;
        self.phase_counts = [0; MotionPhase::COUNT];
        self.max_penetration = f64::NEG_INFINITY;
        self.wear.clear();
        self.last_t = None;
    }

    /// The motion phase of the last sample recorded.
    pub fn phase(&self) -> MotionPhase {
        self.phase
    }

    /// The metrics of the samples in the window.
    pub fn metrics(&self) -> Metrics {
        self.window.metrics()
    }

    /// The metrics window.
    pub fn window(&self) -> &MetricsWindow {
        &self.window
    }

    /// Weighted count of recorded samples in each [`MotionPhase`] (by [`MotionPhase::index`]).
    pub fn phase_counts(&self) -> [u64; MotionPhase::COUNT] {
        self.phase_counts
    }

    /// Largest penetration recorded (m; −∞ before the first sample).
    pub fn max_penetration(&self) -> f64 {
        self.max_penetration
    }

    /// The wall wear so far.
    pub fn wear(&self) -> &WallWear {
        &self.wear
    }

    /// Forget the wall wear only.
    pub fn clear_wear(&mut self) {
        self.wear.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;
    use crate::state::State;

    #[test]
    fn wear_goes_to_the_sector_of_the_contact_and_grows_with_the_friction_power() {
        let model = Model::new(&Params::default());
        let clearance = model.derived.clearance;
        // On the low side (ψ = −90°), sliding at 0.2 m/s.
        let low = State { y: -1.02 * clearance, phi_dot: 5.0, ..State::default() };
        let mut r = Recorder::new(&model, 10);
        for k in 0..3 {
            let s = model.observe(f64::from(k) * 1e-3, &low);
            assert!(s.friction_force > 0.0);
            r.record(&s, 1, true).unwrap_or_else(|e| panic!("{e}"));
        }
        let s = model.observe(0.0, &low);
        let expected = 2.0 * 1e-3 * s.friction_force * s.slip_velocity.abs();
        let sector = WEAR_SECTORS / 4; // ψ = −90° is a quarter turn from −180°
        let w = r.wear().sectors();
        assert!((w[sector] - expected).abs() < 1e-9 * expected, "{} vs {expected}", w[sector]);
        assert_eq!(w.iter().filter(|&&x| x > 0.0).count(), 1, "one sector only");
        assert_eq!(r.phase_counts().iter().sum::<u64>(), 3);
        assert_eq!(r.window().len(), 3);
    }

    #[test]
    fn unhealthy_samples_are_reported_and_a_non_finite_one_is_not_recorded() {
        let model = Model::new(&Params::default());
        let mut r = Recorder::new(&model, 10);
        let nan = model.observe(0.0, &State { vx: f64::NAN, ..State::default() });
        assert!(r.record(&nan, 1, true).unwrap_err().contains("non-finite"));
        assert_eq!(r.window().len(), 0);
        let deep = State { x: 3.0 * model.derived.clearance, ..State::default() };
        let e = r.record(&model.observe(0.0, &deep), 1, true).unwrap_err();
        assert!(e.contains("penetrated") && e.contains("k_wall"), "{e}");
        assert_eq!(r.window().len(), 1, "a finite sample is recorded before it is reported");
        assert_eq!(health_check(&nan, 1.0), Err(NON_FINITE));
    }
}
