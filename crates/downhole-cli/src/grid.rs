//! Sweep axes: `NAME=START:END:STEP`, inclusive of both ends.
//!
//! The values follow [`downhole_model::inclusive_values`] (the app's regime map uses the same
//! rule): `0:90:10` gives the ten values 0, 10, …, 90 and `0:0.3:0.1` gives four, whatever the
//! float rounding.

use crate::error::{CliError, CliResult};
use crate::scenario::{lookup, range_text};
use downhole_model::{ParamSpec, Params, inclusive_values};

/// Largest number of values on one axis.
pub const MAX_AXIS_VALUES: usize = 10_000;

/// Largest number of cells in one sweep (and of shards of it).
pub const MAX_CELLS: usize = 1_000_000;

/// One parsed sweep axis.
#[derive(Debug, Clone)]
pub struct Axis {
    /// The swept parameter.
    pub spec: &'static ParamSpec,
    /// Its values, ascending.
    pub values: Vec<f64>,
}

/// Parse `NAME=START:END:STEP` given to `flag` (`--x` or `--y`); every value is checked
/// against the parameter's range.
pub fn parse_axis(flag: &str, text: &str) -> CliResult<Axis> {
    let context = format!("{flag} {text}");
    let malformed = |why: &str| {
        CliError::Input(format!(
            "{context}: {why} (expected NAME=START:END:STEP, e.g. alpha_deg=0:90:10)"
        ))
    };
    let Some((name, range)) = text.split_once('=') else {
        return Err(malformed("missing '='"));
    };
    let spec = lookup(name.trim(), &context)?;
    let malformed = |why: &str| {
        malformed(&format!("{why}; parameter '{}' allows {}", spec.name, range_text(spec)))
    };
    let parts: Vec<&str> = range.split(':').collect();
    let [start, end, step] = parts.as_slice() else {
        return Err(malformed(&format!("'{range}' has {} part(s), not 3", parts.len())));
    };
    let number = |what: &str, t: &str| -> CliResult<f64> {
        let v: f64 =
            t.trim().parse().map_err(|_| malformed(&format!("{what} '{t}' is not a number")))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(CliError::Input(format!(
                "{context}: {what} of parameter '{}' = {v} is not finite (allowed range {})",
                spec.name,
                range_text(spec)
            )))
        }
    };
    let (start, end, step) = (number("start", start)?, number("end", end)?, number("step", step)?);
    if step <= 0.0 {
        return Err(CliError::Input(format!(
            "{context}: step of parameter '{}' = {step} must be positive (allowed range {})",
            spec.name,
            range_text(spec)
        )));
    }
    if end < start {
        return Err(CliError::Input(format!(
            "{context}: end {end} of parameter '{}' is below its start {start} (allowed range {})",
            spec.name,
            range_text(spec)
        )));
    }
    let n = (end - start) / step;
    if n.is_nan() || n >= MAX_AXIS_VALUES as f64 {
        return Err(CliError::Input(format!(
            "{context}: parameter '{}' would take more than {MAX_AXIS_VALUES} values; use a larger step",
            spec.name
        )));
    }
    let values: Vec<f64> = inclusive_values(start, end, step).collect();
    for &v in &values {
        spec.check(v).map_err(|e| CliError::Input(format!("{context}: {e}")))?;
    }
    Ok(Axis { spec, values })
}

/// The two axes of one of the app's regime maps ([`downhole_map::MapSpec`]): `--map NAME`
/// (`alpha_rpm`, `wob_rpm`, `stick_slip_whirl`) at `--resolution` (`coarse`, `standard`,
/// `fine`; default standard), and `base` with the parameters that map sets itself (the
/// named map `stick_slip_whirl`: vertical, mud swirl 0.5). The error names the flag, the
/// value and what is allowed.
pub fn map_axes(map: &str, resolution: Option<&str>, base: &mut Params) -> CliResult<(Axis, Axis)> {
    let spec = downhole_map::MapSpec::from_names(resolution, None, Some(map))
        .map_err(|e| CliError::Input(format!("--map/--resolution: {e}")))?;
    *base = spec.base(base).map_err(|e| CliError::Input(format!("--map {map}: {e}")))?;
    let (x, y) = spec.grid();
    let axis = |a: downhole_map::Axis| -> CliResult<Axis> {
        let spec = lookup(a.name, "--map")?;
        Ok(Axis { spec, values: a.values })
    };
    Ok((axis(x)?, axis(y)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn inclusive_counts() {
        assert_eq!(parse_axis("--x", "alpha_deg=0:90:10").unwrap().values.len(), 10);
        assert_eq!(parse_axis("--x", "alpha_deg=0:90:90").unwrap().values, vec![0.0, 90.0]);
        assert_eq!(parse_axis("--y", "rpm=60:60:10").unwrap().values, vec![60.0]);
        let a = parse_axis("--x", "mu_s=0:0.3:0.1").unwrap();
        assert_eq!(a.values.len(), 4);
        // 0:90:0.1 ends exactly on 90 although 900 * 0.1 rounds above it.
        let a = parse_axis("--x", "alpha_deg=0:90:0.1").unwrap();
        assert_eq!(a.values.len(), 901);
        assert_eq!(a.values.last(), Some(&90.0));
    }

    #[test]
    fn malformed_axes_are_rejected() {
        for bad in [
            "alpha_deg=0:90",
            "alpha_deg",
            "alpha_deg=0:90:0",
            "alpha_deg=0:90:-10",
            "alpha_deg=90:0:10",
            "alpha_deg=0:100:10",
            "alpha_deg=a:90:10",
            "alpha_deg=0:inf:10",
            "bogus=0:1:1",
            "alpha_deg=0:90:1e-9",
        ] {
            let e = parse_axis("--x", bad).unwrap_err();
            assert_eq!(e.exit_code(), 2);
            assert!(!e.to_string().contains('\n'), "{bad}: {e}");
        }
    }

    proptest! {
        #[test]
        fn count_matches_values_within_range(start in 0.0f64..100.0, len in 0.0f64..100.0, step in 0.01f64..50.0) {
            let end = start + len;
            let n = downhole_model::inclusive_count(start, end, step);
            prop_assert!(n >= 1);
            // The last value is at most END (+ float noise) and the next would pass END.
            prop_assert!(start + (n - 1) as f64 * step <= end + 1e-6 * step);
            prop_assert!(start + n as f64 * step > end);
        }
    }
}
