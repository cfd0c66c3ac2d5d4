//! The messages between the app and a map worker (see the crate docs for the format).

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use downhole_model::{LateralState, PARAM_SPECS, Params, TorsionalState};

use crate::cell::{CellOutcome, classify_cell};

/// What a worker posts once it can take jobs.
pub const READY: &str = "ready";

/// Number of leading numbers in a job before the parameter values.
const JOB_HEADER: usize = 4;

/// One cell to compute.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellJob {
    /// The map's generation when the job was sent (echoed in the reply).
    pub generation: u32,
    /// The cell's index in the map (echoed in the reply).
    pub cell: u32,
    /// Simulated time of the cell (s).
    pub cell_s: f64,
    /// Relative tolerance of the adaptive integrator.
    pub rtol: f64,
    /// The cell's full parameter set.
    pub params: Params,
}

impl CellJob {
    /// The job as the numbers of the `Float64Array` the app posts.
    pub fn encode(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(JOB_HEADER + PARAM_SPECS.len());
        v.extend([f64::from(self.generation), f64::from(self.cell), self.cell_s, self.rtol]);
        v.extend(self.params.values());
        v
    }

    /// The job from the posted numbers; the text says what is wrong with them.
    pub fn decode(msg: &[f64]) -> Result<Self, String> {
        if msg.len() != JOB_HEADER + PARAM_SPECS.len() {
            return Err(format!(
                "map job has {} numbers, expected {}",
                msg.len(),
                JOB_HEADER + PARAM_SPECS.len()
            ));
        }
        let index = |x: f64, what: &str| {
            if x.is_finite() && x >= 0.0 && x <= f64::from(u32::MAX) && (x as u32) as f64 == x {
                Ok(x as u32)
            } else {
                Err(format!("map job {what} = {x} is not an index"))
            }
        };
        let generation = index(msg[0], "generation")?;
        let cell = index(msg[1], "cell")?;
        let params = Params::from_values(&msg[JOB_HEADER..]).map_err(|e| e.to_string())?;
        Ok(Self { generation, cell, cell_s: msg[2], rtol: msg[3], params })
    }

    /// Compute the cell (an adaptive run of `cell_s`, classified over its second half).
    pub fn compute(&self) -> CellReply {
        let outcome = classify_cell(&self.params, self.cell_s, self.rtol);
        CellReply { generation: self.generation, cell: self.cell, outcome }
    }
}

/// A worker's answer to one [`CellJob`].
#[derive(Clone, Debug, PartialEq)]
pub struct CellReply {
    /// The job's generation.
    pub generation: u32,
    /// The job's cell index.
    pub cell: u32,
    /// The result.
    pub outcome: CellOutcome,
}

impl CellReply {
    /// The reply as the text the worker posts.
    pub fn encode(&self) -> String {
        match &self.outcome {
            Ok((lateral, torsional)) => format!(
                "ok {} {} {} {}",
                self.generation,
                self.cell,
                position(&LateralState::ALL, lateral),
                position(&TorsionalState::ALL, torsional)
            ),
            Err(msg) => format!("err {} {} {msg}", self.generation, self.cell),
        }
    }

    /// The reply from the posted text; `None` for anything else (e.g. [`READY`]).
    pub fn decode(text: &str) -> Option<Self> {
        let mut parts = text.splitn(4, ' ');
        let kind = parts.next()?;
        let generation = parts.next()?.parse().ok()?;
        let cell = parts.next()?.parse().ok()?;
        let rest = parts.next()?;
        let outcome = match kind {
            "ok" => {
                let (l, t) = rest.split_once(' ')?;
                let lateral = *LateralState::ALL.get(l.parse::<usize>().ok()?)?;
                let torsional = *TorsionalState::ALL.get(t.parse::<usize>().ok()?)?;
                Ok((lateral, torsional))
            }
            "err" => Err(rest.to_string()),
            _ => return None,
        };
        Some(Self { generation, cell, outcome })
    }
}

fn position<T: PartialEq>(all: &[T], x: &T) -> usize {
    all.iter().position(|a| a == x).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_job_round_trips_exactly() {
        let params = Params { rpm: 130.0, alpha_deg: 37.5, wob_kn: 1.0 / 7.0, ..Params::default() };
        let job = CellJob { generation: 7, cell: 322, cell_s: 20.0, rtol: 1e-6, params };
        assert_eq!(CellJob::decode(&job.encode()), Ok(job));
    }

    #[test]
    fn a_malformed_job_is_refused_with_a_reason() {
        let job =
            CellJob { generation: 1, cell: 2, cell_s: 4.0, rtol: 1e-6, params: Params::default() };
        let mut v = job.encode();
        assert!(CellJob::decode(&v[..5]).unwrap_err().contains("expected"));
        v[1] = 2.5;
        assert!(CellJob::decode(&v).unwrap_err().contains("cell = 2.5"));
        v[1] = 2.0;
        let rpm = JOB_HEADER + PARAM_SPECS.iter().position(|s| s.name == "rpm").unwrap();
        v[rpm] = 1e9;
        assert!(CellJob::decode(&v).unwrap_err().contains("'rpm'"));
    }

    #[test]
    fn replies_round_trip_for_every_state_and_for_errors() {
        for lateral in LateralState::ALL {
            for torsional in TorsionalState::ALL {
                let r = CellReply { generation: 3, cell: 9, outcome: Ok((lateral, torsional)) };
                assert_eq!(CellReply::decode(&r.encode()), Some(r));
            }
        }
        let r = CellReply {
            generation: 3,
            cell: 9,
            outcome: Err("state not finite at t = 1 s".into()),
        };
        assert_eq!(CellReply::decode(&r.encode()), Some(r));
        assert_eq!(CellReply::decode(READY), None);
        assert_eq!(CellReply::decode("ok 1 2 99 0"), None);
    }
}
