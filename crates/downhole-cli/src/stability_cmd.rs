//! `downhole stability`: the linear stability of steady drilling (MODEL.md section 7) at the
//! given parameters, as one JSON object on stdout: the critical speed `critical_rpm` below
//! which any disturbance grows into stick-slip, and the eigenvalues at the set point.

use crate::cli::StabilityArgs;
use crate::error::{CliError, CliResult};
use crate::run_cmd::run_case;
use downhole_model::{CriticalSpeed, DriveTuning, Params, critical_speed, drilling_stability};
use serde::Serialize;

/// One eigenvalue (1/s).
#[derive(Debug, Serialize)]
pub struct Eigenvalue {
    /// Real part: the growth (> 0) or decay (< 0) rate.
    pub re: f64,
    /// Imaginary part: the angular frequency (rad/s).
    pub im: f64,
}

/// The JSON object printed.
#[derive(Debug, Serialize)]
pub struct StabilityJson<'a> {
    /// The critical speed Ω_c (rpm), or `null` when none lies in 0.5–300 rpm.
    pub critical_rpm: Option<f64>,
    /// Why there is no critical speed (`stable at every speed`, `unstable up to 300 rpm`),
    /// or `null`.
    pub critical_note: Option<&'static str>,
    /// The set point (rpm).
    pub set_point_rpm: f64,
    /// Whether steady drilling at the set point survives small disturbances.
    pub stable_at_set_point: bool,
    /// Largest real part of the eigenvalues at the set point (1/s).
    pub growth_rate_per_s: f64,
    /// Steady bit speed (rpm); below the set point only with `ki = 0`.
    pub steady_bit_rpm: f64,
    /// Steady twist of the pipe (rad).
    pub steady_twist_rad: f64,
    /// The bit law's damping WOB r_b μ_b'(w) at the steady speed (N m s/rad; negative on the
    /// velocity-weakening branch).
    pub bit_damping: f64,
    /// Eigenvalues of the linearised chain at the set point.
    pub eigenvalues: Vec<Eigenvalue>,
    /// The top-drive tuning the gains match: `stiff`, `soft torque` or `custom`.
    pub drive: &'static str,
    /// The critical speed with the other tuning of the drive (stiff ↔ soft torque), for
    /// comparison (rpm or `null`).
    pub other_drive_critical_rpm: Option<f64>,
    /// Every parameter, by public name.
    pub params: &'a Params,
}

fn split(c: CriticalSpeed) -> (Option<f64>, Option<&'static str>) {
    match c {
        CriticalSpeed::Rpm(r) => (Some(r), None),
        CriticalSpeed::Never => (None, Some("stable at every speed from 0.5 rpm")),
        CriticalSpeed::AboveRange => (None, Some("unstable up to 300 rpm")),
    }
}

/// The JSON of the stability of `params`.
pub fn report(params: &Params) -> CliResult<String> {
    let lin = drilling_stability(params).ok_or_else(|| {
        CliError::Input(
            "there is no steady drilling at these parameters: the top drive has no gain \
             (kp = ki = 0) or cannot overcome the resisting torque"
                .into(),
        )
    })?;
    let (critical_rpm, critical_note) = split(critical_speed(params));
    let tuning = DriveTuning::of(params);
    let other = match tuning {
        Some(DriveTuning::Stiff) => Some(DriveTuning::SoftTorque),
        Some(DriveTuning::SoftTorque) => Some(DriveTuning::Stiff),
        None => None,
    };
    let other_drive_critical_rpm = other.and_then(|t| {
        let (kp, ki) = t.gains(params);
        critical_speed(&Params { kp, ki, ..*params }).rpm()
    });
    let to_rpm = 60.0 / std::f64::consts::TAU;
    let json = StabilityJson {
        critical_rpm,
        critical_note,
        set_point_rpm: params.rpm,
        stable_at_set_point: lin.stable,
        growth_rate_per_s: lin.growth_rate,
        steady_bit_rpm: lin.steady.bit_speed * to_rpm,
        steady_twist_rad: lin.steady.twist,
        bit_damping: lin.bit_damping,
        eigenvalues: lin.eigenvalues[..lin.order]
            .iter()
            .map(|z| Eigenvalue { re: z.re, im: z.im })
            .collect(),
        drive: tuning.map_or("custom", DriveTuning::label),
        other_drive_critical_rpm,
        params,
    };
    serde_json::to_string_pretty(&json)
        .map_err(|e| CliError::Io(format!("cannot format the report: {e}")))
}

/// Execute `downhole stability`.
pub fn execute(args: &StabilityArgs) -> CliResult<()> {
    let params = run_case(&args.sources, &args.operation)?.params;
    println!("{}", report(&params)?);
    Ok(())
}
