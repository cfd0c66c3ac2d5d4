//! State shared between the app and the outside world (the `window.downhole` JS API on the
//! web): a status snapshot written every frame and a queue of commands the app drains at the
//! start of every frame. Plain Rust, so it is tested natively.

use std::cell::RefCell;
use std::rc::Rc;

use downhole_model::Params;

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
}

/// What the app reports every frame.
#[derive(Clone, Debug, Default)]
pub struct Status {
    /// Simulated time (s).
    pub t: f64,
    /// Parameters in use (updated at once by an accepted `set`).
    pub params: Params,
    /// Lateral state label (MODEL.md spelling).
    pub lateral_state: String,
    /// Torsional state label (MODEL.md spelling).
    pub torsional_state: String,
    /// Motion phase label.
    pub motion_phase: String,
    /// Frames per second (smoothed).
    pub fps: f64,
    /// Simulated seconds per wall-clock second (smoothed).
    pub realtime_factor: f64,
    /// Whether the clock is stopped.
    pub paused: bool,
    /// The notices currently shown.
    pub notices: Vec<String>,
    /// Physics time per frame (ms, smoothed; 0 in test mode).
    pub physics_ms: f64,
    /// UI time per frame (ms, smoothed, without rendering; 0 in test mode).
    pub ui_ms: f64,
    /// The numerical failure that stopped the run (the model's text), if any.
    pub failure: Option<String>,
    /// Frames rendered so far.
    pub frames: u64,
}

/// Escape a string for JSON.
fn json_str(s: &str) -> String {
    let mut o = String::with_capacity(s.len() + 2);
    o.push('"');
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            '\r' => o.push_str("\\r"),
            '\t' => o.push_str("\\t"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

/// A finite number for JSON (`null` otherwise).
fn json_num(v: f64) -> String {
    if v.is_finite() { format!("{v}") } else { "null".to_owned() }
}

impl Status {
    /// The status as a JSON object string.
    pub fn to_json(&self) -> String {
        let notices: Vec<String> = self.notices.iter().map(|n| json_str(n)).collect();
        format!(
            "{{\"t\":{},\"alpha_deg\":{},\"wob_kn\":{},\"rpm\":{},\"lateral_state\":{},\
             \"torsional_state\":{},\"motion_phase\":{},\"fps\":{},\"realtime_factor\":{},\
             \"paused\":{},\"notices\":[{}],\"physics_ms\":{},\"ui_ms\":{},\"failure\":{},\
             \"frames\":{}}}",
            json_num(self.t),
            json_num(self.params.alpha_deg),
            json_num(self.params.wob_kn),
            json_num(self.params.rpm),
            json_str(&self.lateral_state),
            json_str(&self.torsional_state),
            json_str(&self.motion_phase),
            json_num(self.fps),
            json_num(self.realtime_factor),
            self.paused,
            notices.join(","),
            json_num(self.physics_ms),
            json_num(self.ui_ms),
            self.failure.as_deref().map(json_str).unwrap_or_else(|| "null".to_owned()),
            self.frames
        )
    }
}

/// Status plus command queue.
#[derive(Debug, Default)]
pub struct Shared {
    /// Latest status.
    pub status: Status,
    /// Commands not yet applied.
    pub commands: Vec<Command>,
    /// Notices from before the app started (e.g. unreadable saved settings), moved into the
    /// app's notices on its first frame.
    pub startup_notices: Vec<String>,
    /// Display preferences restored from saved settings, applied on the first frame.
    pub restore_prefs: Option<crate::saved_state::Prefs>,
    /// What was last written to browser storage (to write only on change).
    pub last_saved: Option<crate::saved_state::Saved>,
    /// Test hook: panic inside the app on the next frame (`window.downhole.test_panic()`,
    /// only installed with `?test_hooks=1`).
    pub test_panic: bool,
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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_json_has_the_contract_fields() {
        let s = Status {
            t: 1.5,
            lateral_state: "stick-slip".into(),
            torsional_state: "bit stick-slip".into(),
            motion_phase: "creeping".into(),
            notices: vec!["bad \"x\"\n".into()],
            fps: f64::NAN,
            frames: 7,
            ..Status::default()
        };
        let j = s.to_json();
        assert!(j.starts_with("{\"t\":1.5,\"alpha_deg\":90,\"wob_kn\":100,\"rpm\":60,"), "{j}");
        assert!(j.contains("\"lateral_state\":\"stick-slip\""));
        assert!(j.contains("\"notices\":[\"bad \\\"x\\\"\\n\"]"), "{j}");
        assert!(j.contains("\"fps\":null"));
        assert!(j.contains("\"paused\":false") && j.ends_with("\"frames\":7}"));
        assert!(j.contains("\"failure\":null,"), "{j}");
        assert!(j.contains("\"physics_ms\":0,\"ui_ms\":0,"), "{j}");
        let f = Status { failure: Some("the \"state\"".into()), ..Status::default() };
        assert!(f.to_json().contains("\"failure\":\"the \\\"state\\\"\","), "{}", f.to_json());
    }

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
}
