//! Small dense linear algebra for the linear stability of steady drilling: the characteristic
//! polynomial of a matrix of order at most 4, the Routh–Hurwitz test and the roots.

use crate::math::sqrt;

/// Largest matrix order handled.
pub(crate) const MAX_N: usize = 4;

/// A complex number (re, im).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    fn add(self, o: Self) -> Self {
        Self { re: self.re + o.re, im: self.im + o.im }
    }
    fn sub(self, o: Self) -> Self {
        Self { re: self.re - o.re, im: self.im - o.im }
    }
    fn mul(self, o: Self) -> Self {
        Self { re: self.re * o.re - self.im * o.im, im: self.re * o.im + self.im * o.re }
    }
    fn div(self, o: Self) -> Self {
        let d = o.re * o.re + o.im * o.im;
        Self {
            re: (self.re * o.re + self.im * o.im) / d,
            im: (self.im * o.re - self.re * o.im) / d,
        }
    }
    /// |z|.
    pub fn abs(self) -> f64 {
        sqrt(self.re * self.re + self.im * self.im)
    }
}

/// The monic characteristic polynomial `det(sI − A) = s^n + c[1] s^(n−1) + … + c[n]` of the
/// leading `n × n` block of `a` (Faddeev–LeVerrier; `c[0] = 1`).
pub(crate) fn characteristic(a: &[[f64; MAX_N]; MAX_N], n: usize) -> [f64; MAX_N + 1] {
    let mut c = [0.0; MAX_N + 1];
    c[0] = 1.0;
    let mut m = [[0.0; MAX_N]; MAX_N]; // M_0 = 0
    for k in 1..=n {
        // M_k = A M_{k−1} + c_{k−1} I; c_k = −tr(A M_k) / k.
        let mut next = [[0.0; MAX_N]; MAX_N];
        for i in 0..n {
            for j in 0..n {
                let mut s = 0.0;
                for (l, row) in m.iter().enumerate().take(n) {
                    s += a[i][l] * row[j];
                }
                next[i][j] = s + if i == j { c[k - 1] } else { 0.0 };
            }
        }
        let mut trace = 0.0;
        for i in 0..n {
            for (l, row) in next.iter().enumerate().take(n) {
                trace += a[i][l] * row[i];
            }
        }
        c[k] = -trace / k as f64;
        m = next;
    }
    c
}

/// Routh–Hurwitz: every root of the monic polynomial `c` of degree `n` (2 to 4) has a
/// negative real part.
pub(crate) fn hurwitz_stable(c: &[f64; MAX_N + 1], n: usize) -> bool {
    let a = |i: usize| if i <= n { c[i] } else { 0.0 };
    if (1..=n).any(|i| a(i) <= 0.0) {
        return false;
    }
    // With every coefficient positive, the quartic's third Hurwitz determinant
    // a3 (a1 a2 − a3) − a1² a4 > 0 already makes the second, a1 a2 − a3, positive; for the
    // cubic (a4 = 0) it is the second itself, times a3 > 0.
    n == 2 || a(3) * (a(1) * a(2) - a(3)) > a(1) * a(1) * a(4)
}

/// The `n` roots of the monic polynomial `c` (Durand–Kerner).
pub(crate) fn roots(c: &[f64; MAX_N + 1], n: usize) -> [Complex; MAX_N] {
    let eval = |z: Complex| {
        let mut p = Complex { re: 1.0, im: 0.0 };
        for &ck in &c[1..=n] {
            p = p.mul(z).add(Complex { re: ck, im: 0.0 });
        }
        p
    };
    // Start on a circle of the size of the roots (Cauchy's bound), off the real axis.
    let bound = 1.0 + c[1..=n].iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let seed = Complex { re: 0.4, im: 0.9 };
    let mut z = [Complex::default(); MAX_N];
    let mut w = Complex { re: bound, im: 0.0 };
    for zk in z.iter_mut().take(n) {
        w = w.mul(seed);
        *zk = w;
    }
    for _ in 0..2000 {
        let mut moved: f64 = 0.0;
        for i in 0..n {
            let mut den = Complex { re: 1.0, im: 0.0 };
            for j in 0..n {
                if j != i {
                    den = den.mul(z[i].sub(z[j]));
                }
            }
            let step = eval(z[i]).div(den);
            if step.re.is_finite() && step.im.is_finite() {
                z[i] = z[i].sub(step);
                moved = moved.max(step.abs() / z[i].abs().max(1e-300));
            }
        }
        if moved < 1e-15 {
            break;
        }
    }
    // A real root comes out with a round-off imaginary part: make it real.
    for zk in z.iter_mut().take(n) {
        if zk.im.abs() <= 1e-12 * zk.abs() {
            zk.im = 0.0;
        }
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn characteristic_polynomial_roots_and_hurwitz_of_known_matrices() {
        // Companion-like block with eigenvalues −1, −2, −3, −4: (s+1)(s+2)(s+3)(s+4).
        let mut a = [[0.0; MAX_N]; MAX_N];
        for (i, v) in [-1.0, -2.0, -3.0, -4.0].into_iter().enumerate() {
            a[i][i] = v;
        }
        a[0][1] = 5.0; // upper triangular: same eigenvalues
        let c = characteristic(&a, 4);
        assert_eq!(c, [1.0, 10.0, 35.0, 50.0, 24.0]);
        assert!(hurwitz_stable(&c, 4));
        let mut r: Vec<f64> = roots(&c, 4).iter().map(|z| z.re).collect();
        r.sort_by(f64::total_cmp);
        for (got, want) in r.iter().zip([-4.0, -3.0, -2.0, -1.0]) {
            assert!((got - want).abs() < 1e-9, "{r:?}");
        }
        // A lightly unstable pair: s² − 0.1 s + 4 (roots 0.05 ± 2i) times (s + 1).
        let c3 = [1.0, 0.9, 3.9, 4.0, 0.0];
        assert!(!hurwitz_stable(&c3, 3));
        let max_re = roots(&c3, 3).iter().take(3).map(|z| z.re).fold(f64::MIN, f64::max);
        assert!((max_re - 0.05).abs() < 1e-9, "{max_re}");
        let stable3 = [1.0, 1.1, 4.1, 4.0, 0.0]; // (s² + 0.1 s + 4)(s + 1)
        assert!(hurwitz_stable(&stable3, 3));
    }

    /// Routh–Hurwitz at its edge: a pair of roots on the imaginary axis is not stable, for a
    /// cubic, (s + 1)(s² + 1), and a quartic, (s + 1)²(s² + 1); moved just off it, into the
    /// left half plane, it is.
    #[test]
    fn roots_on_the_imaginary_axis_are_not_stable() {
        assert!(!hurwitz_stable(&[1.0, 1.0, 1.0, 1.0, 0.0], 3));
        assert!(hurwitz_stable(&[1.0, 1.01, 1.01, 1.0, 0.0], 3)); // (s + 1)(s² + 0.01 s + 1)
        assert!(!hurwitz_stable(&[1.0, 2.0, 2.0, 2.0, 1.0], 4));
        // (s + 1)²(s² + 0.01 s + 1)
        assert!(hurwitz_stable(&[1.0, 2.01, 2.02, 2.01, 1.0], 4));
        // Quadratics need only positive coefficients.
        assert!(hurwitz_stable(&[1.0, 1e-9, 1e9, 0.0, 0.0], 2));
        assert!(!hurwitz_stable(&[1.0, 0.0, 1.0, 0.0, 0.0], 2));
    }

    /// Roots whose coefficients are no larger than 1 (s² + s + 1: −1/2 ± i √3/2), where the
    /// starting circle's radius 1 + max |c| must stay 2, not 0; and real roots three orders
    /// of magnitude apart come back exactly real.
    #[test]
    fn roots_of_small_and_widely_spread_polynomials() {
        let r = roots(&[1.0, 1.0, 1.0, 0.0, 0.0], 2);
        for z in &r[..2] {
            assert!(
                (z.re + 0.5).abs() < 1e-12 && (z.im.abs() - 0.75f64.sqrt()).abs() < 1e-12,
                "{r:?}"
            );
        }
        // (s + 1)(s + 2)(s + 1000)(s + 2000)
        let c = [1.0, 3003.0, 2_009_002.0, 6_006_000.0, 4_000_000.0];
        let mut re: Vec<f64> = roots(&c, 4)
            .iter()
            .map(|z| {
                assert_eq!(z.im, 0.0, "{z:?}");
                z.re
            })
            .collect();
        re.sort_by(f64::total_cmp);
        for (got, want) in re.iter().zip([-2000.0, -1000.0, -2.0, -1.0]) {
            assert!((got - want).abs() < 1e-9 * want.abs(), "{re:?}");
        }
        // A small complex pair, −1e-3 ± 1e-10 i: its imaginary part is 1e-7 of its size,
        // far above round-off (the test for "real" is relative to |z|), so it stays.
        let r = roots(&[1.0, 2e-3, 1e-6 + 1e-20, 0.0, 0.0], 2);
        for z in &r[..2] {
            assert!((z.im.abs() - 1e-10).abs() < 1e-11 && (z.re + 1e-3).abs() < 1e-12, "{r:?}");
        }
    }

    /// Determinant by cofactor expansion, independent of Faddeev–LeVerrier.
    fn det(a: &[Vec<f64>]) -> f64 {
        match a.len() {
            0 => 1.0,
            1 => a[0][0],
            n => (0..n)
                .map(|j| {
                    let minor: Vec<Vec<f64>> =
                        a[1..].iter().map(|row| [&row[..j], &row[j + 1..]].concat()).collect();
                    let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
                    sign * a[0][j] * det(&minor)
                })
                .sum(),
        }
    }

    /// The characteristic polynomial's coefficients are the sums of principal minors:
    /// `det(sI − A) = Σ (−1)^k e_k s^(n−k)`, e_k the sum of the k × k principal minors.
    #[test]
    #[allow(clippy::needless_range_loop)] // c[k] against the k-th minor sum
    fn characteristic_coefficients_are_signed_sums_of_principal_minors() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
        };
        for n in 1..=MAX_N {
            for _ in 0..50 {
                let mut a = [[0.0; MAX_N]; MAX_N];
                for row in a.iter_mut().take(n) {
                    for x in row.iter_mut().take(n) {
                        *x = next();
                    }
                }
                // Entries outside the leading block must not matter.
                a[MAX_N - 1][0] += if n < MAX_N { 1e3 } else { 0.0 };
                let c = characteristic(&a, n);
                assert_eq!(c[0], 1.0);
                for k in 1..=n {
                    let mut e = 0.0;
                    for mask in 0u32..1 << n {
                        if mask.count_ones() as usize != k {
                            continue;
                        }
                        let idx: Vec<usize> = (0..n).filter(|i| mask & (1 << i) != 0).collect();
                        let sub: Vec<Vec<f64>> =
                            idx.iter().map(|&i| idx.iter().map(|&j| a[i][j]).collect()).collect();
                        e += det(&sub);
                    }
                    let want = if k % 2 == 0 { e } else { -e };
                    assert!(
                        (c[k] - want).abs() <= 1e-9 * (1.0 + want.abs()) * 10f64.powi(k as i32),
                        "n {n}, c[{k}] = {} vs {want}",
                        c[k]
                    );
                }
                for ck in &c[n + 1..] {
                    assert_eq!(*ck, 0.0);
                }
            }
        }
    }

    /// The monic polynomial with the given roots.
    fn from_roots(r: &[Complex]) -> [f64; MAX_N + 1] {
        let mut p = [Complex::default(); MAX_N + 1];
        p[0] = Complex { re: 1.0, im: 0.0 };
        for (k, z) in r.iter().enumerate() {
            for i in (1..=k + 1).rev() {
                p[i] = p[i].sub(p[i - 1].mul(*z));
            }
        }
        core::array::from_fn(|i| p[i].re)
    }

    /// Roots come back from their polynomial (to 1e-9), real ones exactly real; and
    /// Routh–Hurwitz says "stable" exactly when every root has a negative real part.
    #[test]
    fn roots_are_recovered_and_hurwitz_agrees_with_them() {
        let c = |re: f64, im: f64| Complex { re, im };
        let cases: [&[Complex]; 10] = [
            &[c(-1.0, 0.0), c(-3.0, 0.0)],
            &[c(0.5, 2.0), c(0.5, -2.0)],
            &[c(-0.2, 1.5), c(-0.2, -1.5), c(-4.0, 0.0)],
            &[c(-0.2, 1.5), c(-0.2, -1.5), c(0.1, 0.0)],
            &[c(0.05, 3.0), c(0.05, -3.0), c(-1.0, 0.0)],
            &[c(-0.5, 7.0), c(-0.5, -7.0), c(-0.01, 0.3), c(-0.01, -0.3)],
            &[c(-0.5, 7.0), c(-0.5, -7.0), c(0.01, 0.3), c(0.01, -0.3)],
            &[c(0.02, 7.0), c(0.02, -7.0), c(-2.0, 0.3), c(-2.0, -0.3)],
            &[c(-1.0, 0.0), c(-2.0, 0.0), c(-3.0, 0.0), c(-40.0, 0.0)],
            &[c(-1.0, 0.0), c(-2.0, 0.0), c(5.0, 0.0), c(-40.0, 0.0)],
        ];
        for r in cases {
            let n = r.len();
            let poly = from_roots(r);
            let got = roots(&poly, n);
            for want in r {
                let best =
                    got[..n].iter().map(|z| z.sub(*want).abs()).fold(f64::INFINITY, f64::min);
                assert!(best <= 1e-9 * (1.0 + want.abs()), "{want:?} not among {got:?}");
                if want.im == 0.0 {
                    assert!(
                        got[..n].iter().any(|z| z.im == 0.0
                            && (z.re - want.re).abs() < 1e-9 * (1.0 + want.re.abs())),
                        "{want:?} not exactly real in {got:?}"
                    );
                }
            }
            let stable = r.iter().all(|z| z.re < 0.0);
            assert_eq!(hurwitz_stable(&poly, n), stable, "roots {r:?}, polynomial {poly:?}");
        }
        // A zero or negative coefficient is never stable (roots at 0 or pairs on the axis).
        assert!(!hurwitz_stable(&[1.0, 0.0, 4.0, 0.0, 0.0], 2));
        assert!(!hurwitz_stable(&[1.0, 2.0, 0.0, 0.0, 0.0], 2));
        assert!(hurwitz_stable(&[1.0, 2.0, 1.0, 0.0, 0.0], 2));
    }

    #[test]
    fn complex_arithmetic() {
        let (a, b) = (Complex { re: 1.0, im: 2.0 }, Complex { re: 3.0, im: -1.0 });
        assert_eq!(a.add(b), Complex { re: 4.0, im: 1.0 });
        assert_eq!(a.sub(b), Complex { re: -2.0, im: 3.0 });
        assert_eq!(a.mul(b), Complex { re: 5.0, im: 5.0 });
        let q = Complex { re: 5.0, im: 5.0 }.div(b);
        assert!((q.re - 1.0).abs() < 1e-15 && (q.im - 2.0).abs() < 1e-15, "{q:?}");
        assert_eq!(Complex { re: 3.0, im: -4.0 }.abs(), 5.0);
    }
}
