//! Unit tests of the BDF integrator: its coefficient tables, the Newton solve, the LU
//! factors, step-size changes and order selection.

use super::*;

#[test]
fn the_step_change_matrix_u_is_its_own_inverse() {
    // change_d skips factor 1 because U = R(1) satisfies U U = I.
    for order in 1..=MAX_ORDER {
        let u = compute_r(order, 1.0);
        for i in 0..=order {
            for j in 0..=order {
                let uu: f64 = (0..=order).map(|k| u[i][k] * u[k][j]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((uu - want).abs() < 1e-12, "order {order} ({i},{j}): {uu}");
            }
        }
    }
}

#[test]
fn change_d_twice_by_reciprocal_factors_restores_the_differences() {
    let mut d = [[0.0; N]; MAX_ORDER + 3];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = 1.0 + i as f64;
        row[3] = -0.5 * i as f64;
    }
    let before = d;
    change_d(&mut d, 4, 0.37);
    assert!((d[1][0] - before[1][0]).abs() > 1e-3, "the step change did something");
    change_d(&mut d, 4, 1.0 / 0.37);
    for (a, b) in d.iter().zip(before.iter()) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < 1e-9, "{x} vs {y}");
        }
    }
}

/// The simplified Newton iteration on y' = λ y with the Newton matrix of a different
/// Jacobian J' (c = 1, λ = −2, J' = −1, ψ = −1, from the prediction 0): every correction
/// is the last one times ρ = c (λ − J') / (1 − c J') = −1/2, and with all nine components
/// alike every number is a power of two, exact in floating point. The corrections are
/// 1/2, −1/4, 1/8, −1/16 (RMS norms 0.5, 0.25, 0.125, 0.0625; rate 1/2), so the
/// iteration
/// - stops at iteration k once the predicted remaining error ρ/(1 − ρ) |Δ_k| = |Δ_k| is
///   below `tol` (strictly), returning y = d = 1/4, 3/8 or 5/16;
/// - gives up (None) as soon as the error after all four iterations,
///   ρ^(4 − k)/(1 − ρ) |Δ_k| = 1/16 at every k, would still exceed `tol` (strictly), and
///   also after the fourth iteration without convergence;
/// - gives up at once when the rate is 1 or more (λ = −5: ρ = −2), whatever `tol`;
/// - stops after one evaluation when the first correction is exactly zero.
///
/// Each evaluation of f is counted.
#[test]
fn newton_converges_or_gives_up_by_its_rate() {
    let run = |lambda: f64, psi_value: f64, tol: f64| {
        let f = move |s: &State| State::from_array(s.to_array().map(|v| lambda * v));
        let mut jac = [[0.0; N]; N];
        for (i, row) in jac.iter_mut().enumerate() {
            row[i] = -1.0;
        }
        let (lu, piv) = factorize(&jac, 1.0).expect("2 I is regular");
        let predict = [0.0; N];
        let psi = [psi_value; N];
        let scale = [1.0; N];
        let sys = NewtonSystem {
            predict: &predict,
            c: 1.0,
            psi: &psi,
            lu: &lu,
            piv: &piv,
            scale: &scale,
        };
        let mut evaluations = 0;
        let result = newton(&f, &sys, tol, &mut evaluations);
        (result.map(|(y, d, n)| (y[0], d[0], n, y == [y[0]; N] && d == [d[0]; N])), evaluations)
    };
    assert_eq!(run(-2.0, -1.0, 1.0), (Some((0.25, 0.25, 2, true)), 2));
    assert_eq!(
        run(-2.0, -1.0, 0.25),
        (Some((0.375, 0.375, 3, true)), 3),
        "|Δ| = tol is not below it"
    );
    assert_eq!(run(-2.0, -1.0, 0.2), (Some((0.375, 0.375, 3, true)), 3));
    assert_eq!(run(-2.0, -1.0, 0.125), (Some((0.3125, 0.3125, 4, true)), 4));
    assert_eq!(run(-2.0, -1.0, 0.0625), (None, 4), "1/16 = tol: no early give-up, no convergence");
    assert_eq!(run(-2.0, -1.0, 0.06), (None, 2), "gives up once the rate is known");
    assert_eq!(run(-5.0, -1.0, 1e300), (None, 2), "a rate of 2 diverges");
    assert_eq!(run(1.0, -1.0, 1e300), (None, 2), "a rate of exactly 1 does not converge");
    assert_eq!(run(-2.0, 0.0, 1e-300), (Some((0.0, 0.0, 1, true)), 1), "nothing to correct");
    // A non-finite right-hand side stops it after the evaluation.
    assert_eq!(run(f64::NAN, -1.0, 1.0), (None, 1));
}

#[test]
fn lu_solves_a_pivoting_system() {
    // A = I − c J with a J that needs row exchanges.
    let mut jac = [[0.0; N]; N];
    for i in 0..N {
        jac[i][(i + 3) % N] = 2.0 + i as f64;
        jac[i][i] = 1.0;
    }
    let (lu, piv) = factorize(&jac, 1.0).expect("regular");
    let x: Vector = core::array::from_fn(|i| i as f64 - 3.0);
    let mut rhs = [0.0; N];
    for i in 0..N {
        rhs[i] = x[i] - (0..N).map(|j| jac[i][j] * x[j]).sum::<f64>();
    }
    lu_solve(&lu, &piv, &mut rhs);
    for (got, want) in rhs.iter().zip(x) {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
}

#[test]
fn stiff_linear_system_to_tolerance_in_few_steps() {
    // x' = −1000 (x − cos t) − sin t has the solution x = cos t after a fast transient
    // from x(0) = 2; vx is a slow decoupled decay vx' = −vx. An explicit method needs
    // thousands of steps over 10 s (|λ| h < ~3); BDF needs a few hundred.
    let f = |s: &State| {
        let (sin_t, cos_t) = crate::math::sin_cos(s.xi);
        State {
            x: -1000.0 * (s.x - cos_t) - sin_t,
            vx: -s.vx,
            xi: 1.0, // the clock
            ..State::default()
        }
    };
    let y0 = State { x: 2.0, vx: 1.0, ..State::default() };
    let mut b = Bdf::new(&f, 0.0, y0, &ErrorControl { rtol: 1e-7, atol: [1e-9; N], h_max: 1.0 });
    let mut worst: f64 = 0.0;
    let mut next = 0.5;
    while b.time() < 10.0 {
        b.step(&f).unwrap();
        while next <= b.time() {
            let s = b.state_at(next);
            let (_, cos_t) = crate::math::sin_cos(next);
            worst = worst.max((s.x - cos_t).abs()).max((s.vx - crate::math::exp(-next)).abs());
            next += 0.5;
        }
    }
    assert!(worst < 1e-5, "error {worst}");
    assert!(b.stats().accepted < 1000, "{:?}", b.stats());
}

fn control(rtol: f64, atol: f64, h_max: f64) -> ErrorControl {
    ErrorControl { rtol, atol: [atol; N], h_max }
}

#[track_caller]
fn close(what: &str, got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-14 * want.abs().max(1.0), "{what}: {got} vs {want}");
}

/// The method's constants are those of Shampine & Reichelt (1997), Table 1: the NDF
/// coefficients κ, γ_k = Σ_{j≤k} 1/j, α_k = (1 − κ_k) γ_k, and the error constants
/// κ_k γ_k + 1/(k + 1), by hand.
#[test]
fn the_ndf_constants_are_shampine_and_reichelts() {
    let kappa = [0.0, -0.1850, -1.0 / 9.0, -0.0823, -0.0415, 0.0];
    let gamma = [0.0, 1.0, 1.5, 11.0 / 6.0, 25.0 / 12.0, 137.0 / 60.0];
    for k in 0..=MAX_ORDER {
        close("kappa", KAPPA[k], kappa[k]);
        close("gamma", GAMMA[k], gamma[k]);
        close("alpha", ALPHA[k], (1.0 - kappa[k]) * gamma[k]);
        close("error constant", ERROR_CONST[k], kappa[k] * gamma[k] + 1.0 / (k as f64 + 1.0));
    }
    // By hand: order 1, 0.5 − 0.185 = 0.315; order 2, 1/3 − 1.5/9 = 1/6; order 5, 1/6.
    close("C_1", ERROR_CONST[1], 0.315);
    close("C_2", ERROR_CONST[2], 1.0 / 6.0);
    close("C_5", ERROR_CONST[5], 1.0 / 6.0);
    close("C_6", ERROR_CONST[MAX_ORDER + 1], 1.0 / 7.0);
    close("alpha_1", ALPHA[1], 1.185);
    close("alpha_5", ALPHA[5], 137.0 / 60.0);
    assert_eq!((MAX_ORDER, NEWTON_MAXITER), (5, 4));
    // The safety factor falls with the Newton iterations: 0.9 · 9/(8 + n).
    close("safety 1", newton_safety(1), 0.9);
    close("safety 4", newton_safety(4), 0.9 * 9.0 / 12.0);
}

/// x' = A x with A the 9×9 matrix below: the finite-difference Jacobian is A.
#[test]
fn the_jacobian_of_a_linear_system_is_its_matrix() {
    let a: Matrix = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { -10.0 } else { 0.0 }
        })
    });
    let f = move |s: &State| {
        let y = s.to_array();
        State::from_array(core::array::from_fn(|i| (0..N).map(|j| a[i][j] * y[j]).sum()))
    };
    let y0 =
        State::from_array(core::array::from_fn(|i| if i % 2 == 0 { 0.0 } else { 1.0 + i as f64 }));
    let mut b = Bdf::new(&f, 0.0, y0, &control(1e-6, 1e-8, 1.0));
    assert_eq!(b.stats.jacobians, 1);
    assert_eq!(b.stats.rhs_evaluations, 2 + N as u64, "f0, the initial-step probe, the Jacobian");
    for i in 0..N {
        for j in 0..N {
            assert!(
                (b.jac[i][j] - a[i][j]).abs() < 1e-4 * (1.0 + a[i][j].abs()),
                "J[{i}][{j}] = {}",
                b.jac[i][j]
            );
        }
    }
    // A linear system converges in one Newton iteration with the exact Jacobian: the
    // Jacobian is never re-evaluated.
    for _ in 0..50 {
        b.step(&f).unwrap();
    }
    assert_eq!(b.stats.jacobians, 1, "{:?}", b.stats);
}

/// The forward difference of column j steps by δ_j = √ε · max(|y_j|, atol_j / rtol), away
/// from zero (downward for y_j < 0, upward otherwise). For f_i(y) = (y_i − p_i)² the
/// difference quotient at p is δ_i itself, so the Jacobian's diagonal shows each step:
/// its size (the component's own, or atol / rtol = 1e-2 near zero) and its sign.
#[test]
fn the_difference_steps_scale_with_each_component_and_point_away_from_zero() {
    let p = [-2.0, 0.0, 3.0, -0.5, 1e-9, -1e-9, 7.0, -70.0, 0.25];
    let f = move |s: &State| {
        let y = s.to_array();
        State::from_array(core::array::from_fn(|i| (y[i] - p[i]) * (y[i] - p[i])))
    };
    let b = Bdf::new(&f, 0.0, State::from_array(p), &control(1e-6, 1e-8, 1.0));
    for i in 0..N {
        let sign = if p[i] < 0.0 { -1.0 } else { 1.0 };
        let delta = sign * f64::EPSILON.sqrt() * p[i].abs().max(1e-2);
        let got = b.jac[i][i];
        assert!(
            (got - delta).abs() < 1e-6 * delta.abs(),
            "δ_{i} at {}: {got:e} vs {delta:e}",
            p[i]
        );
        for j in 0..N {
            if j != i {
                assert_eq!(b.jac[i][j], 0.0, "J[{i}][{j}]");
            }
        }
    }
}

/// The scale of every error test is atol_i + rtol · |y_i|, component by component.
#[test]
fn the_error_scale_is_atol_plus_rtol_times_the_size() {
    let f = |_: &State| State::default();
    let mut ec = control(0.1, 0.0, 1.0);
    ec.atol = core::array::from_fn(|i| 0.5 + i as f64);
    let b = Bdf::new(&f, 0.0, State::default(), &ec);
    let y: Vector = core::array::from_fn(|i| if i % 2 == 0 { -2.0 - i as f64 } else { 4.0 });
    let s = b.scale(&y);
    for i in 0..N {
        close("scale", s[i], 0.5 + i as f64 + 0.1 * y[i].abs());
    }
}

#[test]
fn a_singular_newton_matrix_is_reported() {
    // I − c J with J = I / c is zero.
    let mut jac = [[0.0; N]; N];
    for (i, row) in jac.iter_mut().enumerate() {
        row[i] = 4.0;
    }
    assert!(factorize(&jac, 0.25).is_none());
    assert!(factorize(&jac, 0.2).is_some());
    // A NaN entry is not factorised either.
    jac[3][3] = f64::NAN;
    assert!(factorize(&jac, 0.2).is_none());
}

/// The harmonic oscillator x'' = −x: the global error follows the tolerance, the order
/// climbs to the top on a smooth problem, no step exceeds h_max, and the dense output
/// passes through the current state and the previous one.
#[test]
fn a_smooth_problem_is_solved_to_tolerance_at_high_order() {
    let f = |s: &State| State { x: s.vx, vx: -s.x, ..State::default() };
    let y0 = State { x: 1.0, ..State::default() };
    let run = |rtol: f64| {
        let mut b = Bdf::new(&f, 0.0, y0, &control(rtol, rtol, 0.5));
        let mut top = 0;
        let mut worst: f64 = 0.0;
        let (mut t_prev, mut y_prev) = (0.0, y0);
        while b.time() < 20.0 {
            b.step(&f).unwrap();
            assert!((1..=MAX_ORDER).contains(&b.order));
            assert!(b.time() - t_prev <= 0.5 * (1.0 + 1e-12), "step {}", b.time() - t_prev);
            top = top.max(b.order);
            let (sin_t, cos_t) = crate::math::sin_cos(b.time());
            worst = worst.max((b.state().x - cos_t).abs()).max((b.state().vx + sin_t).abs());
            assert_eq!(b.state_at(b.time()), b.state());
            let back = b.state_at(t_prev);
            assert!(
                (back.x - y_prev.x).abs() < 1e-3 * rtol.sqrt() + 1e-12,
                "dense at the previous step: {} vs {}",
                back.x,
                y_prev.x
            );
            (t_prev, y_prev) = (b.time(), b.state());
        }
        (worst, top, b.stats)
    };
    let (loose, _, s_loose) = run(1e-4);
    let (tight, top, s_tight) = run(1e-10);
    assert!(tight < 1e-6 && loose < 0.1 && tight < 1e-3 * loose, "{loose:e} {tight:e}");
    assert_eq!(top, MAX_ORDER, "a smooth problem at a tight tolerance reaches order 5");
    assert!(s_tight.accepted > 3 * s_loose.accepted, "{s_loose:?} {s_tight:?}");
    assert!(s_tight.rejected * 5 <= s_tight.accepted, "{s_tight:?}");
}

/// BDF is stable whatever the stiffness: x' = λ (x − cos t) − sin t has the smooth
/// solution cos t, and λ = −1e3 and −1e6 take about the same number of steps (an explicit
/// method would need a thousand times more for the second).
#[test]
fn the_step_count_does_not_grow_with_the_stiffness() {
    let count = |lambda: f64| {
        let f = move |s: &State| {
            let (sin_t, cos_t) = crate::math::sin_cos(s.xi);
            State { x: lambda * (s.x - cos_t) - sin_t, xi: 1.0, ..State::default() }
        };
        let mut b =
            Bdf::new(&f, 0.0, State { x: 1.0, ..State::default() }, &control(1e-6, 1e-8, 1.0));
        while b.time() < 10.0 {
            b.step(&f).unwrap();
        }
        let err = (b.state().x - crate::math::sin_cos(b.time()).1).abs();
        assert!(err < 1e-4, "λ {lambda}: error {err}");
        b.stats.accepted
    };
    let (mild, stiff) = (count(-1e3), count(-1e6));
    assert!(stiff < 2 * mild && mild < 2 * stiff && stiff < 2000, "{mild} vs {stiff} steps");
}

/// A right-hand side that is never finite cannot be stepped: Newton fails at every step
/// size down to the smallest, and the step reports it.
#[test]
fn an_impossible_step_underflows() {
    let bad = |s: &State| State { x: if s.x == 1.0 { 1.0 } else { f64::NAN }, ..State::default() };
    let mut b =
        Bdf::new(&bad, 0.0, State { x: 1.0, ..State::default() }, &control(1e-6, 1e-6, 1e-3));
    assert_eq!(b.step(&bad), Err(StepError::NewtonUnderflow));
    assert_eq!(b.stats.accepted, 0);
    assert!(b.stats.rejected > 10, "{:?}", b.stats);
}

/// On a constant solution (f = 0) every error estimate is zero, so each step choice asks
/// for an unbounded factor: the step grows by MAX_FACTOR = 10, and only after order + 1 = 2
/// steps of equal size, until it reaches h_max; the order stays 1 (the lowest order wins
/// a tie, and order 0 does not exist); Newton converges at its first evaluation.
#[test]
fn a_constant_solution_grows_the_step_tenfold_every_two_steps() {
    let zero = |_: &State| State::default();
    let y0 = State { x: 1.0, theta: -2.0, ..State::default() };
    let mut b = Bdf::new(&zero, 0.0, y0, &control(1e-6, 1e-6, 1e-2));
    assert_eq!(b.h_abs, 1e-6, "the first step of a state at rest");
    let mut want = 1e-6;
    for n in 0..20 {
        let t0 = b.time();
        let evaluations = b.stats.rhs_evaluations;
        b.step(&zero).unwrap();
        let h = b.time() - t0;
        assert!((h - want).abs() < 1e-12 * want, "step {n}: {h:e} vs {want:e}");
        assert_eq!(b.order, 1, "step {n}");
        assert_eq!(b.state(), y0);
        assert_eq!(b.stats.rhs_evaluations, evaluations + 1, "step {n}: one Newton evaluation");
        if n % 2 == 1 {
            want = (want * 10.0).min(1e-2);
        }
    }
    // One LU per step size (1e-6 to 1e-2), one Jacobian (at the start).
    assert_eq!((b.stats.rejected, b.stats.jacobians, b.stats.factorizations), (0, 1, 5));
    // A step of exactly h_max is no step change: it counts as one more equal step, and
    // the step choice still comes every second step (which resets the count).
    assert_eq!(b.h_abs, b.h_max);
    let mut counts = Vec::new();
    for _ in 0..4 {
        b.step(&zero).unwrap();
        counts.push(b.n_equal_steps);
    }
    assert!(counts == [1, 0, 1, 0] || counts == [0, 1, 0, 1], "{counts:?}");
}

/// The dense output is the interpolating polynomial of the backward differences,
/// Σ_i D_i Π_{j<i} (t − t_n + j h) / ((j + 1) h): it passes through the current and the
/// previous state (to rounding), and inside the step it is as accurate as the steps
/// themselves (harmonic oscillator at rtol 1e-9: at a quarter, half and three quarters of
/// every step, at every order, within twice the larger error of the two ends, plus 1e-9).
#[test]
fn the_dense_output_interpolates_the_steps() {
    let f = |s: &State| State { x: s.vx, vx: -s.x, ..State::default() };
    let mut b = Bdf::new(&f, 0.0, State { x: 1.0, ..State::default() }, &control(1e-9, 1e-9, 0.5));
    let mut orders = [0usize; MAX_ORDER + 1];
    let exact_error = |t: f64, s: &State| {
        let (sin_t, cos_t) = crate::math::sin_cos(t);
        (s.x - cos_t).abs().max((s.vx + sin_t).abs())
    };
    let (mut t_prev, mut y_prev) = (0.0, b.state());
    while b.time() < 10.0 {
        b.step(&f).unwrap();
        orders[b.order] += 1;
        let t1 = b.time();
        let bound = 2.0 * exact_error(t_prev, &y_prev).max(exact_error(t1, &b.state())) + 1e-9;
        assert_eq!(b.state_at(t1), b.state());
        let back = b.state_at(t_prev);
        assert!((back.x - y_prev.x).abs() < 1e-14 && (back.vx - y_prev.vx).abs() < 1e-14);
        for th in [0.25, 0.5, 0.75] {
            let t = t_prev + th * (t1 - t_prev);
            let err = exact_error(t, &b.state_at(t));
            assert!(err < bound, "t {t} (order {}): dense error {err:e}, bound {bound:e}", b.order);
        }
        (t_prev, y_prev) = (t1, b.state());
    }
    assert!(orders[3..].iter().all(|&n| n > 0), "{orders:?}");
}

/// The order and step choice of Shampine & Reichelt, recomputed for every step of two
/// uncoupled oscillators (periods 2π and π) that stop at t = 20: after order + 1 accepted steps of one size at
/// order k, the errors orders k − 1, k and k + 1 would have made are
/// C_{k−1} |∇^k y|, C_k |d| and C_{k+1} |∇^{k+2} y| (the differences after the update,
/// d the Newton correction; RMS in units of atol + rtol |y|; none below order 1 or
/// above 5), each allows the factor e^(−1/(k+i)) for i = 0, 1, 2 (unbounded for e = 0),
/// the largest wins (the lowest order on a tie), and the step becomes
/// h · min(safety · factor, 10, h_max / h) with the Newton safety 0.9 · 9/(8 + n).
/// Between choices the order and step stay as they are.
#[test]
fn the_order_and_step_follow_the_three_error_estimates() {
    use core::cell::Cell;
    let calls = Cell::new(0usize);
    let stopped = Cell::new(false);
    let f = |s: &State| {
        calls.set(calls.get() + 1);
        if stopped.get() {
            return State::default();
        }
        State { x: s.vx, vx: -s.x, y: s.vy, vy: -4.0 * s.y, ..State::default() }
    };
    let y0 = State { x: 1.0, vy: 0.5, ..State::default() };
    let mut b = Bdf::new(&f, 0.0, y0, &control(1e-7, 1e-9, 0.5));
    let (mut choices, mut ups, mut downs) = (0, 0, 0);
    while b.time() < 30.0 {
        // From t = 20 the motion stops (f = 0): the higher differences die out and the
        // order comes back down.
        stopped.set(b.time() > 20.0);
        let pre = b.clone();
        calls.set(0);
        b.step(&f).unwrap();
        let k = pre.order;
        let plain = b.stats.rejected == pre.stats.rejected
            && b.stats.jacobians == pre.stats.jacobians
            && pre.h_abs <= pre.h_max;
        if !plain {
            continue;
        }
        if pre.n_equal_steps + 1 < k + 1 {
            assert_eq!((b.order, b.h_abs, b.n_equal_steps), (k, pre.h_abs, pre.n_equal_steps + 1));
            continue;
        }
        // The differences after the update: D[k+1] = d, D[k+2] = d − D_old[k+1], then
        // D[i] = D_old[i] + D[i+1] from the top down.
        // d = y_new − prediction, the prediction being Σ_{i≤k} D_old[i]; the step choice
        // leaves D[0] = y_new as it is.
        let y_new = b.d[0];
        let d_corr: Vector =
            core::array::from_fn(|j| y_new[j] - (0..=k).map(|i| pre.d[i][j]).sum::<f64>());
        let mut upd = pre.d;
        upd[k + 2] = core::array::from_fn(|j| d_corr[j] - pre.d[k + 1][j]);
        upd[k + 1] = d_corr;
        for i in (0..=k).rev() {
            upd[i] = core::array::from_fn(|j| pre.d[i][j] + upd[i + 1][j]);
        }
        let scale = b.scale(&upd[0]);
        let error = |c: f64, x: &Vector| rms_scaled(c, x, &scale);
        let norms = [
            if k > 1 { error(ERROR_CONST[k - 1], &upd[k]) } else { f64::INFINITY },
            error(ERROR_CONST[k], &d_corr),
            if k < MAX_ORDER { error(ERROR_CONST[k + 1], &upd[k + 2]) } else { f64::INFINITY },
        ];
        let factors: Vec<f64> = norms
            .iter()
            .enumerate()
            .map(|(i, &e)| {
                if e == 0.0 {
                    f64::INFINITY
                } else if e.is_infinite() {
                    0.0
                } else {
                    e.powf(-1.0 / (k + i) as f64)
                }
            })
            .collect();
        let mut best = 0;
        for i in 1..3 {
            if factors[i] > factors[best] {
                best = i;
            }
        }
        let safety = 0.9 * 9.0 / (8 + calls.get()) as f64;
        let factor = (safety * factors[best]).min(10.0).min(pre.h_max / pre.h_abs);
        assert_eq!(b.order, k + best - 1, "t {}: norms {norms:?}", b.time());
        let want = pre.h_abs * factor;
        // (d is recomputed as y_new − prediction, to rounding.)
        assert!((b.h_abs - want).abs() < 1e-6 * want, "t {}: {} vs {want}", b.time(), b.h_abs);
        assert_eq!(b.n_equal_steps, 0);
        choices += 1;
        ups += usize::from(b.order > k);
        downs += usize::from(b.order < k);
    }
    assert!(choices > 50 && ups >= 4 && downs > 0, "{choices} choices, {ups} up, {downs} down");
}

/// A failed error test shrinks the step by max(safety · err^(−1/(k+1)), 0.2) (k the order,
/// safety 0.9 · 9/(8 + n) after n Newton iterations) and tries again, counting each
/// failure as a rejection. Set up in closed form: at rest (f = 0) the step grows to
/// h_max = 10 ms at order 1 with a zero Jacobian; then the rate jumps to y' = 1 in every
/// component. Newton then needs two iterations (0.81 safety) and the correction is
/// d = (h / α₁) · 1, so with rtol = 0 the error is C₁ (h / α₁) / atol: over 2 000 at
/// 10 ms, cut by 0.2 four times and then by the formula until it is at most 1.
#[test]
fn a_failed_error_test_shrinks_the_step_by_the_error() {
    let zero = |_: &State| State::default();
    let one = |_: &State| State::from_array([1.0; N]);
    let atol = 1e-6;
    let mut b = Bdf::new(&zero, 0.0, State::default(), &control(0.0, atol, 1e-2));
    while b.h_abs < 1e-2 {
        b.step(&zero).unwrap();
    }
    assert_eq!((b.order, b.stats.rejected), (1, 0));
    let (t0, mut h) = (b.time(), b.h_abs);
    let safety = 0.9 * 9.0 / 10.0;
    let error = |h: f64| ERROR_CONST[1] * (h / ALPHA[1]) / atol;
    let mut rejections = 0;
    while error(h) > 1.0 {
        h *= (safety * error(h).powf(-0.5)).max(0.2);
        rejections += 1;
    }
    assert!(rejections > 6, "{rejections}");
    b.step(&one).unwrap();
    assert_eq!(b.stats.rejected, rejections, "{:?}", b.stats);
    let taken = b.time() - t0;
    assert!((taken - h).abs() < 1e-9 * h, "step {taken:e} vs {h:e}");
    // The new state is the prediction (0: the history's rate is 0) plus the correction.
    let d = taken / ALPHA[1];
    assert!(b.state().to_array().iter().all(|&y| (y - d).abs() < 1e-12 * d), "{:?}", b.state());
}

/// A step longer than the cap is cut to it before it is taken, and the differences array
/// is rescaled to the shorter step (factor h_max / h): lowering the cap to a quarter of
/// the running step on the harmonic oscillator, the next step is exactly h_max long, is
/// accepted at once, and stays on x = cos t.
#[test]
fn a_step_over_the_cap_is_rescaled_to_it() {
    let f = |s: &State| State { x: s.vx, vx: -s.x, ..State::default() };
    let mut b = Bdf::new(&f, 0.0, State { x: 1.0, ..State::default() }, &control(1e-8, 1e-8, 1.0));
    while b.time() < 3.0 || b.order < 3 || b.n_equal_steps != 0 {
        b.step(&f).unwrap();
    }
    let (t0, h) = (b.time(), b.h_abs);
    assert!(h > 0.02, "step {h}");
    b.h_max = 0.25 * h;
    let rejected = b.stats.rejected;
    b.step(&f).unwrap();
    assert_eq!(b.time(), t0 + 0.25 * h, "the step is the cap");
    assert_eq!(b.stats.rejected, rejected, "accepted at once");
    let (sin_t, cos_t) = crate::math::sin_cos(b.time());
    let err = (b.state().x - cos_t).abs().max((b.state().vx + sin_t).abs());
    assert!(err < 1e-6, "error {err:e}");
}

/// The smallest BDF step is 10 ε · max(|t|, 1 ms): every failed Newton iteration halves
/// the step, and the step reports the underflow at the first halving below that, so the
/// number of rejections is fixed by the starting step and the time (at t = 100 s the
/// bound is 10 ε · 100; at t = 0, 10 ε · 1e-3).
#[test]
fn the_smallest_step_is_relative_to_the_time() {
    let bad = |s: &State| State { x: if s.x == 1.0 { 1.0 } else { f64::NAN }, ..State::default() };
    for t0 in [100.0, -100.0, 0.0] {
        let mut b =
            Bdf::new(&bad, t0, State { x: 1.0, ..State::default() }, &control(1e-6, 1e-6, 1e-3));
        let min_step = 10.0 * f64::EPSILON * f64::abs(t0).max(1e-3);
        let (mut h, mut halvings) = (b.h_abs, 0);
        while h >= min_step {
            h *= 0.5;
            halvings += 1;
        }
        assert_eq!(b.step(&bad), Err(StepError::NewtonUnderflow));
        assert_eq!((b.stats.accepted, b.stats.rejected), (0, halvings), "t0 {t0}");
        assert_eq!(b.time(), t0);
        // A step of exactly the smallest size is still taken.
        let zero = |_: &State| State::default();
        let mut b = Bdf::new(&zero, t0, State::default(), &control(1e-6, 1e-6, 1e-3));
        b.h_abs = min_step;
        b.step(&zero).unwrap();
        assert_eq!(b.time(), t0 + min_step, "t0 {t0}");
    }
}

/// The first step: for a state at rest it is small but not zero, and never longer than
/// a hundred times the crude guess.
#[test]
fn the_initial_step_is_bounded_by_the_first_guess() {
    let zero = |_: &State| State::default();
    let y0 = [1.0; N];
    let h = initial_step(&zero, &y0, &[0.0; N], 1e-6, &[1e-6; N]);
    // d1 = d2 = 0: max(h0 · 1e-3, 1e-6) with h0 = 1e-6: 1e-6.
    assert_eq!(h, 1e-6);
    let f = |s: &State| State { x: -s.x, ..State::default() };
    let y = State { x: 1.0, ..State::default() }.to_array();
    let f0 = f(&State::from_array(y)).to_array();
    let g = first_step_guess(&y, &f0, 1e-6, &[1e-6; N]);
    let h = initial_step(&f, &y, &f0, 1e-6, &[1e-6; N]);
    assert!(h > 0.0 && h <= 100.0 * g.h0 + 1e-300, "{h} vs h0 {}", g.h0);
    // sqrt(0.01 / max(d1, d2)): the step of a first-order method with a 1 % error.
    let d2 = {
        let mut y1 = y;
        add_assign(&mut y1, g.h0, &f0);
        let f1 = f(&State::from_array(y1)).to_array();
        let diff: Vector = core::array::from_fn(|i| f1[i] - f0[i]);
        rms(&diff, &g.scale) / g.h0
    };
    close("h", h, (100.0 * g.h0).min((0.01 / g.d1.max(d2)).sqrt()));
    // Only when both the rate and its change are negligible (at most 1e-15 of the scale)
    // is the step the crude 1 µs. A constant rate (d2 = 0, d1 = 1/3 · 1/2e-6) still gets
    // sqrt(0.01 / d1), and a negligible rate that changes fast (x = 0, f0 = 1e-22,
    // f' = 1e6: d1 = 3.3e-17, d2 = 3.3e-11) gets the 100 h0 bound: 100 µs.
    let constant = |_: &State| State { x: 1.0, ..State::default() };
    let f0 = constant(&State::from_array(y)).to_array();
    let g = first_step_guess(&y, &f0, 1e-6, &[1e-6; N]);
    let h = initial_step(&constant, &y, &f0, 1e-6, &[1e-6; N]);
    close("constant rate", h, (100.0 * g.h0).min((0.01 / g.d1).sqrt()));
    assert!(h > 1e-5, "{h}");
    let fast = |s: &State| State { x: 1e-22 + 1e6 * s.x, ..State::default() };
    let mut y = y;
    y[0] = 0.0;
    let f0 = fast(&State::from_array(y)).to_array();
    let g = first_step_guess(&y, &f0, 1e-6, &[1e-6; N]);
    assert!(g.d1 <= 1e-15 && g.h0 == 1e-6, "{}", g.d1);
    let h = initial_step(&fast, &y, &f0, 1e-6, &[1e-6; N]);
    close("changing rate", h, 100.0 * g.h0);
}

/// Partial pivoting takes the first row of largest magnitude in the column (as LAPACK's
/// dgetrf), so equal candidates cause no exchange: for I − J with J's first column all
/// ±1 (the diagonal 1 − 1 = 0 except below), ties keep the upper row, and the factors
/// still solve the system.
#[test]
fn pivoting_keeps_the_first_of_equal_rows() {
    // A = I − J: column 0 of A is (2, 1, −1, 1, −1, …) so |a| ties at 1 below row 0;
    // after row 0 is eliminated every later column has its largest entry on the diagonal.
    let mut jac = [[0.0; N]; N];
    jac[0][0] = -1.0;
    for i in 1..N {
        jac[i][0] = if i % 2 == 0 { 1.0 } else { -1.0 };
    }
    let (lu, piv) = factorize(&jac, 1.0).expect("regular");
    assert_eq!(piv, core::array::from_fn(|k| k), "no exchange");
    // Column 0 with the candidates tied at 2: A[0][0] = 1, the rest ±2 (J = ∓2, 0 on
    // the diagonal): the first of them, row 1, is the pivot.
    let mut jac = [[0.0; N]; N];
    for i in 1..N {
        jac[i][0] = if i % 2 == 0 { 2.0 } else { -2.0 };
    }
    let (lu2, piv2) = factorize(&jac, 1.0).expect("regular");
    assert_eq!(piv2[0], 1, "{piv2:?}");
    for (lu, piv, jac) in [
        (lu, piv, {
            let mut j = [[0.0; N]; N];
            j[0][0] = -1.0;
            for i in 1..N {
                j[i][0] = if i % 2 == 0 { 1.0 } else { -1.0 };
            }
            j
        }),
        (lu2, piv2, jac),
    ] {
        let x: Vector = core::array::from_fn(|i| 0.5 * i as f64 - 1.0);
        let mut rhs: Vector =
            core::array::from_fn(|i| x[i] - (0..N).map(|j| jac[i][j] * x[j]).sum::<f64>());
        lu_solve(&lu, &piv, &mut rhs);
        for (got, want) in rhs.iter().zip(x) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
    }
}
