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

#[cfg(test)]
mod tests {
    use super::*;

    fn one(v: f64) -> [f64; STATE_LEN] {
        core::array::from_fn(|i| if i == 0 { v } else { 0.0 })
    }

    /// rms(x, s) = sqrt(Σ (x_i / s_i)² / 9).
    #[test]
    fn the_norm_is_the_root_mean_square_in_units_of_the_scale() {
        let x = core::array::from_fn(|i| [3.0, -8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0][i]);
        let s = core::array::from_fn(|i| [1.0, 2.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 0.5][i]);
        // (3/1)² + (8/2)² + (1/0.5)² = 9 + 16 + 4 = 29, over 9 components.
        assert!((rms(&x, &s) - (29.0f64 / 9.0).sqrt()).abs() < 1e-15);
        assert_eq!(rms(&[0.0; STATE_LEN], &s), 0.0);
    }

    /// The first guess: 1 % of the state's size over its rate, both measured in units of
    /// `atol + rtol |y0|`; 1 µs when either is below 1e-5 of its scale.
    #[test]
    fn the_first_guess_is_a_hundredth_of_size_over_rate() {
        // y0 = (2, 0, …), f0 = (0.5, 0, …), atol 0.1, rtol 0.2: scale_0 = 0.1 + 0.2 · 2 = 0.5,
        // the others 0.1; d0 = (2/0.5)/3 = 4/3, d1 = (0.5/0.5)/3 = 1/3; h0 = 0.01 · 4 = 0.04.
        let g = first_step_guess(&one(2.0), &one(0.5), 0.2, &[0.1; STATE_LEN]);
        assert!((g.scale[0] - 0.5).abs() < 1e-15 && g.scale[1..].iter().all(|&s| s == 0.1));
        assert!((g.d1 - 1.0 / 3.0).abs() < 1e-15, "d1 {}", g.d1);
        assert!((g.h0 - 0.04).abs() < 1e-15, "h0 {}", g.h0);
        // At rest or not moving: 1 µs.
        assert_eq!(first_step_guess(&one(2.0), &one(0.0), 0.2, &[0.1; STATE_LEN]).h0, 1e-6);
        assert_eq!(first_step_guess(&one(0.0), &one(0.5), 0.2, &[0.1; STATE_LEN]).h0, 1e-6);
        // Exactly 1e-5 of the scale is not "negligible": y0 = 3e-5 with atol 1, rtol 0 has
        // d0 = 3e-5/3 = 1e-5 (exactly, in floating point), and f0 = 1 has d1 = 1/3:
        // h0 = 0.01 · 1e-5 · 3 = 3e-7.
        let atol = [1.0; STATE_LEN];
        let g = first_step_guess(&one(3e-5), &one(1.0), 0.0, &atol);
        assert!((g.h0 - 3e-7).abs() < 1e-20, "h0 {}", g.h0);
        // The same at the rate: d1 = 1e-5, d0 = 1/3: h0 = 0.01 · (1/3) / 1e-5 = 333.3.
        let g = first_step_guess(&one(1.0), &one(3e-5), 0.0, &atol);
        assert!((g.h0 - 1000.0 / 3.0).abs() < 1e-9, "h0 {}", g.h0);
        // Just below: negligible.
        assert_eq!(first_step_guess(&one(2.9e-5), &one(1.0), 0.0, &atol).h0, 1e-6);
        assert_eq!(first_step_guess(&one(1.0), &one(2.9e-5), 0.0, &atol).h0, 1e-6);
    }
}
