//! Every force on the particle, linearised once for all integrators.
//!
//! The contract is OpenFOAM's (`ParticleForces`, `forceSuSp`): each effect contributes an
//! implicit coefficient Sp \[kg/s\] that multiplies the slip (u_f − v), an explicit force Su
//! \[N\], and an added mass \[kg\]. Here only drag has an implicit part, k(|w|):
//!
//! | effect | implicit Sp | explicit Su | added mass |
//! |---|---|---|---|
//! | drag | k(\|w\|) (÷ Cc with slip correction) | | |
//! | gravity | | m·g | |
//! | buoyancy | | −ρf·V·g | |
//! | pressure gradient | | ρf·V·a_f | |
//! | added mass | | C·ρf·V·a_f | C·ρf·V |
//!
//! With the effective mass m_e = m + C·ρf·V the slip w = v − u_f obeys
//! dw/dt = −(k/m_e)·w + a, a = ΣSu/m_e − a_f, with a_f = Du_f/Dt over the step. [`Linearised`]
//! holds exactly that: the drag law with 1/m_e, and the constant forcing a. Every integrator, the
//! stability limit and the output derivatives read it; a new effect changes [`Forces::linearise`]
//! and nothing else. The drag keeps its exact two-eigenvalue Jacobian −(k/m_e)·(I + α·ŵŵᵀ),
//! which the exponential methods rely on.
//!
//! The sums are formed per unit particle mass, in the order that keeps a drag-only or
//! gravity-and-buoyancy model's arithmetic what it was before effects existed (g·(1 − ρf/ρp),
//! never m·g/m), so the default FMU's trajectories stay the same to the bit.

use super::drag::cunningham_factor;
use super::{DragLaw, DragModel, Fluid, Particle, Vec3};

/// The effects acting on the particle, with their parameters as they are now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forces {
    /// The drag law.
    pub drag: DragLaw,
    /// Cunningham slip correction with this mean free path λ \[m\], if on.
    pub slip_correction: Option<f64>,
    /// Gravitational acceleration g \[m/s²\], if gravity acts.
    pub gravity: Option<Vec3>,
    /// Archimedes buoyancy −ρf·V·g (only together with gravity).
    pub buoyancy: bool,
    /// The fluid-acceleration (pressure-gradient) force ρf·V·a_f.
    pub pressure_gradient: bool,
    /// Added mass with this coefficient C_vm, if on.
    pub added_mass: Option<f64>,
}

/// The forces of one communication step in the form the integrators use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearised {
    /// The drag law, with the slip correction folded into its Stokes coefficient and 1/m_e as
    /// its inverse mass.
    pub drag: DragModel,
    /// The constant part of the slip acceleration, a = ΣSu/m_e − a_f \[m/s²\].
    pub forcing: Vec3,
}

impl Forces {
    /// Drag alone, Schiller–Naumann, as the LAMMPS fix applies it.
    pub const DRAG_ONLY: Forces = Forces {
        drag: DragLaw::SchillerNaumann,
        slip_correction: None,
        gravity: None,
        buoyancy: false,
        pressure_gradient: false,
        added_mass: None,
    };

    /// The added mass C·ρf·V \[kg\] of `particle` in `fluid` (0 without added mass).
    pub fn added_mass(&self, particle: &Particle, fluid: &Fluid) -> f64 {
        self.added_mass.map_or(0.0, |c| c * fluid.density * particle.volume())
    }

    /// The forces on `particle` in `fluid`, whose velocity changes at `fluid_acceleration`
    /// (a_f \[m/s²\]) over the step, linearised as the module documentation says.
    #[inline]
    pub fn linearise(&self, particle: &Particle, fluid: &Fluid, fluid_acceleration: Vec3) -> Linearised {
        let mut drag = DragModel::new(particle, fluid);
        drag.law = self.drag;
        if let Some(lambda) = self.slip_correction {
            drag.stokes_coefficient /= cunningham_factor(lambda, particle.radius);
        }
        // Explicit forces per unit particle mass. Gravity and buoyancy together are the weight
        // in the fluid, g·(1 − ρf/ρp).
        let density_ratio = fluid.density / particle.density;
        let mut specific = match self.gravity {
            None => Vec3::zeros(),
            Some(g) if self.buoyancy => g * (1.0 - density_ratio),
            Some(g) => g,
        };
        // The fluid-acceleration forces: ρf·V·a_f (pressure gradient) and C·ρf·V·a_f (the
        // fluid's part of the added mass), per unit mass (ρf/ρp)·a_f each.
        let coupling = if self.pressure_gradient { density_ratio } else { 0.0 }
            + self.added_mass.map_or(0.0, |c| c * density_ratio);
        if coupling != 0.0 {
            specific += coupling * fluid_acceleration;
        }
        // The particle's own part of the added mass, −C·ρf·V·dv/dt, is implicit: it makes the
        // mass m_e = m + C·ρf·V, never a difference of the particle velocity.
        if let Some(c) = self.added_mass {
            let mass_ratio = 1.0 + c * density_ratio;
            specific /= mass_ratio;
            drag.inverse_mass = 1.0 / (particle.mass() + c * fluid.density * particle.volume());
        }
        Linearised { drag, forcing: specific - fluid_acceleration }
    }
}

/// The table above summed in SI units, for tests: the explicit forces \[N\] and the added mass
/// \[kg\].
#[cfg(test)]
fn si_sums(forces: &Forces, particle: &Particle, fluid: &Fluid, a_f: Vec3) -> (Vec3, f64) {
    use std::f64::consts::PI;
    let volume = 4.0 / 3.0 * PI * particle.radius.powi(3);
    let m = particle.density * volume;
    let mut su = Vec3::zeros();
    if let Some(g) = forces.gravity {
        su += m * g;
        if forces.buoyancy {
            su -= fluid.density * volume * g;
        }
    }
    if forces.pressure_gradient {
        su += fluid.density * volume * a_f;
    }
    let mut added = 0.0;
    if let Some(c) = forces.added_mass {
        su += c * fluid.density * volume * a_f;
        added = c * fluid.density * volume;
    }
    (su, added)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bubble() -> (Particle, Fluid) {
        (
            Particle { radius: 1e-3, density: 1.2 },
            Fluid { velocity: Vec3::new(0.1, 0.0, 0.3), density: 998.0, viscosity: 1e-3 },
        )
    }

    const ALL_ON: Forces = Forces {
        drag: DragLaw::SchillerNaumann,
        slip_correction: None,
        gravity: Some(Vec3::new(0.0, 0.0, -9.80665)),
        buoyancy: true,
        pressure_gradient: true,
        added_mass: Some(0.5),
    };

    #[test]
    fn the_linearisation_is_the_si_force_balance_divided_by_the_effective_mass() {
        let (p, f) = bubble();
        let a_f = Vec3::new(0.5, -2.0, 1.5);
        for forces in [
            ALL_ON,
            Forces { buoyancy: false, ..ALL_ON },
            Forces { pressure_gradient: false, ..ALL_ON },
            Forces { added_mass: None, ..ALL_ON },
            Forces { added_mass: Some(0.0), ..ALL_ON },
            Forces::DRAG_ONLY,
        ] {
            let lin = forces.linearise(&p, &f, a_f);
            let (su, added) = si_sums(&forces, &p, &f, a_f);
            let m_e = p.mass() + added;
            let want = su / m_e - a_f;
            assert!((lin.forcing - want).norm() <= 1e-14 * want.norm().max(1.0), "{forces:?}");
            assert!((lin.drag.inverse_mass * m_e - 1.0).abs() < 1e-15, "{forces:?}");
        }
    }

    #[test]
    fn a_neutrally_buoyant_particle_feels_no_forcing_in_an_accelerating_fluid() {
        // (m − ρf·V)/m_e·(g − a_f) = 0: with no slip it follows the fluid.
        let p = Particle { radius: 1e-4, density: 998.0 };
        let f = Fluid { velocity: Vec3::zeros(), density: 998.0, viscosity: 1e-3 };
        let lin = ALL_ON.linearise(&p, &f, Vec3::new(3.0, -1.0, 2.0));
        assert!(lin.forcing.norm() <= 1e-15 * 3.0, "{:?}", lin.forcing);
    }

    #[test]
    fn without_added_mass_and_pressure_gradient_the_arithmetic_is_that_of_body_forces_alone() {
        // Bit for bit: g·(1 − ρf/ρp) − a_f, as the model computed before effects existed.
        let p = Particle { radius: 50e-6, density: 2650.0 };
        let f = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
        let g = Vec3::new(0.0, 0.0, -9.80665);
        let a_f = Vec3::new(0.25, 0.0, 0.0);
        let forces = Forces { gravity: Some(g), buoyancy: true, ..Forces::DRAG_ONLY };
        let lin = forces.linearise(&p, &f, a_f);
        assert_eq!(lin.forcing, g * (1.0 - f.density / p.density) - a_f);
        assert_eq!(lin.drag, DragModel::new(&p, &f));
    }

    #[test]
    fn slip_correction_divides_the_drag_by_the_cunningham_factor() {
        let p = Particle { radius: 1e-7, density: 2650.0 };
        let f = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
        let lambda = 6.65e-8;
        let forces = Forces { slip_correction: Some(lambda), ..Forces::DRAG_ONLY };
        let kn = lambda / p.radius;
        let cc = 1.0 + kn * (1.257 + 0.4 * (-1.1 / kn).exp());
        assert!((cc - 1.886).abs() < 1e-3, "Cc = {cc}");
        let w = Vec3::new(1e-3, 0.0, 0.0);
        let with = forces.linearise(&p, &f, Vec3::zeros()).drag.force(&w);
        let without = DragModel::new(&p, &f).force(&w);
        assert!((with * cc - without).norm() <= 1e-15 * without.norm());
        // λ = 0: the continuum limit, exactly.
        let zero = Forces { slip_correction: Some(0.0), ..Forces::DRAG_ONLY };
        assert_eq!(zero.linearise(&p, &f, Vec3::zeros()).drag, DragModel::new(&p, &f));
    }
}
