//! Top drive: PI speed controller and the drill pipe as a torsional spring–damper.

/// Constants of the top drive and pipe, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TopDrive {
    /// Speed set point Ω (rad/s).
    pub omega: f64,
    /// Proportional gain (N·m·s/rad).
    pub kp: f64,
    /// Integral gain (N·m/rad).
    pub ki: f64,
    /// Pipe torsional stiffness (N·m/rad).
    pub k_tors: f64,
    /// Pipe internal damping (N·m·s/rad).
    pub c_tors: f64,
}

impl TopDrive {
    /// T_motor = kp (Ω − θ̇) + ki ξ.
    #[inline]
    pub fn motor_torque(&self, theta_dot: f64, xi: f64) -> f64 {
        self.kp * (self.omega - theta_dot) + self.ki * xi
    }

    /// T_string = k_t (θ − φ) + c_t (θ̇ − φ̇): torque the pipe applies to the BHA.
    #[inline]
    pub fn string_torque(&self, phi: f64, theta: f64, phi_dot: f64, theta_dot: f64) -> f64 {
        self.k_tors * (theta - phi) + self.c_tors * (theta_dot - phi_dot)
    }
}
