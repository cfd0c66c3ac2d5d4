//! One map cell: what is computed and how it is classified, whoever computes it (a Web
//! Worker, a desktop thread, the UI thread a slice per frame, or `downhole sweep`). A cell is
//! one run without rows ([`downhole_model::BatchRun::summary_only`]) with the adaptive
//! integrator, classified by its second-half states, and with settling on it stops once its
//! motion has settled ([`downhole_model::BatchRun::with_settle`]): [`cell_run`] is the one
//! place that sets a cell up.

use alloc::string::{String, ToString};

use downhole_model::{
    BatchRun, Integrator, LateralState, Params, RunError, RunSummary, TorsionalState,
};

/// A finished cell: its states, and when it stopped if it settled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellStates {
    /// Lateral state.
    pub lateral: LateralState,
    /// Torsional state.
    pub torsional: TorsionalState,
    /// The time the cell stopped because its motion had settled (s); `None` when it ran to
    /// its full length.
    pub settled_s: Option<f64>,
}

/// A cell's states, or the reason it has none.
pub type CellOutcome = Result<CellStates, String>;

/// Set up one cell: `params` for `cell_s` simulated seconds with `integrator`, stopping
/// early once settled when `settle`. The map (adaptive at [`crate::MAP_RTOL`]) and
/// `downhole sweep` (any integrator) both build their cells here.
pub fn cell_run(
    params: &Params,
    cell_s: f64,
    integrator: Integrator,
    settle: bool,
) -> Result<BatchRun, RunError> {
    Ok(BatchRun::summary_only(params, cell_s, integrator)?.with_settle(settle))
}

/// The summary of one cell ([`cell_run`] integrated to its end, or until settled).
pub fn cell_summary(
    params: &Params,
    cell_s: f64,
    integrator: Integrator,
    settle: bool,
) -> Result<RunSummary, RunError> {
    cell_run(params, cell_s, integrator, settle)?.finish(|_| {})
}

/// One cell's run, advanced to the end at once or a slice at a time.
#[derive(Clone, Debug)]
pub struct CellRun {
    run: BatchRun,
}

impl CellRun {
    /// Set up the cell at `params` for `cell_s` simulated seconds at relative tolerance
    /// `rtol`, stopping once settled when `settle`. Errors (bad parameters, duration or
    /// tolerance) as text.
    pub fn new(params: &Params, cell_s: f64, rtol: f64, settle: bool) -> Result<Self, String> {
        cell_run(params, cell_s, Integrator::Adaptive { rtol }, settle)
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

fn states(s: &RunSummary) -> CellStates {
    CellStates {
        lateral: s.lateral_state,
        torsional: s.torsional_state,
        settled_s: s.settled.map(|st| st.t),
    }
}

/// Classify one cell at once: [`CellRun::new`] then [`CellRun::finish`].
pub fn classify_cell(params: &Params, cell_s: f64, rtol: f64, settle: bool) -> CellOutcome {
    CellRun::new(params, cell_s, rtol, settle)?.finish()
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
        let c = classify_cell(&vertical, 10.0, 1e-6, false).unwrap();
        assert_eq!((c.lateral, c.settled_s), (LateralState::PureRotation, None));
        // 4 s: the bit has not broken free yet, nothing turns, with settling or without.
        for settle in [false, true] {
            let c = classify_cell(&vertical, 4.0, 1e-6, settle).unwrap();
            assert_eq!(c.lateral, LateralState::AtRest, "{c:?}");
        }
        let job = CellJob {
            generation: 0,
            cell: 0,
            cell_s: 10.0,
            rtol: 1e-6,
            settle: true,
            params: Params::default(),
        };
        let reply = job.compute();
        let c = reply.outcome.unwrap();
        assert_eq!(
            (c.lateral, c.torsional),
            (LateralState::StickSlip, TorsionalState::BitStickSlip)
        );
        let bad = CellJob { cell_s: -1.0, ..job };
        assert!(bad.compute().outcome.is_err());
    }

    /// A settled cell stops before its end and keeps the full cell's states; the sweep's
    /// summary and the map's cell are the same run.
    #[test]
    fn a_settled_cell_has_the_states_of_the_full_cell() {
        let p = Params { rpm: 0.0, ..Params::default() };
        let full = classify_cell(&p, 20.0, 1e-6, false).unwrap();
        let settled = classify_cell(&p, 20.0, 1e-6, true).unwrap();
        assert!(settled.settled_s.is_some_and(|t| t < 10.0), "{settled:?}");
        assert_eq!((settled.lateral, settled.torsional), (full.lateral, full.torsional));
        let s = cell_summary(&p, 20.0, Integrator::Adaptive { rtol: 1e-6 }, true).unwrap();
        assert_eq!(s.settled.map(|st| st.t), settled.settled_s);
    }

    #[test]
    fn a_cell_advanced_in_slices_equals_the_cell_at_once() {
        let p = Params { alpha_deg: 60.0, rpm: 90.0, ..Params::default() };
        let whole = classify_cell(&p, 4.0, 1e-6, true);
        let mut run = CellRun::new(&p, 4.0, 1e-6, true).unwrap();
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
