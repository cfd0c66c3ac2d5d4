//! Variable-order (1 to 5) backward-differentiation formulas with Newton iterations: the
//! stiff integrator. The model is stiff while the bit sticks (the bit friction's `tanh`
//! regularisation at `w_reg` gives an eigenvalue near −4 000 s⁻¹) and in wall contact (the
//! wall friction's at `v_reg`, about −3 000 s⁻¹). An explicit method must keep its step
//! inside that stability limit whatever the tolerance; an implicit one steps at the size
//! its accuracy needs.
//!
//! The algorithm is the quasi-constant-step NDF/BDF of Shampine & Reichelt, *The MATLAB ODE
//! Suite* (SIAM J. Sci. Comput. 18, 1997), in the form of scipy's `solve_ivp(method="BDF")`:
//! a backward-differences array, order and step chosen from the error estimates of the
//! neighbouring orders, a simplified Newton iteration with the matrix `I − c J` (`J` a
//! finite-difference Jacobian, re-evaluated only when Newton fails to converge, the LU
//! factors re-done only when `c` changes) and a dense output from the differences. The 9×9
//! linear algebra is done in place on fixed arrays: stepping never allocates.

// Dense 9×9 linear algebra reads best with index loops.
#![allow(clippy::needless_range_loop)]

use super::step_control::{ErrorControl, FirstStepGuess, first_step_guess, rms};
use super::{StepError, StepStats, Stepper};
use crate::math::{powf, sqrt};
use crate::state::{STATE_LEN, State};

const N: usize = STATE_LEN;
const MAX_ORDER: usize = 5;
const NEWTON_MAXITER: usize = 4;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;
/// NDF coefficients κ of Shampine & Reichelt (order 1 to 4; order 5 is plain BDF).
const KAPPA: [f64; MAX_ORDER + 1] = [0.0, -0.1850, -1.0 / 9.0, -0.0823, -0.0415, 0.0];

/// γ_k = Σ_{j ≤ k} 1/j.
const GAMMA: [f64; MAX_ORDER + 1] = {
    let mut g = [0.0; MAX_ORDER + 1];
    let mut k = 1;
    while k <= MAX_ORDER {
        g[k] = g[k - 1] + 1.0 / k as f64;
        k += 1;
    }
    g
};
/// α_k = (1 − κ_k) γ_k.
const ALPHA: [f64; MAX_ORDER + 1] = {
    let mut a = [0.0; MAX_ORDER + 1];
    let mut k = 0;
    while k <= MAX_ORDER {
        a[k] = (1.0 - KAPPA[k]) * GAMMA[k];
        k += 1;
    }
    a
};
/// The error constant of each order, κ_k γ_k + 1/(k + 1) (and 1/(k + 1) one order up).
const ERROR_CONST: [f64; MAX_ORDER + 2] = {
    let mut e = [0.0; MAX_ORDER + 2];
    let mut k = 0;
    while k <= MAX_ORDER {
        e[k] = KAPPA[k] * GAMMA[k] + 1.0 / (k + 1) as f64;
        k += 1;
    }
    e[MAX_ORDER + 1] = 1.0 / (MAX_ORDER + 2) as f64;
    e
};

use super::linalg::{Matrix, Vector, factorize, lu_solve};

/// BDF stepper for `ṡ = f(s)` under an [`ErrorControl`].
#[derive(Clone, Debug)]
pub struct Bdf {
    rtol: f64,
    atol: Vector,
    h_abs: f64,
    h_max: f64,
    t: f64,
    /// Backward differences of the solution, scaled by the step: row 0 is the current state.
    d: [Vector; MAX_ORDER + 3],
    order: usize,
    n_equal_steps: usize,
    newton_tol: f64,
    jac: Matrix,
    /// LU factors of `I − c J` with their pivots, and the `c` they were made for.
    lu: Option<(Matrix, [usize; N], f64)>,
    stats: StepStats,
}

impl Bdf {
    /// Start at `(t0, y0)` under the error control `ec`.
    pub fn new<F: Fn(&State) -> State>(f: &F, t0: f64, y0: State, ec: &ErrorControl) -> Self {
        let ErrorControl { rtol, atol, h_max } = *ec;
        let y = y0.to_array();
        let f0 = f(&y0).to_array();
        let h_abs = initial_step(f, &y, &f0, rtol, &atol).min(h_max);
        let mut d = [[0.0; N]; MAX_ORDER + 3];
        d[0] = y;
        d[1] = f0.map(|v| v * h_abs);
        let mut s = Self {
            rtol,
            atol,
            h_abs,
            h_max,
            t: t0,
            d,
            order: 1,
            n_equal_steps: 0,
            newton_tol: (10.0 * f64::EPSILON / rtol).max(sqrt(rtol).min(0.03)),
            jac: [[0.0; N]; N],
            lu: None,
            stats: StepStats::default(),
        };
        s.stats.rhs_evaluations = 2; // f0 and the initial-step probe f(y0 + h0 f0)
        s.jac = s.jacobian(f, &y, &f0);
        s
    }

    fn scale(&self, y: &Vector) -> Vector {
        let mut s = self.atol;
        for (si, yi) in s.iter_mut().zip(y) {
            *si += self.rtol * yi.abs();
        }
        s
    }

    /// Forward-difference Jacobian at `y` (with `fy = f(y)`), steps scaled by each
    /// component's size or, near zero, by its tolerance scale `atol / rtol`.
    fn jacobian<F: Fn(&State) -> State>(&mut self, f: &F, y: &Vector, fy: &Vector) -> Matrix {
        let mut jac = [[0.0; N]; N];
        for j in 0..N {
            let size = y[j].abs().max(self.atol[j] / self.rtol);
            let delta = sqrt(f64::EPSILON) * size * if y[j] < 0.0 { -1.0 } else { 1.0 };
            let mut yp = *y;
            yp[j] += delta;
            let delta = yp[j] - y[j];
            let fp = f(&State::from_array(yp)).to_array();
            for i in 0..N {
                jac[i][j] = (fp[i] - fy[i]) / delta;
            }
        }
        self.stats.rhs_evaluations += N as u64;
        self.stats.jacobians += 1;
        jac
    }
}

impl Stepper for Bdf {
    fn time(&self) -> f64 {
        self.t
    }

    fn state(&self) -> State {
        State::from_array(self.d[0])
    }

    fn stats(&self) -> StepStats {
        self.stats
    }

    /// Fails if the step size underflows or the state stops being finite.
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), StepError> {
        let t = self.t;
        let min_step = 10.0 * f64::EPSILON * t.abs().max(1e-3);
        let mut h_abs = self.h_abs;
        if h_abs > self.h_max {
            change_d(&mut self.d, self.order, self.h_max / h_abs);
            h_abs = self.h_max;
            self.n_equal_steps = 0;
        }
        let order = self.order;
        let mut jac_is_current = false;
        let (y_new, d_corr, n_iter, scale, error_norm) = loop {
            if h_abs.is_nan() || h_abs < min_step {
                return Err(StepError::NewtonUnderflow);
            }
            let c = h_abs / ALPHA[order];
            let mut predict = [0.0; N];
            for row in &self.d[..=order] {
                add_assign(&mut predict, 1.0, row);
            }
            let scale = self.scale(&predict);
            let mut psi = [0.0; N];
            for k in 1..=order {
                add_assign(&mut psi, GAMMA[k] / ALPHA[order], &self.d[k]);
            }
            let result = loop {
                if self.lu.as_ref().is_none_or(|lu| lu.2 != c) {
                    self.stats.factorizations += 1;
                    self.lu = factorize(&self.jac, c).map(|(lu, piv)| (lu, piv, c));
                }
                let result = match &self.lu {
                    Some((lu, piv, _)) => newton(
                        f,
                        &NewtonSystem { predict: &predict, c, psi: &psi, lu, piv, scale: &scale },
                        self.newton_tol,
                        &mut self.stats.rhs_evaluations,
                    ),
                    None => None,
                };
                if result.is_some() || jac_is_current {
                    break result;
                }
                self.jac = self.jacobian(f, &predict, &f(&State::from_array(predict)).to_array());
                self.stats.rhs_evaluations += 1;
                self.lu = None;
                jac_is_current = true;
            };
            let Some((y_new, d_corr, n_iter)) = result else {
                self.stats.rejected += 1;
                h_abs *= 0.5;
                change_d(&mut self.d, order, 0.5);
                self.n_equal_steps = 0;
                continue;
            };
            let scale = self.scale(&y_new);
            let error_norm = rms_scaled(ERROR_CONST[order], &d_corr, &scale);
            if error_norm.is_finite() && error_norm <= 1.0 {
                break (y_new, d_corr, n_iter, scale, error_norm);
            }
            self.stats.rejected += 1;
            let safety = newton_safety(n_iter);
            let factor = if error_norm.is_finite() {
                (safety * powf(error_norm, -1.0 / (order + 1) as f64)).max(MIN_FACTOR)
            } else {
                MIN_FACTOR
            };
            h_abs *= factor;
            change_d(&mut self.d, order, factor);
            self.n_equal_steps = 0;
        };
        if !y_new.iter().all(|v| v.is_finite()) {
            return Err(StepError::NonFinite);
        }

        self.stats.accepted += 1;
        self.n_equal_steps += 1;
        self.t = t + h_abs;
        self.h_abs = h_abs;
        // Update the differences: D[order+2] = d − D[order+1], D[order+1] = d, then
        // D[i] += D[i+1] from the top down (D[0] becomes y_new).
        let d = &mut self.d;
        for k in 0..N {
            d[order + 2][k] = d_corr[k] - d[order + 1][k];
            d[order + 1][k] = d_corr[k];
        }
        for i in (0..=order).rev() {
            let (lo, hi) = d.split_at_mut(i + 1);
            add_assign(&mut lo[i], 1.0, &hi[0]);
        }
        if self.n_equal_steps < order + 1 {
            return Ok(());
        }

        // Order and step selection from the error estimates of orders k−1, k, k+1.
        let error_m = if order > 1 {
            rms_scaled(ERROR_CONST[order - 1], &self.d[order], &scale)
        } else {
            f64::INFINITY
        };
        let error_p = if order < MAX_ORDER {
            rms_scaled(ERROR_CONST[order + 1], &self.d[order + 2], &scale)
        } else {
            f64::INFINITY
        };
        let norms = [error_m, error_norm, error_p];
        let mut best = 1;
        let mut best_factor = f64::NEG_INFINITY;
        for (i, &e) in norms.iter().enumerate() {
            let factor = if e == 0.0 {
                f64::INFINITY
            } else if e.is_infinite() {
                0.0
            } else {
                powf(e, -1.0 / (order + i) as f64)
            };
            if factor > best_factor {
                best_factor = factor;
                best = i;
            }
        }
        let new_order = order + best - 1;
        let factor =
            (newton_safety(n_iter) * best_factor).min(MAX_FACTOR).min(self.h_max / self.h_abs);
        self.order = new_order;
        self.h_abs *= factor;
        change_d(&mut self.d, new_order, factor);
        self.n_equal_steps = 0;
        Ok(())
    }

    /// Dense output between the previous step and the current one (the interpolating
    /// polynomial of the backward differences).
    fn state_at(&self, t: f64) -> State {
        let h = self.h_abs;
        let mut y = self.d[0];
        let mut p = 1.0;
        for i in 0..self.order {
            let shift = self.t - h * i as f64;
            p *= (t - shift) / (h * (i + 1) as f64);
            add_assign(&mut y, p, &self.d[i + 1]);
        }
        State::from_array(y)
    }
}

/// The equations of one BDF step's Newton iteration.
struct NewtonSystem<'a> {
    predict: &'a Vector,
    c: f64,
    psi: &'a Vector,
    lu: &'a Matrix,
    piv: &'a [usize; N],
    scale: &'a Vector,
}

/// Simplified Newton iteration for `y = predict + d` with `c f(y) − ψ − d = 0`. Returns the
/// solution, the correction `d` and the iteration count, or `None` when it does not converge
/// fast enough. Counts its evaluations into `evaluations`.
fn newton<F: Fn(&State) -> State>(
    f: &F,
    sys: &NewtonSystem<'_>,
    tol: f64,
    evaluations: &mut u64,
) -> Option<(Vector, Vector, usize)> {
    let mut y = *sys.predict;
    let mut d = [0.0; N];
    let mut dy_norm_old: Option<f64> = None;
    for k in 0..NEWTON_MAXITER {
        let fy = f(&State::from_array(y)).to_array();
        *evaluations += 1;
        if !fy.iter().all(|v| v.is_finite()) {
            return None;
        }
        let mut dy = [0.0; N];
        for i in 0..N {
            dy[i] = sys.c * fy[i] - sys.psi[i] - d[i];
        }
        lu_solve(sys.lu, sys.piv, &mut dy);
        let dy_norm = rms(&dy, sys.scale);
        let rate = dy_norm_old.map(|old| dy_norm / old);
        if let Some(rate) = rate
            && (rate >= 1.0 || powi(rate, NEWTON_MAXITER - k) / (1.0 - rate) * dy_norm > tol)
        {
            return None;
        }
        add_assign(&mut y, 1.0, &dy);
        add_assign(&mut d, 1.0, &dy);
        if dy_norm == 0.0 || rate.is_some_and(|rate| rate / (1.0 - rate) * dy_norm < tol) {
            return Some((y, d, k + 1));
        }
        dy_norm_old = Some(dy_norm);
    }
    None
}

/// Step-size safety factor, lower when Newton needed more iterations.
fn newton_safety(n_iter: usize) -> f64 {
    0.9 * (2 * NEWTON_MAXITER + 1) as f64 / (2 * NEWTON_MAXITER + n_iter) as f64
}

/// Rescale the differences array in place for a step changed by `factor`
/// (`D ← (R U)ᵀ D` over rows `0..=order`).
fn change_d(d: &mut [Vector; MAX_ORDER + 3], order: usize, factor: f64) {
    if factor == 1.0 {
        return; // R(1) U = U U = I
    }
    let r = compute_r(order, factor);
    let u = &U[order];
    let mut ru = [[0.0; MAX_ORDER + 1]; MAX_ORDER + 1];
    for i in 0..=order {
        for j in 0..=order {
            let mut sum = 0.0;
            for k in 0..=order {
                sum += r[i][k] * u[k][j];
            }
            ru[i][j] = sum;
        }
    }
    let mut out = [[0.0; N]; MAX_ORDER + 1];
    for (j, row) in out.iter_mut().enumerate().take(order + 1) {
        for (i, di) in d.iter().enumerate().take(order + 1) {
            add_assign(row, ru[i][j], di);
        }
    }
    d[..=order].copy_from_slice(&out[..=order]);
}

/// `U = R(1)` of every order, computed at compile time.
const U: [[[f64; MAX_ORDER + 1]; MAX_ORDER + 1]; MAX_ORDER + 1] = {
    let mut u = [[[0.0; MAX_ORDER + 1]; MAX_ORDER + 1]; MAX_ORDER + 1];
    let mut order = 0;
    while order <= MAX_ORDER {
        u[order] = compute_r(order, 1.0);
        order += 1;
    }
    u
};

/// The matrix of Shampine & Reichelt for changing the differences array.
const fn compute_r(order: usize, factor: f64) -> [[f64; MAX_ORDER + 1]; MAX_ORDER + 1] {
    let mut m = [[0.0; MAX_ORDER + 1]; MAX_ORDER + 1];
    let mut j = 0;
    while j <= order {
        m[0][j] = 1.0;
        j += 1;
    }
    let mut i = 1;
    while i <= order {
        let mut j = 1;
        while j <= order {
            m[i][j] = (i as f64 - 1.0 - factor * j as f64) / i as f64;
            j += 1;
        }
        i += 1;
    }
    // Cumulative product down each column.
    let mut i = 1;
    while i <= order {
        let mut j = 0;
        while j <= order {
            m[i][j] *= m[i - 1][j];
            j += 1;
        }
        i += 1;
    }
    m
}

fn add_assign(y: &mut Vector, a: f64, x: &Vector) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// The RMS norm of `c · x` in units of `scale`.
fn rms_scaled(c: f64, x: &Vector, scale: &Vector) -> f64 {
    rms(&x.map(|v| v * c), scale)
}

/// x^n for a small whole n.
fn powi(x: f64, n: usize) -> f64 {
    (0..n).fold(1.0, |p, _| p * x)
}

/// Hairer's starting-step heuristic for a first-order method (as scipy's
/// `select_initial_step` with order 1): the first guess, refined by a second evaluation.
fn initial_step<F: Fn(&State) -> State>(
    f: &F,
    y0: &Vector,
    f0: &Vector,
    rtol: f64,
    atol: &Vector,
) -> f64 {
    let FirstStepGuess { h0, d1, scale } = first_step_guess(y0, f0, rtol, atol);
    let mut y1 = *y0;
    add_assign(&mut y1, h0, f0);
    let f1 = f(&State::from_array(y1)).to_array();
    let diff: Vector = core::array::from_fn(|i| f1[i] - f0[i]);
    let d2 = rms(&diff, &scale) / h0;
    let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        powf(0.01 / d1.max(d2), 0.5)
    };
    (100.0 * h0).min(h1)
}

#[cfg(test)]
mod tests;
