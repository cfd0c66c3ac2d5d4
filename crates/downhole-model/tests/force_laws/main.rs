//! The force laws of MODEL.md section 3, each checked on its own against closed-form values
//! computed by hand from the formulas, and against the physical invariants they must keep
//! (friction opposes the slip, the wall never pulls). One module per law. These tests are
//! fast (milliseconds): `scripts/mutants.sh --ci` runs every mutant of `contact.rs`, `bit.rs`,
//! `fluid.rs` and `top_drive.rs` against this binary alone.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod bit_friction;
mod fluid_force;
mod friction_power;
mod top_drive;
mod wall_contact;
mod wall_friction;

/// |got − want| ≤ tol · max(1, |want|), with a message naming the quantity.
#[track_caller]
pub fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * want.abs().max(1.0),
        "{what}: got {got:e}, want {want:e} (tolerance {tol:e})"
    );
}

/// The central difference (f(x + h) − f(x − h)) / 2h.
pub fn central_difference(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (f(x + h) - f(x - h)) / (2.0 * h)
}
