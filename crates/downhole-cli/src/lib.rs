//! # `downhole`: batch runs and sweeps of the Downhole drill-string model
//!
//! The command-line front end of [`downhole_model`]: the same physics as the lab, run in
//! batch.
//!
//! ## Commands
//!
//! - `downhole run [--alpha DEG] [--rpm RPM] [--wob KN] [--preset NAME] [--set name=value]...
//!   [--scenario FILE] [--duration S] [--every N] [--integrator rk4|adaptive|bdf] [--rtol R]
//!   --out FILE.csv [--summary]`: integrate one
//!   scenario from the default initial state (default 30 s) and write the time series, one
//!   row every `N` steps (default 10) from t = 0, with the header
//!   `t,x,y,phi,theta,vx,vy,phi_dot,theta_dot,xi,normal_force,slip_velocity,string_torque,bit_torque,wall_torque,motor_torque`
//!   (SI units). `--summary` prints one JSON object: the MODEL.md section-5 metrics over the
//!   second half of the run (top-level keys `contact_fraction`, `roll_fraction`, ...),
//!   `lateral_state`, `torsional_state`, `steps`, `duration_s`, `steps_per_second` (wall
//!   clock of the integration, CSV writing excluded), `phase_fractions` (share of the run in
//!   each instantaneous motion phase), `max_penetration` (m) and `params` (every parameter
//!   by public name), plus `integrator` (`rk4`, `adaptive` or `bdf`), `rtol` (`null` for RK4),
//!   `rhs_evaluations`, `accepted_steps` and `rejected_steps`.
//! - `--integrator rk4|adaptive|bdf` (both commands; default `rk4` for `run`, `adaptive` for
//!   `sweep`) and `--rtol R` (adaptive and bdf only, 1e-10 to 1e-2, default 1e-6): fixed-step
//!   RK4 at `dt`, Dormand–Prince 5(4) with error control, or variable-order BDF with Newton
//!   iterations (the stiff integrator: fewest evaluations on stick-slip); the dense output
//!   of both error-controlled ones gives the same row times t = k · every · dt.
//! - `downhole sweep --x NAME=START:END:STEP --y NAME=START:END:STEP [--preset ..]
//!   [--scenario ..] [--set ...] [--duration S] [--jobs N] [--integrator ..] [--rtol R]
//!   [--shard K/N] --out map.csv [--png map.png]`: every cell of the
//!   grid (both ends inclusive) simulated in parallel (default 20 s per cell), one row per
//!   cell, `--y` outer and `--x` inner. Columns: the two swept parameters, then
//!   `contact_fraction, roll_fraction, fan_span_deg, fan_center_deg, whirl_revs,
//!   bit_stick_fraction, ssi, lateral_state, torsional_state`. A diverged cell has empty
//!   metrics and the state `diverged`; the sweep still exits 0 with a warning.
//!   `--shard K/N` computes only the K-th of N contiguous blocks of those rows (same header;
//!   `{ head -n 1 map.1.csv; for k in $(seq N); do tail -n +2 map.$k.csv; done; }` rebuilds
//!   the unsharded CSV byte for byte). `--png map.png` also draws the map: one cell per grid
//!   point, `--x` to the right and `--y` upward, colour = lateral state (Okabe–Ito), dot =
//!   bit stick-slip, hatch = torsional oscillation, with tick labels and a legend; refused
//!   with `--shard`.
//!   `--map alpha_rpm|wob_rpm|stick_slip_whirl [--resolution coarse|standard|fine]` replaces
//!   `--x` and `--y` by the grid of one of the app's regime maps (`downhole_map::MapSpec`,
//!   the same cells as the map window; the standard `alpha_rpm` map is 19 × 17 cells).
//! - `downhole params [--format table|markdown|json]`: every parameter with its default, unit,
//!   range and meaning.
//! - `downhole stability [--wob KN] [--alpha DEG] [--rpm RPM] [--preset NAME] [--scenario FILE]
//!   [--set name=value]...`: the linear stability of steady drilling (MODEL.md section 7) as
//!   one JSON object: `critical_rpm` (the speed below which stick-slip grows from any
//!   disturbance, or `null` with `critical_note`), `stable_at_set_point`,
//!   `growth_rate_per_s`, `steady_bit_rpm`, `steady_twist_rad`, `bit_damping`, `eigenvalues`,
//!   `drive` (`stiff`, `soft torque` or `custom`), `other_drive_critical_rpm` and `params`.
//! - `run --start rest|steady`: start from rest (default) or from steady drilling (the
//!   equilibrium twist and speeds; the summary's `start` says which).
//!
//! ## Parameter precedence
//!
//! Later wins: defaults < `--preset` < `--scenario` file (its `preset` key first, then its
//! values) < `--set` (in order) < `--alpha` / `--rpm` / `--wob`; for `sweep` the grid axes
//! come last. Each value is range-checked when it arrives; the relations between parameters
//! (`collar_od < hole_d`, `mu_k <= mu_s`, ...) once all are in.
//!
//! ## Scenario files
//!
//! TOML (`.toml`) or JSON (`.json`), by extension. One flat table of public parameter names
//! to numbers, any subset, plus an optional `preset` key:
//!
//! ```toml
//! preset = "horizontal"   # optional, applied first
//! alpha_deg = 60
//! rpm = 80.0
//! ```
//!
//! Unknown keys, non-numeric values and out-of-range values are rejected with the file, the
//! key, the value and the allowed range. Examples live in `assets/scenarios/`.
//!
//! ## Exit status
//!
//! | status | meaning |
//! |---|---|
//! | 0 | success |
//! | 1 | an I/O failure after the input was accepted (nothing is left at `--out`) |
//! | 2 | bad input: unknown parameter or preset, out-of-range or non-finite value, malformed `--set` or grid, bad scenario file, unknown flag; a one-line `error: ...` on stderr and no output file |
//! | 3 | `run` diverged numerically: the rows before the failure are kept in `--out` |
//!
//! The binary is a thin `main` over this library; the library exists so that fuzz targets and
//! tests can reach the scenario parser and the grid parser directly.

pub mod cli;
pub mod error;
pub mod fuzz_bodies;
pub mod grid;
pub mod integrator_opt;
pub mod map_png;
pub mod output;
pub mod params_cmd;
pub mod run_cmd;
pub mod scenario;
pub mod shard;
pub mod stability_cmd;
pub mod sweep_cmd;
