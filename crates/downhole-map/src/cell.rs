//! One map cell: what is computed and how it is classified, whoever computes it (a Web
//! Worker, a desktop thread, or the UI thread a slice per frame). A cell is one run without
//! rows ([`downhole_model::BatchRun::summary_only`], the same as a cell of `downhole sweep`)
//! with the adaptive integrator, classified by its second-half states.

use alloc::string::{String, ToString};

use downhole_model::{BatchRun, Integrator, LateralState, Params, RunSummary, TorsionalState};

/// A cell's lateral and torsional state, or the reason it has none.
pub type CellOutcome = Result<(LateralState, TorsionalState), String>;

/// One cell's run, advanced to the end at once or a slice at a time.
#[derive(Clone, Debug)]
pub struct CellRun {
    run: BatchRun,
}

impl CellRun {
    /// Set up the cell at `params` for `cell_s` simulated seconds at relative tolerance
    /// `rtol`. Errors (bad parameters, duration or tolerance) as text.
    pub fn new(params: &Params, cell_s: f64, rtol: f64) -> Result<Self, String> {
        BatchRun::summary_only(params, cell_s, Integrator::Adaptive { rtol })
            .map(|run| Self { run })
            .map_err(|e| e.to_string())
    }

    /// Share of the cell done, 0 to 1.
    pub fn progress(&self) -> f64 {
        self.run.progress()
    }

    /// Integrate about `max_steps` more steps of `dt`; the outcome once the cell is done.
    pub fn advance(&mut self, max_steps: u64) -> Option<CellOutcome> {
        match self.run.advance(max_steps, |_| {}) {
            Ok(None) => None,
            Ok(Some(summary)) => Some(Ok(states(&summary))),
            Err(e) => Some(Err(e.to_string())),
        }
    }

    /// Integrate to the end.
    pub fn finish(self) -> CellOutcome {
        self.run.finish(|_| {}).map(|s| states(&s)).map_err(|e| e.to_string())
    }
}

fn states(s: &RunSummary) -> (LateralState, TorsionalState) {
    (s.lateral_state, s.torsional_state)
}

/// Classify one cell at once: [`CellRun::new`] then [`CellRun::finish`].
pub fn classify_cell(params: &Params, cell_s: f64, rtol: f64) -> CellOutcome {
    CellRun::new(params, cell_s, rtol)?.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::CellJob;

    #[test]
    fn a_cell_is_classified_like_the_paper_cases() {
        // Vertical: no wall contact (10 s: the bit is free of its start-up stick by the
        // second half); horizontal default: stick-slip on the low side.
        let vertical = Params { alpha_deg: 0.0, ..Params::default() };
        let (lateral, _) = classify_cell(&vertical, 10.0, 1e-6).unwrap();
        assert_eq!(lateral, LateralState::PureRotation);
        // 4 s: the bit has not broken free yet, nothing turns.
        let (lateral, _) = classify_cell(&vertical, 4.0, 1e-6).unwrap();
        assert_eq!(lateral, LateralState::AtRest);
        let job =
            CellJob { generation: 0, cell: 0, cell_s: 10.0, rtol: 1e-6, params: Params::default() };
        let reply = job.compute();
        assert_eq!(reply.outcome, Ok((LateralState::StickSlip, TorsionalState::BitStickSlip)));
        let bad = CellJob { cell_s: -1.0, ..job };
        assert!(bad.compute().outcome.is_err());
    }

    #[test]
    fn a_cell_advanced_in_slices_equals_the_cell_at_once() {
        let p = Params { alpha_deg: 60.0, rpm: 90.0, ..Params::default() };
        let whole = classify_cell(&p, 4.0, 1e-6);
        let mut run = CellRun::new(&p, 4.0, 1e-6).unwrap();
        let mut slices = 0;
        let sliced = loop {
            slices += 1;
            if let Some(outcome) = run.advance(1000) {
                break outcome;
            }
        };
        assert_eq!(sliced, whole);
        assert!(slices >= 40, "{slices} slices");
    }
}
