//! Settled runs: the test that lets a batch run (a map or sweep cell) stop once its motion
//! has settled, instead of integrating to its full length.
//!
//! A [`SettleDetector`] cuts the samples a run keeps into back-to-back steady windows of
//! [`STEADY_WINDOW_S`] and into cycles of the bit's rotation, and calls the run settled
//! ([`SettleKind`]) when three steady windows agree ([`windows_agree`]), two cycles agree
//! ([`cycles_agree`]), the bit is stuck until past the end, or a torsional oscillation
//! decays with the collar laterally steady. The rules, their tolerances and their reasons
//! are in docs/MODEL-NOTES.md ("Settled cells"); the files here are the tolerances and
//! predicates, the ring of windows being filled, the bit speed's extrema, and the detector.
//!
//! Invariant: the detector only reads samples; it never changes the trajectory.

mod detector;
mod extrema;
mod ring;
#[cfg(test)]
mod tests;
mod tolerances;

pub use detector::{SettleDetector, SettleKind, Settled};
pub use tolerances::*;
