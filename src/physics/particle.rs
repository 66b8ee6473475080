//! The solid sphere.

use std::f64::consts::PI;

/// A rigid sphere of uniform density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Particle {
    /// Radius r \[m\].
    pub radius: f64,
    /// Material density ρp \[kg/m³\].
    pub density: f64,
}

impl Particle {
    /// Volume V = 4/3·π·r³ \[m³\].
    pub fn volume(&self) -> f64 {
        4.0 / 3.0 * PI * self.radius.powi(3)
    }

    /// Mass m = ρp·V \[kg\].
    pub fn mass(&self) -> f64 {
        self.density * self.volume()
    }

    /// Stokes response time τ = ρp·(2r)²/(18·μ) = m/(6π·μ·r) \[s\] in a fluid of viscosity `mu`.
    pub fn stokes_time(&self, mu: f64) -> f64 {
        self.density * (2.0 * self.radius).powi(2) / (18.0 * mu)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stokes_time_is_mass_over_stokes_drag_coefficient() {
        let p = Particle { radius: 50e-6, density: 2650.0 };
        let mu = 1.8e-5;
        let from_mass = p.mass() / (6.0 * PI * mu * p.radius);
        assert!((p.stokes_time(mu) / from_mass - 1.0).abs() < 1e-14);
    }
}
