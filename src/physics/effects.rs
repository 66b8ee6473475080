//! Body forces other than drag. Each is off unless the scene asks for it.

use super::{Fluid, Particle, Vec3};

/// The body forces acting on the particle besides drag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyForces {
    /// Gravitational acceleration g \[m/s²\] when gravity is on, `None` when off.
    pub gravity: Option<Vec3>,
    /// Archimedes buoyancy −ρf·V·g. It acts only together with gravity.
    pub buoyancy: bool,
}

impl BodyForces {
    /// Drag only, as the LAMMPS fix applies: no gravity, no buoyancy.
    pub const NONE: BodyForces = BodyForces { gravity: None, buoyancy: false };

    /// Acceleration of the particle from these forces alone \[m/s²\].
    ///
    /// Gravity gives g; with buoyancy the net weight m·g − ρf·V·g gives g·(1 − ρf/ρp).
    pub fn acceleration(&self, particle: &Particle, fluid: &Fluid) -> Vec3 {
        match self.gravity {
            None => Vec3::zeros(),
            Some(g) if self.buoyancy => g * (1.0 - fluid.density / particle.density),
            Some(g) => g,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buoyancy_cancels_gravity_for_a_neutrally_buoyant_particle() {
        let p = Particle { radius: 1e-3, density: 1000.0 };
        let f = Fluid { velocity: Vec3::zeros(), density: 1000.0, viscosity: 1e-3 };
        let g = Vec3::new(0.0, 0.0, -9.80665);
        let with = BodyForces { gravity: Some(g), buoyancy: true };
        assert_eq!(with.acceleration(&p, &f), Vec3::zeros());
        let without = BodyForces { gravity: Some(g), buoyancy: false };
        assert_eq!(without.acceleration(&p, &f), g);
        // Buoyancy alone does nothing: it is the weight of displaced fluid.
        let alone = BodyForces { gravity: None, buoyancy: true };
        assert_eq!(alone.acceleration(&p, &f), Vec3::zeros());
    }
}
