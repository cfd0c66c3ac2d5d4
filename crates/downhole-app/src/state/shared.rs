//! State shared between the app and the outside world (the `window.downhole` JS API on the
//! web): the status snapshots the app writes every frame ([`crate::state::status`]) and a
//! queue of commands the app drains at the start of every frame. Plain Rust, so it is tested
//! natively.

use std::cell::RefCell;
use std::rc::Rc;

use downhole_map::MapSpec;

use crate::state::saved::Prefs;
use crate::state::status::{MapStatus, Status};

/// A request from outside the app.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Set a parameter (already validated against [`Status::params`]).
    Set(String, f64),
    /// Stop the clock.
    Pause,
    /// Start the clock.
    Play,
    /// Back to t = 0.
    Reset,
    /// Open the regime map window and start computing this map around the live parameters.
    MapStart(MapSpec),
    /// Test hook: panic inside the app's next frame (`window.downhole.test_panic()`, only
    /// installed with `?test_hooks=1`).
    TestPanic,
}

/// Status plus command queue.
#[derive(Debug, Default)]
pub struct Shared {
    /// Latest status of the live run.
    pub status: Status,
    /// Latest status of the regime map (`None` before the first map).
    pub map_status: Option<MapStatus>,
    /// Commands not yet applied.
    pub commands: Vec<Command>,
    /// Notices from before the app started (e.g. unreadable saved settings), added to the
    /// app's notices when it is made.
    pub startup_notices: Vec<String>,
    /// Display preferences restored from saved settings, applied when the app is made.
    pub restore_prefs: Option<Prefs>,
    /// The app's context, to wake it up when a command arrives while it is idle (paused, or
    /// stopped by a numerical failure, it does not repaint by itself).
    pub repaint: Option<egui::Context>,
}

/// Handle shared by the app and the JS closures.
pub type SharedHandle = Rc<RefCell<Shared>>;

impl Shared {
    /// Validate and queue a parameter change; the status reflects it at once.
    /// Returns the model's error text when the value is rejected.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        let mut p = self.status.params;
        p.set(name, value).map_err(|e| e.to_string())?;
        self.status.params = p;
        self.push(Command::Set(name.to_owned(), value));
        Ok(())
    }

    /// Queue a command and wake the app up.
    fn push(&mut self, c: Command) {
        self.commands.push(c);
        self.wake();
    }

    /// Ask the app for a frame (it idles while paused).
    pub fn wake(&self) {
        if let Some(ctx) = &self.repaint {
            ctx.request_repaint();
        }
    }

    /// Queue a pause.
    pub fn pause(&mut self) {
        self.status.paused = true;
        self.push(Command::Pause);
    }

    /// Queue a play.
    pub fn play(&mut self) {
        self.status.paused = false;
        self.push(Command::Play);
    }

    /// Queue a reset.
    pub fn reset(&mut self) {
        self.push(Command::Reset);
    }

    /// Queue the start of a regime map.
    pub fn map_start(&mut self, spec: MapSpec) {
        self.push(Command::MapStart(spec));
    }

    /// Queue the test hook's panic.
    pub fn test_panic(&mut self) {
        self.push(Command::TestPanic);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_validates_before_queueing() {
        let mut sh = Shared::default();
        assert!(sh.set("rpm", 150.0).is_ok());
        assert_eq!(sh.status.params.rpm, 150.0);
        let e = sh.set("rpm", -1.0).unwrap_err();
        assert!(e.contains("'rpm'"), "{e}");
        assert!(sh.set("nope", 1.0).is_err());
        assert_eq!(sh.commands, vec![Command::Set("rpm".into(), 150.0)]);
    }

    #[test]
    fn map_start_and_the_panic_hook_are_queued() {
        let mut sh = Shared::default();
        sh.map_start(MapSpec::default());
        sh.test_panic();
        assert_eq!(sh.commands, vec![Command::MapStart(MapSpec::default()), Command::TestPanic]);
    }
}
