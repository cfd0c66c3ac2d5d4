//! Settled runs: the test that lets a batch run (a map or sweep cell) stop once its motion
//! has settled, instead of integrating to its full length.
//!
//! A [`SettleDetector`] watches the samples a run keeps (one per metrics interval, from
//! t = 0) and cuts them into windows of two kinds:
//!
//! - **steady windows** of [`STEADY_WINDOW_S`], back to back;
//! - **cycles** of the bit's rotation: from one upward crossing of the set speed Ω by the bit
//!   speed φ̇ to the next, re-armed only once φ̇ has dropped below [`CYCLE_ARM`] · Ω (so a
//!   small wobble around Ω is not a cycle), at most [`MAX_CYCLE_S`] long. This is the
//!   stick-slip limit cycle, and any torsional oscillation large enough to matter.
//!
//! The run is **settled** ([`SettleKind`]) at the first of:
//!
//! - **steady**: three steady windows in a row, each agreeing with the one before
//!   ([`windows_agree`]: every section-5 metric the classifier reads within its tolerance,
//!   the same states, the mean pipe torque within [`TORQUE_TOL`], since a bit stuck while the
//!   pipe winds up looks still but its torque grows, and no drift that would cross a threshold
//!   before the end, [`no_drift_across`]). Three, not two, so that a pattern two or three
//!   windows long is not taken for a steady state;
//! - **periodic**: two consecutive cycles agree ([`cycles_agree`], periods within
//!   [`PERIOD_TOL`]): a limit cycle repeating itself;
//! - **stuck to the end**: two steady windows with the bit stuck and the collar still, before
//!   half the run, and the pipe torque so far below the bit's breakout torque that even a
//!   wind-up [`WIND_UP_MARGIN`] faster than `k_tors · Ω` cannot reach it before the end;
//! - **converging**: inside the classifier's window (the run's second half), a torsional
//!   oscillation that decays, with the collar laterally steady. The bit speed's peaks and
//!   troughs ([`EXTREMUM_HYSTERESIS`]) swing less each time ([`DECAY_MIN`], over the last
//!   three swings), the last peak and trough are inside the window, and the lateral state is
//!   robust ([`lateral_robust`]) over the window so far and the last three steady windows.
//!   Then every later sample lies between that peak and trough, so the window's extremes are
//!   already known, the bit does not stop later, and the SSI of the full window is bounded
//!   whatever the mean of the rest: the run stops when both bounds fall on the same side of
//!   [`crate::SSI_SMOOTH`]. Not past
//!   the swirl's whirl threshold ([`crate::Derived::swirl_whirl_speed`]), where a whirl can
//!   grow out of a collar that looks steady.
//!
//! The settled window is the last one; its metrics are what the run reports (see
//! [`crate::BatchRun::with_settle`] for how they are combined with the run's own window).
//!
//! Invariant: the detector only reads samples; it never changes the trajectory. A run with
//! settling on is, up to the time it stops, bit-identical to the same run with it off.
//! docs/MODEL-NOTES.md ("Settled cells") gives the tolerances' reasons and the agreement
//! measured on the standard maps.

mod detector;
mod extrema;
mod ring;
#[cfg(test)]
mod tests;
mod tolerances;

pub use detector::{SettleDetector, SettleKind, Settled};
pub use tolerances::*;
