//! Command-line argument structures (clap derive).
//!
//! Parameter values (`--set`, the shorthands, grid axes) are taken as strings here and parsed
//! in [`crate::scenario`] / [`crate::grid`], so every bad value is reported the same way: one
//! line naming the key, the value and the allowed range.

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

const PRECEDENCE: &str = "\
Parameter precedence (later wins):
  1. defaults (see `downhole params`)
  2. --preset NAME
  3. --scenario FILE (its own `preset = \"...\"` key is applied first, then its values)
  4. --set name=value (in the order given)
  5. the shorthands --alpha, --rpm, --wob
Relations between parameters (collar_od < hole_d, mu_k <= mu_s, ...) are checked once all
layers are applied.

Scenario files: TOML (.toml) or JSON (.json), chosen by extension, flat keys holding any
subset of the parameters by public name, e.g.
  preset = \"smooth\"      # optional, applied first
  alpha_deg = 60
  rpm = 120.0
Unknown keys, non-numeric values and out-of-range values are errors.

Presets: horizontal, build60, build30, vertical, smooth, swirl_whirl, backward_whirl,
soft_torque, near_buckling.

Exit status: 0 success, 1 I/O failure while writing, 2 bad input (nothing written),
3 numerical divergence (rows computed so far are kept).";

/// `downhole`: batch runs and parameter sweeps of the Downhole drill-string model.
#[derive(Debug, Parser)]
#[command(name = "downhole", version, about, after_long_help = PRECEDENCE, after_help = PRECEDENCE)]
pub struct Cli {
    /// The subcommand to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Integrate one scenario and write its time series to a CSV file.
    Run(RunArgs),
    /// Simulate every cell of a two-parameter grid in parallel; one CSV row per cell.
    Sweep(SweepArgs),
    /// List every model parameter with its default, unit, range and meaning.
    Params(ParamsArgs),
    /// Linear stability of steady drilling: the critical speed below which stick-slip grows
    /// from any disturbance (JSON on stdout).
    Stability(StabilityArgs),
}

/// Where a scenario's parameters come from (shared by `run` and `sweep`).
#[derive(Debug, Args, Clone, Default)]
pub struct ParamSources {
    /// Start from a named preset (see the list below).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Scenario file (.toml or .json) with any subset of the parameters.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Set one parameter by public name; repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

/// The shorthands for the three operating parameters (shared by `run` and `stability`).
#[derive(Debug, Args, Clone, Default)]
pub struct Operation {
    /// Well inclination, shorthand for --set alpha_deg=DEG.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub alpha: Option<String>,
    /// Top-drive speed, shorthand for --set rpm=RPM.
    #[arg(long, value_name = "RPM", allow_hyphen_values = true)]
    pub rpm: Option<String>,
    /// Weight on bit, shorthand for --set wob_kn=KN.
    #[arg(long, value_name = "KN", allow_hyphen_values = true)]
    pub wob: Option<String>,
}

/// Arguments of `downhole run`.
#[derive(Debug, Args)]
#[command(after_help = PRECEDENCE)]
pub struct RunArgs {
    /// Inclination, rotary speed and WOB.
    #[command(flatten)]
    pub operation: Operation,
    /// Preset, scenario file and --set values.
    #[command(flatten)]
    pub sources: ParamSources,
    /// Start from rest (centred, nothing turning; the default) or from steady drilling (the
    /// equilibrium twist and speeds of the torsional chain).
    #[arg(long, value_enum, value_name = "FROM", default_value_t = StartChoice::Rest)]
    pub start: StartChoice,
    /// Simulated duration (s).
    #[arg(long, value_name = "S", default_value_t = 30.0, allow_hyphen_values = true)]
    pub duration: f64,
    /// Write one CSV row every N integration steps (the first row is at t = 0).
    #[arg(long, value_name = "N", default_value_t = 10, allow_hyphen_values = true)]
    pub every: u64,
    /// Output CSV file (written to a temporary file first, renamed when complete).
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
    /// Print a JSON summary (second-half metrics, states, parameters, speed) to stdout.
    #[arg(long)]
    pub summary: bool,
    /// Integrator: fixed-step RK4 at dt (the reference, default for `run`), adaptive
    /// Dormand-Prince 5(4) or stiff BDF; rows stay at t = k * every * dt either way.
    #[arg(long, value_enum, value_name = "NAME")]
    pub integrator: Option<IntegratorChoice>,
    /// Relative tolerance of the adaptive and BDF integrators, 1e-10 to 1e-2 (default 1e-6).
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub rtol: Option<String>,
    /// Stop the run once its motion has settled (steady, a repeating limit cycle, or a bit
    /// stuck until past the end); the summary then says when (`settled_at_s`) and its metrics
    /// are those of the settled window. Off by default for `run`.
    #[arg(long, value_enum, value_name = "ON|OFF", default_value_t = Settle::Off)]
    pub settle: Settle,
}

/// Value of `--settle`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Settle {
    /// Stop a run once its motion has settled.
    On,
    /// Always run to full length.
    Off,
}

impl Settle {
    /// True for [`Settle::On`].
    pub fn is_on(self) -> bool {
        self == Self::On
    }
}

/// The value name of a sweep axis.
const AXIS: &str = "NAME=START:END:STEP";

/// Arguments of `downhole sweep`.
#[derive(Debug, Args)]
#[command(after_help = PRECEDENCE)]
#[command(group(clap::ArgGroup::new("axes").args(["x", "y"]).multiple(true).conflicts_with("map")))]
pub struct SweepArgs {
    /// First axis: NAME=START:END:STEP, inclusive of both ends (inner loop of the rows).
    #[arg(long, value_name = AXIS, allow_hyphen_values = true, required_unless_present = "map")]
    pub x: Option<String>,
    /// Second axis: NAME=START:END:STEP, inclusive of both ends (outer loop of the rows).
    #[arg(long, value_name = AXIS, allow_hyphen_values = true, required_unless_present = "map")]
    pub y: Option<String>,
    /// Instead of --x and --y: the grid of one of the app's regime maps, alpha_rpm
    /// (inclination x rotary speed), wob_rpm (WOB x rotary speed) or stick_slip_whirl (WOB x
    /// 0-300 rpm, vertical, mud swirl 0.5: the map sets those two).
    #[arg(long, value_name = "NAME")]
    pub map: Option<String>,
    /// Resolution of --map: coarse, standard (the app's default) or fine.
    #[arg(long, value_name = "NAME")]
    pub resolution: Option<String>,
    /// Preset, scenario file and --set values (the axes override them).
    #[command(flatten)]
    pub sources: ParamSources,
    /// Simulated duration of each cell (s); metrics are over its second half.
    #[arg(
        long,
        value_name = "S",
        default_value_t = downhole_map::DEFAULT_CELL_S,
        allow_hyphen_values = true
    )]
    pub duration: f64,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub jobs: Option<usize>,
    /// Output CSV file (written to a temporary file first, renamed when complete).
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
    /// Compute only shard K of N: the K-th of N contiguous blocks of cells in row order. Each
    /// shard writes the full header; the header of one shard and the data rows of shards 1..N
    /// in order make the unsharded CSV.
    #[arg(long, value_name = "K/N", allow_hyphen_values = true)]
    pub shard: Option<String>,
    /// Also write the regime map as a PNG image (one cell per grid point, colour = lateral
    /// state, pattern = torsional state; not with --shard).
    #[arg(long, value_name = "FILE.png")]
    pub png: Option<PathBuf>,
    /// Integrator of every cell: adaptive Dormand-Prince 5(4) (default for `sweep`), stiff
    /// BDF or fixed-step RK4 at dt.
    #[arg(long, value_enum, value_name = "NAME")]
    pub integrator: Option<IntegratorChoice>,
    /// Relative tolerance of the adaptive and BDF integrators, 1e-10 to 1e-2 (default 1e-6).
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub rtol: Option<String>,
    /// Stop each cell once its motion has settled (the app's map does the same), or run every
    /// cell to its full --duration. A settled cell's row has the time it stopped in
    /// `settled_s` and the metrics of its settled window.
    #[arg(long, value_enum, value_name = "ON|OFF", default_value_t = Settle::On)]
    pub settle: Settle,
}

/// Value of `--start`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StartChoice {
    /// Centred and at rest.
    Rest,
    /// Steady drilling at the set point.
    Steady,
}

/// Arguments of `downhole stability`.
#[derive(Debug, Args)]
#[command(after_help = PRECEDENCE)]
pub struct StabilityArgs {
    /// Inclination, rotary speed and WOB.
    #[command(flatten)]
    pub operation: Operation,
    /// Preset, scenario file and --set values.
    #[command(flatten)]
    pub sources: ParamSources,
}

/// Value of `--integrator`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorChoice {
    /// Classical RK4 at the fixed step dt.
    Rk4,
    /// Dormand-Prince 5(4) with error control (--rtol) and dense output.
    Adaptive,
    /// Variable-order BDF with Newton iterations (stiff; --rtol) and dense output.
    Bdf,
}

/// Output format of `downhole params`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum ParamsFormat {
    /// Aligned plain-text table.
    #[default]
    Table,
    /// Markdown table (for docs/PARAMETERS.md).
    Markdown,
    /// JSON array of objects.
    Json,
}

/// Arguments of `downhole params`.
#[derive(Debug, Args)]
pub struct ParamsArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = ParamsFormat::Table)]
    pub format: ParamsFormat,
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn help_lists_every_preset() {
        let ids: Vec<&str> = downhole_model::PRESETS.iter().map(|p| p.id).collect();
        let line = format!("Presets: {}.", ids.join(", "));
        assert!(
            PRECEDENCE.replace(",\n", ", ").contains(&line),
            "update the preset list in the help text: {line}"
        );
    }

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
