//! The state vector `s = (x, y, φ, θ, vx, vy, φ̇, θ̇, ξ)`.

use core::ops::{Add, Mul};

/// Number of state variables.
pub const STATE_LEN: usize = 9;

/// The model state (SI units). `xi` is the top-drive controller's integral state
/// ξ = ∫(Ω − θ̇) dt.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct State {
    /// Lateral displacement of the rotor centre toward x (m).
    pub x: f64,
    /// Lateral displacement toward the high side (m).
    pub y: f64,
    /// BHA / bit rotation angle (rad), positive with the drilling rotation.
    pub phi: f64,
    /// Top-drive rotation angle (rad).
    pub theta: f64,
    /// Lateral velocity along x (m/s).
    pub vx: f64,
    /// Lateral velocity along y (m/s).
    pub vy: f64,
    /// BHA / bit rotary speed (rad/s).
    pub phi_dot: f64,
    /// Top-drive rotary speed (rad/s).
    pub theta_dot: f64,
    /// Controller integral state (rad).
    pub xi: f64,
}

impl State {
    /// As an array in the documented order.
    pub fn to_array(self) -> [f64; STATE_LEN] {
        [
            self.x,
            self.y,
            self.phi,
            self.theta,
            self.vx,
            self.vy,
            self.phi_dot,
            self.theta_dot,
            self.xi,
        ]
    }

    /// From an array in the documented order.
    pub fn from_array(a: [f64; STATE_LEN]) -> Self {
        Self {
            x: a[0],
            y: a[1],
            phi: a[2],
            theta: a[3],
            vx: a[4],
            vy: a[5],
            phi_dot: a[6],
            theta_dot: a[7],
            xi: a[8],
        }
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}

impl Add for State {
    type Output = State;
    #[inline(always)]
    fn add(self, o: State) -> State {
        State {
            x: self.x + o.x,
            y: self.y + o.y,
            phi: self.phi + o.phi,
            theta: self.theta + o.theta,
            vx: self.vx + o.vx,
            vy: self.vy + o.vy,
            phi_dot: self.phi_dot + o.phi_dot,
            theta_dot: self.theta_dot + o.theta_dot,
            xi: self.xi + o.xi,
        }
    }
}

impl Mul<State> for f64 {
    type Output = State;
    #[inline(always)]
    fn mul(self, s: State) -> State {
        State {
            x: self * s.x,
            y: self * s.y,
            phi: self * s.phi,
            theta: self * s.theta,
            vx: self * s.vx,
            vy: self * s.vy,
            phi_dot: self * s.phi_dot,
            theta_dot: self * s.theta_dot,
            xi: self * s.xi,
        }
    }
}
