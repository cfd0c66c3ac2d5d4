//! What the two error-controlled steppers share (Dormand–Prince in `dopri5.rs`, BDF in
//! `bdf.rs`): the scaled RMS norm of their error tests and the first guess of the starting
//! step (Hairer, Nørsett & Wanner, *Solving ODEs I*, section II.4).

use crate::math::sqrt;
use crate::state::STATE_LEN;

/// The error control of Dormand–Prince and BDF: component `i` of a step's error must stay
/// below `atol[i] + rtol · |y_i|` in an RMS norm, and no step may be longer than `h_max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorControl {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance of each state component.
    pub atol: [f64; STATE_LEN],
    /// Largest step allowed (s).
    pub h_max: f64,
}

/// The RMS of `x[i] / scale[i]`: the norm of every error test (1 means at the tolerance).
pub(crate) fn rms(x: &[f64; STATE_LEN], scale: &[f64; STATE_LEN]) -> f64 {
    let sum: f64 = x.iter().zip(scale).map(|(v, s)| (v / s) * (v / s)).sum();
    sqrt(sum / STATE_LEN as f64)
}

/// The first guess of the starting step, from the initial state and its derivative alone.
/// Dormand–Prince takes `h0`; the BDF refines it with `d1` and `scale`.
#[cfg_attr(not(feature = "bdf"), allow(dead_code))]
pub(crate) struct FirstStepGuess {
    /// The guess: 1 % of the state's size over its rate of change (s), or 1 µs when either
    /// is negligible.
    pub h0: f64,
    /// The derivative's size in units of `scale`.
    pub d1: f64,
    /// `atol + rtol · |y0|`, the scale of both norms.
    pub scale: [f64; STATE_LEN],
}

/// [`FirstStepGuess`] for the state `y0` with derivative `f0`.
pub(crate) fn first_step_guess(
    y0: &[f64; STATE_LEN],
    f0: &[f64; STATE_LEN],
    rtol: f64,
    atol: &[f64; STATE_LEN],
) -> FirstStepGuess {
    let scale: [f64; STATE_LEN] = core::array::from_fn(|i| atol[i] + rtol * y0[i].abs());
    let d0 = rms(y0, &scale);
    let d1 = rms(f0, &scale);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    FirstStepGuess { h0, d1, scale }
}
