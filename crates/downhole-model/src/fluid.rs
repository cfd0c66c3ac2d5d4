//! Fluid forces on the lateral motion: linear damping, quadratic drag and the cross-coupled
//! swirl force (MODEL.md section 3). Added mass is part of the lateral inertia (`derived`).

use glam::DVec2;

/// Constants of the fluid force, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidLaw {
    /// Linear damping c_l (N·s/m).
    pub c_lat: f64,
    /// Quadratic drag c_h (N·s²/m²).
    pub c_drag: f64,
    /// Swirl ratio λ.
    pub swirl: f64,
}

impl FluidLaw {
    /// F_fluid = −c_l v − c_h |v| v + λ c_l φ̇ (−y, x).
    #[inline]
    pub fn force(&self, pos: DVec2, vel: DVec2, phi_dot: f64) -> DVec2 {
        let speed = vel.length();
        -(self.c_lat + self.c_drag * speed) * vel + (self.swirl * self.c_lat * phi_dot) * pos.perp()
    }
}
