//! The Cunningham slip correction: a particle not much larger than the mean free path of the
//! fluid's molecules slips through it, and the continuum drag is divided by the factor Cc.

use super::{Accepts, Balance, Context, Effect, ParameterSpec, Spec};
use crate::physics::drag::cunningham_factor;

/// The default mean free path \[m\]: air at 20 °C and 1 atm.
pub const DEFAULT_MEAN_FREE_PATH: f64 = 6.65e-8;

/// Drag ÷ Cc(λ/r) with the mean free path λ \[m\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlipCorrection(pub f64);

impl Effect for SlipCorrection {
    const SPEC: Spec = Spec {
        key: "slip_correction",
        title: "slip correction",
        formula: "drag/(1 + Kn*(1.257 + 0.4*exp(-1.1/Kn)))",
        parameters: &[ParameterSpec {
            key: "mean_free_path",
            variable: "slip_correction.mean_free_path",
            components: 1,
            default: [DEFAULT_MEAN_FREE_PATH, 0.0, 0.0],
            unit: "m",
            accepts: Accepts::NonNegative,
            description: "Mean free path lambda of the fluid's molecules (>= 0; 6.65e-8 m: air at 20 C): drag divided by \
                          the Cunningham factor 1 + Kn*(1.257 + 0.4*exp(-1.1/Kn)), Kn = lambda/r",
        }],
        switch: None,
        needs: None,
        uses_fluid_acceleration: false,
        changes_drag: true,
        changes_fluid_force: false,
    };

    #[inline]
    fn from_values(values: &[f64]) -> Self {
        SlipCorrection(values[0])
    }

    /// Only the drag's implicit coefficient changes: its Stokes part, so the law's Reynolds
    /// correction applies on top.
    fn linearise(&self, context: &Context, balance: &mut Balance) {
        balance.drag.stokes_coefficient /= cunningham_factor(self.0, context.particle.radius);
    }
}
