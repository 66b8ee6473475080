//! Archimedes buoyancy, −ρf·V·g: the weight of the displaced fluid, which acts only where
//! gravity does.

use super::{Balance, Context, Effect, Spec, SwitchSpec};

/// −ρf·V·g.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Buoyancy;

impl Effect for Buoyancy {
    const SPEC: Spec = Spec {
        key: "buoyancy",
        title: "buoyancy",
        formula: "-rho_f*V*g",
        parameters: &[],
        switch: Some(SwitchSpec {
            on: "Apply Archimedes buoyancy -rho_f*V*g (acts only together with gravity)",
            off: "Apply Archimedes buoyancy -rho_f*V*g (acts only together with gravity)",
        }),
        needs: Some("gravity"),
        uses_fluid_acceleration: false,
        changes_drag: false,
        changes_fluid_force: false,
    };

    fn from_values(_: &[f64]) -> Self {
        Buoyancy
    }

    /// Per unit particle mass the weight in the fluid is g·(1 − ρf/ρp): the factor, not a
    /// second force, so that the sum is what it always was.
    fn linearise(&self, context: &Context, balance: &mut Balance) {
        balance.weight_factor -= context.density_ratio();
    }
}
