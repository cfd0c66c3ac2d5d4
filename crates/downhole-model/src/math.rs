//! Private float shim: one place that decides which maths backend the model uses.
//!
//! With the `libm` feature the pure-Rust `libm` functions are used, with or without `std`;
//! this makes native and WebAssembly builds bit-identical. Without `libm`, the standard
//! library's functions are used (`std` is then required).

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("downhole-model needs the `std` or the `libm` feature for its float maths");

#[cfg(feature = "libm")]
mod backend {
    #[inline(always)]
    pub fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    #[inline(always)]
    pub fn exp(x: f64) -> f64 {
        libm::exp(x)
    }
    #[inline(always)]
    pub fn tanh(x: f64) -> f64 {
        libm::tanh(x)
    }
    #[inline(always)]
    pub fn sin_cos(x: f64) -> (f64, f64) {
        libm::sincos(x)
    }
    #[inline(always)]
    pub fn atan2(y: f64, x: f64) -> f64 {
        libm::atan2(y, x)
    }
    #[inline(always)]
    pub fn floor(x: f64) -> f64 {
        libm::floor(x)
    }
    #[inline(always)]
    pub fn round(x: f64) -> f64 {
        libm::round(x)
    }
    #[inline(always)]
    pub fn ln(x: f64) -> f64 {
        libm::log(x)
    }
    #[inline(always)]
    pub fn asin(x: f64) -> f64 {
        libm::asin(x)
    }
}

#[cfg(not(feature = "libm"))]
mod backend {
    #[inline(always)]
    pub fn sqrt(x: f64) -> f64 {
        x.sqrt()
    }
    #[inline(always)]
    pub fn exp(x: f64) -> f64 {
        x.exp()
    }
    #[inline(always)]
    pub fn tanh(x: f64) -> f64 {
        x.tanh()
    }
    #[inline(always)]
    pub fn sin_cos(x: f64) -> (f64, f64) {
        x.sin_cos()
    }
    #[inline(always)]
    pub fn atan2(y: f64, x: f64) -> f64 {
        y.atan2(x)
    }
    #[inline(always)]
    pub fn floor(x: f64) -> f64 {
        x.floor()
    }
    #[inline(always)]
    pub fn round(x: f64) -> f64 {
        x.round()
    }
    #[inline(always)]
    pub fn ln(x: f64) -> f64 {
        x.ln()
    }
    #[inline(always)]
    pub fn asin(x: f64) -> f64 {
        x.asin()
    }
}

pub(crate) use backend::{asin, atan2, exp, floor, ln, round, sin_cos, sqrt, tanh};

/// `tanh(x)` that skips the transcendental where it is exactly ±1 in f64 (|x| > 19.1).
#[inline(always)]
pub(crate) fn tanh_sat(x: f64) -> f64 {
    if x > 20.0 {
        1.0
    } else if x < -20.0 {
        -1.0
    } else {
        tanh(x)
    }
}

/// `exp(x)` for x ≤ 0 that skips the transcendental where it underflows below 1e-300.
#[inline(always)]
pub(crate) fn exp_neg(x: f64) -> f64 {
    if x < -690.0 { 0.0 } else { exp(x) }
}

/// Wrap an angle in degrees into (−180°, 180°].
#[inline]
pub(crate) fn wrap_deg(a: f64) -> f64 {
    let w = a - 360.0 * floor((a + 180.0) / 360.0);
    if w <= -180.0 { w + 360.0 } else { w }
}

/// x^y for x > 0, via exp and ln of the backend.
#[inline]
pub(crate) fn powf(x: f64, y: f64) -> f64 {
    exp(y * ln(x))
}
