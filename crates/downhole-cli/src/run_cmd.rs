//! `downhole run`: integrate one scenario, write its time series, optionally print a JSON
//! summary.

use crate::cli::{IntegratorChoice, Operation, ParamSources, RunArgs, StartChoice};
use crate::error::{CliError, CliResult};
use crate::integrator_opt::choose;
use crate::output::{AtomicCsv, check_dest};
use crate::scenario::{Case, assemble_case, finish};
use downhole_model::{
    BatchRun, Integrator, Metrics, MotionPhase, Params, RunError, RunSummary, Start, Well,
    torsional_period_s,
};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};
use std::time::{Duration, Instant};

/// The CSV header of `downhole run`, in SI units: the model's trace columns.
pub const RUN_HEADER: [&str; 16] = downhole_model::TRACE_COLUMNS;

/// Largest accepted `--duration` (s), the model's own limit.
pub const MAX_DURATION_S: f64 = 1e6;

/// Check a `--duration` value: finite, at least one step, at most [`MAX_DURATION_S`].
pub fn check_duration(duration: f64, dt: f64) -> CliResult<()> {
    if !(duration.is_finite() && duration >= dt && duration <= MAX_DURATION_S) {
        return Err(CliError::Input(format!(
            "--duration = {duration} is outside the allowed range {dt} (one step dt) to {MAX_DURATION_S} s"
        )));
    }
    Ok(())
}

/// Shares of the whole run spent in each motion phase, serialised as an object keyed by
/// [`MotionPhase::as_str`].
#[derive(Debug, Clone, Copy)]
pub struct PhaseFractions(pub [f64; MotionPhase::COUNT]);

impl PhaseFractions {
    /// Fractions from the summary's phase counts (all zero when nothing was counted).
    pub fn from_counts(counts: &[u64; MotionPhase::COUNT]) -> Self {
        let total: u64 = counts.iter().sum();
        let mut f = [0.0; MotionPhase::COUNT];
        if total > 0 {
            for (fi, &c) in f.iter_mut().zip(counts) {
                *fi = c as f64 / total as f64;
            }
        }
        Self(f)
    }
}

impl Serialize for PhaseFractions {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(MotionPhase::ALL.len()))?;
        for phase in MotionPhase::ALL {
            map.serialize_entry(phase.as_str(), &self.0[phase.index()])?;
        }
        map.end()
    }
}

/// The JSON object printed by `--summary`.
#[derive(Debug, Serialize)]
pub struct SummaryJson<'a> {
    /// Second-half metrics, flattened to top-level keys with their MODEL.md names.
    #[serde(flatten)]
    pub metrics: &'a Metrics,
    /// Lateral state label, as MODEL.md spells it.
    pub lateral_state: &'static str,
    /// Torsional state label, as MODEL.md spells it.
    pub torsional_state: &'static str,
    /// Steps integrated.
    pub steps: u64,
    /// Simulated duration (s): `--duration`, or less when the run settled.
    pub duration_s: f64,
    /// When the run stopped settled (`--settle on`), the time it stopped (s); `null` for a
    /// run to full length.
    pub settled_at_s: Option<f64>,
    /// Integration speed: steps over the wall-clock time of the run, CSV writing excluded.
    pub steps_per_second: f64,
    /// The integrator: `rk4`, `adaptive` or `bdf`.
    pub integrator: &'static str,
    /// Where the run started: `rest` or `steady` (steady drilling).
    pub start: &'static str,
    /// Relative tolerance of the adaptive integrator (`null` for RK4).
    pub rtol: Option<f64>,
    /// Right-hand-side evaluations of the whole run (4 per RK4 step).
    pub rhs_evaluations: u64,
    /// Integrator steps accepted (equal to `steps` for RK4).
    pub accepted_steps: u64,
    /// Adaptive step attempts rejected by the error control (0 for RK4).
    pub rejected_steps: u64,
    /// Share of the run in each instantaneous motion phase.
    pub phase_fractions: PhaseFractions,
    /// Largest penetration into the wall over the run (m).
    pub max_penetration: f64,
    /// Every parameter, by public name.
    pub params: &'a Params,
    /// The well the string's `k_tors` and `j_bha` were derived from (`null` when the string
    /// was given by its parameters).
    pub well: Option<Well>,
    /// The string's first torsional period with the top drive held, `2π √(j_bha / k_tors)`
    /// (s): stick-slip's swing.
    pub torsional_period_s: f64,
}

impl<'a> SummaryJson<'a> {
    /// Build the summary of a finished run.
    pub fn new(
        summary: &'a RunSummary,
        case: &'a Case,
        integrator: Integrator,
        start: Start,
        elapsed: Duration,
    ) -> Self {
        let secs = elapsed.as_secs_f64();
        Self {
            metrics: &summary.metrics,
            lateral_state: summary.lateral_state.as_str(),
            torsional_state: summary.torsional_state.as_str(),
            steps: summary.steps,
            duration_s: summary.duration_s,
            settled_at_s: summary.settled.map(|st| st.t),
            steps_per_second: if secs > 0.0 { summary.steps as f64 / secs } else { 0.0 },
            integrator: integrator.name(),
            start: start.name(),
            rtol: integrator.rtol(),
            rhs_evaluations: summary.rhs_evaluations,
            accepted_steps: summary.accepted_steps,
            rejected_steps: summary.rejected_steps,
            phase_fractions: PhaseFractions::from_counts(&summary.phase_counts),
            max_penetration: summary.max_penetration,
            params: &case.params,
            well: case.well,
            torsional_period_s: torsional_period_s(&case.params),
        }
    }
}

/// Assemble the case of `downhole run` and `downhole stability` (precedence: defaults <
/// preset < scenario < --set < shorthands) and check its parameters.
pub fn run_case(sources: &ParamSources, operation: &Operation) -> CliResult<Case> {
    let mut shorthands = Vec::new();
    for (flag, name, value) in [
        ("--alpha", "alpha_deg", &operation.alpha),
        ("--rpm", "rpm", &operation.rpm),
        ("--wob", "wob_kn", &operation.wob),
    ] {
        if let Some(v) = value {
            shorthands.push((flag, name, v.as_str()));
        }
    }
    let case = assemble_case(sources, &shorthands)?;
    Ok(Case { params: finish(case.params)?, ..case })
}

/// Execute `downhole run`: the CSV, and the summary on standard output with `--summary`.
pub fn execute(args: &RunArgs) -> CliResult<()> {
    if let Some(json) = run(args)? {
        println!("{json}");
    }
    Ok(())
}

/// Run `downhole run`: write the CSV; return the summary's JSON text when `--summary` asks
/// for it.
pub fn run(args: &RunArgs) -> CliResult<Option<String>> {
    let integrator = choose(args.integrator, args.rtol.as_deref(), IntegratorChoice::Rk4)?;
    let case = run_case(&args.sources, &args.operation)?;
    let params = case.params;
    let start = match args.start {
        StartChoice::Rest => Start::Rest,
        StartChoice::Steady => Start::SteadyDrilling,
    };
    let start_state =
        start.state(&params).map_err(|e| CliError::Input(format!("--start steady: {e}")))?;
    check_duration(args.duration, params.dt)?;
    if args.every == 0 {
        return Err(CliError::Input(
            "--every = 0 is outside the allowed range 1 or more steps".into(),
        ));
    }
    let run = BatchRun::with_start(&params, args.duration, args.every, integrator, start_state)
        .map_err(|e| CliError::Input(e.to_string()))?
        .with_settle(args.settle.is_on());
    check_dest(&args.out)?;
    let mut out = AtomicCsv::create(&args.out, &RUN_HEADER)?;
    let mut write_err: Option<CliError> = None;
    let mut in_callback = Duration::ZERO;
    let clock = Instant::now();
    let result = run.finish(|s| {
        let t0 = Instant::now();
        if write_err.is_none()
            && let Err(e) = out.write_numbers(&s.trace_row())
        {
            write_err = Some(e);
        }
        in_callback += t0.elapsed();
    });
    let elapsed = clock.elapsed().saturating_sub(in_callback);
    if let Some(e) = write_err {
        return Err(e);
    }
    match result {
        Ok(summary) => {
            out.persist()?;
            if !args.summary {
                return Ok(None);
            }
            let json = serde_json::to_string_pretty(&SummaryJson::new(
                &summary, &case, integrator, start, elapsed,
            ))
            .map_err(|e| CliError::Io(format!("cannot format the summary: {e}")))?;
            Ok(Some(json))
        }
        Err(RunError::Diverged { t, reason }) => {
            let rows = out.rows();
            let dest = out.persist()?;
            Err(CliError::Diverged(format!(
                "integration diverged at t = {t:.4} s: {reason}; the {rows} rows before it were written to '{}'",
                dest.display()
            )))
        }
        Err(e) => Err(CliError::Input(e.to_string())),
    }
}
