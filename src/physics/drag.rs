//! Schiller–Naumann drag, as in the LAMMPS GRANULAR `fix viscous/nonlinear`.
//!
//! With the relative velocity w = v − u_f and Re = ρf·|w|·2r/μf, the drag coefficient is
//! Cd = 24/Re·(1 + 0.15·Re^0.687) and the force
//!
//! ```text
//! F = −½·Cd·ρf·π·r²·|w|·w = −k(|w|)·w,   k = 6π·μf·r·(1 + 0.15·Re^0.687).
//! ```
//!
//! The second form has no division by Re, so it is branch-free and exact in the Stokes limit
//! Re → 0 (k → 6π·μf·r).

use std::f64::consts::PI;

use super::{Fluid, Particle, Vec3, safe_norm};

/// The Schiller–Naumann correction coefficient (0.15).
pub const SN_COEFFICIENT: f64 = 0.15;
/// The Schiller–Naumann Reynolds exponent (0.687).
pub const SN_EXPONENT: f64 = 0.687;

/// The drag law of one particle in one fluid, with its constants folded once.
///
/// Building it costs a few multiplications; evaluating it costs one `powf`. Integrators build
/// one per communication step (the fluid properties are inputs and may change between steps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragModel {
    /// Stokes drag coefficient 6π·μf·r \[kg/s\].
    pub stokes_coefficient: f64,
    /// Re per unit slip speed, 2r·ρf/μf \[s/m\].
    pub reynolds_per_speed: f64,
    /// 1/m_eff \[1/kg\]: the mass that the drag force accelerates.
    pub inverse_mass: f64,
}

/// The drag law evaluated at one relative velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragEvaluation {
    /// Slip speed |w| \[m/s\].
    pub speed: f64,
    /// Particle Reynolds number Re \[1\].
    pub reynolds: f64,
    /// Schiller–Naumann correction q = 0.15·Re^0.687 \[1\].
    pub correction: f64,
    /// k = 6π·μf·r·(1 + q) \[kg/s\]; the force is −k·w.
    pub coefficient: f64,
}

impl DragModel {
    /// The drag law for `particle` in `fluid`, accelerating the particle's own mass.
    pub fn new(particle: &Particle, fluid: &Fluid) -> Self {
        Self {
            stokes_coefficient: 6.0 * PI * fluid.viscosity * particle.radius,
            reynolds_per_speed: 2.0 * particle.radius * fluid.density / fluid.viscosity,
            inverse_mass: 1.0 / particle.mass(),
        }
    }

    /// Evaluates the law at relative velocity `w` = v − u_f.
    #[inline]
    pub fn evaluate(&self, w: &Vec3) -> DragEvaluation {
        let speed = safe_norm(w);
        let reynolds = self.reynolds_per_speed * speed;
        let correction = SN_COEFFICIENT * reynolds.powf(SN_EXPONENT);
        DragEvaluation { speed, reynolds, correction, coefficient: self.stokes_coefficient * (1.0 + correction) }
    }

    /// Drag force on the particle, −k(|w|)·w \[N\].
    #[inline]
    pub fn force(&self, w: &Vec3) -> Vec3 {
        -self.evaluate(w).coefficient * w
    }

    /// Stokes relaxation rate 1/τ = 6π·μf·r/m \[1/s\].
    pub fn stokes_rate(&self) -> f64 {
        self.stokes_coefficient * self.inverse_mass
    }
}

impl DragEvaluation {
    /// Relaxation rate β = k/m \[1/s\] for a drag model with inverse mass `inverse_mass`.
    #[inline]
    pub fn rate(&self, inverse_mass: f64) -> f64 {
        self.coefficient * inverse_mass
    }

    /// Anisotropy α = 0.687·q/(1 + q) of the drag Jacobian.
    ///
    /// d(k(|w|)·w)/dw = k·(I + α·ŵŵᵀ): the drag stiffens along the slip direction as Re grows.
    #[inline]
    pub fn anisotropy(&self) -> f64 {
        SN_EXPONENT * self.correction / (1.0 + self.correction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sand_in_air() -> (Particle, Fluid) {
        (
            Particle { radius: 50e-6, density: 2650.0 },
            Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 },
        )
    }

    #[test]
    fn equals_the_drag_coefficient_form_of_the_lammps_documentation() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        for &speed in &[1e-3, 0.1, 1.0, 10.0, 300.0] {
            let w = Vec3::new(0.3, -0.5, 0.8).normalize() * speed;
            let re = f.density * speed * 2.0 * p.radius / f.viscosity;
            let cd = 24.0 / re * (1.0 + 0.15 * re.powf(0.687));
            let expected = -0.5 * cd * f.density * PI * p.radius * p.radius * speed * w;
            let got = law.force(&w);
            assert!((got - expected).norm() <= 1e-13 * expected.norm(), "speed {speed}");
        }
    }

    #[test]
    fn stokes_limit_is_exact_at_zero_slip() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        let e = law.evaluate(&Vec3::zeros());
        assert_eq!(e.reynolds, 0.0);
        assert_eq!(e.coefficient, 6.0 * PI * f.viscosity * p.radius);
        assert_eq!(law.force(&Vec3::zeros()), Vec3::zeros());
    }

    #[test]
    fn subnormal_and_huge_slip_stay_finite() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        let tiny = law.force(&Vec3::new(1e-320, 0.0, 0.0));
        assert!(tiny.iter().all(|c| c.is_finite()));
        assert!(tiny.x <= 0.0 && tiny.x.abs() < 1e-300);
        let huge = law.force(&Vec3::new(1e6, 0.0, 0.0));
        assert!(huge.iter().all(|c| c.is_finite()) && huge.x < 0.0);
    }

    #[test]
    fn anisotropy_matches_a_finite_difference_of_the_force() {
        let (p, f) = sand_in_air();
        let law = DragModel::new(&p, &f);
        let w = Vec3::new(0.0, 0.0, 2.0);
        let e = law.evaluate(&w);
        // Along ŵ the derivative of k(|w|)|w| is k(1 + α).
        let dh = 1e-6;
        let g = |s: f64| law.evaluate(&Vec3::new(0.0, 0.0, s)).coefficient * s;
        let along = (g(2.0 + dh) - g(2.0 - dh)) / (2.0 * dh);
        assert!((along / (e.coefficient * (1.0 + e.anisotropy())) - 1.0).abs() < 1e-8);
    }
}
