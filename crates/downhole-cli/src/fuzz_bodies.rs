//! The bodies of the fuzz targets in `fuzz/` (cargo fuzz, nightly), kept here so that the
//! stable test suite runs the very same checks over the saved crash inputs in
//! `fuzz/regressions/` and over random inputs (proptest). Each body panics only when it finds
//! a bug: a parser or loader that panics, or an accepted input that breaks an invariant.
//!
//! The targets for the app's URL query and saved settings have their bodies beside the app's
//! parsers (`downhole_settings::fuzz_bodies`).

use crate::cli::ParamSources;
use crate::error::CliError;
use crate::scenario::{assemble, finish, parse_json, parse_toml};
use downhole_model::{BatchRun, Integrator, PARAM_SPECS, Params, RunError};
use std::io::Write;
use std::path::PathBuf;

/// Scratch files the scenario fuzz body writes its input to (one pair per thread, reused), in
/// memory (`/dev/shm`) where there is such a file system: rewriting a file on a disk file
/// system costs milliseconds (ext4 flushes a truncated file on close), which would make the
/// fuzzer ten times slower.
fn scratch_paths() -> (PathBuf, PathBuf) {
    thread_local! {
        static DIR: tempfile::TempDir = {
            let shm = std::path::Path::new("/dev/shm");
            let dir = if shm.is_dir() { tempfile::tempdir_in(shm) } else { tempfile::tempdir() };
            dir.unwrap_or_else(|e| panic!("scratch dir: {e}"))
        };
    }
    DIR.with(|d| (d.path().join("fuzz.toml"), d.path().join("fuzz.json")))
}

/// Write `data` to `path` (truncating).
fn write_scratch(path: &std::path::Path, data: &[u8]) {
    let mut f = std::fs::File::create(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    f.write_all(data).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

/// An error of the scenario loader must name its cause: one line, saying where the input came
/// from (the scenario file) or which combination of parameters is invalid.
fn check_input_error(e: &CliError, input: &str) {
    let text = e.to_string();
    assert_eq!(e.exit_code(), 2, "{input}: a bad scenario is bad input: {text}");
    assert!(!text.contains('\n'), "{input}: error on more than one line: {text:?}");
    assert!(
        text.contains("scenario file '") || text.starts_with("invalid parameter combination: "),
        "{input}: error does not say where it comes from: {text:?}"
    );
}

/// Scenario files (TOML and JSON): the real loader (`scenario::assemble` with a scenario
/// file, then `scenario::finish`, as `downhole run --scenario FILE` does) never panics on any
/// bytes; what it accepts validates and holds only in-range values; what it rejects is a
/// one-line input error that says where it comes from. The parsers alone, on the input read
/// as (lossy) UTF-8, accept only known parameters and well keys in range, and applying what
/// they accept either validates or is rejected naming a parameter.
pub fn scenario_text(data: &[u8]) {
    let (toml_path, json_path) = scratch_paths();
    for path in [toml_path, json_path] {
        write_scratch(&path, data);
        let sources = ParamSources { scenario: Some(path.clone()), ..ParamSources::default() };
        match assemble(&sources, &[]).and_then(finish) {
            Ok(p) => {
                assert!(p.validate().is_ok(), "{}: accepted and invalid", path.display());
                for s in PARAM_SPECS {
                    assert!(s.check(s.get(&p)).is_ok(), "{} = {} accepted", s.name, s.get(&p));
                }
            }
            Err(e) => check_input_error(&e, &path.display().to_string()),
        }
    }
    let text = String::from_utf8_lossy(data);
    for parsed in [parse_toml(&text, "fuzz.toml"), parse_json(&text, "fuzz.json")] {
        let Ok(scenario) = parsed else { continue };
        let mut p = scenario.preset.map_or_else(Params::default, |pr| pr.params());
        for &(name, value) in &scenario.values {
            let spec =
                downhole_model::spec(name).unwrap_or_else(|| panic!("unknown {name} accepted"));
            assert!(spec.check(value).is_ok(), "{name} = {value} accepted out of range");
            p.set_unchecked_relations(name, value).unwrap_or_else(|e| panic!("{e}"));
        }
        for &(name, value) in &scenario.well {
            let spec = downhole_model::well_spec(name)
                .unwrap_or_else(|| panic!("unknown well key {name} accepted"));
            assert!(spec.check(value).is_ok(), "well {name} = {value} accepted out of range");
        }
        if let Ok(valid) = finish(p) {
            assert!(valid.validate().is_ok());
        }
    }
}

/// Steps of `dt` each fuzzed RK4 run covers.
pub const FUZZ_RUN_STEPS: u64 = 2000;

/// Longest simulated time of a fuzzed run with an error-controlled integrator (s): their cost
/// grows with the simulated time, not with dt.
pub const FUZZ_ADAPTIVE_MAX_S: f64 = 0.2;

/// Steps of `dt` a fuzzed run with `integrator` covers: [`FUZZ_RUN_STEPS`], or fewer for the
/// error-controlled integrators so that they simulate at most [`FUZZ_ADAPTIVE_MAX_S`].
pub fn fuzz_run_steps(integrator: Integrator, dt: f64) -> u64 {
    match integrator {
        Integrator::Rk4 => FUZZ_RUN_STEPS,
        _ => FUZZ_RUN_STEPS.min(((FUZZ_ADAPTIVE_MAX_S / dt).round() as u64).max(1)),
    }
}

/// The parameter set and integrator encoded by fuzz bytes: 8 bytes per parameter of
/// [`PARAM_SPECS`] (in order, mapped into its range linearly, or logarithmically for ranges
/// spanning decades; missing bytes leave the default), then one byte choosing the integrator
/// (RK4, Dormand–Prince or BDF; missing: RK4) and one choosing the relative tolerance of the
/// last two (1e-8 to 1e-3, logarithmically; missing: 1e-6).
pub fn decode_run(data: &[u8]) -> (Params, Integrator) {
    let mut p = Params::default();
    for (i, spec) in PARAM_SPECS.iter().enumerate() {
        let Some(chunk) = data.get(8 * i..8 * i + 8) else { break };
        let mut b = [0u8; 8];
        b.copy_from_slice(chunk);
        let u = (u64::from_le_bytes(b) >> 11) as f64 / (1u64 << 53) as f64;
        let v = if spec.min > 0.0 && spec.max / spec.min > 100.0 {
            spec.min * (spec.max / spec.min).powf(u)
        } else {
            spec.min + u * (spec.max - spec.min)
        };
        spec.write_unchecked(&mut p, v.clamp(spec.min, spec.max));
    }
    let tail = data.get(8 * PARAM_SPECS.len()..).unwrap_or(&[]);
    let rtol = tail.get(1).map_or(1e-6, |&b| 10f64.powf(-8.0 + 5.0 * f64::from(b) / 255.0));
    let integrator = match tail.first().map(|b| b % 3) {
        Some(1) => Integrator::Adaptive { rtol },
        Some(2) => Integrator::Bdf { rtol },
        _ => Integrator::Rk4,
    };
    (p, integrator)
}

/// Random parameter sets and integrators ([`decode_run`]). A set that does not validate must
/// be rejected before anything is integrated. A set that validates is run as a batch run of
/// [`fuzz_run_steps`] steps of dt with the chosen integrator (RK4, Dormand–Prince or BDF),
/// one row every 1 ms metrics interval (see [`integrate_params_every`]).
pub fn integrate_params(data: &[u8]) {
    let (p, _) = decode_run(data);
    integrate_params_every(data, metrics_interval_steps(p.dt));
}

/// Steps of `dt` between two samples a batch run health-checks (its 1 ms metrics interval).
pub fn metrics_interval_steps(dt: f64) -> u64 {
    ((downhole_model::METRICS_INTERVAL_S / dt).round() as u64).max(1)
}

/// [`integrate_params`] with one row every `every` steps. Either the run finishes, every row
/// finite, never pulled by the wall, and the collar never deeper in the wall than the
/// clearance; or it stops with a divergence that names its cause, at a time inside the run,
/// after finite rows only.
///
/// Known gap (not fixed here): a batch run health-checks only its metrics samples, so with
/// `every` not a multiple of [`metrics_interval_steps`] a non-finite row can be handed out
/// before the divergence is reported (`fuzz/known-bugs/`, test
/// `rows_before_a_divergence_are_finite_at_any_output_interval`, ignored until fixed).
pub fn integrate_params_every(data: &[u8], every: u64) {
    let (p, integrator) = decode_run(data);
    let steps = fuzz_run_steps(integrator, p.dt);
    let duration = steps as f64 * p.dt;
    let mut rows = 0u64;
    let setup = BatchRun::new(&p, duration, every, integrator);
    let valid = p.validate();
    let run = match (setup, valid) {
        (Ok(run), Ok(())) => run,
        (Err(RunError::Param(e)), Err(v)) => {
            assert_eq!(e, v, "the run reports the validation error");
            return;
        }
        (setup, valid) => panic!("setup {setup:?} disagrees with validation {valid:?}"),
    };
    let clearance = downhole_model::Model::new(&p).derived.clearance;
    let mut deepest = f64::NEG_INFINITY;
    let mut on_row = |s: &downhole_model::Sample| {
        rows += 1;
        assert!(s.state.is_finite(), "{integrator:?}: non-finite row {s:?}");
        assert!(s.normal_force >= 0.0, "{integrator:?}: the wall pulls: {s:?}");
        deepest = deepest.max(s.penetration);
    };
    match run.finish(&mut on_row) {
        Ok(summary) => {
            assert_eq!(summary.steps, steps);
            assert!(
                summary.max_penetration <= clearance && deepest <= clearance,
                "{integrator:?}: finished {} mm deep in a {} mm clearance (rows: {} mm)",
                summary.max_penetration * 1e3,
                clearance * 1e3,
                deepest * 1e3
            );
            assert_eq!(rows, steps / every + 1, "one row at t = 0 and every {every} steps");
        }
        Err(RunError::Diverged { t, reason }) => {
            assert!(t > 0.0 && t <= duration * (1.0 + 1e-12), "{integrator:?}: diverged at {t}");
            assert!(reason.len() > 20, "{integrator:?}: a divergence must name its cause");
        }
        Err(e) => panic!("{integrator:?}: a valid run failed without diverging: {e}"),
    }
}
