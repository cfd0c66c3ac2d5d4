//! Equations of motion `M(φ) q̈ = f` (MODEL.md section 4), their closed-form solve, the
//! observables of one state (section 5) and the total energy.

use crate::bit::BitLaw;
use crate::contact::{WallContact, WallLaw};
use crate::derived::Derived;
use crate::fluid::FluidLaw;
use crate::math::{atan2, sin_cos, sqrt};
use crate::params::Params;
use crate::state::State;
use crate::top_drive::TopDrive;
use core::f64::consts::{FRAC_PI_2, PI};
use glam::DVec2;

/// The assembled model: parameters, derived constants and the force laws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Model {
    /// Parameters this model was built from.
    pub params: Params,
    /// Derived constants.
    pub derived: Derived,
    /// Wall-contact law.
    pub wall: WallLaw,
    /// Fluid force law.
    pub fluid: FluidLaw,
    /// Bit–rock law.
    pub bit: BitLaw,
    /// Top drive and pipe.
    pub top_drive: TopDrive,
}

/// Everything observable at one instant (MODEL.md section 5), SI units.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Simulated time (s).
    pub t: f64,
    /// The state.
    pub state: State,
    /// Wall normal force F_n ≥ 0 (N).
    pub normal_force: f64,
    /// Slip velocity of the contact point (m/s); zero off the wall.
    pub slip_velocity: f64,
    /// Torque the pipe applies to the BHA (N·m).
    pub string_torque: f64,
    /// Bit–rock torque resisting rotation (N·m).
    pub bit_torque: f64,
    /// Wall friction torque on φ (N·m), −R μ F_n.
    pub wall_torque: f64,
    /// Top-drive motor torque (N·m).
    pub motor_torque: f64,
    /// Wall friction force magnitude |μ| F_n (N).
    pub friction_force: f64,
    /// Radial position r = |(x, y)| (m).
    pub r: f64,
    /// Whirl angle ψ = atan2(y, x) (rad).
    pub psi: f64,
    /// Angle from the low side β = wrap(ψ + 90°) (rad), in (−π, π].
    pub beta: f64,
    /// Penetration r − δ (m); negative off the wall.
    pub penetration: f64,
}

/// The columns of a recorded trace (CLI `run` CSV, the app's CSV export), SI units, in the
/// order of [`Sample::trace_row`].
pub const TRACE_COLUMNS: [&str; 16] = [
    "t",
    "x",
    "y",
    "phi",
    "theta",
    "vx",
    "vy",
    "phi_dot",
    "theta_dot",
    "xi",
    "normal_force",
    "slip_velocity",
    "string_torque",
    "bit_torque",
    "wall_torque",
    "motor_torque",
];

impl Sample {
    /// The values of [`TRACE_COLUMNS`] for this sample.
    pub fn trace_row(&self) -> [f64; 16] {
        let st = &self.state;
        [
            self.t,
            st.x,
            st.y,
            st.phi,
            st.theta,
            st.vx,
            st.vy,
            st.phi_dot,
            st.theta_dot,
            st.xi,
            self.normal_force,
            self.slip_velocity,
            self.string_torque,
            self.bit_torque,
            self.wall_torque,
            self.motor_torque,
        ]
    }

    /// True when the rotor touches the wall (F_n > 0).
    pub fn in_contact(&self) -> bool {
        self.normal_force > 0.0
    }

    /// β in degrees.
    pub fn beta_deg(&self) -> f64 {
        self.beta.to_degrees()
    }
}

impl Model {
    /// Build the model. `params` should be valid ([`Params::validate`]); the simulation
    /// front end ([`crate::Simulation`]) guarantees it.
    pub fn new(params: &Params) -> Self {
        let d = Derived::new(params);
        Self {
            params: *params,
            derived: d,
            wall: WallLaw {
                clearance: d.clearance,
                collar_r: d.collar_r,
                k_wall: params.k_wall,
                c_wall: d.c_wall,
                mu_s: params.mu_s,
                mu_k: params.mu_k,
                v_stribeck: params.v_stribeck,
                v_reg: params.v_reg,
            },
            fluid: FluidLaw { c_lat: d.c_lat, c_drag: d.c_drag, swirl: params.fluid_swirl },
            bit: BitLaw {
                wob_times_radius: d.wob * params.bit_r,
                mu_sb: params.mu_sb,
                mu_cb: params.mu_cb,
                gamma_b: params.gamma_b,
                w_reg: params.w_reg,
            },
            top_drive: TopDrive {
                omega: d.omega,
                kp: params.kp,
                ki: params.ki,
                k_tors: params.k_tors,
                c_tors: params.c_tors,
            },
        }
    }

    /// Time derivative of the state: the right-hand side of the state-space form.
    #[inline]
    pub fn rhs(&self, s: &State) -> State {
        let d = &self.derived;
        let pos = DVec2::new(s.x, s.y);
        let vel = DVec2::new(s.vx, s.vy);
        let (sin_phi, cos_phi) = sin_cos(s.phi);

        let wall = self.wall.evaluate(pos, vel, s.phi_dot);
        let fluid = self.fluid.force(pos, vel, s.phi_dot);
        let t_string = self.top_drive.string_torque(s.phi, s.theta, s.phi_dot, s.theta_dot);
        let t_motor = self.top_drive.motor_torque(s.theta_dot, s.xi);
        let t_bit = self.bit.torque(s.phi_dot);

        let centrifugal = d.me * s.phi_dot * s.phi_dot;
        let fx = centrifugal * cos_phi - d.k_eff * s.x + wall.force.x + fluid.x;
        let fy = centrifugal * sin_phi - d.k_eff * s.y - d.gravity_load + wall.force.y + fluid.y;
        let fphi =
            t_string - self.params.c_visc * s.phi_dot - d.gravity_load * self.params.ecc * cos_phi
                + wall.torque
                - t_bit;
        let ftheta = t_motor - t_string;

        // Closed-form solve of the 3×3 block
        //   | a      0     −b s |
        //   | 0      a      b c |  with a = M_l, b = m e, s = sin φ, c = cos φ.
        //   | −b s   b c    J   |
        // Solution: φ̈ = (f_φ + b (s f_x − c f_y)/a) / (J − b²/a), then a_x, a_y.
        let inv_a = d.inv_lateral_mass;
        let b = d.me;
        let phi_ddot = (fphi + b * (sin_phi * fx - cos_phi * fy) * inv_a) * d.inv_reduced_j_phi;
        let ax = (fx + b * sin_phi * phi_ddot) * inv_a;
        let ay = (fy - b * cos_phi * phi_ddot) * inv_a;

        State {
            x: s.vx,
            y: s.vy,
            phi: s.phi_dot,
            theta: s.theta_dot,
            vx: ax,
            vy: ay,
            phi_dot: phi_ddot,
            theta_dot: ftheta * d.inv_j_td,
            xi: d.omega - s.theta_dot,
        }
    }

    /// The wall contact at state `s`.
    pub fn wall_contact(&self, s: &State) -> WallContact {
        self.wall.evaluate(DVec2::new(s.x, s.y), DVec2::new(s.vx, s.vy), s.phi_dot)
    }

    /// All observables of state `s` at time `t`.
    pub fn observe(&self, t: f64, s: &State) -> Sample {
        let wall = self.wall_contact(s);
        let psi = atan2(s.y, s.x);
        let mut beta = psi + FRAC_PI_2;
        if beta > PI {
            beta -= 2.0 * PI;
        }
        Sample {
            t,
            state: *s,
            normal_force: wall.normal_force,
            slip_velocity: if wall.normal_force > 0.0 { wall.slip_velocity } else { 0.0 },
            string_torque: self.top_drive.string_torque(s.phi, s.theta, s.phi_dot, s.theta_dot),
            bit_torque: self.bit.torque(s.phi_dot),
            wall_torque: wall.torque,
            motor_torque: self.top_drive.motor_torque(s.theta_dot, s.xi),
            friction_force: (wall.mu * wall.normal_force).abs(),
            r: sqrt(s.x * s.x + s.y * s.y),
            psi,
            beta,
            penetration: wall.penetration,
        }
    }

    /// Total mechanical energy E = T + V (J) of MODEL.md section 4. It is conserved when
    /// damping, friction, drive, bit and swirl are all off.
    pub fn energy(&self, s: &State) -> f64 {
        let d = &self.derived;
        let (sin_phi, cos_phi) = sin_cos(s.phi);
        let kinetic = 0.5 * d.lateral_mass * (s.vx * s.vx + s.vy * s.vy)
            + d.me * s.phi_dot * (s.vy * cos_phi - s.vx * sin_phi)
            + 0.5 * d.j_phi * s.phi_dot * s.phi_dot
            + 0.5 * self.params.j_td * s.theta_dot * s.theta_dot;
        let twist = s.theta - s.phi;
        let pen = sqrt(s.x * s.x + s.y * s.y) - d.clearance;
        let wall = if pen > 0.0 { 0.5 * self.params.k_wall * pen * pen } else { 0.0 };
        let potential = 0.5 * d.k_eff * (s.x * s.x + s.y * s.y)
            + d.gravity_load * (s.y + self.params.ecc * sin_phi)
            + 0.5 * self.params.k_tors * twist * twist
            + wall;
        kinetic + potential
    }
}
