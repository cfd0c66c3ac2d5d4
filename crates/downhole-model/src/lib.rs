//! # downhole-model
//!
//! The dynamics of a bottom-hole-assembly (BHA) span rotating in a deviated borehole: a
//! four-degree-of-freedom Lagrangian rotor–stator model with penalty wall contact, Stribeck
//! wall friction, velocity-weakening bit torque, fluid added mass and damping and a PI top
//! drive, integrated with fixed-step fourth-order Runge–Kutta (the reference; [`Rk4`]),
//! adaptive Dormand–Prince 5(4) ([`Dopri5`], used by sweeps and maps) or variable-order BDF
//! with Newton iterations (`Bdf`, feature `bdf`, for the stiff stick-slip regime), all
//! behind one [`Stepper`] trait. The reference is the
//! project's `MODEL.md`; `docs/MODEL-NOTES.md` records where this code refines it.
//!
//! ## Conventions
//!
//! - **Units**: SI everywhere inside (m, kg, s, rad, N, N·m). Only three public parameters
//!   are not SI, and their names say so: `alpha_deg` (degrees), `wob_kn` (kilonewtons) and
//!   `rpm` (revolutions per minute).
//! - **Frame**: the cross-section plane at the contact section, origin on the hole axis,
//!   looking **downhole**. `y` points to the **high side**; `x` completes the frame so that
//!   the drilling rotation is **positive** (it turns +x toward +y). Gravity's in-plane part
//!   points to −y.
//! - **Angles**: whirl angle ψ = atan2(y, x); the low side is ψ = −90°. The angle from the low
//!   side is β = wrap(ψ + 90°) in (−180°, 180°]. A rotor rolling on the wall without slip
//!   whirls backward (against the spin) and climbs the wall on the β < 0 side.
//! - **Signs**: torques on the BHA are positive in the drilling direction, except
//!   [`Sample::bit_torque`], which is the torque *resisting* rotation as drillers read it:
//!   positive while the bit turns forward, negative in the rare instants it turns backward. [`Sample::wall_torque`] is the wall
//!   friction torque on the BHA (negative while the collar turns forward on the wall).
//! - **State**: `s = (x, y, φ, θ, vx, vy, φ̇, θ̇, ξ)` ([`State`]); default initial state all
//!   zeros.
//!
//! ## Use
//!
//! ```
//! use downhole_model::{Params, Simulation, MetricsWindow};
//! let mut sim = Simulation::new(Params::default()).unwrap();
//! let mut window = MetricsWindow::new(10_000);
//! for _ in 0..1000 {
//!     sim.step_n(10).unwrap(); // 1 ms of simulated time (RK4 never fails)
//!     window.push(&sim.sample());
//! }
//! sim.set_param("rpm", 120.0).unwrap(); // live change, the state carries on
//! let m = window.metrics();
//! assert!(m.contact_fraction > 0.5); // horizontal well: the collar drops onto the low side
//! ```
//!
//! ## Features
//!
//! - `std` (default): use the standard library.
//! - `libm` (default): pure-Rust float maths from the `libm` crate, with or without `std`, so
//!   native and WebAssembly trajectories are bit-identical. Without it (and with `std`) the
//!   platform's float functions are used.
//! - `serde`: serialisation of parameters and metrics.
//! - `bdf` (default): the stiff BDF integrator, `Integrator::Bdf` (`Bdf`).
//!
//! The crate is `no_std` (with `alloc`) without `std`; stepping never allocates.

#![cfg_attr(not(feature = "std"), no_std)]

extern crate alloc;

mod batch;
mod bit;
mod contact;
mod derived;
pub mod drive;
mod dynamics;
mod dysfunction;
mod error;
mod fluid;
mod integrate;
mod math;
mod metrics;
mod params;
mod phase;
mod poly;
mod presets;
mod record;
pub mod settle;
mod simulation;
mod state;
mod steady_drilling;
mod step_limit;
mod sweep;
mod telemetry;
mod top_drive;
mod validate;
mod well;

pub use batch::{
    BatchRun, MAX_WINDOW_SAMPLES, METRICS_INTERVAL_S, RunSummary, run, run_summary, run_with,
};
pub use bit::BitLaw;
pub use contact::{WallContact, WallLaw};
pub use derived::{Derived, G};
pub use dynamics::{Model, Sample, TRACE_COLUMNS};
pub use dysfunction::Dysfunction;
pub use error::RunError;
pub use fluid::FluidLaw;
pub use integrate::{
    ADAPTIVE_MAX_STEP_S, AnyStepper, Dopri5, ErrorControl, Integrator, Rk4, StepError, StepStats,
    Stepper, adaptive_atol,
};
#[cfg(feature = "bdf")]
pub use integrate::{BDF_MAX_STEP_S, Bdf};
pub use metrics::{
    AT_REST_SPEED, BIT_STICK_THRESHOLD, CONTACT_FULL, CONTACT_NONE, FAN_TUMBLING_DEG, LateralState,
    MIN_SPIN_REVS, Metrics, MetricsWindow, OFF_WALL_WHIRL_RATIO_THRESHOLD, ORBIT_THRESHOLD,
    ROLL_SLIDING, ROLL_SLIP_THRESHOLD, SET_SPEED_STOPPED, SSI_SMOOTH, TorsionalState,
    WHIRL_RATIO_THRESHOLD, stick_slip_period_s,
};
pub use params::{
    NameBuf, Num, PARAM_SPECS, ParamError, ParamGroup, ParamSpec, Params, RangeText, spec,
};
pub use phase::{
    CREEP_MAX_SPEED, CREEP_MIN_SPEED, IMPACT_FORCE_RATIO, IMPACT_HOLD_S, IMPACT_MIN_FLIGHT_S,
    LOW_SIDE_MIN_INCLINATION_DEG, MotionPhase, PhaseTracker, RESTING_MAX_SPIN, SLIP_BACK_MIN_SPEED,
};
pub use poly::Complex;
pub use presets::{PRESETS, Preset, preset};
pub use record::{Recorder, WEAR_SECTORS, WallWear, health_check};
pub use settle::{SettleDetector, SettleKind, Settled};
pub use simulation::Simulation;
pub use state::{STATE_LEN, State};
pub use steady_drilling::{
    CriticalSpeed, DrillingStability, Start, SteadyDrilling, critical_speed, drilling_stability,
};
pub use step_limit::{MAX_RATE_TIMES_DT, StepLimit, step_limit};
pub use sweep::{inclusive_count, inclusive_values};
pub use telemetry::{
    DRILLING_STARTUP_S, LATERAL_HIGH_G, LATERAL_MEDIUM_G, MudPulse, ON_BOTTOM_WOB_KN, Severity,
    TELEMETRY_DELAY_S, TELEMETRY_FRAME_MAX_S, TELEMETRY_FRAME_MIN_S, TELEMETRY_FRAME_S,
    TELEMETRY_HISTORY, TelemetryFrame,
};
pub use top_drive::{DriveTuning, PIPE_INERTIA, STICK_SLIP_FREQUENCY, TopDrive};
pub use well::{
    BIT_SIZES, BitSize, COLLAR_SIZES, DRILL_PIPE_SIZES, POISSON_RATIO, TubeSize, WELL_SPECS, Well,
    WellSpec, WellTorsion, bit_size, stick_slip_frequency, torsional_period_s, tube_size,
    well_spec, with_bit,
};

/// Wrap an angle in degrees into (−180°, 180°].
pub fn wrap_deg(a: f64) -> f64 {
    math::wrap_deg(a)
}
