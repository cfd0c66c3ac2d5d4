//! The messages between the app and a map worker (see the crate docs for the format).

use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;

use downhole_model::{LateralState, PARAM_SPECS, Params, TorsionalState};

use crate::cell::{CellOutcome, CellStates, classify_cell};

/// What a worker posts once it can take jobs.
pub const READY: &str = "ready";

/// Number of leading numbers in a job before the parameter values.
const JOB_HEADER: usize = 5;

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
    /// Stop the cell once its motion has settled.
    pub settle: bool,
    /// The cell's full parameter set.
    pub params: Params,
}

impl CellJob {
    /// The job as the numbers of the `Float64Array` the app posts.
    pub fn encode(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(JOB_HEADER + PARAM_SPECS.len());
        v.extend([
            f64::from(self.generation),
            f64::from(self.cell),
            self.cell_s,
            self.rtol,
            f64::from(u8::from(self.settle)),
        ]);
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
        let settle = match msg[4] {
            0.0 => false,
            1.0 => true,
            x => return Err(format!("map job settle = {x} is not one of 0 (off), 1 (on)")),
        };
        let params = Params::from_values(&msg[JOB_HEADER..]).map_err(|e| e.to_string())?;
        Ok(Self { generation, cell, cell_s: msg[2], rtol: msg[3], settle, params })
    }

    /// Compute the cell (an adaptive run of `cell_s`, classified over its second half,
    /// stopped once settled when [`CellJob::settle`]).
    pub fn compute(&self) -> CellReply {
        let outcome = classify_cell(&self.params, self.cell_s, self.rtol, self.settle);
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
            Ok(c) => {
                let settled = c.settled_s.map_or_else(|| "-".to_string(), |t| format!("{t}"));
                format!(
                    "ok {} {} {} {} {settled}",
                    self.generation,
                    self.cell,
                    position(&LateralState::ALL, &c.lateral),
                    position(&TorsionalState::ALL, &c.torsional)
                )
            }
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
                let mut fields = rest.split(' ');
                let lateral = *LateralState::ALL.get(fields.next()?.parse::<usize>().ok()?)?;
                let torsional = *TorsionalState::ALL.get(fields.next()?.parse::<usize>().ok()?)?;
                let settled_s = match fields.next()? {
                    "-" => None,
                    t => Some(t.parse::<f64>().ok().filter(|t| t.is_finite())?),
                };
                if fields.next().is_some() {
                    return None;
                }
                Ok(CellStates { lateral, torsional, settled_s })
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
        for settle in [false, true] {
            let job =
                CellJob { generation: 7, cell: 322, cell_s: 20.0, rtol: 1e-6, settle, params };
            assert_eq!(CellJob::decode(&job.encode()), Ok(job));
        }
    }

    #[test]
    fn a_malformed_job_is_refused_with_a_reason() {
        let job = CellJob {
            generation: 1,
            cell: 2,
            cell_s: 4.0,
            rtol: 1e-6,
            settle: true,
            params: Params::default(),
        };
        let mut v = job.encode();
        assert!(CellJob::decode(&v[..5]).unwrap_err().contains("expected"));
        v[1] = 2.5;
        assert!(CellJob::decode(&v).unwrap_err().contains("cell = 2.5"));
        v[1] = 2.0;
        v[4] = 0.5;
        let e = CellJob::decode(&v).unwrap_err();
        assert_eq!(e, "map job settle = 0.5 is not one of 0 (off), 1 (on)");
        v[4] = 1.0;
        let rpm = JOB_HEADER + PARAM_SPECS.iter().position(|s| s.name == "rpm").unwrap();
        v[rpm] = 1e9;
        assert!(CellJob::decode(&v).unwrap_err().contains("'rpm'"));
    }

    #[test]
    fn replies_round_trip_for_every_state_and_for_errors() {
        for lateral in LateralState::ALL {
            for torsional in TorsionalState::ALL {
                for settled_s in [None, Some(3.25), Some(1.0 / 3.0)] {
                    let outcome = Ok(CellStates { lateral, torsional, settled_s });
                    let r = CellReply { generation: 3, cell: 9, outcome };
                    assert_eq!(CellReply::decode(&r.encode()), Some(r));
                }
            }
        }
        assert!(CellReply::decode("ok 1 2 0 0 -").is_some());
        assert_eq!(CellReply::decode("ok 1 2 0 0"), None, "the settled field is required");
        assert_eq!(CellReply::decode("ok 1 2 0 0 x"), None);
        assert_eq!(CellReply::decode("ok 1 2 0 0 1 2"), None);
        let r = CellReply {
            generation: 3,
            cell: 9,
            outcome: Err("state not finite at t = 1 s".into()),
        };
        assert_eq!(CellReply::decode(&r.encode()), Some(r));
        assert_eq!(CellReply::decode(READY), None);
        assert_eq!(CellReply::decode("ok 1 2 99 0 -"), None);
    }
}
