//! Gravity, m·g: an explicit force, the particle's weight.

use super::{Accepts, Balance, Context, Effect, ParameterSpec, Spec, SwitchSpec};
use crate::physics::Vec3;

/// Standard gravity \[m/s²\], the default of `effects.gravity.acceleration` along −z.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// m·g with the gravitational acceleration g \[m/s²\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gravity(pub Vec3);

impl Effect for Gravity {
    const SPEC: Spec = Spec {
        key: "gravity",
        title: "gravity",
        formula: "m*g",
        parameters: &[ParameterSpec {
            key: "acceleration",
            variable: "gravity",
            components: 3,
            default: [0.0, 0.0, -STANDARD_GRAVITY],
            unit: "m/s2",
            accepts: Accepts::Finite,
            description: "Gravitational acceleration, {c} component",
        }],
        switch: Some(SwitchSpec {
            on: "Apply gravity m*g (on at the start)",
            off: "Apply gravity m*g (off by default: drag only, as the LAMMPS fix)",
        }),
        needs: None,
        uses_fluid_acceleration: false,
        changes_drag: false,
        changes_fluid_force: false,
    };

    #[inline]
    fn from_values(values: &[f64]) -> Self {
        Gravity(Vec3::new(values[0], values[1], values[2]))
    }

    fn linearise(&self, _: &Context, balance: &mut Balance) {
        balance.gravity = Some(self.0);
    }
}
