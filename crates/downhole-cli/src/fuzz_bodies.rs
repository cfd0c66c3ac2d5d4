//! The bodies of the fuzz targets in `fuzz/` (cargo fuzz, nightly), kept here so that the
//! stable test suite runs the very same checks over the saved crash inputs in
//! `fuzz/regressions/` and over random inputs (proptest). Each body panics only when it finds
//! a bug: a parser that panics, or an accepted input that breaks an invariant.

use crate::scenario::{finish, parse_json, parse_toml};
use downhole_model::{PARAM_SPECS, Params, Simulation, health_check};

/// Scenario text (TOML and JSON): parsing never panics; an accepted scenario holds only
/// in-range values of known parameters, and applying it either validates or is rejected with
/// an error naming a parameter.
pub fn scenario_text(data: &[u8]) {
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
        if let Ok(valid) = finish(p) {
            assert!(valid.validate().is_ok());
        }
    }
}

/// Random parameter sets: bytes pick every parameter inside its range (8 bytes each, mapped
/// linearly, or logarithmically for ranges spanning decades). A set that validates is
/// integrated for 2 000 steps; the state must stay finite or the health check must catch it,
/// and the normal force is never negative. A set that does not validate must never reach the
/// integrator.
pub fn integrate_params(data: &[u8]) {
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
    let Ok(mut sim) = Simulation::new(p) else { return };
    let clearance = sim.model().derived.clearance;
    for _ in 0..200 {
        if sim.step_n(10).is_err() {
            return; // a step error names its cause, like the health check
        }
        let s = sim.sample();
        assert!(s.normal_force >= 0.0 || s.normal_force.is_nan());
        if health_check(&s, clearance).is_err() {
            return; // caught and explained: what the front ends report
        }
        assert!(s.state.is_finite(), "non-finite state passed the health check");
    }
}
