//! The regime map on every core, natively: a pool of threads that take cells from a shared
//! queue, the native twin of the web's Web Worker pool (`platform/web/workers.rs`), with the
//! same job and reply types (`downhole_map`) and the same [`CellPool`] interface. Once per
//! frame [`CellPool::pump`] hands the finished cells to the [`RegimeMap`] and queues its
//! waiting cells; a cancelled or replaced map has a new generation, so its queued cells are
//! dropped and its late results ignored.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Condvar, Mutex, PoisonError};
use std::thread::JoinHandle;

use downhole_map::{CellJob, CellReply};

use crate::map::{CellPool, RegimeMap};

/// The queue the threads take cells from.
#[derive(Default)]
struct Queue {
    jobs: Mutex<VecDeque<CellJob>>,
    wake: Condvar,
    stop: AtomicBool,
}

/// The pool of map threads (stopped when dropped).
pub struct MapThreads {
    queue: Arc<Queue>,
    replies: Receiver<CellReply>,
    generation: u32,
    threads: Vec<JoinHandle<()>>,
}

impl std::fmt::Debug for MapThreads {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "MapThreads({})", self.threads.len())
    }
}

impl MapThreads {
    /// Start `n` threads; `None` for 0 or when the system refuses threads.
    pub fn spawn(n: usize) -> Option<Self> {
        let queue = Arc::new(Queue::default());
        let (send, replies) = channel();
        let mut threads = Vec::new();
        for i in 0..n {
            let (q, s) = (Arc::clone(&queue), send.clone());
            let spawned =
                std::thread::Builder::new().name(format!("map-{i}")).spawn(move || work(&q, &s));
            match spawned {
                Ok(t) => threads.push(t),
                Err(e) => log::warn!("map thread {i} did not start: {e}"),
            }
        }
        (!threads.is_empty()).then_some(Self { queue, replies, generation: 0, threads })
    }
}

/// Start a pool of `n` map threads ([`crate::map::pool::StartPool`]).
pub fn start_cell_pool(n: usize) -> Option<Box<dyn CellPool>> {
    MapThreads::spawn(n).map(|p| Box::new(p) as Box<dyn CellPool>)
}

impl CellPool for MapThreads {
    /// Threads computing cells.
    fn alive(&self) -> usize {
        self.threads.len()
    }

    /// Hand finished cells to the map and queue its waiting cells. Call once per frame.
    fn pump(&mut self, map: &mut RegimeMap) {
        let mut jobs = self.queue.jobs.lock().unwrap_or_else(PoisonError::into_inner);
        if self.generation != map.generation() {
            jobs.clear();
            self.generation = map.generation();
        }
        while let Ok(reply) = self.replies.try_recv() {
            map.finish_reply(reply);
        }
        let mut queued = false;
        while let Some(job) = map.next_cell_job() {
            jobs.push_back(job);
            queued = true;
        }
        drop(jobs);
        if queued {
            self.queue.wake.notify_all();
        }
    }
}

impl Drop for MapThreads {
    fn drop(&mut self) {
        self.queue.stop.store(true, Ordering::Relaxed);
        self.queue.jobs.lock().unwrap_or_else(PoisonError::into_inner).clear();
        self.queue.wake.notify_all();
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

/// A thread's loop: take a cell, compute it, send the reply; until the pool stops.
fn work(queue: &Queue, replies: &Sender<CellReply>) {
    loop {
        let job = {
            let mut jobs = queue.jobs.lock().unwrap_or_else(PoisonError::into_inner);
            loop {
                if queue.stop.load(Ordering::Relaxed) {
                    return;
                }
                if let Some(job) = jobs.pop_front() {
                    break job;
                }
                jobs = queue.wake.wait(jobs).unwrap_or_else(PoisonError::into_inner);
            }
        };
        let reply = std::panic::catch_unwind(|| job.compute()).unwrap_or_else(|_| CellReply {
            generation: job.generation,
            cell: job.cell,
            outcome: Err("the cell's computation panicked".to_owned()),
        });
        if replies.send(reply).is_err() {
            return;
        }
    }
}
