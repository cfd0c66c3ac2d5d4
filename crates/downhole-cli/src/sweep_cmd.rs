//! `downhole sweep`: simulate every cell of a two-parameter grid in parallel (rayon) and write
//! one CSV row per cell.
//!
//! Rows are in a fixed order whatever the thread count: `--y` is the outer loop and `--x` the
//! inner one (all x values for the first y, then for the next y, ...). A cell whose
//! integration diverges gets empty metric fields and the state `diverged` in both state
//! columns; the sweep still succeeds (exit 0) and a warning on stderr counts such cells.

use crate::cli::SweepArgs;
use crate::error::{CliError, CliResult};
use crate::grid::{Axis, parse_axis};
use crate::output::{AtomicCsv, check_dest};
use crate::run_cmd::check_duration;
use crate::scenario::{assemble, finish};
use downhole_model::{Params, RunError, RunSummary};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;

/// The metric columns of a sweep, by their MODEL.md names.
pub const METRIC_COLUMNS: [&str; 7] = [
    "contact_fraction",
    "roll_fraction",
    "fan_span_deg",
    "fan_center_deg",
    "whirl_revs",
    "bit_stick_fraction",
    "ssi",
];

/// The state written for a cell whose integration diverged.
pub const DIVERGED: &str = "diverged";

/// Largest number of cells in one sweep.
pub const MAX_CELLS: usize = 1_000_000;

/// One grid cell, ready to integrate.
#[derive(Debug, Clone, Copy)]
pub struct Cell {
    /// Value of the `--x` parameter.
    pub x: f64,
    /// Value of the `--y` parameter.
    pub y: f64,
    /// The cell's full, validated parameters.
    pub params: Params,
}

/// Build and validate every cell (y outer, x inner) before anything is integrated.
pub fn cells(base: &Params, x: &Axis, y: &Axis, duration: f64) -> CliResult<Vec<Cell>> {
    let n = x.values.len().saturating_mul(y.values.len());
    if n > MAX_CELLS {
        return Err(CliError::Input(format!(
            "the grid has {n} cells, more than the allowed {MAX_CELLS}; use larger steps"
        )));
    }
    let mut out = Vec::with_capacity(n);
    for &yv in &y.values {
        for &xv in &x.values {
            let mut p = *base;
            let context = format!("cell {}={xv}, {}={yv}", x.spec.name, y.spec.name);
            for (name, v) in [(y.spec.name, yv), (x.spec.name, xv)] {
                p.set_unchecked_relations(name, v)
                    .map_err(|e| CliError::Input(format!("{context}: {e}")))?;
            }
            let params = finish(p).map_err(|e| CliError::Input(format!("{context}: {e}")))?;
            check_duration(duration, params.dt)?;
            out.push(Cell { x: xv, y: yv, params });
        }
    }
    Ok(out)
}

/// The CSV header of a sweep over parameters `x` and `y`.
pub fn header<'a>(x: &'a str, y: &'a str) -> Vec<&'a str> {
    let mut h = vec![x, y];
    h.extend(METRIC_COLUMNS);
    h.extend(["lateral_state", "torsional_state"]);
    h
}

/// One CSV row of a cell's result.
pub fn row(cell: &Cell, result: &Result<RunSummary, RunError>) -> Vec<String> {
    let mut r = vec![cell.x.to_string(), cell.y.to_string()];
    match result {
        Ok(s) => {
            let m = &s.metrics;
            r.extend(
                [
                    m.contact_fraction,
                    m.roll_fraction,
                    m.fan_span_deg,
                    m.fan_center_deg,
                    m.whirl_revs,
                    m.bit_stick_fraction,
                    m.ssi,
                ]
                .map(|v| v.to_string()),
            );
            r.push(s.lateral_state.as_str().to_owned());
            r.push(s.torsional_state.as_str().to_owned());
        }
        Err(_) => {
            r.extend(METRIC_COLUMNS.map(|_| String::new()));
            r.push(DIVERGED.to_owned());
            r.push(DIVERGED.to_owned());
        }
    }
    r
}

/// A progress bar on stderr, hidden when stderr is not a terminal.
fn progress(n: usize) -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let pb = ProgressBar::with_draw_target(Some(n as u64), target);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} cells  {elapsed_precise} (eta {eta})")
    {
        pb.set_style(style);
    }
    pb
}

/// Execute `downhole sweep`.
pub fn execute(args: &SweepArgs) -> CliResult<()> {
    let x = parse_axis("--x", &args.x)?;
    let y = parse_axis("--y", &args.y)?;
    if x.spec.name == y.spec.name {
        return Err(CliError::Input(format!(
            "--x and --y both sweep parameter '{}'; choose two different parameters",
            x.spec.name
        )));
    }
    let base = assemble(&args.sources, &[])?;
    let cells = cells(&base, &x, &y, args.duration)?;
    check_dest(&args.out)?;
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(j) = args.jobs {
        if j == 0 {
            return Err(CliError::Input(
                "--jobs = 0 is outside the allowed range 1 or more".into(),
            ));
        }
        builder = builder.num_threads(j);
    }
    let pool = builder
        .build()
        .map_err(|e| CliError::Io(format!("cannot start the worker threads: {e}")))?;
    let mut out = AtomicCsv::create(&args.out, &header(x.spec.name, y.spec.name))?;

    let pb = progress(cells.len());
    let duration = args.duration;
    let results: Vec<Result<RunSummary, RunError>> = pool.install(|| {
        cells
            .par_iter()
            .map(|c| {
                // No rows are needed: an output interval past the end of the run.
                let r = downhole_model::run(&c.params, duration, u64::MAX / 2, |_| {});
                pb.inc(1);
                r
            })
            .collect()
    });
    pb.finish_and_clear();

    let mut diverged = 0usize;
    for (cell, result) in cells.iter().zip(&results) {
        match result {
            Ok(_) | Err(RunError::Diverged { .. }) => {}
            Err(e) => return Err(CliError::Input(e.to_string())),
        }
        if result.is_err() {
            diverged += 1;
        }
        out.write_row(row(cell, result))?;
    }
    out.persist()?;
    if diverged > 0 {
        eprintln!(
            "warning: {diverged} of {} cells diverged; their rows have empty metrics and state '{DIVERGED}'",
            cells.len()
        );
    }
    Ok(())
}
