//! The safe instance API: everything an FMI call does, with Rust types and `Result`s.
//!
//! An instance runs one scene's [`Layout`]. Inputs and parameters live in `values`, indexed by
//! value reference; the particle's motion lives in `motion`, whatever outputs the scene has.
//! Every output is computed from the motion, the inputs and the parameters by one match on
//! [`Computed`], the outputs' side of [`Quantity::computed`]. FMU states are in [`super::fmu_states`].

use std::collections::BTreeMap;
use std::sync::Arc;

use crate::decimal::{Decimal, Decimals};
use crate::physics::{Fluid, Forces, Particle, Vec3};
use crate::solver::{Integrator, Method, MethodKind, Problem, SolveError, State};

use super::cloud::{Aggregates, Cloud, Coupling, Draw};
use super::layout::{Computed, Entry, Layout, Quantity, Variable};
use super::lifecycle::{Call, States};
use super::logging::{LogCategory, LogSink, Status};
use super::snapshot::Snapshot;
use super::variables::{BaseType, Causality, Unit};

/// A failed call: fmi2Error or fmi2Fatal, with the message for the log.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// [`Status::Error`] or [`Status::Fatal`].
    pub status: Status,
    /// What went wrong, naming the variable and the value where there is one.
    pub message: String,
}

impl Failure {
    /// An fmi2Error with `message`.
    pub fn error(message: impl Into<String>) -> Self {
        Failure { status: Status::Error, message: message.into() }
    }
}

/// What every call returns: a non-failing status, or a failure.
pub type CallResult<T = Status> = Result<T, Failure>;

/// With the `fault-injection` feature, an fmi2DoStep of this size panics (test builds only).
#[cfg(feature = "fault-injection")]
pub const INJECTED_FAULT_STEP: f64 = 1.234_567e-300;

/// Relative tolerance when comparing a master's communication point with the FMU's time.
const TIME_TOLERANCE: f64 = 1e-9;

/// The tightest tolerance the integrators are given (the lower bound of `solver.tolerance`).
const MIN_TOLERANCE: f64 = 1e-14;

/// One instance of the model.
pub struct Instance {
    /// The GUID of the model description this instance was created for; it tags serialized
    /// FMU states, so that bytes of another model are refused.
    pub(super) guid: String,
    /// The scene's variables.
    pub(super) layout: Arc<Layout>,
    sink: Box<dyn LogSink>,
    logging: [bool; LogCategory::ALL.len()],
    pub(super) state: States,
    /// Value of every input and parameter, by value reference (Booleans as 0/1). The slots of
    /// outputs are unused: outputs are computed.
    pub(super) values: Vec<f64>,
    /// Position and velocity of the particle (one-particle scenes).
    pub(super) motion: State,
    /// The parcels (cloud scenes).
    pub(super) cloud: Option<Cloud>,
    /// The start values the motion (or the cloud) was last loaded from, so that reading outputs
    /// in initialization mode draws a cloud again only when a start value changed.
    pub(super) loaded_from: Option<Vec<f64>>,
    /// Internal steps accepted in the last fmi2DoStep.
    pub(super) steps: u64,
    pub(super) start_time: f64,
    pub(super) time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) master_tolerance: Option<f64>,
    pub(super) solver: Integrator,
    /// du_f/dt of the fluid velocity inputs over the next step (fmi2SetRealInputDerivatives),
    /// per component where the master gave one since it last set the value.
    pub(super) input_derivatives: [Option<f64>; 3],
    /// FMU states held for the master, by handle. The handle is what the master sees as its
    /// `fmi2FMUstate` pointer, so a foreign or freed pointer is an unknown handle, never memory.
    pub(super) fmu_states: BTreeMap<u64, Snapshot>,
    pub(super) last_handle: u64,
}

/// The FMU states an instance keeps at most, so that a master that never frees them cannot
/// exhaust memory.
pub const MAX_FMU_STATES: usize = 100_000;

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

/// What one call that reads several outputs computes once.
#[derive(Default)]
struct Cache {
    /// The particle's drag force and Reynolds number.
    drag: Option<(Vec3, f64)>,
    /// The cloud outputs.
    cloud: Option<Aggregates>,
}

/// `value` of `var` with its unit, for messages.
fn fmt_value(var: &Variable, value: f64) -> String {
    match var.unit {
        Some(unit) if unit != Unit::One => format!("{} {}", Decimal(value), unit.symbol()),
        _ => Decimal(value).to_string(),
    }
}

impl Instance {
    /// A freshly instantiated instance of `layout`, whose model description has GUID `guid`,
    /// with start values, logging to `sink`.
    pub fn new(layout: Arc<Layout>, guid: impl Into<String>, logging_on: bool, sink: Box<dyn LogSink>) -> Self {
        let mut instance = Instance {
            guid: guid.into(),
            values: Vec::new(),
            layout,
            sink,
            logging: LogCategory::ALL.map(|c| c.on_by_default(logging_on)),
            state: States::INSTANTIATED,
            motion: State { position: Vec3::zeros(), velocity: Vec3::zeros() },
            cloud: None,
            loaded_from: None,
            steps: 0,
            start_time: 0.0,
            time: 0.0,
            stop_time: None,
            master_tolerance: None,
            solver: Integrator::new(MethodKind::ExponentialRosenbrock, 1e-9, None),
            input_derivatives: [None; 3],
            fmu_states: BTreeMap::new(),
            last_handle: 0,
        };
        instance.restore_start();
        instance
    }

    fn restore_start(&mut self) {
        self.values = self.layout.variables.iter().map(|v| v.start.unwrap_or(0.0)).collect();
        self.state = States::INSTANTIATED;
        self.start_time = 0.0;
        self.time = 0.0;
        self.stop_time = None;
        self.master_tolerance = None;
        self.solver = self.configured_integrator();
        self.input_derivatives = [None; 3];
        // The scene's start values draw a valid cloud (the layout checked them), so this cannot
        // fail; a master's values are checked when it reads or initializes.
        let _ = self.load_initial_state();
    }

    /// The scene's variables.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The current life-cycle state.
    pub fn state(&self) -> States {
        self.state
    }

    /// Whether messages of `category` are delivered.
    pub fn logs(&self, category: LogCategory) -> bool {
        self.logging[category as usize]
    }

    /// Sends `message` to the sink when `category` is on. The message is built only then,
    /// so switched-off logging costs one branch.
    pub fn log(&self, status: Status, category: LogCategory, message: impl FnOnce() -> String) {
        if self.logs(category) {
            self.sink.log(status, category, &message());
        }
    }

    /// Runs `body` as FMI function `call`: logs the call with its arguments (`args`, built only
    /// when logCalls is on, from the layout that names the variables), checks it against the life cycle, logs the failure (prefixed with
    /// the function's name) and moves to the Error or Fatal state when the call fails.
    pub fn run<T>(
        &mut self,
        call: Call,
        args: impl FnOnce(&Layout) -> String,
        body: impl FnOnce(&mut Self) -> CallResult<T>,
    ) -> CallResult<T> {
        self.log(Status::Ok, LogCategory::Calls, || format!("{}({})", call.name(), args(&self.layout)));
        let result = if call.allowed_in().contains(self.state) {
            body(self)
        } else {
            Err(Failure::error(format!("illegal call sequence: not allowed in state {}", self.state.name())))
        };
        result.map_err(|failure| {
            let message = format!("{}: {}", call.name(), failure.message);
            self.fail(failure.status, &message);
            Failure { status: failure.status, message }
        })
    }

    /// Logs `message` and moves to the Error or Fatal state.
    pub fn fail(&mut self, status: Status, message: &str) {
        self.log(status, LogCategory::for_status(status), || message.to_string());
        // FreeInstance and Reset may fail only by being called wrongly; neither may bring a
        // Fatal instance back to Error.
        if self.state != States::FATAL {
            self.state = if status == Status::Fatal { States::FATAL } else { States::ERROR };
        }
    }

    /// fmi2SetDebugLogging: switches `categories` (all when empty) on or off.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        let mut chosen = Vec::with_capacity(categories.len());
        for name in categories {
            match LogCategory::parse(name) {
                Some(c) => chosen.push(c),
                None => {
                    let known: Vec<_> = LogCategory::ALL.iter().map(|c| c.name()).collect();
                    return Err(Failure::error(format!(
                        "unknown log category \"{name}\" (declared: {})",
                        known.join(", ")
                    )));
                }
            }
        }
        if chosen.is_empty() {
            chosen.extend(LogCategory::ALL);
        }
        for c in chosen {
            self.logging[c as usize] = on;
        }
        Ok(Status::Ok)
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> CallResult {
        if !start.is_finite() {
            return Err(Failure::error(format!("startTime = {} s must be finite", Decimal(start))));
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return Err(Failure::error(format!(
                "stopTime = {} s must be finite and >= startTime = {} s",
                Decimal(stop),
                Decimal(start)
            )));
        }
        if let Some(tol) = tolerance
            && !(tol.is_finite() && tol > 0.0)
        {
            return Err(Failure::error(format!("tolerance = {} must be a finite number > 0", Decimal(tol))));
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        self.master_tolerance = tolerance;
        Ok(Status::Ok)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = States::INITIALIZATION_MODE;
        Ok(Status::Ok)
    }

    /// fmi2ExitInitializationMode: checks every value and sets the particle at its start.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        for (vr, var) in self.layout.variables.iter().enumerate() {
            if var.causality != Causality::Output {
                self.check_value(var, self.values[vr])?;
            }
        }
        self.load_initial_state()?;
        self.solver = self.configured_integrator();
        self.time = self.start_time;
        self.state = States::STEP_COMPLETE;
        Ok(Status::Ok)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.state = States::TERMINATED;
        Ok(Status::Ok)
    }

    /// fmi2Reset: back to the freshly instantiated state with start values. Logging settings
    /// are kept: they belong to the master's session, not to the model.
    pub fn reset(&mut self) -> CallResult {
        self.restore_start();
        Ok(Status::Ok)
    }

    /// The variable with value reference `vr`, which must be accessed as `base`.
    fn variable(&self, vr: u32, base: BaseType) -> CallResult<Entry<'_>> {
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
    fn name(&self, vr: u32) -> String {
        self.layout.name_of(vr).unwrap_or_else(|| format!("vr {vr}"))
    }

    /// The value of input or parameter `quantity` (component `c`), if the scene has it.
    fn quantity(&self, quantity: Quantity, c: usize) -> Option<f64> {
        self.layout.vr(quantity).map(|vr| self.values[vr as usize + c])
    }

    /// The vector input or parameter `quantity`, if the scene has it.
    fn vector(&self, quantity: Quantity) -> Option<Vec3> {
        self.layout.vr(quantity).map(|vr| Vec3::from_column_slice(&self.values[vr as usize..vr as usize + 3]))
    }

    /// A quantity every scene has.
    fn required(&self, quantity: Quantity) -> f64 {
        self.quantity(quantity, 0).expect("every scene has the fluid, particle and solver variables")
    }

    /// The drag force and Reynolds number at the current motion and inputs.
    fn drag_outputs(&self) -> (Vec3, f64) {
        let problem = self.problem();
        let w = self.motion.velocity - problem.fluid_velocity;
        let e = problem.drag.evaluate(&w);
        (-e.coefficient * w, e.reynolds)
    }

    /// The cloud outputs now (computed once per call that reads any).
    fn aggregates(&self) -> Aggregates {
        let cloud = self.cloud.as_ref().expect("cloud outputs exist only in cloud scenes");
        cloud.aggregates(&self.fluid(), &self.forces(), self.fluid_acceleration())
    }

    /// What parcel `i` puts on the fluid, and its drag.
    fn coupling(&self, i: usize) -> Coupling {
        let cloud = self.cloud.as_ref().expect("parcel outputs exist only in cloud scenes");
        let v = Vec3::from(cloud.motion_of(i).velocity);
        Coupling::of(&cloud.particle_of(i), v, &self.fluid(), &self.forces(), self.fluid_acceleration())
    }

    /// The value of output `quantity`, component `c`, of `parcel` for a per-parcel one. `cache`
    /// holds what one call computes once for several outputs: the drag outputs and the cloud's.
    fn output(&self, quantity: Quantity, c: usize, parcel: Option<usize>, cache: &mut Cache) -> f64 {
        let mut drag_outputs = || *cache.drag.get_or_insert_with(|| self.drag_outputs());
        let parcel_index = || parcel.expect("a per-parcel variable has a parcel");
        let cloud = || self.cloud.as_ref().expect("cloud outputs exist only in cloud scenes");
        match quantity.computed() {
            Some(Computed::Position) => self.motion.position[c],
            Some(Computed::Velocity) => self.motion.velocity[c],
            Some(Computed::DragForce) => drag_outputs().0[c],
            Some(Computed::Reynolds) => drag_outputs().1,
            Some(Computed::SolverSteps) => {
                let steps = self.cloud.as_ref().map_or(self.steps, |cloud| cloud.steps);
                steps.min(i32::MAX as u64) as f64
            }
            Some(Computed::ParcelRadius) => cloud().particle_of(parcel_index()).radius,
            Some(Computed::ParcelDensity) => cloud().particle_of(parcel_index()).density,
            Some(Computed::ParcelPosition) => cloud().motion_of(parcel_index()).position[c],
            Some(Computed::ParcelVelocity) => cloud().motion_of(parcel_index()).velocity[c],
            Some(Computed::ParcelDragForce) => self.coupling(parcel_index()).drag[c],
            Some(Computed::ParcelReynolds) => self.coupling(parcel_index()).reynolds,
            Some(Computed::CloudCount) => cloud().active as f64,
            Some(Computed::CloudEscapedCount) => cloud().escaped.count as f64,
            Some(Computed::CloudEscapedMass) => cloud().escaped.mass,
            Some(Computed::EscapedThrough(face)) => {
                cloud().escaped.through[crate::scene::Face::ALL.iter().position(|f| *f == face).expect("a face")]
            }
            Some(Computed::CloudMeanResidenceTime) => {
                let e = cloud().escaped;
                if e.mass > 0.0 { e.mass_time / e.mass } else { 0.0 }
            }
            Some(
                computed @ (Computed::CloudMass
                | Computed::CloudMeanPosition
                | Computed::CloudMeanVelocity
                | Computed::CloudMaxReynolds
                | Computed::CloudForceOnFluid
                | Computed::CloudForceCoefficient),
            ) => {
                let a = *cache.cloud.get_or_insert_with(|| self.aggregates());
                match computed {
                    Computed::CloudMass => a.mass,
                    Computed::CloudMeanPosition => a.mean_position[c],
                    Computed::CloudMeanVelocity => a.mean_velocity[c],
                    Computed::CloudMaxReynolds => a.max_reynolds,
                    Computed::CloudForceOnFluid => a.force_on_fluid[c],
                    _ => a.force_coefficient,
                }
            }
            None => self.quantity(quantity, c).expect("the layout holds the quantity it names"),
        }
    }

    /// Reads `vrs` of type `base` into `out` through `convert`.
    fn get<T>(&mut self, vrs: &[u32], out: &mut [T], base: BaseType, convert: impl Fn(f64) -> T) -> CallResult {
        if self.state == States::INITIALIZATION_MODE && self.loaded_from.as_ref() != Some(&self.values) {
            // Outputs are "calculated" from the start values as they are now.
            self.load_initial_state()?;
        }
        let mut cache = Cache::default();
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            let entry = self.variable(vr, base)?;
            let value = self.output(entry.variable.quantity, entry.variable.component, entry.parcel, &mut cache);
            if !value.is_finite() {
                let (velocity, fluid) = (self.motion.velocity, self.fluid().velocity);
                return Err(Failure::error(format!(
                    "{} = {value} overflows f64 at the current state and inputs (velocity {} m/s, fluid velocity {} m/s)",
                    self.name(vr),
                    Decimals(velocity.as_slice()),
                    Decimals(fluid.as_slice())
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
    fn check_value(&self, var: &Variable, value: f64) -> CallResult<()> {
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
        for (&vr, &value) in vrs.iter().zip(values) {
            // Only the variables before the per-parcel ones can be set (checked above).
            self.values[vr as usize] = value;
            let var = &self.layout.variables[vr as usize];
            // A value set without a derivative holds until the next communication point.
            if var.quantity == Quantity::FluidVelocity {
                self.input_derivatives[var.component] = None;
            }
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

    /// The particle as the parameters describe it.
    pub fn particle(&self) -> Particle {
        Particle { radius: self.required(Quantity::ParticleRadius), density: self.required(Quantity::ParticleDensity) }
    }

    /// The fluid as the inputs describe it now.
    pub fn fluid(&self) -> Fluid {
        Fluid {
            velocity: self.vector(Quantity::FluidVelocity).expect("every scene has the fluid velocity"),
            density: self.required(Quantity::FluidDensity),
            viscosity: self.required(Quantity::FluidViscosity),
        }
    }

    /// The forces acting, as the scene declares them and the parameters set them now.
    pub fn forces(&self) -> Forces {
        let layout = &self.layout;
        let switched = |quantity| self.quantity(quantity, 0).is_none_or(|on| on != 0.0);
        let gravity = (layout.gravity && switched(Quantity::GravityEnabled))
            .then(|| self.vector(Quantity::Gravity).expect("a scene with gravity has gravity.x|y|z"));
        Forces {
            drag: layout.drag,
            slip_correction: self.quantity(Quantity::MeanFreePath, 0),
            gravity,
            buoyancy: layout.buoyancy && switched(Quantity::BuoyancyEnabled),
            pressure_gradient: layout.pressure_gradient,
            added_mass: self.quantity(Quantity::AddedMassCoefficient, 0),
        }
    }

    /// The fluid acceleration a_f over the next step: the fluid velocity's input derivative
    /// where the master gave one, else the `fluid.acceleration.*` input where the scene has it,
    /// else 0.
    pub fn fluid_acceleration(&self) -> Vec3 {
        Vec3::from_fn(|c, _| {
            self.input_derivatives[c].unwrap_or_else(|| self.quantity(Quantity::FluidAcceleration, c).unwrap_or(0.0))
        })
    }

    /// The problem of the next step: the particle, the fluid and the forces, linearised.
    fn problem(&self) -> Problem {
        Problem::new(&self.particle(), &self.fluid(), &self.forces(), self.fluid_acceleration())
    }

    /// Position and velocity of the particle now.
    pub fn particle_state(&self) -> State {
        self.motion
    }

    /// Puts the particle at its initial position and velocity.
    fn load_initial_state(&mut self) -> CallResult<()> {
        self.steps = 0;
        self.loaded_from = None;
        if self.layout.cloud.is_some() {
            self.cloud = Some(self.draw_cloud()?);
        } else {
            self.motion = State {
                position: self.vector(Quantity::InitialPosition).expect("a one-particle scene has an initial position"),
                velocity: self.vector(Quantity::InitialVelocity).expect("a one-particle scene has an initial velocity"),
            };
        }
        self.loaded_from = Some(self.values.clone());
        Ok(())
    }

    /// The cloud the parameters describe now, at its start.
    fn draw_cloud(&self) -> CallResult<Cloud> {
        let scene = self.layout.cloud.as_ref().expect("a cloud scene");
        let pair = |one: Quantity, median: Quantity, spread: Quantity, min: Quantity, max: Quantity| {
            let get = |q| self.quantity(q, 0);
            get(one)
                .map(|v| [v, 0.0])
                .or_else(|| Some([get(median)?, get(spread)?]))
                .or_else(|| Some([get(min)?, get(max)?]))
        };
        let radius = pair(
            Quantity::CloudRadius,
            Quantity::CloudRadiusMedian,
            Quantity::CloudRadiusSpread,
            Quantity::CloudRadiusMin,
            Quantity::CloudRadiusMax,
        );
        let density = pair(
            Quantity::CloudDensity,
            Quantity::CloudDensityMedian,
            Quantity::CloudDensitySpread,
            Quantity::CloudDensityMin,
            Quantity::CloudDensityMax,
        );
        for (name, spec, values) in
            [("cloud.radius", &scene.radius, radius), ("cloud.density", &scene.density, density)]
        {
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

    /// The method the parameters choose, fresh (no step size carried yet).
    pub(super) fn configured_integrator(&self) -> Integrator {
        let step = self.required(Quantity::SolverStep);
        Integrator::new(self.method(), self.effective_tolerance(), (step > 0.0).then_some(step))
    }

    /// The method `solver.method` names.
    pub(super) fn method(&self) -> MethodKind {
        MethodKind::from_value(self.required(Quantity::SolverMethod) as i64)
            .unwrap_or(MethodKind::ExponentialRosenbrock)
    }

    /// The tolerance the integrator uses: `solver.tolerance`, or the master's tighter one, but
    /// never below 1e-14 (the smallest `solver.tolerance` accepts: tighter asks for more than f64
    /// resolves, and the adaptive methods would shrink their steps to nothing).
    pub fn effective_tolerance(&self) -> f64 {
        let own = self.required(Quantity::SolverTolerance);
        self.master_tolerance.map_or(own, |m| own.min(m.max(MIN_TOLERANCE)))
    }

    /// fmi2DoStep: advances from `t` (which must be the FMU's time) by `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        #[cfg(feature = "fault-injection")]
        if h == INJECTED_FAULT_STEP {
            panic!("injected fault at t = {t}");
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!(
                "communicationStepSize = {} s must be a finite number > 0",
                Decimal(h)
            )));
        }
        let slack = TIME_TOLERANCE * self.time.abs().max(h);
        // Written so that a NaN communication point fails the test too.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !((t - self.time).abs() <= slack) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {} s is not the FMU's current time {} s",
                Decimal(t),
                Decimal(self.time)
            )));
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + TIME_TOLERANCE * stop.abs().max(h)
        {
            return Err(Failure::error(format!(
                "the step from {} s by {} s ends after stopTime = {} s",
                Decimal(t),
                Decimal(h),
                Decimal(stop)
            )));
        }
        for (vr, var) in self.layout.variables.iter().enumerate() {
            if var.causality == Causality::Input {
                self.check_value(var, self.values[vr])?;
            }
        }
        if self.cloud.is_some() {
            return self.step_cloud(t, h);
        }
        let problem = self.problem();
        let mut solver = self.solver;
        let (next, stats) = match solver.advance(&problem, &self.motion, h) {
            Ok(done) => done,
            Err(e @ SolveError::Unstable { .. }) => {
                // The step cannot be made as asked; the state stays at t, where the master can
                // read fmi2LastSuccessfulTime and decide.
                self.state = States::STEP_FAILED;
                self.log(Status::Discard, LogCategory::StatusDiscard, || {
                    format!("fmi2DoStep: step from t = {} s discarded: {e}", Decimal(t))
                });
                return Ok(Status::Discard);
            }
            Err(e) => return Err(Failure::error(format!("integration from t = {} s failed: {e}", Decimal(t)))),
        };
        // The fluid velocity input as the FMU extrapolated it to the end of the step: checked
        // before anything is kept, so that an overflow is this call's error, not the next one's.
        let fluid_end = problem.fluid_velocity_at(h);
        if !fluid_end.iter().all(|c| c.is_finite()) {
            return Err(Failure::error(format!(
                "the fluid velocity extrapolated to t = {} s overflows f64 (velocity {} m/s, acceleration {} m/s2)",
                Decimal(t + h),
                Decimals(problem.fluid_velocity.as_slice()),
                Decimals(problem.fluid_acceleration.as_slice())
            )));
        }
        self.solver = solver;
        self.motion = next;
        self.steps = stats.accepted;
        let first = self.layout.vr(Quantity::FluidVelocity).expect("every scene has the fluid velocity") as usize;
        self.values[first..first + 3].copy_from_slice(fluid_end.as_slice());
        self.time = t + h;
        self.log(Status::Ok, LogCategory::Solver, || {
            format!(
                "t = {} s, {}: {} steps accepted, {} rejected, {} drag evaluations, next step {}",
                Decimal(self.time),
                self.method().name(),
                stats.accepted,
                stats.rejected,
                stats.drag_evaluations,
                self.solver.next_step().map_or_else(|| "fixed".to_string(), |h| format!("{} s", Decimal(h)))
            )
        });
        Ok(Status::Ok)
    }

    /// fmi2DoStep of a cloud scene, the step's arguments checked: every parcel by its own
    /// integrator (see [`super::cloud`]).
    fn step_cloud(&mut self, t: f64, h: f64) -> CallResult {
        let fluid = self.fluid();
        let a_f = self.fluid_acceleration();
        let fluid_end = fluid.velocity + a_f * h;
        if !fluid_end.iter().all(|c| c.is_finite()) {
            return Err(Failure::error(format!(
                "the fluid velocity extrapolated to t = {} s overflows f64 (velocity {} m/s, acceleration {} m/s2)",
                Decimal(t + h),
                Decimals(fluid.velocity.as_slice()),
                Decimals(a_f.as_slice())
            )));
        }
        let forces = self.forces();
        let layout = Arc::clone(&self.layout);
        let domain = layout.cloud.as_ref().and_then(|c| c.domain.as_ref());
        let template = self.solver;
        let start = self.start_time;
        let cloud = self.cloud.as_mut().expect("a cloud scene");
        match cloud.advance(&fluid, &forces, a_f, template, h, domain, (t, start)) {
            Ok(()) => {}
            Err((parcel, e @ SolveError::Unstable { .. })) => {
                self.state = States::STEP_FAILED;
                self.log(Status::Discard, LogCategory::StatusDiscard, || {
                    format!("fmi2DoStep: step from t = {} s discarded: parcel {}: {e}", Decimal(t), parcel + 1)
                });
                return Ok(Status::Discard);
            }
            Err((parcel, e)) => {
                return Err(Failure::error(format!(
                    "integration from t = {} s failed for parcel {}: {e}",
                    Decimal(t),
                    parcel + 1
                )));
            }
        }
        let first = self.layout.vr(Quantity::FluidVelocity).expect("every scene has the fluid velocity") as usize;
        self.values[first..first + 3].copy_from_slice(fluid_end.as_slice());
        self.time = t + h;
        self.log(Status::Ok, LogCategory::Solver, || {
            let cloud = self.cloud.as_ref().expect("a cloud scene");
            format!(
                "t = {} s, {}: {} steps over {} parcels ({} escaped)",
                Decimal(self.time),
                self.method().name(),
                cloud.steps,
                cloud.active,
                cloud.escaped.count
            )
        });
        Ok(Status::Ok)
    }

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
        let single = if self.cloud.is_none() { Some(Rates::of(&self.problem(), self.motion.velocity)) } else { None };
        let mut aggregates = None;
        for ((&vr, &order), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let (entry, name) = self.first_derivative_of(vr, order, Causality::Output)?;
            let c = entry.variable.component;
            let parcel = || {
                let i = entry.parcel.expect("a per-parcel variable has a parcel");
                let cloud = self.cloud.as_ref().expect("parcel outputs exist only in cloud scenes");
                let problem =
                    Problem::new(&cloud.particle_of(i), &self.fluid(), &self.forces(), self.fluid_acceleration());
                Rates::of(&problem, Vec3::from(cloud.motion_of(i).velocity))
            };
            let one = || single.expect("one-particle outputs exist only in one-particle scenes");
            let mut cloud = || *aggregates.get_or_insert_with(|| self.aggregates());
            *slot = match entry.variable.quantity.computed() {
                Some(Computed::Position) => one().velocity[c],
                Some(Computed::Velocity) => one().acceleration[c],
                Some(Computed::DragForce) => one().force[c],
                Some(Computed::Reynolds) => one().reynolds,
                Some(Computed::ParcelPosition) => parcel().velocity[c],
                Some(Computed::ParcelVelocity) => parcel().acceleration[c],
                Some(Computed::ParcelDragForce) => parcel().force[c],
                Some(Computed::ParcelReynolds) => parcel().reynolds,
                Some(Computed::CloudMeanPosition) => cloud().mean_velocity[c],
                Some(Computed::CloudMeanVelocity) => cloud().mean_acceleration[c],
                // Constant between the steps in which parcels escape.
                Some(
                    Computed::CloudMass
                    | Computed::CloudEscapedMass
                    | Computed::EscapedThrough(_)
                    | Computed::CloudMeanResidenceTime,
                ) => 0.0,
                Some(Computed::CloudMaxReynolds | Computed::CloudForceOnFluid | Computed::CloudForceCoefficient) => {
                    return Err(Failure::error(format!(
                        "{name}: the FMU provides no time derivative of this cloud output"
                    )));
                }
                Some(
                    Computed::SolverSteps
                    | Computed::CloudCount
                    | Computed::CloudEscapedCount
                    | Computed::ParcelRadius
                    | Computed::ParcelDensity,
                )
                | None => {
                    return Err(Failure::error(format!("{name} is not a continuous Real output")));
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

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last completed step.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::Description;
    use crate::scene::Scene;

    struct Quiet;
    impl LogSink for Quiet {
        fn log(&self, _: Status, _: LogCategory, _: &str) {}
    }

    /// An initialized instance of the scene in `text`, and a lookup of its value references.
    fn initialized(text: &str) -> (Instance, impl Fn(&str) -> u32) {
        let layout = Arc::new(Layout::build(&Scene::parse("test.toml", text).unwrap()).unwrap());
        let guid = Description::of(&layout).guid;
        let find = {
            let layout = Arc::clone(&layout);
            move |name: &str| layout.find(name).unwrap()
        };
        let mut i = Instance::new(layout, guid, false, Box::new(Quiet));
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        (i, find)
    }

    #[test]
    fn a_step_whose_fluid_velocity_would_overflow_is_refused_and_changes_nothing() {
        // Whichever check trips first (the particle's integration, or the fluid velocity
        // extrapolated to the end of the step), nothing non-finite is stored.
        let (mut i, vr) = initialized("[model]\nname = \"A\"\n[effects.pressure_gradient]\n");
        for (u0, a) in [(0.0, 1e307), (1.7e308, 1e307)] {
            i.set_real(&[vr("fluid.velocity.x"), vr("fluid.acceleration.x")], &[u0, a]).unwrap();
            let before = i.snapshot();
            let err = i.do_step(i.last_successful_time(), 100.0).unwrap_err();
            assert!(err.message.contains("fail") || err.message.contains("overflows"), "{}", err.message);
            assert_eq!(i.snapshot(), before, "a refused step changed the instance");
        }
    }

    #[test]
    fn a_master_tolerance_below_1e_14_counts_as_1e_14() {
        let (mut i, _) = initialized("[model]\nname = \"A\"\n");
        i.master_tolerance = Some(1e-300);
        assert_eq!(i.effective_tolerance(), MIN_TOLERANCE);
        i.master_tolerance = Some(1e-12);
        assert_eq!(i.effective_tolerance(), 1e-12);
        i.master_tolerance = Some(1e-3);
        assert_eq!(i.effective_tolerance(), 1e-9, "a master may tighten the tolerance, never loosen it");
    }
}
