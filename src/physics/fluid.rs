//! The carrier fluid: uniform in space, given as inputs.

use super::Vec3;

/// Properties of the fluid around the particle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    /// Fluid velocity u_f \[m/s\]. Zero by default: the fluid is at rest, as in LAMMPS.
    pub velocity: Vec3,
    /// Density ρf \[kg/m³\].
    pub density: f64,
    /// Dynamic viscosity μf \[Pa·s\].
    pub viscosity: f64,
}
