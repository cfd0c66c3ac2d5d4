//! Classical fixed-step fourth-order Runge–Kutta: the reference integrator.

use crate::state::State;

/// Advance `s` by one RK4 step of size `h` for the autonomous system `ṡ = f(s)`.
/// No allocation; four evaluations of `f`.
#[inline]
pub fn rk4_step<F: Fn(&State) -> State>(f: &F, s: &State, h: f64) -> State {
    let k1 = f(s);
    let k2 = f(&(*s + (0.5 * h) * k1));
    let k3 = f(&(*s + (0.5 * h) * k2));
    let k4 = f(&(*s + h * k3));
    *s + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
}
