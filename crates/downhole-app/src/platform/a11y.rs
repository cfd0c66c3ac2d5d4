//! What the platform does for assistive technology, the same on every platform: the
//! user's display preferences ([`UserPrefs`], read by [`crate::platform::user_prefs`]) and
//! the announcements of state changes ([`StateAnnouncer`], said through the page's polite
//! live region by [`announce_states`]; natively nothing is said).
//!
//! A state is announced only once it has held for [`HOLD_S`] of simulated time, so a run that
//! flickers between two states (stick-slip cycling through its phases, a whirl that comes
//! and goes) does not chatter.

use egui_dom_a11y::DomA11yPlugin;

/// Seconds of simulated time a new state must hold before it is announced.
pub const HOLD_S: f64 = 2.0;

/// The user's display preferences (the browser's media queries; natively all off).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UserPrefs {
    /// `prefers-reduced-motion: reduce`: still the fading trails.
    pub reduced_motion: bool,
    /// `prefers-contrast: more`: the high-contrast look.
    pub more_contrast: bool,
}

/// One state string and how long it has held.
#[derive(Clone, Debug, Default, PartialEq)]
struct Held {
    /// The state announced last (or the first one seen, which is not announced: it is on
    /// screen and in the tree from the start).
    said: Option<String>,
    /// The state now and the simulated time it began.
    now: Option<(String, f64)>,
}

impl Held {
    /// Feed the state at time `t`; returns it when it is new and has held long enough.
    fn feed(&mut self, t: f64, state: &str) -> Option<String> {
        match &self.now {
            // A jump back in time (a reset) restarts the count.
            Some((s, since)) if s == state && t >= *since => {}
            _ => self.now = Some((state.to_owned(), t)),
        }
        let (s, since) = self.now.as_ref()?;
        if self.said.is_none() {
            self.said = Some(s.clone());
            return None;
        }
        (self.said.as_deref() != Some(s.as_str()) && t - since >= HOLD_S).then(|| {
            self.said = Some(s.clone());
            s.clone()
        })
    }
}

/// Decides when a change of the lateral or torsional state is announced.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StateAnnouncer {
    lateral: Held,
    torsional: Held,
}

impl StateAnnouncer {
    /// Feed the states at simulated time `t`; returns what to announce now, if anything, e.g.
    /// "State: forward whirl" or "Bit: stick-slip" (both, joined, when both changed).
    pub fn feed(&mut self, t: f64, lateral: &str, torsional: &str) -> Option<String> {
        let lat = self.lateral.feed(t, lateral).map(|s| format!("State: {s}"));
        let tor = self.torsional.feed(t, torsional).map(|s| format!("Bit: {s}"));
        match (lat, tor) {
            (Some(a), Some(b)) => Some(format!("{a}. {b}")),
            (a, b) => a.or(b),
        }
    }
}

/// Feed this frame's states to the announcer kept in `ctx`'s memory and say what it decides
/// through the live region (on the web; a no-op where no mirror is registered).
pub fn announce_states(ctx: &egui::Context, t: f64, lateral: &str, torsional: &str) {
    let id = egui::Id::unique("downhole_state_announcer");
    let said = ctx
        .data_mut(|d| d.get_temp_mut_or_default::<StateAnnouncer>(id).feed(t, lateral, torsional));
    if let Some(text) = said {
        DomA11yPlugin::announce(ctx, &text);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_change_is_said_once_after_it_has_held_for_two_seconds() {
        let mut a = StateAnnouncer::default();
        assert_eq!(a.feed(0.0, "steady", "smooth"), None, "the first state is not news");
        assert_eq!(a.feed(1.0, "whirl", "smooth"), None);
        assert_eq!(a.feed(2.9, "whirl", "smooth"), None, "held 1.9 s");
        assert_eq!(a.feed(3.0, "whirl", "smooth").as_deref(), Some("State: whirl"));
        assert_eq!(a.feed(9.0, "whirl", "smooth"), None, "said once");
        assert_eq!(a.feed(9.0, "steady", "stick-slip"), None);
        assert_eq!(
            a.feed(11.5, "steady", "stick-slip").as_deref(),
            Some("State: steady. Bit: stick-slip")
        );
    }

    #[test]
    fn flicker_is_not_said_and_a_reset_restarts_the_count() {
        let mut a = StateAnnouncer::default();
        a.feed(0.0, "steady", "stick-slip");
        let mut said = 0;
        // Twenty seconds of a state flipping every 0.5 s: nothing holds for 2 s.
        for i in 0..=40 {
            let s = if i % 2 == 0 { "steady" } else { "whirl" };
            said += usize::from(a.feed(0.5 * f64::from(i), s, "stick-slip").is_some());
        }
        assert_eq!(said, 0);
        a.feed(21.0, "whirl", "stick-slip");
        // A reset back to t = 0 while in the new state: it must hold 2 s from there.
        assert_eq!(a.feed(0.0, "whirl", "stick-slip"), None);
        assert_eq!(a.feed(1.5, "whirl", "stick-slip"), None);
        assert_eq!(a.feed(2.0, "whirl", "stick-slip").as_deref(), Some("State: whirl"));
    }
}
