//! The regime map panel's state, kept in the app: whether its window is open, the map the
//! controls ask for, the map being computed and its timing, and the pool of computers that
//! computes its cells ([`crate::map::CellPool`], started with the first map). Once per frame
//! [`MapPanel::advance`] moves the computation on; without a pool the cells are computed here,
//! within [`MAP_BUDGET_S`] of wall time per frame.

use downhole_model::Params;
use egui::Rect;

use crate::map::model::{MapSpec, RegimeMap};
use crate::map::pool::{CellPool, Clock, StartPool};
use crate::state::status::MapStatus;

/// Wall time the map may use per frame (s), on top of the live simulation's budget.
pub const MAP_BUDGET_S: f64 = 0.012;

/// A cell's parameters loaded into the live simulation: (x name, x, y name, y).
pub type CellChoice = (&'static str, f64, &'static str, f64);

/// The map window's state (kept in the app).
#[derive(Debug)]
pub struct MapPanel {
    /// Window shown.
    pub open: bool,
    /// What the controls ask for; the map restarts when it changes.
    pub spec: MapSpec,
    /// The map, once started.
    pub map: Option<RegimeMap>,
    /// Where the grid was drawn last frame (screen points), for tests.
    pub grid_rect: Option<Rect>,
    /// The parameters last loaded from a cell.
    pub loaded: Option<CellChoice>,
    started_at: f64,
    finished_at: Option<f64>,
    /// The Web Workers or threads computing the cells (started with the first map).
    pool: Option<Box<dyn CellPool>>,
    pool_tried: bool,
    /// How many Web Workers or threads to start (0: compute on the UI thread).
    pool_size: usize,
    start_pool: StartPool,
    clock: Clock,
}

impl MapPanel {
    /// A panel whose maps are computed by a pool of `workers` computers, started by
    /// `start_pool` with the first map (0: on the UI thread within [`MAP_BUDGET_S`] per
    /// frame); `clock` is the platform's wall clock.
    pub fn new(workers: usize, start_pool: StartPool, clock: Clock) -> Self {
        Self {
            open: false,
            spec: MapSpec::default(),
            map: None,
            grid_rect: None,
            loaded: None,
            started_at: 0.0,
            finished_at: None,
            pool: None,
            pool_tried: false,
            pool_size: workers,
            start_pool,
            clock,
        }
    }

    /// Start a map of the chosen spec around `live` (a fresh one unless the current map is
    /// the same spec and base and only cancelled part-way).
    pub fn start(&mut self, live: &Params) {
        let resume = self.map.as_ref().is_some_and(|m| {
            m.spec() == self.spec && m.base() == &off_axes(live, m) && !m.is_complete()
        });
        if !resume {
            // The named maps set some parameters themselves; the base is always valid then
            // (the overrides are valid values of parameters with no relations to others).
            let base = self.spec.base(live).unwrap_or(*live);
            self.map = Some(RegimeMap::new(self.spec, base));
            self.started_at = (self.clock)();
            self.finished_at = None;
        }
        if let Some(m) = &mut self.map {
            m.start();
        }
    }

    /// Cancel the computation (finished cells stay).
    pub fn cancel(&mut self) {
        if let Some(m) = &mut self.map {
            m.cancel();
        }
    }

    /// True while the map's cells are being computed.
    pub fn is_running(&self) -> bool {
        self.map.as_ref().is_some_and(RegimeMap::is_running)
    }

    /// Share done, 0 to 1, or `None` without a map.
    pub fn progress(&self) -> Option<f64> {
        self.map.as_ref().map(RegimeMap::progress)
    }

    /// Wall time from Start to the last cell (or to now while running), s.
    pub fn elapsed_s(&self) -> f64 {
        match (&self.map, self.finished_at) {
            (None, _) => 0.0,
            (Some(_), Some(t)) => t - self.started_at,
            (Some(_), None) => (self.clock)() - self.started_at,
        }
    }

    /// Background computers of cells: the Web Workers or threads alive (0 when the map is
    /// computed within the frame budget on the UI thread).
    pub fn workers(&self) -> usize {
        self.pool.as_ref().map_or(0, |p| p.alive())
    }

    /// Advance the map (call once per frame): hand cells to the Web Workers or threads and
    /// collect their results, or, without them, compute within [`MAP_BUDGET_S`] here.
    pub fn advance(&mut self, live: &Params) {
        let clock = self.clock;
        let Some(m) = &mut self.map else { return };
        if m.respec(self.spec, *live) {
            self.started_at = clock();
            self.finished_at = None;
        }
        if !m.is_running() {
            return;
        }
        if !self.pool_tried {
            self.pool_tried = true;
            self.pool = (self.start_pool)(self.pool_size);
        }
        match self.pool.as_mut().filter(|p| p.alive() > 0) {
            Some(p) => p.pump(m),
            None => {
                let t0 = clock();
                m.advance(&mut || clock() - t0 > MAP_BUDGET_S, &clock);
            }
        }
        if m.is_complete() && self.finished_at.is_none() {
            self.finished_at = Some(clock());
        }
    }

    /// What `window.downhole.map_status()` reports: `None` without a map.
    pub fn status(&self) -> Option<MapStatus> {
        let map = self.map.as_ref()?;
        Some(MapStatus {
            progress: map.progress(),
            cells: map.cells().len(),
            done: map.cells_done(),
            elapsed_s: self.elapsed_s(),
            compute_s: map.compute_s(),
            running: map.is_running(),
            workers: self.workers(),
            x: map.x_axis().name,
            y: map.y_axis().name,
            columns: map.x_axis().len(),
            lateral: map.cells().iter().map(|c| c.result.label()).collect(),
        })
    }
}

/// `live` with the map's axis parameters and its overrides set to the base's values: equal
/// to the base when only those changed since the map was made.
pub fn off_axes(live: &Params, m: &RegimeMap) -> Params {
    let mut p = *live;
    let overrides = m.spec().axes.overrides().iter().map(|o| o.0);
    for name in [m.x_axis().name, m.y_axis().name].into_iter().chain(overrides) {
        if let Ok(v) = m.base().get(name) {
            let _ = p.set(name, v);
        }
    }
    p
}
