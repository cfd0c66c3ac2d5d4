//! The regime map's computation: a grid over two operating parameters (inclination × rotary
//! speed, or WOB × rotary speed) at the other parameters of the live simulation, one
//! adaptive run per cell ([`downhole_map::CellRun`]), advanced a slice at a time within a
//! per-frame time budget so the UI and the live simulation stay responsive. Pure logic,
//! tested natively; drawing is in [`crate::map::window`].
//!
//! The standard map is the CLI's `downhole sweep --x alpha_deg=0:90:5 --y rpm=0:160:10` with
//! 20 s cells: 19 × 17 cells. Cells are classified like the CLI's sweep (second-half
//! metrics of the run).

pub use downhole_map::{
    Axis, CELL_TIMES_S, DEFAULT_CELL_S, MAP_RTOL, MapAxes, MapSpec, Resolution,
};
use downhole_map::{CellJob, CellOutcome, CellReply, CellRun};
use downhole_model::{LateralState, Params, TorsionalState};

/// Simulated time integrated per call into a cell's run before the budget is checked (s).
pub const SLICE_S: f64 = 0.1;

/// The result of one cell.
#[derive(Clone, Debug, PartialEq)]
pub enum CellResult {
    /// Not computed yet.
    Pending,
    /// Classified over the second half of the run.
    Done {
        /// Lateral state.
        lateral: LateralState,
        /// Torsional state.
        torsional: TorsionalState,
    },
    /// The integration failed (or the parameters were rejected): the model's text.
    Failed(String),
}

/// One grid point.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// Index along x.
    pub i: usize,
    /// Index along y.
    pub j: usize,
    /// Value of the x parameter.
    pub x: f64,
    /// Value of the y parameter.
    pub y: f64,
    /// Its result so far.
    pub result: CellResult,
}

/// A regime map being computed: the cells, the run in progress and the scheduler state.
///
/// Cells are handed out as jobs ([`RegimeMap::next_job`]) and their results come back by
/// [`RegimeMap::finish`], so they can be computed elsewhere (a [`crate::map::CellPool`]: Web
/// Workers on the web, threads natively); [`RegimeMap::advance`] computes them here
/// instead, within a time budget. Every map, and every cancel, has a new
/// [`RegimeMap::generation`]: results sent for an older one are dropped.
#[derive(Clone, Debug)]
pub struct RegimeMap {
    spec: MapSpec,
    base: Params,
    /// The critical speed of steady drilling along the x axis, (x, rpm), for a map of WOB ×
    /// rotary speed; empty otherwise.
    critical_line: Vec<[f64; 2]>,
    x: Axis,
    y: Axis,
    cells: Vec<Cell>,
    /// Cells handed out and not finished yet.
    in_flight: Vec<bool>,
    /// No pending cell before this index that is not in flight.
    next: usize,
    /// The cell computed here by [`RegimeMap::advance`].
    current: Option<(usize, CellRun)>,
    running: bool,
    generation: u32,
    /// Wall time spent computing (s), summed over [`RegimeMap::advance`] calls.
    compute_s: f64,
}

/// A fresh generation number for every map and every cancel, unique in this process.
fn new_generation() -> u32 {
    use std::sync::atomic::{AtomicU32, Ordering};
    static NEXT: AtomicU32 = AtomicU32::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

/// Points of the critical-speed line over a WOB (x) × rpm (y) grid: 41 WOB values across
/// the axis, the model's critical speed at each.
fn critical_line(base: &Params, x: &Axis, y: &Axis) -> Vec<[f64; 2]> {
    if x.name != "wob_kn" || y.name != "rpm" || x.is_empty() {
        return Vec::new();
    }
    let (w0, w1) = (x.values[0], x.values[x.len() - 1]);
    (0..=40)
        .filter_map(|k| {
            let wob_kn = w0 + (w1 - w0) * f64::from(k) / 40.0;
            downhole_model::critical_speed(&Params { wob_kn, ..*base }).rpm().map(|r| [wob_kn, r])
        })
        .collect()
}

impl From<CellOutcome> for CellResult {
    fn from(outcome: CellOutcome) -> Self {
        match outcome {
            Ok((lateral, torsional)) => Self::Done { lateral, torsional },
            Err(e) => Self::Failed(e),
        }
    }
}

impl CellResult {
    /// Short text: the lateral state's name, `pending` or `failed`.
    pub fn label(&self) -> &'static str {
        match self {
            Self::Pending => "pending",
            Self::Done { lateral, .. } => lateral.as_str(),
            Self::Failed(_) => "failed",
        }
    }
}

impl RegimeMap {
    /// A map of `spec` around `base` (the parameters not on an axis), not started.
    pub fn new(spec: MapSpec, base: Params) -> Self {
        let (x, y) = spec.grid();
        let mut cells = Vec::with_capacity(x.len() * y.len());
        // Row by row from the bottom (y ascending), x ascending within a row: the order of
        // the CLI's CSV rows.
        for (j, &yv) in y.values.iter().enumerate() {
            for (i, &xv) in x.values.iter().enumerate() {
                cells.push(Cell { i, j, x: xv, y: yv, result: CellResult::Pending });
            }
        }
        let in_flight = vec![false; cells.len()];
        Self {
            spec,
            critical_line: critical_line(&base, &x, &y),
            base,
            x,
            y,
            cells,
            in_flight,
            next: 0,
            current: None,
            running: false,
            generation: new_generation(),
            compute_s: 0.0,
        }
    }

    /// What this map computes.
    pub fn spec(&self) -> MapSpec {
        self.spec
    }

    /// The critical speed of steady drilling (MODEL.md section 7) along the x axis, as
    /// (WOB, rpm) points, for the maps over WOB and rotary speed (empty for the others, and
    /// where steady drilling is stable at every speed).
    pub fn critical_line(&self) -> &[[f64; 2]] {
        &self.critical_line
    }

    /// The parameters off the axes (those of the live simulation when the map was made).
    pub fn base(&self) -> &Params {
        &self.base
    }

    /// The x axis.
    pub fn x_axis(&self) -> &Axis {
        &self.x
    }

    /// The y axis.
    pub fn y_axis(&self) -> &Axis {
        &self.y
    }

    /// Every cell, row by row from the bottom.
    pub fn cells(&self) -> &[Cell] {
        &self.cells
    }

    /// The cell at (i, j).
    pub fn cell(&self, i: usize, j: usize) -> Option<&Cell> {
        (i < self.x.len() && j < self.y.len()).then(|| &self.cells[j * self.x.len() + i])
    }

    /// The full parameter set of a cell: the base with the two axis values.
    pub fn cell_params(&self, cell: &Cell) -> Result<Params, String> {
        let mut p = self.base;
        p.set(self.x.name, cell.x).map_err(|e| e.to_string())?;
        p.set(self.y.name, cell.y).map_err(|e| e.to_string())?;
        Ok(p)
    }

    /// Make this map compute `spec`: when it differs from the current one, the map is
    /// replaced by a fresh one around `base` (restarted if it was running). Returns true
    /// when it restarted.
    pub fn respec(&mut self, spec: MapSpec, base: Params) -> bool {
        if spec == self.spec {
            return false;
        }
        let running = self.running;
        *self = Self::new(spec, base);
        if running {
            self.start();
        }
        true
    }

    /// Start (or resume after a cancel) computing the remaining cells.
    pub fn start(&mut self) {
        self.running = !self.is_complete();
    }

    /// Stop computing; the finished cells stay, the cells in progress are dropped (a later
    /// [`RegimeMap::start`] recomputes them from the beginning) and results still on their
    /// way for them are ignored (the generation changes).
    pub fn cancel(&mut self) {
        self.current = None;
        self.in_flight.fill(false);
        self.next = 0;
        self.generation = new_generation();
        self.running = false;
    }

    /// True while cells remain and computing has not been cancelled.
    pub fn is_running(&self) -> bool {
        self.running
    }

    /// This map's generation: a job's result is accepted only with the generation it was
    /// handed out in.
    pub fn generation(&self) -> u32 {
        self.generation
    }

    /// Cells handed out and not finished.
    pub fn cells_in_flight(&self) -> usize {
        self.in_flight.iter().filter(|&&f| f).count()
    }

    /// Hand out the next cell to compute: its index and full parameters, or `None` when no
    /// cell is waiting (or the map is not running). Cells whose parameters are rejected are
    /// marked failed on the way.
    pub fn next_job(&mut self) -> Option<(usize, Params)> {
        if !self.running {
            return None;
        }
        while self.next < self.cells.len() {
            let k = self.next;
            self.next += 1;
            if self.cells[k].result != CellResult::Pending || self.in_flight[k] {
                continue;
            }
            match self.cell_params(&self.cells[k]) {
                Ok(p) => {
                    self.in_flight[k] = true;
                    return Some((k, p));
                }
                Err(e) => self.set_result(k, CellResult::Failed(e)),
            }
        }
        None
    }

    /// The result of cell `k`, handed out in `generation`. Returns false (and changes
    /// nothing) for a result of another generation or of a cell not in flight.
    pub fn finish(&mut self, generation: u32, k: usize, result: CellResult) -> bool {
        if generation != self.generation || !self.in_flight.get(k).copied().unwrap_or(false) {
            return false;
        }
        self.in_flight[k] = false;
        self.set_result(k, result);
        true
    }

    /// [`RegimeMap::next_job`] as the job a Web Worker or a thread computes: this map's
    /// generation, the cell's index and parameters, the cell time and [`MAP_RTOL`].
    pub fn next_cell_job(&mut self) -> Option<CellJob> {
        let (k, params) = self.next_job()?;
        let (generation, cell_s) = (self.generation, self.spec.cell_s);
        Some(CellJob { generation, cell: k as u32, cell_s, rtol: MAP_RTOL, params })
    }

    /// [`RegimeMap::finish`] with a worker's or thread's reply.
    pub fn finish_reply(&mut self, reply: CellReply) -> bool {
        self.finish(reply.generation, reply.cell as usize, CellResult::from(reply.outcome))
    }

    /// Give cell `k` back unfinished (its computer went away): it is handed out again.
    pub fn release(&mut self, generation: u32, k: usize) {
        if generation == self.generation && self.in_flight.get(k).copied().unwrap_or(false) {
            self.in_flight[k] = false;
            self.next = self.next.min(k);
        }
    }

    fn set_result(&mut self, k: usize, result: CellResult) {
        self.cells[k].result = result;
        if self.is_complete() {
            self.running = false;
        }
    }

    /// True when every cell has a result.
    pub fn is_complete(&self) -> bool {
        self.cells_done() == self.cells.len()
    }

    /// Cells with a result.
    pub fn cells_done(&self) -> usize {
        self.cells.iter().filter(|c| c.result != CellResult::Pending).count()
    }

    /// Share of the map computed, 0 to 1 (the cell computed here counts by its progress,
    /// cells computed elsewhere only once finished).
    pub fn progress(&self) -> f64 {
        let partial = self.current.as_ref().map_or(0.0, |(_, r)| r.progress());
        (self.cells_done() as f64 + partial) / self.cells.len().max(1) as f64
    }

    /// Wall time spent computing so far (s).
    pub fn compute_s(&self) -> f64 {
        self.compute_s
    }

    /// Compute cells here until `over_budget()` says stop (checked after every slice of
    /// [`SLICE_S`] simulated seconds of a cell), no cell is waiting, or the map is not
    /// running. `now()` is the wall clock in seconds (for [`RegimeMap::compute_s`]). Returns
    /// the number of cells finished by this call.
    pub fn advance(
        &mut self,
        over_budget: &mut dyn FnMut() -> bool,
        now: &dyn Fn() -> f64,
    ) -> usize {
        if !self.running {
            return 0;
        }
        let t0 = now();
        let mut finished = 0;
        // Output steps per slice (dt is never an axis, so the base's is every cell's).
        let slice = (SLICE_S / self.base.dt).round().max(1.0) as u64;
        loop {
            if self.current.is_none() {
                let Some((k, p)) = self.next_job() else { break };
                match CellRun::new(&p, self.spec.cell_s, MAP_RTOL) {
                    Ok(run) => self.current = Some((k, run)),
                    Err(e) => {
                        self.finish(self.generation, k, CellResult::Failed(e));
                        finished += 1;
                        continue;
                    }
                }
            }
            if let Some((k, run)) = self.current.as_mut() {
                let k = *k;
                if let Some(outcome) = run.advance(slice) {
                    self.current = None;
                    self.finish(self.generation, k, CellResult::from(outcome));
                    finished += 1;
                }
            }
            if over_budget() {
                break;
            }
        }
        self.compute_s += now() - t0;
        finished
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seconds since the first call (the tests run natively; the app's clock is the
    /// platform's).
    fn now_s() -> f64 {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START.get_or_init(std::time::Instant::now).elapsed().as_secs_f64()
    }

    /// The coarse grid (10 × 9 cells) of 1 s cells: 10 slices per cell.
    fn coarse_1s() -> MapSpec {
        MapSpec { resolution: Resolution::Coarse, cell_s: 1.0, ..MapSpec::default() }
    }

    fn budget(slices: usize) -> impl FnMut() -> bool {
        let mut left = slices;
        move || {
            left = left.saturating_sub(1);
            left == 0
        }
    }

    #[test]
    fn the_standard_map_is_19_by_17_with_the_right_corners() {
        let m = RegimeMap::new(MapSpec::default(), Params::default());
        assert_eq!((m.x_axis().len(), m.y_axis().len()), (19, 17));
        assert_eq!(m.cells().len(), 19 * 17);
        let c = |i, j| m.cell(i, j).map(|c| (c.x, c.y));
        assert_eq!(c(0, 0), Some((0.0, 0.0)));
        assert_eq!(c(18, 0), Some((90.0, 0.0)));
        assert_eq!(c(0, 16), Some((0.0, 160.0)));
        assert_eq!(c(18, 16), Some((90.0, 160.0)));
        assert_eq!(c(19, 0), None);
        assert_eq!(m.x_axis().name, "alpha_deg");
        assert_eq!(m.y_axis().name, "rpm");
        // The other parameters are the base's.
        let base = Params { wob_kn: 150.0, ..Params::default() };
        let m = RegimeMap::new(MapSpec::default(), base);
        let p = m.cell_params(&m.cells()[20]).expect("valid");
        assert_eq!((p.alpha_deg, p.rpm, p.wob_kn), (5.0, 10.0, 150.0));
        // Coarse and fine, and WOB × rpm.
        let coarse = MapSpec { resolution: Resolution::Coarse, ..MapSpec::default() };
        let (x, y) = coarse.grid();
        assert_eq!((x.len(), y.len()), (10, 9));
        let fine = MapSpec { resolution: Resolution::Fine, ..MapSpec::default() };
        let (x, y) = fine.grid();
        assert_eq!((x.len(), y.len()), (37, 33));
        assert_eq!(*x.values.last().expect("values"), 90.0);
        let wob = MapSpec { axes: MapAxes::WobRpm, ..MapSpec::default() };
        let (x, _) = wob.grid();
        assert_eq!((x.name, x.len(), x.values[1]), ("wob_kn", 11, 20.0));
    }

    #[test]
    fn a_small_budget_computes_some_cells_but_not_all() {
        let spec = coarse_1s();
        let mut m = RegimeMap::new(spec, Params::default());
        // Not started: nothing happens.
        assert_eq!(m.advance(&mut budget(100), &now_s), 0);
        assert_eq!(m.progress(), 0.0);
        m.start();
        // 1 s cells are 10 slices each: 35 slices finish 3 cells and part of a fourth.
        let done = m.advance(&mut budget(35), &now_s);
        assert_eq!(done, 3);
        assert_eq!(m.cells_done(), 3);
        assert!(m.progress() > 3.0 / 90.0 && m.progress() < 4.0 / 90.0, "{}", m.progress());
        assert!(m.is_running() && !m.is_complete());
        assert!(matches!(m.cells()[0].result, CellResult::Done { .. }));
        assert_eq!(m.cells()[3].result, CellResult::Pending);
        // More budget, more cells.
        m.advance(&mut budget(20), &now_s);
        assert_eq!(m.cells_done(), 5);
    }

    #[test]
    fn a_tiny_map_finishes_with_the_states_of_its_cells() {
        // 2 × 2 cells of 4 s: alpha 0 and 90, rpm 60 and 120 (coarse grid subsampled).
        let spec = MapSpec { cell_s: 4.0, ..MapSpec::default() };
        let mut m = RegimeMap::new(spec, Params::default());
        m.x = Axis { values: vec![0.0, 90.0], ..m.x.clone() };
        m.y = Axis { values: vec![60.0, 120.0], ..m.y.clone() };
        m.cells = vec![
            Cell { i: 0, j: 0, x: 0.0, y: 60.0, result: CellResult::Pending },
            Cell { i: 1, j: 0, x: 90.0, y: 60.0, result: CellResult::Pending },
            Cell { i: 0, j: 1, x: 0.0, y: 120.0, result: CellResult::Pending },
            Cell { i: 1, j: 1, x: 90.0, y: 120.0, result: CellResult::Pending },
        ];
        m.in_flight = vec![false; 4];
        m.start();
        let t0 = now_s();
        while m.is_running() {
            m.advance(&mut || true, &now_s);
        }
        println!("2 x 2 map of 4 s cells: {:.3} s wall", now_s() - t0);
        assert!(m.is_complete());
        assert_eq!(m.progress(), 1.0);
        let lat = |i, j| match &m.cell(i, j).expect("cell").result {
            CellResult::Done { lateral, .. } => Some(*lateral),
            _ => None,
        };
        // At 60 rpm the bit has not broken free of its start-up stick within 4 s: nothing
        // turns in the second half. At 120 rpm it has: the vertical collar turns in place, the
        // horizontal one works on the wall.
        assert_eq!(lat(0, 0), Some(LateralState::AtRest));
        assert_eq!(lat(0, 1), Some(LateralState::PureRotation));
        assert!(lat(1, 1).is_some_and(|s| s != LateralState::PureRotation), "{:?}", lat(1, 1));
    }

    #[test]
    fn maps_over_wob_carry_the_critical_speed_line() {
        let wob = MapSpec { axes: MapAxes::WobRpm, ..MapSpec::default() };
        let m = RegimeMap::new(wob, Params::default());
        let line = m.critical_line();
        // No critical speed without WOB; from a few kN on, one that rises with WOB.
        assert!(line.len() >= 39, "{line:?}");
        assert!(line.windows(2).all(|w| w[1][1] > w[0][1]), "rises with WOB: {line:?}");
        let at_100 = line.iter().find(|p| p[0] == 100.0).expect("a point at 100 kN");
        let model = downhole_model::critical_speed(&Params::default()).rpm().expect("Ω_c");
        assert_eq!(at_100[1], model, "the model's critical speed");
        assert!(RegimeMap::new(MapSpec::default(), Params::default()).critical_line().is_empty());
        // The named map computes it at its own vertical, swirling base.
        let named = MapSpec { axes: MapAxes::StickSlipWhirl, ..MapSpec::default() };
        let base = named.base(&Params::default()).expect("valid");
        assert!(!RegimeMap::new(named, base).critical_line().is_empty());
    }

    #[test]
    fn cancel_stops_and_start_resumes() {
        let spec = coarse_1s();
        let mut m = RegimeMap::new(spec, Params::default());
        m.start();
        m.advance(&mut budget(25), &now_s);
        assert_eq!(m.cells_done(), 2);
        m.cancel();
        assert!(!m.is_running());
        let p = m.progress();
        assert_eq!(p, 2.0 / 90.0, "the cell in progress is dropped");
        assert_eq!(m.advance(&mut budget(100), &now_s), 0);
        assert_eq!(m.progress(), p, "no progress after cancel");
        m.start();
        m.advance(&mut budget(10), &now_s);
        assert_eq!(m.cells_done(), 3, "resumes at the dropped cell");
        assert_eq!(m.cells()[3].result, CellResult::Pending);
    }

    #[test]
    fn jobs_are_handed_out_once_and_stale_results_are_dropped() {
        let spec = coarse_1s();
        let mut m = RegimeMap::new(spec, Params::default());
        assert_eq!(m.next_job(), None, "not started: no jobs");
        m.start();
        let g = m.generation();
        let (a, pa) = m.next_job().expect("first job");
        let (b, _) = m.next_job().expect("second job");
        assert_eq!((a, b), (0, 1), "row order, each cell once");
        assert_eq!((pa.alpha_deg, pa.rpm), (0.0, 0.0));
        assert_eq!(m.cells_in_flight(), 2);
        let done = CellResult::Done {
            lateral: LateralState::PureRotation,
            torsional: TorsionalState::Smooth,
        };
        assert!(m.finish(g, b, done.clone()));
        assert!(!m.finish(g, b, done.clone()), "a cell is finished once");
        assert!(!m.finish(g, 5, done.clone()), "a cell not handed out is not finished");
        assert_eq!((m.cells_done(), m.cells_in_flight()), (1, 1));
        // A computer went away: cell a is handed out again, before the later cells.
        m.release(g, a);
        assert_eq!(m.next_job().map(|(k, _)| k), Some(a));
        // Cancel: a new generation; the old result is dropped, the cell recomputed.
        m.cancel();
        assert_ne!(m.generation(), g);
        assert!(!m.finish(g, a, done.clone()), "stale generation");
        assert_eq!(m.cells()[a].result, CellResult::Pending);
        assert_eq!(m.next_job(), None, "cancelled: no jobs");
        m.start();
        assert_eq!(m.next_job().map(|(k, _)| k), Some(a), "resumes at the dropped cell");
        // Every map has its own generation.
        assert_ne!(RegimeMap::new(spec, Params::default()).generation(), m.generation());
    }

    #[test]
    fn a_map_finished_by_jobs_stops_running() {
        let spec = coarse_1s();
        let mut m = RegimeMap::new(spec, Params::default());
        m.start();
        let g = m.generation();
        let failed = CellResult::Failed("x".into());
        while let Some((k, _)) = m.next_job() {
            assert!(m.finish(g, k, failed.clone()));
        }
        assert!(m.is_complete() && !m.is_running());
        assert_eq!(m.progress(), 1.0);
    }

    #[test]
    fn changing_the_axes_restarts() {
        let spec = coarse_1s();
        let mut m = RegimeMap::new(spec, Params::default());
        m.start();
        m.advance(&mut budget(25), &now_s);
        assert_eq!(m.cells_done(), 2);
        assert!(!m.respec(spec, Params::default()), "same spec: kept");
        assert_eq!(m.cells_done(), 2);
        let wob = MapSpec { axes: MapAxes::WobRpm, ..spec };
        assert!(m.respec(wob, Params::default()));
        assert_eq!((m.cells_done(), m.progress()), (0, 0.0));
        assert_eq!(m.x_axis().name, "wob_kn");
        assert!(m.is_running(), "still running, from the start");
        m.advance(&mut budget(10), &now_s);
        assert_eq!(m.cells_done(), 1);
        let finer = MapSpec { resolution: Resolution::Standard, ..wob };
        assert!(m.respec(finer, Params::default()));
        assert_eq!(m.cells_done(), 0);
        assert_eq!(m.cells().len(), 11 * 17);
    }

    /// The standard 19 × 17 map of 20 s cells, timed (printed, not asserted). Slow in debug
    /// builds: `cargo test -p downhole-app --release --lib standard_map_timing -- --ignored
    /// --nocapture`.
    #[test]
    #[ignore = "about a minute in debug builds; run with --release --ignored to time"]
    fn standard_map_timing() {
        let mut m = RegimeMap::new(MapSpec::default(), Params::default());
        m.start();
        let t0 = now_s();
        while m.is_running() {
            m.advance(&mut || true, &now_s);
        }
        let wall = now_s() - t0;
        println!("standard 19 x 17 map of 20 s cells: {wall:.2} s wall on one core (native)");
        assert!(m.is_complete());
    }
}
