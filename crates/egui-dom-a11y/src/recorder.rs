//! A [`Host`] without a DOM, for tests: it keeps every operation it was given and what it was
//! asked to say, and hands the plugin the DOM events a test queues. Clones share their
//! contents, so a test keeps one clone and gives the other to the plugin.

use std::sync::{Arc, Mutex, PoisonError};

use crate::mirror::{DomEvent, DomOp, Mirror};
use crate::plugin::Host;

/// The recording host.
#[derive(Clone, Debug, Default)]
pub struct Recorder {
    ops: Arc<Mutex<Vec<DomOp>>>,
    events: Arc<Mutex<Vec<(String, DomEvent)>>>,
    said: Arc<Mutex<Vec<String>>>,
}

impl Recorder {
    /// Every operation applied so far, in order.
    pub fn ops(&self) -> Vec<DomOp> {
        self.ops.lock().unwrap_or_else(PoisonError::into_inner).clone()
    }

    /// Queue a DOM event on the element with DOM id `dom_id`, for the next frame.
    pub fn push_event(&self, dom_id: &str, event: DomEvent) {
        let mut events = self.events.lock().unwrap_or_else(PoisonError::into_inner);
        events.push((dom_id.to_owned(), event));
    }

    /// Everything announced so far.
    pub fn said(&self) -> Vec<String> {
        self.said.lock().unwrap_or_else(PoisonError::into_inner).clone()
    }
}

impl Host for Recorder {
    fn setup(&mut self, _ctx: &egui::Context) {}

    fn apply(&mut self, _mirror: &Mirror, ops: &[DomOp]) {
        self.ops.lock().unwrap_or_else(PoisonError::into_inner).extend_from_slice(ops);
    }

    fn take_events(&mut self) -> Vec<(String, DomEvent)> {
        std::mem::take(&mut *self.events.lock().unwrap_or_else(PoisonError::into_inner))
    }

    fn has_focus(&self) -> bool {
        false
    }

    fn announce(&mut self, text: &str) {
        self.said.lock().unwrap_or_else(PoisonError::into_inner).push(text.to_owned());
    }
}
