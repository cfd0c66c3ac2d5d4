//! Dense linear algebra of the state's size for the implicit integrator: LU factors with
//! partial pivoting of `I − c J`, and the solve from them.

// Index loops over fixed-size arrays read as the textbook algorithm.
#![allow(clippy::needless_range_loop)]

use crate::state::STATE_LEN;

const N: usize = STATE_LEN;

/// A state-sized vector.
pub(super) type Vector = [f64; N];
/// A state-sized square matrix.
pub(super) type Matrix = [[f64; N]; N];

/// LU factors (partial pivoting) of `I − c J`; `None` if it is singular.
pub(super) fn factorize(jac: &Matrix, c: f64) -> Option<(Matrix, [usize; N])> {
    let mut a = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            a[i][j] = -c * jac[i][j];
        }
        a[i][i] += 1.0;
    }
    let mut piv = [0; N];
    for k in 0..N {
        let mut p = k;
        for i in k + 1..N {
            if a[i][k].abs() > a[p][k].abs() {
                p = i;
            }
        }
        if a[p][k] == 0.0 || !a[p][k].is_finite() {
            return None;
        }
        a.swap(k, p);
        piv[k] = p;
        let pivot = a[k][k];
        for i in k + 1..N {
            let m = a[i][k] / pivot;
            a[i][k] = m;
            if m != 0.0 {
                for j in k + 1..N {
                    a[i][j] -= m * a[k][j];
                }
            }
        }
    }
    Some((a, piv))
}

/// Solve `A x = b` in place from the LU factors of [`factorize`].
pub(super) fn lu_solve(lu: &Matrix, piv: &[usize; N], b: &mut Vector) {
    for k in 0..N {
        b.swap(k, piv[k]);
    }
    for i in 1..N {
        let mut s = b[i];
        for j in 0..i {
            s -= lu[i][j] * b[j];
        }
        b[i] = s;
    }
    for i in (0..N).rev() {
        let mut s = b[i];
        for j in i + 1..N {
            s -= lu[i][j] * b[j];
        }
        b[i] = s / lu[i][i];
    }
}
