//! fmi2Get and fmi2Set: what each variable reads and accepts, and how an output is computed from
//! the body, the inputs and the parameters (one match on [`Computed`] per kind of body).

use crate::decimal::{Decimal, Decimals};
use crate::physics::Vec3;
use crate::solver::State;

use super::super::body::Body;
use super::super::cloud::{Aggregates, CellSums, Cloud, Coupling};
use super::super::layout::{Computed, Entry, Quantity, Variable};
use super::super::lifecycle::States;
use super::super::variables::{BaseType, Causality, Unit};
use super::{CallResult, Failure, Instance, Status};

/// What one call that reads several outputs computes once.
#[derive(Default)]
struct Cache {
    /// The particle's drag force and Reynolds number.
    drag: Option<(Vec3, f64)>,
    /// The cloud outputs.
    cloud: Option<Aggregates>,
    /// The cloud outputs per cell of the fluid profile.
    cells: Option<CellSums>,
}

/// `value` of `var` with its unit, for messages.
fn fmt_value(var: &Variable, value: f64) -> String {
    match var.unit {
        Some(unit) if unit != Unit::One => format!("{} {}", Decimal(value), unit.symbol()),
        _ => Decimal(value).to_string(),
    }
}

impl Instance {
    /// The variable with value reference `vr`, which must be accessed as `base`.
    pub(super) fn variable(&self, vr: u32, base: BaseType) -> CallResult<Entry<'_>> {
        let entry = self.layout.entry(vr).ok_or_else(|| {
            Failure::error(format!("unknown value reference {vr} (the model has 0..{})", self.layout.len() - 1))
        })?;
        if entry.variable.base.access() != base {
            return Err(Failure::error(format!(
                "value reference {vr} ({}) is a {:?}, not a {base:?}",
                self.name(vr),
                entry.variable.base
            )));
        }
        Ok(entry)
    }

    /// The name of `vr`'s variable, for messages.
    pub(super) fn name(&self, vr: u32) -> String {
        self.layout.name_of(vr).unwrap_or_else(|| format!("vr {vr}"))
    }

    /// The drag force and Reynolds number of the particle at `motion` and the inputs now.
    fn drag_outputs(&self, motion: &State) -> (Vec3, f64) {
        let problem = self.problem();
        let w = motion.velocity - problem.fluid_velocity;
        let e = problem.drag.evaluate(&w);
        (-e.coefficient * w, e.reynolds)
    }

    /// The outputs of `cloud` now (computed once per call that reads any).
    pub(super) fn aggregates(&self, cloud: &Cloud) -> Aggregates {
        let forces = self.forces();
        self.with_field(|field| {
            self.workers.run(self.threads(), cloud.is_parallel(), |pool| cloud.aggregates(&field, &forces, pool))
        })
    }

    /// The outputs of `cloud` now and per cell of the fluid profile (none without one), in one
    /// pass.
    fn all_sums(&self, cloud: &Cloud) -> (Aggregates, CellSums) {
        let forces = self.forces();
        let cells = self.layout.profile.as_ref().map_or(0, |p| p.cells);
        self.with_field(|field| {
            self.workers.run(self.threads(), cloud.is_parallel(), |pool| cloud.sums(&field, cells, &forces, pool))
        })
    }

    /// The sums of `cloud` in `cache`, computed by the call's first read of any.
    fn cached_sums<'c>(&self, cloud: &Cloud, cache: &'c mut Cache) -> (&'c Aggregates, &'c CellSums) {
        if cache.cloud.is_none() || cache.cells.is_none() {
            let (totals, cells) = self.all_sums(cloud);
            (cache.cloud, cache.cells) = (Some(totals), Some(cells));
        }
        (cache.cloud.as_ref().expect("just computed"), cache.cells.as_ref().expect("just computed"))
    }

    /// What parcel `i` of `cloud` puts on the fluid where it is, and its drag.
    fn coupling(&self, cloud: &Cloud, i: usize) -> Coupling {
        let m = cloud.motion_of(i);
        self.with_field(|field| {
            let (fluid, a_f) = field.at(&m.position);
            Coupling::of(&cloud.particle_of(i), Vec3::from(m.velocity), &fluid, &self.forces(), a_f)
        })
    }

    /// The value of `vr`, which holds `quantity`, component `c`, of `parcel` for a per-parcel
    /// one: the value last set for an input or a parameter, else computed from the body. `cache` holds what one
    /// call computes once for several outputs: the drag outputs and the cloud's.
    fn output(&self, vr: u32, quantity: Quantity, c: usize, parcel: Option<usize>, cache: &mut Cache) -> f64 {
        let Some(computed) = quantity.computed() else {
            return self.values[vr as usize];
        };
        match &self.body {
            Body::Particle(motion) => self.particle_output(motion, computed, c, cache),
            Body::Cloud(cloud) => self.cloud_output(cloud, computed, c, parcel, cache),
            Body::Unloaded => unreachable!("every read loads the body first (ensure_loaded)"),
        }
    }

    /// Output `computed`, component `c`, of the particle at `motion`.
    fn particle_output(&self, motion: &State, computed: Computed, c: usize, cache: &mut Cache) -> f64 {
        let mut drag_outputs = || *cache.drag.get_or_insert_with(|| self.drag_outputs(motion));
        match computed {
            Computed::Position => motion.position[c],
            Computed::Velocity => motion.velocity[c],
            Computed::DragForce => drag_outputs().0[c],
            Computed::Reynolds => drag_outputs().1,
            Computed::SolverSteps => self.steps.min(i32::MAX as u64) as f64,
            cloud_only => unreachable!("{cloud_only:?} is an output of cloud scenes only, and this is a particle's"),
        }
    }

    /// Output `computed`, component `c`, of `cloud` (of `parcel` for a per-parcel one).
    fn cloud_output(
        &self,
        cloud: &Cloud,
        computed: Computed,
        c: usize,
        parcel: Option<usize>,
        cache: &mut Cache,
    ) -> f64 {
        let parcel_index = || parcel.expect("a per-parcel variable has a parcel");
        match computed {
            Computed::SolverSteps => cloud.steps.min(i32::MAX as u64) as f64,
            Computed::ParcelRadius => cloud.particle_of(parcel_index()).radius,
            Computed::ParcelDensity => cloud.particle_of(parcel_index()).density,
            Computed::ParcelPosition => cloud.motion_of(parcel_index()).position[c],
            Computed::ParcelVelocity => cloud.motion_of(parcel_index()).velocity[c],
            Computed::ParcelDragForce => self.coupling(cloud, parcel_index()).drag[c],
            Computed::ParcelReynolds => self.coupling(cloud, parcel_index()).reynolds,
            Computed::CloudCount => cloud.active as f64,
            Computed::CloudEscapedCount => cloud.escaped.count as f64,
            Computed::CloudEscapedMass => cloud.escaped.mass,
            Computed::OutletMassFlow(face) => cloud.escaped.mass_flow(face),
            Computed::Deposited(face) => cloud.escaped.deposited[face.index()],
            Computed::EscapedThrough(face) => cloud.escaped.through[face.index()],
            Computed::OutletClassFlow(face) => cloud.class_flow(face, c),
            Computed::OutletResidence(face) => cloud.escaped.mean_residence_time(face),
            Computed::OutletResidenceMass(face) => cloud.residence_mass(face, c),
            Computed::InletInjectedMass => cloud.fed.injected_mass,
            Computed::InletRefusedMass => cloud.fed.refused_mass,
            Computed::InletPendingMass => cloud.fed.pending,
            Computed::CloudMeanResidenceTime => {
                let e = cloud.escaped;
                if e.mass > 0.0 { e.mass_time / e.mass } else { 0.0 }
            }
            Computed::CloudMass
            | Computed::CloudMeanPosition
            | Computed::CloudMeanVelocity
            | Computed::CloudMaxReynolds
            | Computed::CloudForceOnFluid
            | Computed::CloudForceCoefficient => {
                let a = *self.cached_sums(cloud, cache).0;
                match computed {
                    Computed::CloudMass => a.mass,
                    Computed::CloudMeanPosition => a.mean_position[c],
                    Computed::CloudMeanVelocity => a.mean_velocity[c],
                    Computed::CloudMaxReynolds => a.max_reynolds,
                    Computed::CloudForceOnFluid => a.force_on_fluid[c],
                    _ => a.force_coefficient,
                }
            }
            Computed::CellMomentumSource => cloud.momentum_source(c / 3)[c % 3],
            Computed::CellCount
            | Computed::CellHoldup
            | Computed::CellForceOnFluid
            | Computed::CellForceCoefficient => {
                let cells = self.cached_sums(cloud, cache).1;
                match computed {
                    Computed::CellCount => cells.count[c],
                    Computed::CellHoldup => cells.holdup[c],
                    Computed::CellForceOnFluid => cells.force_on_fluid[c / 3][c % 3],
                    _ => cells.force_coefficient[c],
                }
            }
            particle_only @ (Computed::Position | Computed::Velocity | Computed::DragForce | Computed::Reynolds) => {
                unreachable!("{particle_only:?} is an output of one-particle scenes only, and this is a cloud's")
            }
        }
    }

    /// Reads `vrs` of type `base` into `out` through `convert`.
    fn get<T>(&mut self, vrs: &[u32], out: &mut [T], base: BaseType, convert: impl Fn(f64) -> T) -> CallResult {
        self.ensure_loaded()?;
        let mut cache = Cache::default();
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            let entry = self.variable(vr, base)?;
            let value = self.output(vr, entry.variable.quantity, entry.variable.component, entry.parcel, &mut cache);
            if !value.is_finite() {
                let velocity = match &self.body {
                    Body::Particle(motion) => format!("velocity {} m/s, ", Decimals(motion.velocity.as_slice())),
                    Body::Cloud(_) | Body::Unloaded => String::new(),
                };
                return Err(Failure::error(format!(
                    "{} = {value} overflows f64 at the current state and inputs ({velocity}fluid velocity {} m/s)",
                    self.name(vr),
                    Decimals(self.fluid().velocity.as_slice())
                )));
            }
            *slot = convert(value);
        }
        Ok(Status::Ok)
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> CallResult {
        self.get(vrs, out, BaseType::Real, |v| v)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.get(vrs, out, BaseType::Integer, |v| v as i32)
    }

    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> CallResult {
        self.get(vrs, out, BaseType::Boolean, |v| v != 0.0)
    }

    /// Checks that `value` may be given to `var` now.
    pub(super) fn check_value(&self, var: &Variable, value: f64) -> CallResult<()> {
        if let Some(reason) = var.domain.violation(value) {
            return Err(Failure::error(format!(
                "{} = {} is invalid: {reason}{}",
                var.name,
                fmt_value(var, value),
                match var.domain.bounds() {
                    (Some(lo), Some(hi)) => format!(" [{}, {}]", Decimal(lo), Decimal(hi)),
                    _ => String::new(),
                }
            )));
        }
        Ok(())
    }

    fn check_settable(&self, vr: u32, var: &Variable) -> CallResult<()> {
        let ok = match var.causality {
            Causality::Output | Causality::CalculatedParameter => false,
            Causality::Input => true,
            Causality::Parameter => self.state != States::STEP_COMPLETE,
        };
        if ok {
            Ok(())
        } else {
            let what = match var.causality {
                Causality::Output => "an output, computed by the FMU",
                Causality::CalculatedParameter => {
                    "a calculated parameter, drawn by the FMU from the cloud's parameters"
                }
                _ => "a fixed parameter, which cannot change after initialization",
            };
            Err(Failure::error(format!("{} cannot be set: it is {what}", self.name(vr))))
        }
    }

    /// Writes `values` to `vrs`: all of them or, when one is refused, none.
    fn set(&mut self, vrs: &[u32], values: &[f64], base: BaseType) -> CallResult {
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = self.variable(vr, base)?.variable;
            self.check_settable(vr, var)?;
            self.check_value(var, value)?;
        }
        let mut effects_set = false;
        for (&vr, &value) in vrs.iter().zip(values) {
            // Only the variables before the per-parcel ones can be set (checked above).
            self.values[vr as usize] = value;
            let var = &self.layout.variables[vr as usize];
            // A value set without a derivative holds until the next communication point.
            if var.quantity == Quantity::FluidVelocity {
                self.input_derivatives[var.component] = None;
            }
            effects_set |= var.quantity.shared();
        }
        if effects_set {
            self.refresh_forces();
        }
        Ok(Status::Ok)
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.set(vrs, values, BaseType::Real)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        let values: Vec<f64> = values.iter().map(|&v| v as f64).collect();
        self.set(vrs, &values, BaseType::Integer)
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> CallResult {
        let values: Vec<f64> = values.iter().map(|&v| if v { 1.0 } else { 0.0 }).collect();
        self.set(vrs, &values, BaseType::Boolean)
    }

    /// fmi2GetString / fmi2SetString: the model has no String variable, so any value reference
    /// is unknown.
    pub fn no_strings(&mut self, vrs: &[u32]) -> CallResult {
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(Failure::error(format!("unknown value reference {vr}: the model has no String variable"))),
        }
    }
}
