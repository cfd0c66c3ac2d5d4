//! Classical fixed-step fourth-order Runge–Kutta: the reference integrator.
//!
//! Its dense output is the continuous extension of third order that uses the four stages
//! of the step and no extra evaluation (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! section II.6): with θ = (t − t₀)/h, the weights are `b₁(θ) = θ − 3θ²/2 + 2θ³/3`,
//! `b₂ = b₃ = θ² − 2θ³/3`, `b₄ = −θ²/2 + 2θ³/3`, which give the step's own result at θ = 1.

use super::{StepError, StepStats, Stepper};
use crate::state::State;

/// Fixed-step RK4 for `ṡ = f(s)`: four evaluations a step, never fails, never allocates.
#[derive(Clone, Debug)]
pub struct Rk4 {
    h: f64,
    t0: f64,
    /// Steps taken since `t0`: the time is `t0 + n·h`, exact while `h` is fixed.
    n: u64,
    y: State,
    /// The last step: its start state and its four stages (for the dense output).
    seg_y0: State,
    seg_k: [State; 4],
}

impl Rk4 {
    /// Start at `(t0, y0)` with the step `h` (s).
    pub fn new(t0: f64, y0: State, h: f64) -> Self {
        Self { h, t0, n: 0, y: y0, seg_y0: y0, seg_k: [State::default(); 4] }
    }

    /// The fixed step (s).
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// `n` steps: the same bits as `n` calls of [`Stepper::step`], with the dense output's
    /// bookkeeping done for the last step only (the live simulation's inner loop).
    #[inline]
    pub fn step_n<F: Fn(&State) -> State>(&mut self, f: &F, n: u64) {
        if n == 0 {
            return;
        }
        let mut s = self.y;
        for _ in 1..n {
            s = stages(f, &s, self.h).0;
        }
        let (y1, k) = stages(f, &s, self.h);
        self.y = y1;
        self.seg_y0 = s;
        self.seg_k = k;
        self.n += n;
    }
}

/// One RK4 step of `h` from `s`: the new state and the four stages.
#[inline(always)]
fn stages<F: Fn(&State) -> State>(f: &F, s: &State, h: f64) -> (State, [State; 4]) {
    let k1 = f(s);
    let k2 = f(&(*s + (0.5 * h) * k1));
    let k3 = f(&(*s + (0.5 * h) * k2));
    let k4 = f(&(*s + h * k3));
    (*s + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4), [k1, k2, k3, k4])
}

impl Stepper for Rk4 {
    fn time(&self) -> f64 {
        self.t0 + self.n as f64 * self.h
    }

    fn state(&self) -> State {
        self.y
    }

    #[inline]
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), StepError> {
        self.step_n(f, 1);
        Ok(())
    }

    fn state_at(&self, t: f64) -> State {
        let t1 = self.time();
        if self.n == 0 || t >= t1 {
            return self.y;
        }
        let th = (t - (t1 - self.h)) / self.h;
        let (th2, th3) = (th * th, th * th * th);
        let b1 = th - 1.5 * th2 + 2.0 / 3.0 * th3;
        let b23 = th2 - 2.0 / 3.0 * th3;
        let b4 = -0.5 * th2 + 2.0 / 3.0 * th3;
        let [k1, k2, k3, k4] = self.seg_k;
        self.seg_y0 + self.h * (b1 * k1 + b23 * (k2 + k3) + b4 * k4)
    }

    fn stats(&self) -> StepStats {
        StepStats { accepted: self.n, rhs_evaluations: 4 * self.n, ..StepStats::default() }
    }

    /// `n` of its own steps, batched ([`Rk4::step_n`]): the grid is RK4's step.
    #[inline]
    fn advance_to<F: Fn(&State) -> State>(
        &mut self,
        f: &F,
        _t: f64,
        n: u64,
    ) -> Result<State, StepError> {
        self.step_n(f, n);
        Ok(self.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dense_output_is_third_order_and_exact_at_the_step_ends() {
        // x' = vx, vx' = −x from (1, 0): x = cos t. One step of h from t = 0.
        let f = |s: &State| State { x: s.vx, vx: -s.x, ..State::default() };
        let err = |h: f64| {
            let mut rk = Rk4::new(0.0, State { x: 1.0, ..State::default() }, h);
            rk.step(&f).unwrap_or_default();
            assert_eq!(rk.state_at(h), rk.state(), "θ = 1 is the step's result");
            (rk.state_at(0.5 * h).x - crate::math::sin_cos(0.5 * h).1).abs()
        };
        // A local error of order 4 (third-order extension): halving h divides it by ~16.
        let ratio = err(0.2) / err(0.1);
        assert!((12.0..20.0).contains(&ratio), "ratio {ratio}");
        let rk = Rk4::new(2.0, State { x: 3.0, ..State::default() }, 0.1);
        assert_eq!(rk.state_at(1.95).x, 3.0, "before the first step: the start state");
        // Past the end of the last step: the current state, not an extrapolation.
        let mut after = Rk4::new(0.0, State { x: 1.0, ..State::default() }, 0.1);
        after.step(&f).unwrap_or_default();
        assert_eq!(after.state_at(0.15), after.state());
        assert_eq!(after.state_at(0.1 + 1e-12), after.state());
        assert_eq!((rk.time(), rk.stats().rhs_evaluations), (2.0, 0));
    }

    /// x' = vx, vx' = −x (a rotation) and theta' = λ theta: one RK4 step multiplies the
    /// state by the degree-4 Taylor polynomial of the exact flow, Σ_{k≤4} (hA)^k / k!.
    fn linear(s: &State) -> State {
        State { x: s.vx, vx: -s.x, theta: -3.0 * s.theta, ..State::default() }
    }

    #[test]
    fn one_step_is_the_fourth_order_taylor_polynomial_of_the_flow() {
        let h = 0.3;
        let y0 = State { x: 0.7, vx: -0.2, theta: 1.5, ..State::default() };
        let mut rk = Rk4::new(0.0, y0, h);
        rk.step(&linear).unwrap_or_default();
        let y = rk.state();
        // theta: 1 + z + z²/2 + z³/6 + z⁴/24 at z = −0.9.
        let z = -3.0 * h;
        let r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
        assert!((y.theta - 1.5 * r).abs() < 1e-15, "{} vs {}", y.theta, 1.5 * r);
        // The rotation: (hA)² = −h² I, so the polynomial is (1 − h²/2 + h⁴/24) I + (h − h³/6) A.
        let (c, s) = (1.0 - h * h / 2.0 + h.powi(4) / 24.0, h - h.powi(3) / 6.0);
        assert!((y.x - (c * 0.7 + s * -0.2)).abs() < 1e-15, "x {}", y.x);
        assert!((y.vx - (c * -0.2 - s * 0.7)).abs() < 1e-15, "vx {}", y.vx);
        assert_eq!(
            (y.y, y.phi, y.vy, y.phi_dot, y.theta_dot, y.xi),
            (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        );
    }

    /// x' = 3 ξ², ξ' = 1: x = ξ³, a cubic. RK4 integrates it exactly, and its third-order
    /// continuous extension reproduces it exactly anywhere inside the step.
    #[test]
    fn a_cubic_solution_is_exact_at_the_steps_and_in_between() {
        let f = |s: &State| State { x: 3.0 * s.xi * s.xi, xi: 1.0, ..State::default() };
        let (t0, h) = (0.5, 0.25);
        let mut rk = Rk4::new(t0, State { x: t0 * t0 * t0, xi: t0, ..State::default() }, h);
        for n in 1..=4 {
            rk.step(&f).unwrap_or_default();
            let t1 = t0 + f64::from(n) * h;
            assert_eq!(rk.time(), t1);
            assert!((rk.state().x - t1 * t1 * t1).abs() < 1e-14, "x({t1}) = {}", rk.state().x);
            for th in [0.1, 0.25, 0.5, 0.8] {
                let t = t1 - h + th * h;
                let s = rk.state_at(t);
                assert!((s.x - t * t * t).abs() < 1e-14, "dense x({t}) = {} vs {}", s.x, t * t * t);
                assert!((s.xi - t).abs() < 1e-14, "dense clock {} at {t}", s.xi);
            }
        }
    }

    #[test]
    fn n_steps_at_once_are_n_steps_and_are_counted() {
        let y0 = State { x: 0.7, vx: -0.2, theta: 1.5, ..State::default() };
        let mut one = Rk4::new(1.0, y0, 0.01);
        let mut many = Rk4::new(1.0, y0, 0.01);
        for _ in 0..37 {
            one.step(&linear).unwrap_or_default();
        }
        many.step_n(&linear, 37);
        assert_eq!(one.state(), many.state());
        assert_eq!(
            one.state_at(1.365),
            many.state_at(1.365),
            "same last step for the dense output"
        );
        assert_eq!(many.time(), 1.0 + 37.0 * 0.01);
        assert_eq!(many.step_size(), 0.01);
        assert_eq!(
            many.stats(),
            StepStats { accepted: 37, rejected: 0, rhs_evaluations: 148, ..StepStats::default() }
        );
        many.step_n(&linear, 0);
        assert_eq!(many.stats().accepted, 37, "zero steps do nothing");
        assert_eq!(many.state(), one.state());
    }
}
