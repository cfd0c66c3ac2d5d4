//! One map cell: what is computed and how it is classified, whoever computes it (a Web
//! Worker, a desktop thread, the UI thread, or `downhole sweep`).

use alloc::string::{String, ToString};

use downhole_model::{Integrator, LateralState, Params, TorsionalState, run_with};

/// A cell's lateral and torsional state, or the reason it has none.
pub type CellOutcome = Result<(LateralState, TorsionalState), String>;

/// Classify one cell: an adaptive run of `cell_s` simulated seconds at `rtol`, the states of
/// its second half. Errors (bad parameters or duration, numerical failure) as text.
pub fn classify_cell(params: &Params, cell_s: f64, rtol: f64) -> CellOutcome {
    // No rows are wanted: only the summary.
    run_with(params, cell_s, u64::MAX / 2, Integrator::Adaptive { rtol }, |_| {})
        .map(|s| (s.lateral_state, s.torsional_state))
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::CellJob;

    #[test]
    fn a_cell_is_classified_like_the_paper_cases() {
        // Vertical: no wall contact; horizontal default: stick-slip on the low side.
        let vertical = Params { alpha_deg: 0.0, ..Params::default() };
        let (lateral, _) = classify_cell(&vertical, 4.0, 1e-6).unwrap();
        assert_eq!(lateral, LateralState::PureRotation);
        let job =
            CellJob { generation: 0, cell: 0, cell_s: 10.0, rtol: 1e-6, params: Params::default() };
        let reply = job.compute();
        assert_eq!(reply.outcome, Ok((LateralState::StickSlip, TorsionalState::BitStickSlip)));
        let bad = CellJob { cell_s: -1.0, ..job };
        assert!(bad.compute().outcome.is_err());
    }
}
