//! The bit speed's peaks and troughs, for the converging test.

use crate::settle::tolerances::*;

/// A peak or trough of the bit speed.
#[derive(Clone, Copy, Debug)]
pub(super) struct Extremum {
    /// φ̇ there (rad/s).
    pub(super) value: f64,
    /// Its time (s).
    pub(super) t: f64,
}

/// The bit speed's peaks and troughs, each confirmed once φ̇ has moved back from it by the
/// hysteresis: the last four, alternating, newest last.
#[derive(Clone, Debug)]
pub(super) struct Extrema {
    pub(super) hysteresis: f64,
    /// The direction φ̇ moves in: `None` before it has moved by the hysteresis.
    pub(super) rising: Option<bool>,
    /// The extreme value of the current run (the highest while rising, the lowest while
    /// falling); before a direction is known, the highest.
    pub(super) run: Extremum,
    /// The lowest value before a direction is known.
    pub(super) run_low: Extremum,
    pub(super) last: [Option<Extremum>; 4],
}

impl Extrema {
    pub(super) fn new(hysteresis: f64) -> Self {
        let none = Extremum { value: f64::NAN, t: 0.0 };
        Self { hysteresis, rising: None, run: none, run_low: none, last: [None; 4] }
    }

    pub(super) fn confirm(&mut self, e: Extremum) {
        self.last.rotate_left(1);
        self.last[3] = Some(e);
    }

    /// Take the next sample; true when it confirmed a peak or a trough.
    pub(super) fn push(&mut self, w: f64, t: f64) -> bool {
        let here = Extremum { value: w, t };
        let h = self.hysteresis;
        match self.rising {
            None => {
                if self.run.value.is_nan() || w > self.run.value {
                    self.run = here;
                }
                if self.run_low.value.is_nan() || w < self.run_low.value {
                    self.run_low = here;
                }
                if w >= self.run_low.value + h {
                    self.rising = Some(true);
                } else if w <= self.run.value - h {
                    self.rising = Some(false);
                    self.run = self.run_low;
                }
                false
            }
            Some(rising) => {
                let further = if rising { w > self.run.value } else { w < self.run.value };
                let back = if rising { w < self.run.value - h } else { w > self.run.value + h };
                if further {
                    self.run = here;
                } else if back {
                    self.confirm(self.run);
                    self.rising = Some(!rising);
                    self.run = here;
                    return true;
                }
                false
            }
        }
    }

    /// True when each of the last three swings (peak to trough or back) is smaller than the
    /// one before by at least [`DECAY_MIN`].
    pub(super) fn decaying(&self) -> bool {
        let Some([e0, e1, e2, e3]) = self.four() else { return false };
        let swing = |a: Extremum, b: Extremum| (a.value - b.value).abs();
        let (s1, s2, s3) = (swing(e0, e1), swing(e1, e2), swing(e2, e3));
        s2 <= (1.0 - DECAY_MIN) * s1 && s3 <= (1.0 - DECAY_MIN) * s2
    }

    /// The last four extrema, oldest first, once there are four.
    pub(super) fn four(&self) -> Option<[Extremum; 4]> {
        Some([self.last[0]?, self.last[1]?, self.last[2]?, self.last[3]?])
    }
}
