//! The regime map on every core the browser offers: a pool of Web Workers, each running
//! the `downhole-map-worker` wasm module (the model only). The protocol is in the
//! `downhole_map` crate.
//!
//! Once per frame, [`CellPool::pump`] moves every waiting cell of the [`RegimeMap`] into
//! the pool's queue and hands the workers' results back to the map. A worker that answers
//! takes its next cell from the queue at once, in its message callback, so the workers never
//! wait for a frame (frames can be slow: 1.5–5 fps in software-rendered headless Chromium).
//! A cancelled or replaced map has a new generation: the queue is emptied and late results
//! are dropped by the map.
//!
//! The pool is started with the first map. A worker that fails (its script or wasm does not
//! load, or it crashes) is dropped and its cell handed out again. With no worker left the
//! map falls back to the per-frame budget on the UI thread ([`crate::map::MapPanel`]).

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

use downhole_map::{CellJob, CellReply, READY};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

use crate::map::{CellPool, CellResult, RegimeMap};
use crate::platform::web::clock::now_s;

/// The worker's loader script, written by Trunk next to index.html (`data-loader-shim`).
const WORKER_SCRIPT: &str = "./downhole-map-worker_loader.js";
/// At most this many workers, whatever the browser reports.
const MAX_WORKERS: usize = 8;
/// A worker that has not said it is ready this long after it was started is given up (its
/// wasm did not load: that fails inside the worker without an error event).
const READY_TIMEOUT_S: f64 = 20.0;

/// A worker's two callbacks (kept alive as long as the pool).
type Callbacks = (Closure<dyn FnMut(web_sys::MessageEvent)>, Closure<dyn FnMut(web_sys::Event)>);

/// What a worker said, kept until the next frame.
enum Event {
    /// A worker's reply text, with the job it was computing (taken off its slot).
    Reply(Option<(u32, usize)>, String),
    Failed(usize, String),
}

/// A worker as its callbacks see it.
struct Slot {
    worker: web_sys::Worker,
    ready: bool,
    alive: bool,
    /// The job it is computing: (generation, cell).
    job: Option<(u32, usize)>,
}

/// State shared by the pool and the workers' callbacks (all on the UI thread).
struct Shared {
    slots: Vec<Slot>,
    queue: VecDeque<CellJob>,
    /// The generation of the map whose cells are queued.
    generation: u32,
    events: VecDeque<Event>,
}

impl Shared {
    /// Give worker `i` the next queued cell, if it is idle and one is waiting.
    fn feed(&mut self, i: usize) {
        let slot = &self.slots[i];
        if !(slot.alive && slot.ready && slot.job.is_none()) {
            return;
        }
        let Some(job) = self.queue.pop_front() else { return };
        let numbers = js_sys::Float64Array::from(job.encode().as_slice());
        match self.slots[i].worker.post_message(&numbers) {
            Ok(()) => self.slots[i].job = Some((job.generation, job.cell as usize)),
            Err(e) => {
                self.queue.push_front(job);
                self.events.push_back(Event::Failed(i, format!("post failed: {e:?}")));
            }
        }
    }
}

/// The pool of map workers.
pub struct MapWorkers {
    shared: Rc<RefCell<Shared>>,
    started_at: f64,
    // The callbacks live as long as the pool.
    _callbacks: Vec<Callbacks>,
}

impl std::fmt::Debug for MapWorkers {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "MapWorkers({} alive)", self.alive())
    }
}

/// How many workers the web app starts: one per logical core the browser reports
/// (`navigator.hardwareConcurrency`), 1 to [`MAX_WORKERS`].
pub fn browser_cores() -> usize {
    web_sys::window()
        .map(|w| w.navigator().hardware_concurrency())
        .filter(|c| c.is_finite() && *c >= 1.0)
        .map_or(1, |c| (c as usize).min(MAX_WORKERS))
}

impl MapWorkers {
    /// Start `n` workers (at most [`MAX_WORKERS`]); `None` for 0 or when the browser cannot
    /// start any (no Worker support).
    pub fn spawn(n: usize) -> Option<Self> {
        let shared = Rc::new(RefCell::new(Shared {
            slots: Vec::new(),
            queue: VecDeque::new(),
            generation: 0,
            events: VecDeque::new(),
        }));
        let mut callbacks = Vec::new();
        for i in 0..n.min(MAX_WORKERS) {
            match web_sys::Worker::new(WORKER_SCRIPT) {
                Ok(worker) => {
                    callbacks.push(listen(i, &worker, &shared));
                    shared.borrow_mut().slots.push(Slot {
                        worker,
                        ready: false,
                        alive: true,
                        job: None,
                    });
                }
                Err(e) => log::warn!("map worker {i} did not start: {e:?}"),
            }
        }
        let started = !shared.borrow().slots.is_empty();
        started.then_some(Self { shared, started_at: now_s(), _callbacks: callbacks })
    }
}

/// Start a pool of `n` map workers ([`crate::map::pool::StartPool`]).
pub fn start_cell_pool(n: usize) -> Option<Box<dyn CellPool>> {
    MapWorkers::spawn(n).map(|p| Box::new(p) as Box<dyn CellPool>)
}

impl CellPool for MapWorkers {
    /// Workers still usable (started, not failed).
    fn alive(&self) -> usize {
        self.shared.borrow().slots.iter().filter(|s| s.alive).count()
    }

    /// Hand the workers' results to the map, queue the map's waiting cells, and start every
    /// idle worker. Call once per frame.
    fn pump(&mut self, map: &mut RegimeMap) {
        let mut sh = self.shared.borrow_mut();
        if sh.generation != map.generation() {
            // Cancelled or replaced: the queued cells belong to a map that is gone.
            sh.queue.clear();
            sh.generation = map.generation();
        }
        if now_s() - self.started_at > READY_TIMEOUT_S {
            for i in 0..sh.slots.len() {
                if sh.slots[i].alive && !sh.slots[i].ready {
                    let msg = format!("not ready after {READY_TIMEOUT_S} s");
                    sh.events.push_back(Event::Failed(i, msg));
                }
            }
        }
        while let Some(ev) = sh.events.pop_front() {
            match ev {
                Event::Reply(job, text) => match CellReply::decode(&text) {
                    Some(reply) if job == Some((reply.generation, reply.cell as usize)) => {
                        map.finish_reply(reply);
                    }
                    // Not the answer to its job (a worker from another build?): the cell
                    // fails rather than waiting forever.
                    _ => {
                        if let Some((g, k)) = job {
                            let why = format!("the map worker answered {text:?}");
                            map.finish(g, k, CellResult::Failed(why));
                        }
                    }
                },
                Event::Failed(i, msg) => {
                    let slot = &mut sh.slots[i];
                    if slot.alive {
                        log::warn!("map worker {i} failed: {msg}");
                        slot.alive = false;
                        slot.worker.terminate();
                        if let Some((g, k)) = slot.job.take() {
                            map.release(g, k);
                        }
                    }
                }
            }
        }
        if sh.slots.iter().all(|s| !s.alive) {
            // Nobody left to compute the queued cells: give them back (the map goes on on
            // the UI thread).
            while let Some(job) = sh.queue.pop_front() {
                map.release(job.generation, job.cell as usize);
            }
            return;
        }
        while let Some(job) = map.next_cell_job() {
            sh.queue.push_back(job);
        }
        for i in 0..sh.slots.len() {
            sh.feed(i);
        }
    }
}

/// Install worker `i`'s callbacks: a reply is kept for the frame and the worker gets its
/// next cell at once; an error marks it failed.
fn listen(i: usize, worker: &web_sys::Worker, shared: &Rc<RefCell<Shared>>) -> Callbacks {
    let sh = Rc::clone(shared);
    let on_message =
        Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |ev: web_sys::MessageEvent| {
            let text = ev.data().as_string().unwrap_or_default();
            let mut sh = sh.borrow_mut();
            if text == READY {
                sh.slots[i].ready = true;
            } else {
                let job = sh.slots[i].job.take();
                sh.events.push_back(Event::Reply(job, text));
            }
            sh.feed(i);
        });
    let sh = Rc::clone(shared);
    let on_error = Closure::<dyn FnMut(web_sys::Event)>::new(move |ev: web_sys::Event| {
        ev.prevent_default();
        // An error inside the worker is an ErrorEvent; a script that fails to load is a
        // plain Event.
        let msg = ev.dyn_ref::<web_sys::ErrorEvent>().map_or_else(
            || "the worker script did not load".to_owned(),
            web_sys::ErrorEvent::message,
        );
        sh.borrow_mut().events.push_back(Event::Failed(i, msg));
    });
    worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
    (on_message, on_error)
}
