//! Adaptive Dormand–Prince 5(4) integrator with FSAL, a PI step-size controller and a
//! fourth-order dense output: the fast option for sweeps and maps. The fixed-step
//! [`super::Rk4`] stays the reference.
//!
//! Coefficients: Dormand & Prince (1980); error weights and the continuous extension as in
//! Hairer, Nørsett & Wanner, *Solving ODEs I*, and scipy's `RK45`.

use super::step_control::{ErrorControl, first_step_guess, rms};
use super::{StepError, StepStats, Stepper};
use crate::math::powf;
use crate::state::{STATE_LEN, State};

/// Stage nodes (the model is autonomous, so they only enter the tableau check).
#[cfg(test)]
const C: [f64; 6] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0];
const A: [[f64; 5]; 6] = [
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0],
];
const B: [f64; 6] =
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0];
/// Difference between the 5th- and 4th-order weights (7 stages, the last is FSAL).
const E: [f64; 7] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// Dense output: y(t0 + θh) = y0 + h Σ_i k_i (P_i · [θ, θ², θ³, θ⁴]).
const P: [[f64; 4]; 7] = [
    [
        1.0,
        -8048581381.0 / 2820520608.0,
        8663915743.0 / 2820520608.0,
        -12715105075.0 / 11282082432.0,
    ],
    [0.0, 0.0, 0.0, 0.0],
    [
        0.0,
        131558114200.0 / 32700410799.0,
        -68118460800.0 / 10900136933.0,
        87487479700.0 / 32700410799.0,
    ],
    [0.0, -1754552775.0 / 470086768.0, 14199869525.0 / 1410260304.0, -10690763975.0 / 1880347072.0],
    [
        0.0,
        127303824393.0 / 49829197408.0,
        -318862633887.0 / 49829197408.0,
        701980252875.0 / 199316789632.0,
    ],
    [0.0, -282668133.0 / 205662961.0, 2019193451.0 / 616988883.0, -1453857185.0 / 822651844.0],
    [0.0, 40617522.0 / 29380423.0, -110615467.0 / 29380423.0, 69997945.0 / 29380423.0],
];

const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 5.0;
/// PI controller exponents (Hairer's DOPRI5: β = 0.04, α = 0.2 − 0.75 β).
const ALPHA: f64 = 0.17;
const BETA: f64 = 0.04;

/// Dormand–Prince 5(4) stepper for `ṡ = f(s)` under an [`ErrorControl`].
#[derive(Clone, Debug)]
pub struct Dopri5 {
    rtol: f64,
    atol: [f64; STATE_LEN],
    h: f64,
    h_max: f64,
    t: f64,
    y: State,
    /// f(y) at the current point (first stage of the next step, FSAL).
    f: State,
    err_prev: f64,
    /// The last accepted step, for dense output: start time, size, start state, stages.
    seg_t0: f64,
    seg_h: f64,
    seg_y0: State,
    seg_k: [State; 7],
    stats: StepStats,
}

impl Dopri5 {
    /// Start at `(t0, y0)` under the error control `ec`.
    pub fn new<F: Fn(&State) -> State>(f: &F, t0: f64, y0: State, ec: &ErrorControl) -> Self {
        let ErrorControl { rtol, atol, h_max } = *ec;
        let f0 = f(&y0);
        Self {
            rtol,
            atol,
            h: initial_step(&y0, &f0, rtol, &atol).min(h_max),
            h_max,
            t: t0,
            y: y0,
            f: f0,
            err_prev: 1e-4,
            seg_t0: t0,
            seg_h: 0.0,
            seg_y0: y0,
            seg_k: [f0; 7],
            stats: StepStats { rhs_evaluations: 1, ..StepStats::default() },
        }
    }

    fn error_norm(&self, err: &State, y0: &State, y1: &State) -> f64 {
        let (a, b) = (y0.to_array(), y1.to_array());
        let scale: [f64; STATE_LEN] =
            core::array::from_fn(|i| self.atol[i] + self.rtol * a[i].abs().max(b[i].abs()));
        rms(&err.to_array(), &scale)
    }
}

impl Stepper for Dopri5 {
    fn time(&self) -> f64 {
        self.t
    }

    fn state(&self) -> State {
        self.y
    }

    fn stats(&self) -> StepStats {
        self.stats
    }

    /// Fails if the step size underflows (the state stays finite: a non-finite trial step
    /// is rejected).
    fn step<F: Fn(&State) -> State>(&mut self, f: &F) -> Result<(), StepError> {
        let y0 = self.y;
        let mut h = self.h;
        let mut rejected_once = false;
        loop {
            if h.is_nan() || h <= 1e-14 * (1.0 + self.t.abs()) {
                return Err(StepError::ErrorControlUnderflow);
            }
            let mut k = [self.f; 7];
            for i in 1..6 {
                let mut incr = State::default();
                for (j, kj) in k.iter().enumerate().take(i) {
                    if A[i][j] != 0.0 {
                        incr = incr + A[i][j] * *kj;
                    }
                }
                k[i] = f(&(y0 + h * incr));
            }
            let mut incr = State::default();
            for (i, ki) in k.iter().enumerate().take(6) {
                if B[i] != 0.0 {
                    incr = incr + B[i] * *ki;
                }
            }
            let y1 = y0 + h * incr;
            k[6] = f(&y1);
            self.stats.rhs_evaluations += 6;

            let mut err_vec = State::default();
            for (i, ki) in k.iter().enumerate() {
                if E[i] != 0.0 {
                    err_vec = err_vec + E[i] * *ki;
                }
            }
            let err = self.error_norm(&(h * err_vec), &y0, &y1);
            if err.is_finite() && err <= 1.0 && y1.is_finite() {
                let mut factor = if err == 0.0 {
                    MAX_FACTOR
                } else {
                    SAFETY * powf(err, -ALPHA) * powf(self.err_prev, BETA)
                };
                factor = factor.clamp(MIN_FACTOR, MAX_FACTOR);
                if rejected_once {
                    factor = factor.min(1.0);
                }
                self.seg_t0 = self.t;
                self.seg_h = h;
                self.seg_y0 = y0;
                self.seg_k = k;
                self.t += h;
                self.y = y1;
                self.f = k[6];
                self.err_prev = err.max(1e-4);
                self.h = (h * factor).min(self.h_max);
                self.stats.accepted += 1;
                return Ok(());
            }
            self.stats.rejected += 1;
            rejected_once = true;
            let factor = if err.is_finite() {
                (SAFETY * powf(err, -0.2)).clamp(MIN_FACTOR, 1.0)
            } else {
                MIN_FACTOR
            };
            h *= factor;
        }
    }

    /// Dense output inside the last accepted step, `t` in `[t − h, t]` (4th order).
    fn state_at(&self, t: f64) -> State {
        if self.seg_h == 0.0 || t >= self.t {
            return self.y;
        }
        let theta = (t - self.seg_t0) / self.seg_h;
        let powers = [theta, theta * theta, theta * theta * theta, theta * theta * theta * theta];
        let mut incr = State::default();
        for (i, ki) in self.seg_k.iter().enumerate() {
            let w: f64 = P[i].iter().zip(powers.iter()).map(|(p, q)| p * q).sum();
            if w != 0.0 {
                incr = incr + w * *ki;
            }
        }
        self.seg_y0 + self.seg_h * incr
    }
}

/// Hairer's starting-step heuristic, simplified: the first guess only, no second evaluation
/// (the BDF in `bdf.rs` refines it with one).
fn initial_step(y0: &State, f0: &State, rtol: f64, atol: &[f64; STATE_LEN]) -> f64 {
    first_step_guess(&y0.to_array(), &f0.to_array(), rtol, atol).h0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tableau_is_consistent() {
        for (i, row) in A.iter().enumerate() {
            let s: f64 = row.iter().sum();
            assert!((s - C[i]).abs() < 1e-14, "row {i}");
        }
        assert!((B.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert!(E.iter().sum::<f64>().abs() < 1e-14);
        // The dense output at θ = 1 is the 5th-order solution.
        for i in 0..7 {
            let w: f64 = P[i].iter().sum();
            let b = if i < 6 { B[i] } else { 0.0 };
            assert!((w - b).abs() < 1e-12, "stage {i}: {w} vs {b}");
        }
    }

    #[test]
    fn harmonic_oscillator_to_tolerance_with_dense_output() {
        // x'' = −x as (x, vx); exact x = cos t.
        let f = |s: &State| State { x: s.vx, vx: -s.x, ..State::default() };
        let y0 = State { x: 1.0, ..State::default() };
        let mut d = Dopri5::new(
            &f,
            0.0,
            y0,
            &ErrorControl { rtol: 1e-8, atol: [1e-10; STATE_LEN], h_max: 1.0 },
        );
        let mut worst: f64 = 0.0;
        let mut next = 0.05;
        while d.time() < 10.0 {
            d.step(&f).unwrap_or_else(|e| panic!("{e}"));
            while next <= d.time() {
                worst = worst.max((d.state_at(next).x - libm_cos(next)).abs());
                next += 0.05;
            }
        }
        assert!(worst < 1e-6, "dense output error {worst}");
        assert!(d.stats().accepted < 400, "{:?}", d.stats());
    }

    fn libm_cos(x: f64) -> f64 {
        crate::math::sin_cos(x).1
    }

    fn control(rtol: f64, atol: f64, h_max: f64) -> ErrorControl {
        ErrorControl { rtol, atol: [atol; STATE_LEN], h_max }
    }

    /// One accepted step on x' = λx multiplies x by the stability function of
    /// Dormand–Prince 5(4), R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 + z⁵/120 + z⁶/600, at
    /// z = λh, whatever step the controller chose.
    #[test]
    fn one_step_multiplies_by_the_stability_function() {
        let f = |s: &State| State { x: -2.0 * s.x, ..State::default() };
        let mut d =
            Dopri5::new(&f, 0.0, State { x: 1.0, ..State::default() }, &control(1e-3, 1e-6, 1.0));
        for _ in 0..5 {
            let (t0, x0) = (d.time(), d.state().x);
            d.step(&f).unwrap_or_else(|e| panic!("{e}"));
            let z = -2.0 * (d.time() - t0);
            let r = 1.0
                + z
                + z * z / 2.0
                + z.powi(3) / 6.0
                + z.powi(4) / 24.0
                + z.powi(5) / 120.0
                + z.powi(6) / 600.0;
            assert!((d.state().x - r * x0).abs() < 1e-15, "{} vs {}", d.state().x, r * x0);
        }
    }

    /// x' = 5 ξ⁴, ξ' = 1 (x = ξ⁵) is integrated exactly by the fifth-order solution, and
    /// x' = 4 ξ³ (x = ξ⁴) exactly by the fourth-order dense output anywhere in the step.
    #[test]
    fn polynomial_solutions_up_to_the_order_are_exact() {
        let quintic = |s: &State| State { x: 5.0 * s.xi.powi(4), xi: 1.0, ..State::default() };
        let quartic = |s: &State| State { x: 4.0 * s.xi.powi(3), xi: 1.0, ..State::default() };
        let start = |p: i32| State { x: 0.5f64.powi(p), xi: 0.5, ..State::default() };
        let mut d = Dopri5::new(&quintic, 0.5, start(5), &control(1e-3, 1e-3, 0.2));
        let mut e = Dopri5::new(&quartic, 0.5, start(4), &control(1e-3, 1e-3, 0.2));
        for _ in 0..6 {
            d.step(&quintic).unwrap_or_else(|e| panic!("{e}"));
            e.step(&quartic).unwrap_or_else(|e| panic!("{e}"));
            let t = d.time();
            assert!((d.state().x - t.powi(5)).abs() < 1e-13, "x({t}) = {}", d.state().x);
            let t1 = e.time();
            let h = e.seg_h;
            assert!(h > 0.0 && h <= 0.2);
            for th in [0.0, 0.2, 0.5, 0.9] {
                let t = t1 - h + th * h;
                let x = e.state_at(t).x;
                assert!((x - t.powi(4)).abs() < 1e-13, "dense x({t}) = {x} vs {}", t.powi(4));
            }
            assert_eq!(e.state_at(t1 + 1.0), e.state(), "past the step: the current state");
        }
    }

    /// The step size follows the error: a 5(4) pair's steps scale as tol^(−1/5), so 1e5
    /// times tighter is 10 times more steps (within 30 %); no step is longer than h_max;
    /// every attempt costs 6 evaluations (FSAL), plus 1 at the start.
    #[test]
    fn steps_scale_as_the_fifth_root_of_the_tolerance() {
        let f = |s: &State| State { x: s.vx, vx: -s.x, ..State::default() };
        let y0 = State { x: 1.0, ..State::default() };
        let run = |rtol: f64, h_max: f64| {
            let mut d = Dopri5::new(&f, 0.0, y0, &control(rtol, rtol, h_max));
            let mut longest: f64 = 0.0;
            while d.time() < 20.0 {
                let t0 = d.time();
                d.step(&f).unwrap_or_else(|e| panic!("{e}"));
                longest = longest.max(d.time() - t0);
            }
            let err = (d.state().x - crate::math::sin_cos(d.time()).1).abs();
            (d.stats(), longest, err)
        };
        let (loose, _, err_loose) = run(1e-5, 10.0);
        let (tight, _, err_tight) = run(1e-10, 10.0);
        let ratio = tight.accepted as f64 / loose.accepted as f64;
        assert!(
            (7.0..13.0).contains(&ratio),
            "{} → {} steps: ratio {ratio}",
            loose.accepted,
            tight.accepted
        );
        assert!(
            err_tight < 1e-7 && err_loose < 1e-2 && err_tight < 1e-3 * err_loose,
            "{err_loose} {err_tight}"
        );
        for s in [loose, tight] {
            assert_eq!(s.rhs_evaluations, 1 + 6 * (s.accepted + s.rejected), "{s:?}");
            assert!(s.rejected * 10 <= s.accepted, "a smooth problem rarely rejects: {s:?}");
        }
        let (capped, longest, _) = run(1e-5, 0.05);
        assert!(longest <= 0.05 * (1.0 + 1e-12), "longest step {longest}");
        assert!(capped.accepted >= 400, "{capped:?}");
    }

    /// A right-hand side that is never finite cannot be stepped: the step shrinks by the
    /// smallest factor at every rejection until it underflows, and the state stays put.
    #[test]
    fn an_impossible_step_underflows_and_leaves_the_state() {
        let bad =
            |s: &State| State { x: if s.x == 1.0 { 1.0 } else { f64::NAN }, ..State::default() };
        let y0 = State { x: 1.0, ..State::default() };
        let mut d = Dopri5::new(&bad, 0.0, y0, &control(1e-6, 1e-6, 1e-3));
        assert_eq!(d.step(&bad), Err(StepError::ErrorControlUnderflow));
        assert_eq!((d.state(), d.time()), (y0, 0.0));
        // From 1e-3 down to 1e-14 by factors of 5: 16 rejections.
        let s = d.stats();
        assert_eq!((s.accepted, s.rejected), (0, 16), "{s:?}");
    }

    /// The first step is the first guess of `first_step_guess` (1 % of the state's size over
    /// its rate, in units of atol + rtol |y0|), capped at h_max.
    #[test]
    fn the_first_step_is_the_first_guess_capped_at_h_max() {
        let f = |s: &State| State { x: -3.0 * s.x, vx: 0.5, ..State::default() };
        let y0 = State { x: 2.0, vx: -1.0, ..State::default() };
        let guess = first_step_guess(&y0.to_array(), &f(&y0).to_array(), 1e-3, &[1e-4; STATE_LEN]);
        assert!(guess.h0 > 1e-4 && guess.h0 < 1.0, "{}", guess.h0);
        let d = Dopri5::new(&f, 0.0, y0, &control(1e-3, 1e-4, 1.0));
        assert_eq!(d.h, guess.h0);
        let d = Dopri5::new(&f, 0.0, y0, &control(1e-3, 1e-4, 0.5 * guess.h0));
        assert_eq!(d.h, 0.5 * guess.h0);
        // Before the first step the dense output is the start state.
        assert_eq!(d.state_at(-1.0), y0);
        assert_eq!((d.stats().rhs_evaluations, d.stats().accepted), (1, 0));
    }

    /// The error of a step is measured in units of atol_i + rtol · max(|y0_i|, |y1_i|), the
    /// larger size of the component at the two ends, as an RMS over the nine components.
    #[test]
    fn the_error_is_measured_against_the_larger_end_of_the_step() {
        let f = |_: &State| State::default();
        let mut ec = control(0.5, 0.0, 1.0);
        ec.atol = core::array::from_fn(|i| 0.25 * (i + 1) as f64);
        let d = Dopri5::new(&f, 0.0, State::default(), &ec);
        let y0 = State::from_array(core::array::from_fn(|i| [2.0, -3.0, 0.0][i % 3]));
        let y1 = State::from_array(core::array::from_fn(|i| [-1.0, 4.0, 0.5][i % 3]));
        let err = State::from_array(core::array::from_fn(|i| 0.1 * (i as f64 - 4.0)));
        let want: f64 = (0..STATE_LEN)
            .map(|i| {
                let size = [2.0f64, 4.0, 0.5][i % 3];
                let scale = 0.25 * (i + 1) as f64 + 0.5 * size;
                let e = 0.1 * (i as f64 - 4.0) / scale;
                e * e
            })
            .sum::<f64>()
            / 9.0;
        let got = d.error_norm(&err, &y0, &y1);
        assert!((got - want.sqrt()).abs() < 1e-15, "{got} vs {}", want.sqrt());
    }

    /// The PI step-size controller after an accepted step: with err the step's error (in the
    /// norm above) and err_prev the last accepted one's (at least 1e-4, and 1e-4 at the start),
    /// the next step is h · clamp(0.9 · err^(−0.17) · err_prev^(0.04), 0.2, 5), at most h_max.
    /// Recomputed from each step's own stages on x' = −2x, y' = x (a smooth problem that never
    /// rejects at this tolerance).
    #[test]
    fn the_next_step_follows_the_pi_controller() {
        let f = |s: &State| State { x: -2.0 * s.x, y: s.x, ..State::default() };
        let mut d = Dopri5::new(
            &f,
            0.0,
            State { x: 1.0, y: 0.5, ..State::default() },
            &control(1e-7, 1e-9, 0.05),
        );
        let mut err_prev: f64 = 1e-4;
        let mut capped = false;
        for n in 0..40 {
            d.step(&f).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(d.stats().rejected, 0);
            let h = d.seg_h;
            let mut e = State::default();
            for (ei, ki) in E.iter().zip(&d.seg_k) {
                e = e + *ei * *ki;
            }
            let err = d.error_norm(&(h * e), &d.seg_y0, &d.state());
            let factor = (0.9 * err.powf(-0.17) * err_prev.powf(0.04)).clamp(0.2, 5.0);
            let want = (h * factor).min(0.05);
            capped |= want == 0.05;
            assert!((d.h - want).abs() < 1e-12 * want, "step {n}: {} vs {want}", d.h);
            err_prev = err.max(1e-4);
        }
        assert!(capped, "the cap must be reached");
    }

    /// The smallest step is relative to the time: a step of 1e-14 (1 + |t|) or less is an
    /// underflow. At t = 100 that is 1.01e-12, which the step 1e-3 passes after 13 cuts by
    /// the smallest factor 0.2 (1e-3 · 0.2¹² = 4.1e-12 > 1.01e-12 ≥ 1e-3 · 0.2¹³ = 8.2e-13),
    /// three fewer than at t = 0.
    #[test]
    fn the_underflow_threshold_grows_with_the_time() {
        let bad =
            |s: &State| State { x: if s.x == 1.0 { 1.0 } else { f64::NAN }, ..State::default() };
        let y0 = State { x: 1.0, ..State::default() };
        let mut d = Dopri5::new(&bad, 100.0, y0, &control(1e-6, 1e-6, 1e-3));
        assert_eq!(d.step(&bad), Err(StepError::ErrorControlUnderflow));
        assert_eq!((d.state(), d.time()), (y0, 100.0));
        let s = d.stats();
        assert_eq!((s.accepted, s.rejected), (0, 13), "{s:?}");
    }

    /// After a rejected attempt the accepted step does not let the next one grow.
    #[test]
    fn a_rejection_stops_the_step_from_growing() {
        // x' = 0 far from t = 1, a bump 0.05 wide there: the steps grow up to h_max before
        // it, the bump forces rejections, and the step after a rejected-then-accepted one is
        // no longer.
        let f = |s: &State| {
            let u = (s.xi - 1.0) / 0.05;
            State { x: 1e3 * crate::math::exp(-u * u), xi: 1.0, ..State::default() }
        };
        let mut d = Dopri5::new(&f, 0.0, State::default(), &control(1e-8, 1e-8, 0.1));
        let mut saw = false;
        while d.time() < 2.0 {
            let (rejected, h_before) = (d.stats().rejected, d.h);
            d.step(&f).unwrap_or_else(|e| panic!("{e}"));
            if d.stats().rejected > rejected {
                saw = true;
                assert!(d.h <= h_before, "grew after a rejection: {h_before} → {}", d.h);
            }
        }
        assert!(saw, "the pulse must force a rejection");
    }
}
