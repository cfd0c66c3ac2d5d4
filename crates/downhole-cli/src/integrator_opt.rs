//! `--integrator rk4|adaptive|bdf` and `--rtol R`, shared by `run` and `sweep`.

use crate::cli::IntegratorChoice;
use crate::error::{CliError, CliResult};
use downhole_model::Integrator;

/// The integrator chosen by `--integrator` (or `default` when absent) and `--rtol`.
///
/// `--rtol` must be a number in [`Integrator::RTOL_RANGE`] and is only accepted with the
/// adaptive and BDF integrators.
pub fn choose(
    choice: Option<IntegratorChoice>,
    rtol: Option<&str>,
    default: IntegratorChoice,
) -> CliResult<Integrator> {
    let (lo, hi) = Integrator::RTOL_RANGE;
    let rtol = match rtol {
        None => None,
        Some(text) => {
            let bad = |v: &str| {
                CliError::Input(format!(
                    "--rtol = {v} is outside the allowed range {lo:e} to {hi:e} (a relative \
                     tolerance of the adaptive and BDF integrators)"
                ))
            };
            let v: f64 = text.trim().parse().map_err(|_| bad(&format!("'{text}'")))?;
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(bad(text.trim()));
            }
            Some((v, text.trim()))
        }
    };
    match choice.unwrap_or(default) {
        IntegratorChoice::Rk4 => match rtol {
            Some((_, v)) => Err(CliError::Input(format!(
                "--rtol = {v} is only used by --integrator adaptive or bdf, and the integrator \
                 is rk4 (allowed: --integrator adaptive|bdf --rtol {lo:e}..{hi:e})"
            ))),
            None => Ok(Integrator::Rk4),
        },
        IntegratorChoice::Adaptive => {
            Ok(Integrator::Adaptive { rtol: rtol.map_or(Integrator::DEFAULT_RTOL, |r| r.0) })
        }
        IntegratorChoice::Bdf => {
            Ok(Integrator::Bdf { rtol: rtol.map_or(Integrator::DEFAULT_RTOL, |r| r.0) })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use IntegratorChoice::{Adaptive, Bdf, Rk4};

    #[test]
    fn defaults_and_choices() {
        assert_eq!(choose(None, None, Rk4).unwrap(), Integrator::Rk4);
        assert_eq!(choose(None, None, Adaptive).unwrap(), Integrator::Adaptive { rtol: 1e-6 });
        assert_eq!(choose(Some(Rk4), None, Adaptive).unwrap(), Integrator::Rk4);
        assert_eq!(
            choose(Some(Adaptive), Some("1e-8"), Rk4).unwrap(),
            Integrator::Adaptive { rtol: 1e-8 }
        );
        assert_eq!(
            choose(None, Some("1e-2"), Adaptive).unwrap(),
            Integrator::Adaptive { rtol: 1e-2 }
        );
        assert_eq!(
            choose(None, Some("1e-10"), Adaptive).unwrap(),
            Integrator::Adaptive { rtol: 1e-10 }
        );
        assert_eq!(choose(Some(Bdf), None, Rk4).unwrap(), Integrator::Bdf { rtol: 1e-6 });
        assert_eq!(choose(Some(Bdf), Some("1e-9"), Rk4).unwrap(), Integrator::Bdf { rtol: 1e-9 });
    }

    #[test]
    fn bad_rtol() {
        for (bad, choice) in ["0", "1e-11", "0.1", "-1e-6", "nan", "inf", "fast", ""]
            .into_iter()
            .flat_map(|b| [(b, Adaptive), (b, Bdf)])
        {
            let e = choose(Some(choice), Some(bad), Rk4).unwrap_err();
            assert_eq!(e.exit_code(), 2);
            let text = e.to_string();
            assert!(text.contains("--rtol") && text.contains("1e-10 to 1e-2"), "{bad}: {text}");
            assert!(!text.contains('\n'));
        }
        // A tolerance with the fixed-step integrator is a mistake, not silently ignored.
        let e = choose(Some(Rk4), Some("1e-6"), Adaptive).unwrap_err();
        assert!(e.to_string().contains("rk4"), "{e}");
        let e = choose(None, Some("1e-6"), Rk4).unwrap_err();
        assert!(e.to_string().contains("--integrator adaptive"), "{e}");
    }
}
