//! The driver loop ([`downhole_model::drive`]): where a drive is cut into stretches never
//! changes the trajectory or what is recorded, it lands on every record-grid step and every
//! row step, and a watch that says stop stops it at that landing.
#![allow(clippy::unwrap_used, clippy::expect_used)] // test code: a panic is a failure

mod common;
use downhole_model::drive::{DriveEnd, Landings, Watch, drive};
use downhole_model::{Integrator, MotionPhase, Recorder, STATE_LEN, Sample, Simulation, State};

/// Writes down every landing: its step, whether it was recorded, the state's bits.
#[derive(Default)]
struct Log {
    landings: Vec<(u64, bool, [u64; STATE_LEN])>,
    stop_at: Option<u64>,
}

impl Watch for Log {
    fn landed(
        &mut self,
        sim: &Simulation,
        _recorder: &Recorder,
        s: &Sample,
        recorded: Option<Result<MotionPhase, &'static str>>,
    ) -> Result<bool, &'static str> {
        let bits = s.state.to_array().map(f64::to_bits);
        self.landings.push((sim.steps(), recorded.is_some(), bits));
        Ok(self.stop_at != Some(sim.steps()))
    }
}

const AT: Landings = Landings { record_every: 7, look_every: 10, window_from: 50, last: Some(333) };

/// Drive a fresh run of `integrator` to step 333 in stretches of `chunks` steps (the last
/// repeated); the recorded landings and the recorder's window afterwards.
fn driven(integrator: Integrator, chunks: &[u64]) -> (Vec<(u64, [u64; STATE_LEN])>, usize, u64) {
    let p = common::params(&[("rpm", 80.0)]);
    let mut sim = Simulation::with_integrator(p, integrator, State::default()).unwrap();
    let mut recorder = Recorder::new(sim.model(), 100);
    let mut log = Log::default();
    let mut k = 0;
    while sim.steps() < 333 {
        let n = chunks[k.min(chunks.len() - 1)].min(333 - sim.steps());
        let d = drive(&mut sim, &mut recorder, AT, n, &mut log);
        assert_eq!((d.steps, d.end), (n, DriveEnd::Done));
        k += 1;
    }
    let recorded = log.landings.iter().filter(|l| l.1).map(|l| (l.0, l.2)).collect();
    (recorded, recorder.window().len(), recorder.phase_counts().iter().sum())
}

#[test]
fn stretches_do_not_change_what_is_recorded() {
    for integrator in [Integrator::Rk4, Integrator::Adaptive { rtol: 1e-6 }] {
        let whole = driven(integrator, &[333]);
        for chunks in [&[1][..], &[3, 11, 2], &[50, 1, 100]] {
            assert_eq!(driven(integrator, chunks), whole, "{integrator:?} in {chunks:?}");
        }
        let steps: Vec<u64> = whole.0.iter().map(|r| r.0).collect();
        let mut grid: Vec<u64> = (1..=47).map(|k| 7 * k).collect();
        grid.push(333); // the run's last step is recorded off the grid
        assert_eq!(steps, grid, "{integrator:?}: every record step, and the last");
        // Window from step 50: the recorded steps 56, 63, …, 329 and 333.
        assert_eq!(whole.1, grid.iter().filter(|&&s| s >= 50).count());
        assert_eq!(whole.2, 48 * 7, "each sample stands for the record interval");
    }
}

#[test]
fn it_lands_on_every_row_and_stops_where_the_watch_says() {
    let p = common::params(&[]);
    let mut sim = Simulation::new(p).unwrap();
    let mut recorder = Recorder::new(sim.model(), 100);
    let mut log = Log { stop_at: Some(40), ..Log::default() };
    let d = drive(&mut sim, &mut recorder, AT, 1000, &mut log);
    assert_eq!((d.steps, d.end), (40, DriveEnd::Stopped));
    let steps: Vec<u64> = log.landings.iter().map(|l| l.0).collect();
    assert_eq!(steps, [7, 10, 14, 20, 21, 28, 30, 35, 40]);
    let d = drive(&mut sim, &mut recorder, AT, 5, &mut log);
    assert_eq!((d.steps, d.end, sim.steps()), (5, DriveEnd::Done, 45));
    assert_eq!(log.landings.last().map(|l| (l.0, l.1)), Some((45, false)), "off the grids");
}
