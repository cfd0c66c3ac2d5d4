//! `downhole sweep`: simulate every cell of a two-parameter grid in parallel (rayon) and write
//! one CSV row per cell.
//!
//! Each cell is [`downhole_map::cell_summary`], the app's map cell: with `--settle on` (the
//! default) it stops once its motion has settled and its row says when (`settled_s`, empty
//! for a cell run to full length).
//!
//! Rows are in a fixed order whatever the thread count: `--y` is the outer loop and `--x` the
//! inner one (all x values for the first y, then for the next y, ...). A cell whose
//! integration diverges gets empty metric fields and the state `diverged` in both state
//! columns; the sweep still succeeds (exit 0) and a warning on stderr counts such cells.
//!
//! With `--shard K/N` only the K-th of N contiguous blocks of those rows is computed (see
//! [`crate::shard`]); with `--png` the map is also drawn as an image (see [`crate::map_png`]).

use crate::cli::{IntegratorChoice, SweepArgs};
use crate::error::{CliError, CliResult};
use crate::grid::{Axis, map_axes, parse_axis};
use crate::integrator_opt::choose;
use crate::map_png::{self, CellState};
use crate::output::{AtomicCsv, AtomicFile, check_dest, check_dest_of};
use crate::run_cmd::check_duration;
use crate::scenario::{assemble, finish};
use crate::shard::parse_shard;
use downhole_model::{Params, RunError, RunSummary};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;

/// The metric columns of a sweep, by their MODEL.md names.
pub const METRIC_COLUMNS: [&str; 7] = downhole_model::Metrics::MODEL_NAMES;

/// The state written for a cell whose integration diverged.
pub const DIVERGED: &str = "diverged";

pub use crate::grid::MAX_CELLS;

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
    h.extend(["lateral_state", "torsional_state", "settled_s"]);
    h
}

/// One CSV row of a cell's result.
pub fn row(cell: &Cell, result: &Result<RunSummary, RunError>) -> Vec<String> {
    let mut r = vec![cell.x.to_string(), cell.y.to_string()];
    match result {
        Ok(s) => {
            r.extend(s.metrics.model_values().map(|v| v.to_string()));
            r.push(s.lateral_state.as_str().to_owned());
            r.push(s.torsional_state.as_str().to_owned());
            r.push(s.settled.map(|st| st.t.to_string()).unwrap_or_default());
        }
        Err(_) => {
            r.extend(METRIC_COLUMNS.map(|_| String::new()));
            r.push(DIVERGED.to_owned());
            r.push(DIVERGED.to_owned());
            r.push(String::new());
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
    let mut base = assemble(&args.sources, &[])?;
    let (x, y) = match (&args.map, &args.x, &args.y) {
        (Some(map), _, _) => map_axes(map, args.resolution.as_deref(), &mut base)?,
        (None, _, _) if args.resolution.is_some() => {
            return Err(CliError::Input(
                "--resolution is only used with --map (the grid of --x and --y has its own steps)"
                    .into(),
            ));
        }
        (None, Some(x), Some(y)) => (parse_axis("--x", x)?, parse_axis("--y", y)?),
        // clap requires both axes when --map is absent.
        _ => return Err(CliError::Input("give --x and --y, or --map".into())),
    };
    if x.spec.name == y.spec.name {
        return Err(CliError::Input(format!(
            "--x and --y both sweep parameter '{}'; choose two different parameters",
            x.spec.name
        )));
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    if let (Some(s), Some(png)) = (&args.shard, &args.png) {
        return Err(CliError::Input(format!(
            "--png '{}' cannot be combined with --shard '{s}': a shard is not the whole map; \
             draw the image with an unsharded sweep",
            png.display()
        )));
    }
    let integrator = choose(args.integrator, args.rtol.as_deref(), IntegratorChoice::Adaptive)?;
    let all_cells = cells(&base, &x, &y, args.duration)?;
    check_dest(&args.out)?;
    if let Some(png) = &args.png {
        check_dest_of("--png", png)?;
        if png == &args.out {
            return Err(CliError::Input(format!(
                "--png '{}' is the same file as --out; give the image its own name",
                png.display()
            )));
        }
    }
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

    let mine = match shard {
        Some(s) => &all_cells[s.range(all_cells.len())],
        None => &all_cells[..],
    };
    let pb = progress(mine.len());
    let (duration, settle) = (args.duration, args.settle.is_on());
    let results: Vec<Result<RunSummary, RunError>> = pool.install(|| {
        mine.par_iter()
            .map(|c| {
                // A cell is a regime-map cell: the same set-up and settled rule as the app's.
                let r = downhole_map::cell_summary(&c.params, duration, integrator, settle);
                pb.inc(1);
                r
            })
            .collect()
    });
    pb.finish_and_clear();

    let mut diverged = 0usize;
    for (cell, result) in mine.iter().zip(&results) {
        match result {
            Ok(_) | Err(RunError::Diverged { .. }) => {}
            Err(e) => return Err(CliError::Input(e.to_string())),
        }
        if result.is_err() {
            diverged += 1;
        }
        out.write_row(row(cell, result))?;
    }
    let image = match &args.png {
        Some(png) => {
            let states: Vec<CellState> = results
                .iter()
                .map(|r| r.as_ref().ok().map(|s| (s.lateral_state, s.torsional_state)))
                .collect();
            let bytes = map_png::encode(&map_png::render(&x, &y, &states))?;
            Some(AtomicFile::create("--png", png, &bytes)?)
        }
        None => None,
    };
    out.persist()?;
    if let Some(image) = image {
        image.persist()?;
    }
    if diverged > 0 {
        eprintln!(
            "warning: {diverged} of {} cells diverged; their rows have empty metrics and state '{DIVERGED}'",
            mine.len()
        );
    }
    Ok(())
}
