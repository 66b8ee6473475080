//! fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives: the first time derivatives the
//! FMU takes in and hands out.

use crate::decimal::{Decimal, Decimals};
use crate::physics::Vec3;
use crate::solver::Problem;

use super::super::body::Body;
use super::super::cloud::{Aggregates, Cloud};
use super::super::layout::{Computed, Entry, Quantity};
use super::super::variables::{BaseType, Causality};
use super::{CallResult, Failure, Instance, Status};

/// The time derivatives of one particle's outputs.
#[derive(Clone, Copy)]
struct Rates {
    velocity: Vec3,
    acceleration: Vec3,
    force: Vec3,
    reynolds: f64,
}

impl Rates {
    /// Of a particle at velocity `v` under `problem`.
    fn of(problem: &Problem, v: Vec3) -> Rates {
        let w = v - problem.fluid_velocity;
        let e = problem.drag.evaluate(&w);
        // dw/dt = a − β·w, and dv/dt = dw/dt + du_f/dt.
        let w_rate = problem.forcing - e.rate(problem.drag.inverse_mass) * w;
        let direction = if e.speed > 0.0 { w / e.speed } else { Vec3::zeros() };
        let speed_rate = direction.dot(&w_rate);
        Rates {
            velocity: v,
            acceleration: w_rate + problem.fluid_acceleration,
            // d(−k(|w|)·w)/dt = −k·(ẇ + α·(ŵ·ẇ)·ŵ).
            force: -e.coefficient * (w_rate + e.anisotropy() * speed_rate * direction),
            reynolds: problem.drag.reynolds_per_speed * speed_rate,
        }
    }
}

/// Why an output has no time derivative.
enum NoRate {
    /// It is not a continuous Real output.
    NotContinuous,
    /// A cloud output whose derivative the FMU does not compute.
    NotProvided,
}

/// The time derivative of one-particle output `computed`, component `c`, from its `rates`.
fn particle_rate(rates: &Rates, computed: Computed, c: usize) -> Result<f64, NoRate> {
    Ok(match computed {
        Computed::Position => rates.velocity[c],
        Computed::Velocity => rates.acceleration[c],
        Computed::DragForce => rates.force[c],
        Computed::Reynolds => rates.reynolds,
        Computed::SolverSteps => return Err(NoRate::NotContinuous),
        cloud_only => unreachable!("{cloud_only:?} is an output of cloud scenes only, and this is a particle's"),
    })
}

impl Instance {
    /// The Real variable `vr` of `causality`, whose derivative of `order` is asked for; only
    /// first derivatives exist (canInterpolateInputs, maxOutputDerivativeOrder = 1).
    fn first_derivative_of(&self, vr: u32, order: i32, causality: Causality) -> CallResult<(Entry<'_>, String)> {
        let entry = self.variable(vr, BaseType::Real)?;
        let name = self.name(vr);
        if entry.variable.causality != causality {
            let what = match causality {
                Causality::Input => "an input",
                Causality::Output => "an output",
                Causality::Parameter => "a parameter",
                Causality::CalculatedParameter => "a calculated parameter",
            };
            return Err(Failure::error(format!("{name} is not {what}")));
        }
        if order != 1 {
            return Err(Failure::error(format!(
                "derivative order {order} of {name}: only first derivatives are supported"
            )));
        }
        Ok((entry, name))
    }

    /// fmi2SetRealInputDerivatives: first derivatives of the fluid velocity inputs, applied
    /// over the next step(s) until the input is set again. Derivatives of the other inputs can
    /// only be zero: they are held constant over a step.
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> CallResult {
        let mut updates = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let (entry, name) = self.first_derivative_of(vr, order, Causality::Input)?;
            let var = entry.variable;
            if !value.is_finite() {
                return Err(Failure::error(format!("d({name})/dt = {} must be finite", Decimal(value))));
            }
            match var.quantity {
                Quantity::FluidVelocity => updates.push((var.component, value)),
                _ if value == 0.0 => {}
                _ => {
                    return Err(Failure::error(format!(
                        "d({name})/dt = {}: {name} is held constant over a step; only the fluid velocity can vary",
                        Decimal(value)
                    )));
                }
            }
        }
        for (c, value) in updates {
            self.input_derivatives[c] = Some(value);
        }
        Ok(Status::Ok)
    }

    /// fmi2GetRealOutputDerivatives: first time derivatives of the Real outputs at the current
    /// time (the position's is the velocity, the velocity's the acceleration, and so on).
    pub fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> CallResult {
        self.ensure_loaded()?;
        let mut single = None;
        let mut aggregates = None;
        for ((&vr, &order), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let (entry, name) = self.first_derivative_of(vr, order, Causality::Output)?;
            let c = entry.variable.component;
            let rate = match (&self.body, entry.variable.quantity.computed()) {
                (_, None) => Err(NoRate::NotContinuous),
                (Body::Particle(motion), Some(computed)) => {
                    let rates = single.get_or_insert_with(|| Rates::of(&self.problem(), motion.velocity));
                    particle_rate(rates, computed, c)
                }
                (Body::Unloaded, Some(_)) => unreachable!("ensure_loaded loaded the body"),
                (Body::Cloud(cloud), Some(computed)) => {
                    self.cloud_rate(cloud, computed, c, entry.parcel, &mut aggregates)
                }
            };
            *slot = match rate {
                Ok(value) => value,
                Err(NoRate::NotContinuous) => {
                    return Err(Failure::error(format!("{name} is not a continuous Real output")));
                }
                Err(NoRate::NotProvided) => {
                    return Err(Failure::error(format!(
                        "{name}: the FMU provides no time derivative of this cloud output"
                    )));
                }
            };
            if !slot.is_finite() {
                return Err(Failure::error(format!(
                    "d({name})/dt = {} overflows f64 at the current state and inputs (fluid velocity {} m/s)",
                    slot,
                    Decimals(self.fluid().velocity.as_slice())
                )));
            }
        }
        Ok(Status::Ok)
    }

    /// The time derivative of cloud output `computed`, component `c` (of `parcel` for a
    /// per-parcel one); `aggregates` holds the cloud's sums once computed.
    fn cloud_rate(
        &self,
        cloud: &Cloud,
        computed: Computed,
        c: usize,
        parcel: Option<usize>,
        aggregates: &mut Option<Aggregates>,
    ) -> Result<f64, NoRate> {
        let parcel = || {
            let i = parcel.expect("a per-parcel variable has a parcel");
            let m = cloud.motion_of(i);
            let problem = self.with_field(|field| field.problem(&cloud.particle_of(i), m, &self.forces()));
            Rates::of(&problem, Vec3::from(m.velocity))
        };
        let mut sums = || *aggregates.get_or_insert_with(|| self.aggregates(cloud));
        Ok(match computed {
            Computed::ParcelPosition => parcel().velocity[c],
            Computed::ParcelVelocity => parcel().acceleration[c],
            Computed::ParcelDragForce => parcel().force[c],
            Computed::ParcelReynolds => parcel().reynolds,
            Computed::CloudMeanPosition => sums().mean_velocity[c],
            Computed::CloudMeanVelocity => sums().mean_acceleration[c],
            // Constant between the steps in which parcels escape (an outlet's flow and a cell's
            // momentum source are the last step's, held until the next).
            Computed::CloudMass
            | Computed::CloudEscapedMass
            | Computed::EscapedThrough(_)
            | Computed::OutletMassFlow(_)
            | Computed::Deposited(_)
            | Computed::OutletClassFlow(_)
            | Computed::OutletResidence(_)
            | Computed::OutletResidenceMass(_)
            | Computed::InletInjectedMass
            | Computed::InletRefusedMass
            | Computed::InletPendingMass
            | Computed::CellMomentumSource
            | Computed::CloudMeanResidenceTime => 0.0,
            // A cell's sums jump where a parcel crosses a face.
            Computed::CloudMaxReynolds
            | Computed::CloudForceOnFluid
            | Computed::CloudForceCoefficient
            | Computed::CellHoldup
            | Computed::CellForceOnFluid
            | Computed::CellForceCoefficient => {
                return Err(NoRate::NotProvided);
            }
            Computed::SolverSteps
            | Computed::CellCount
            | Computed::CloudCount
            | Computed::CloudEscapedCount
            | Computed::ParcelRadius
            | Computed::ParcelDensity => return Err(NoRate::NotContinuous),
            particle_only @ (Computed::Position | Computed::Velocity | Computed::DragForce | Computed::Reynolds) => {
                unreachable!("{particle_only:?} is an output of one-particle scenes only, and this is a cloud's")
            }
        })
    }
}
