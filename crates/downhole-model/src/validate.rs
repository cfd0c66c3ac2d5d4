//! Validation of a parameter set: each value against its range ([`crate::PARAM_SPECS`]), the
//! relations between parameters, and the step size against the fastest mode of the model
//! ([`crate::step_limit`]). Apart from the plain table in `params.rs` because the step limit
//! needs the derived quantities, which need the table.

use crate::params::{NameBuf, PARAM_SPECS, ParamError, Params, spec};
use crate::step_limit::step_limit;

impl Params {
    /// Set a parameter by public name after checking its range and its relations with the
    /// other parameters. On error `self` is unchanged.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let s = spec(name).ok_or(ParamError::Unknown { name: NameBuf::new(name) })?;
        s.check(value)?;
        let mut next = *self;
        (s.set)(&mut next, value);
        next.check_relations(Some(s.name))?;
        check_step(&next)?;
        *self = next;
        Ok(())
    }

    /// Check every parameter against its range, every relation between parameters, and the
    /// step size against the fastest mode of the model ([`crate::step_limit`]).
    pub fn validate(&self) -> Result<(), ParamError> {
        for s in PARAM_SPECS {
            s.check(s.get(self))?;
        }
        self.check_relations(None)?;
        check_step(self)
    }
}

/// `dt` of `p` against the largest stable step of its fastest mode.
fn check_step(p: &Params) -> Result<(), ParamError> {
    let limit = step_limit(p);
    if p.dt > limit.dt_max {
        return Err(ParamError::StepTooLarge {
            dt: p.dt,
            dt_max: limit.dt_max,
            cause: limit.cause,
        });
    }
    Ok(())
}
