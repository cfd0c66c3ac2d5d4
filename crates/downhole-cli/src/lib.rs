//! # `downhole`: batch runs and sweeps of the Downhole drill-string model
//!
//! The command-line front end of [`downhole_model`]: the same physics as the lab, run in
//! batch (`run`, `sweep`, `params`, `stability`). The commands, their options, the CSV
//! columns, the summary's keys, the parameter precedence, scenario files and the exit status
//! are documented once, in `docs/CLI.md`; `downhole --help` repeats the rules.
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
