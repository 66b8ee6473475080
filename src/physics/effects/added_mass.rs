//! Added mass, C·ρf·V·(Du_f/Dt − dv/dt): the fluid that the particle must accelerate with it.

use super::{Accepts, Balance, Context, Effect, ParameterSpec, Spec};
use crate::physics::Vec3;

/// The default coefficient: a sphere in potential flow.
pub const DEFAULT_ADDED_MASS_COEFFICIENT: f64 = 0.5;

/// C·ρf·V·(a_f − dv/dt) with the coefficient C \[1\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AddedMass(pub f64);

impl Effect for AddedMass {
    const SPEC: Spec = Spec {
        key: "added_mass",
        title: "added mass",
        formula: "C_vm*rho_f*V*(Du_f/Dt - dv/dt)",
        parameters: &[ParameterSpec {
            key: "coefficient",
            variable: "added_mass.coefficient",
            components: 1,
            default: [DEFAULT_ADDED_MASS_COEFFICIENT, 0.0, 0.0],
            unit: "1",
            accepts: Accepts::NonNegative,
            description: "Added-mass coefficient C_vm (>= 0; 0.5 for a sphere): the force C_vm*rho_f*V*(Du_f/Dt - dv/dt)",
        }],
        switch: None,
        needs: None,
        uses_fluid_acceleration: true,
        changes_drag: false,
        changes_fluid_force: true,
    };

    #[inline]
    fn from_values(values: &[f64]) -> Self {
        AddedMass(values[0])
    }

    /// The fluid's part, C·ρf·V·a_f, is explicit ((C·ρf/ρp)·a_f per unit mass); the particle's
    /// own part, −C·ρf·V·dv/dt, is implicit: it adds C·ρf·V to the mass the forces accelerate,
    /// never a difference of the particle velocity.
    fn linearise(&self, context: &Context, balance: &mut Balance) {
        let c = self.0;
        balance.fluid_acceleration_factor += c * context.density_ratio();
        balance.add_mass(c * context.density_ratio(), c * context.fluid.density * context.particle.volume());
    }

    fn fluid_force(&self, context: &Context, acceleration: Vec3) -> Option<Vec3> {
        Some(self.0 * context.displaced_mass() * (context.fluid_acceleration - acceleration))
    }
}
