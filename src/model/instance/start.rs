//! Where a run starts: the start values, and the particle or the cloud they put in place.

use crate::decimal::{Decimal, Decimals};
use crate::solver::State;

use super::super::body::Body;
use super::super::cloud::{Cloud, Draw};
use super::super::layout::Quantity;
use super::super::lifecycle::States;
use super::{CallResult, Failure, Instance};

impl Instance {
    /// The freshly instantiated state with the scene's start values (fmi2Instantiate, fmi2Reset):
    /// nothing is loaded yet.
    pub(super) fn restore_start(&mut self) {
        self.values = self.layout.variables.iter().map(|v| v.start.unwrap_or(0.0)).collect();
        self.refresh_forces();
        self.state = States::INSTANTIATED;
        self.start_time = 0.0;
        self.time = 0.0;
        self.stop_time = None;
        self.master_tolerance = None;
        self.solver = self.configured_integrator();
        self.input_derivatives = vec![None; 3 * self.layout.cells()];
        self.steps = 0;
        // Loaded from the start values as they are when initialization first needs them.
        self.body = Body::Unloaded;
        self.loaded_from = None;
    }

    /// Loads the body before a read of the outputs: when it is not loaded yet (from
    /// fmi2Instantiate or fmi2Reset on), and in initialization mode again whenever a start value
    /// changed since it was (outputs are "calculated" from the start values as they are now).
    pub(super) fn ensure_loaded(&mut self) -> CallResult<()> {
        let stale = self.state == States::INITIALIZATION_MODE && self.loaded_from.as_ref() != Some(&self.values);
        if matches!(self.body, Body::Unloaded) || stale {
            self.load_initial_state()?;
        }
        Ok(())
    }

    /// Loads the body from the values now: the particle at its initial position and velocity, or
    /// the cloud drawn from its parameters.
    pub(super) fn load_initial_state(&mut self) -> CallResult<()> {
        self.steps = 0;
        self.loaded_from = None;
        self.body = if self.layout.cloud.is_some() {
            Body::Cloud(Box::new(self.draw_cloud()?))
        } else {
            Body::Particle(State {
                position: self.vector(Quantity::InitialPosition).expect("a one-particle scene has an initial position"),
                velocity: self.vector(Quantity::InitialVelocity).expect("a one-particle scene has an initial velocity"),
            })
        };
        self.loaded_from = Some(self.values.clone());
        Ok(())
    }

    /// The parameters of a scalar parcel property whose quantities are `[one value, median,
    /// spread, min, max]`: one value (and 0), the median and spread, or the bounds.
    pub(super) fn scalar_parameters(&self, quantities: [Quantity; 5]) -> Option<[f64; 2]> {
        let [one, median, spread, min, max] = quantities;
        let get = |q| self.quantity(q, 0);
        get(one)
            .map(|v| [v, 0.0])
            .or_else(|| Some([get(median)?, get(spread)?]))
            .or_else(|| Some([get(min)?, get(max)?]))
    }

    /// The cloud the parameters describe now, at its start.
    fn draw_cloud(&self) -> CallResult<Cloud> {
        let scene = self.layout.cloud.as_ref().expect("a cloud scene");
        let radius = self.scalar_parameters(Quantity::CLOUD_RADIUS);
        let density = self.scalar_parameters(Quantity::CLOUD_DENSITY);
        let mut checks = vec![("cloud.radius", &scene.radius, radius), ("cloud.density", &scene.density, density)];
        if let Some(injection) = &scene.injection {
            checks.push(("inlet.radius", &injection.radius, self.scalar_parameters(Quantity::INLET_RADIUS)));
            checks.push(("inlet.density", &injection.density, self.scalar_parameters(Quantity::INLET_DENSITY)));
            if let (Some(domain), Some(p)) = (&scene.domain, self.vector(Quantity::InletPosition))
                && !domain.contains(p.into())
            {
                return Err(Failure::error(format!(
                    "inlet.position = {} m is outside cloud.domain",
                    Decimals(p.as_slice())
                )));
            }
        }
        for (name, spec, values) in checks {
            if let (crate::scene::ScalarSpec::Uniform { .. }, Some([lo, hi])) = (spec, values)
                && lo > hi
            {
                return Err(Failure::error(format!(
                    "{name}.min = {} exceeds {name}.max = {}",
                    Decimal(lo),
                    Decimal(hi)
                )));
            }
        }
        let vector = |q: Quantity| self.vector(q).map(Into::into);
        let draw = Draw {
            scene,
            parcel_size: self.required(Quantity::CloudParcelSize),
            radius: radius.unwrap_or_default(),
            density: density.unwrap_or_default(),
            initial_position: vector(Quantity::CloudInitialPosition),
            initial_velocity: vector(Quantity::CloudInitialVelocity),
        };
        Cloud::draw(&draw).map_err(|e| Failure::error(format!("parcel {}: {}", e.parcel + 1, e.message)))
    }
}
