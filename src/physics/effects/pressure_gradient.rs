//! The fluid-acceleration (pressure-gradient) force ρf·V·a_f: the force that accelerates the
//! fluid the particle displaces.

use super::{Balance, Context, Effect, Spec};
use crate::physics::Vec3;

/// ρf·V·Du_f/Dt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PressureGradient;

impl Effect for PressureGradient {
    const SPEC: Spec = Spec {
        key: "pressure_gradient",
        title: "pressure gradient",
        formula: "rho_f*V*Du_f/Dt",
        parameters: &[],
        switch: None,
        needs: None,
        uses_fluid_acceleration: true,
        changes_drag: false,
        changes_fluid_force: false,
    };

    fn from_values(_: &[f64]) -> Self {
        PressureGradient
    }

    /// Per unit particle mass (ρf/ρp)·a_f.
    fn linearise(&self, context: &Context, balance: &mut Balance) {
        balance.fluid_acceleration_factor += context.density_ratio();
    }

    /// The pressure field that pushes the particle pushes the fluid it displaces no less: the
    /// fluid feels ρf·V·a_f less.
    fn fluid_force(&self, context: &Context, _: Vec3) -> Option<Vec3> {
        Some(context.displaced_mass() * context.fluid_acceleration)
    }
}
