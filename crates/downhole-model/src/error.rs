//! Why a run could not start or stopped early.

use crate::params::ParamError;
use core::fmt;

/// Why a run stopped early.
#[derive(Clone, Debug, PartialEq)]
pub enum RunError {
    /// The parameters are invalid; nothing was integrated.
    Param(ParamError),
    /// The duration or output interval is unusable.
    BadOptions(&'static str),
    /// The integration failed at time `t`.
    Diverged {
        /// Simulated time of the failure (s).
        t: f64,
        /// What went wrong and the likely cause.
        reason: &'static str,
    },
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Param(e) => e.fmt(f),
            Self::BadOptions(why) => f.write_str(why),
            Self::Diverged { t, reason } => {
                write!(f, "integration failed at t = {t:.4} s: {reason}")
            }
        }
    }
}

impl core::error::Error for RunError {}

impl From<ParamError> for RunError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}
