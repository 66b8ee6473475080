//! The safe instance API: everything an FMI call does, with Rust types and `Result`s.
//!
//! An instance runs one scene's [`Layout`]. Inputs and parameters live in `values`, indexed by
//! value reference; what moves is its [`Body`]: the particle, or the cloud's parcels. Every
//! output is computed from the body, the inputs and the parameters by one match on
//! [`super::layout::Computed`] per kind of body ([`values`]). The life cycle is here; the
//! getters and setters in [`values`], the step in [`step`], the input and output derivatives in
//! [`derivatives`], the start of a run in [`start`], FMU states in [`super::fmu_states`].

use std::collections::BTreeMap;
use std::sync::Arc;

use crate::decimal::Decimal;
use crate::physics::{Fluid, Forces, Particle, Vec3};
use crate::solver::{Integrator, MethodKind, Problem};

use super::body::Body;
use super::cloud::FluidField;
use super::layout::{Layout, Quantity};
use super::lifecycle::{Call, States};
use super::logging::{LogCategory, LogSink, Status};
use super::snapshot::HeldState;
use super::variables::Causality;
use super::workers::Workers;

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
    /// The forces as the effect parameters in `values` set them, kept with them: recomputed
    /// wherever `values` is written (`restore_start`, `set`, `restore`), so that a step and an
    /// output take them as they are instead of walking the layout's effects each time.
    pub(super) forces: Forces,
    /// What moves: the particle, or the cloud's parcels.
    pub(super) body: Body,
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
    /// per component (of each cell, `3·k + c`) where the master gave one since it last set the
    /// value.
    pub(super) input_derivatives: Vec<Option<f64>>,
    /// FMU states held for the master, by handle. The handle is what the master sees as its
    /// `fmi2FMUstate` pointer, so a foreign or freed pointer is an unknown handle, never memory.
    pub(super) fmu_states: BTreeMap<u64, HeldState>,
    pub(super) last_handle: u64,
    /// The threads a cloud's step and sums run on (started at the first parallel step, joined
    /// when the instance is dropped).
    workers: Workers,
    /// Each cell's fluid for a cloud's step, kept so that a step allocates nothing.
    gas: Gas,
}

/// The fluid inputs of a cloud's step, cell by cell (one cell for a uniform fluid).
#[derive(Debug, Default)]
pub(super) struct Gas {
    /// Each cell's fluid at the step's start.
    fluids: Vec<Fluid>,
    /// Each cell's fluid acceleration over the step \[m/s²\].
    accelerations: Vec<Vec3>,
    /// Each cell's fluid velocity extrapolated to the step's end, `3·k + c` \[m/s\].
    ends: Vec<f64>,
}

/// The FMU states an instance keeps at most, so that a master that never frees them cannot
/// exhaust memory.
pub const MAX_FMU_STATES: usize = 100_000;

impl Instance {
    /// A freshly instantiated instance of `layout`, whose model description has GUID `guid`,
    /// with start values, logging to `sink`.
    pub fn new(layout: Arc<Layout>, guid: impl Into<String>, logging_on: bool, sink: Box<dyn LogSink>) -> Self {
        let mut instance = Instance {
            guid: guid.into(),
            values: Vec::new(),
            forces: Forces::DRAG_ONLY,
            layout,
            sink,
            logging: LogCategory::ALL.map(|c| c.on_by_default(logging_on)),
            state: States::INSTANTIATED,
            body: Body::Unloaded,
            loaded_from: None,
            steps: 0,
            start_time: 0.0,
            time: 0.0,
            stop_time: None,
            master_tolerance: None,
            solver: Integrator::new(MethodKind::ExponentialRosenbrock, 1e-9, None),
            input_derivatives: Vec::new(),
            fmu_states: BTreeMap::new(),
            last_handle: 0,
            workers: Workers::default(),
            gas: Gas::default(),
        };
        instance.restore_start();
        instance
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
        // Loads the start unless a read in initialization mode loaded it from these values already.
        self.ensure_loaded()?;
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

    /// `cloud.threads`: the threads a cloud's step and sums may use (0: one per core).
    fn threads(&self) -> usize {
        self.quantity(Quantity::CloudThreads, 0).map_or(1, |n| n as usize)
    }

    /// The worker threads this instance has started (0 before a cloud's first parallel step).
    pub fn worker_threads(&self) -> usize {
        self.workers.started()
    }

    /// The particle as the parameters describe it, in a one-particle scene (a cloud's parcels
    /// are [`Instance::body`]'s).
    pub fn particle(&self) -> Option<Particle> {
        Some(Particle {
            radius: self.quantity(Quantity::ParticleRadius, 0)?,
            density: self.quantity(Quantity::ParticleDensity, 0)?,
        })
    }

    /// The fluid as the inputs describe it now (of the first cell, in a scene with a profile).
    pub fn fluid(&self) -> Fluid {
        self.fluid_in(0)
    }

    /// The fluid of cell `k` (from 0) as the inputs describe it now.
    pub fn fluid_in(&self, k: usize) -> Fluid {
        let at = |q: Quantity| self.layout.vr(q).expect("every scene has the fluid inputs") as usize;
        let v = at(Quantity::FluidVelocity) + 3 * k;
        Fluid {
            velocity: Vec3::from_column_slice(&self.values[v..v + 3]),
            density: self.values[at(Quantity::FluidDensity) + k],
            viscosity: self.values[at(Quantity::FluidViscosity) + k],
        }
    }

    /// The forces acting, as the scene declares them and the parameters set them now.
    pub fn forces(&self) -> Forces {
        self.forces
    }

    /// Recomputes [`Instance::forces`] from the values: every declared effect whose switch (if
    /// it has one) is on, built from its parameters' values.
    pub(super) fn refresh_forces(&mut self) {
        self.forces = self.forces_from_values();
    }

    /// The forces the values set now.
    fn forces_from_values(&self) -> Forces {
        let mut forces = Forces::drag(self.layout.drag);
        for e in &self.layout.effects {
            if e.switch.is_some_and(|vr| self.values[vr as usize] == 0.0) {
                continue;
            }
            forces.add(e.kind, &self.values[e.parameters.start as usize..e.parameters.end as usize]);
        }
        forces
    }

    /// The fluid acceleration a_f over the next step: the fluid velocity's input derivative
    /// where the master gave one, else the `fluid.acceleration.*` input where the scene has it,
    /// else 0 (of the first cell, in a scene with a profile).
    pub fn fluid_acceleration(&self) -> Vec3 {
        self.fluid_acceleration_in(0)
    }

    /// The fluid acceleration of cell `k` over the next step, as [`Instance::fluid_acceleration`].
    pub fn fluid_acceleration_in(&self, k: usize) -> Vec3 {
        Vec3::from_fn(|c, _| {
            let j = 3 * k + c;
            self.input_derivatives[j].unwrap_or_else(|| self.quantity(Quantity::FluidAcceleration, j).unwrap_or(0.0))
        })
    }

    /// Calls `f` with the fluid the cloud's parcels see now: uniform, or one per cell.
    pub(super) fn with_field<R>(&self, f: impl FnOnce(FluidField) -> R) -> R {
        match &self.layout.profile {
            None => f(FluidField::Uniform { fluid: &self.fluid(), a_f: self.fluid_acceleration() }),
            Some(profile) => {
                let fluids: Vec<Fluid> = (0..profile.cells).map(|k| self.fluid_in(k)).collect();
                let a_f: Vec<Vec3> = (0..profile.cells).map(|k| self.fluid_acceleration_in(k)).collect();
                f(FluidField::Cells { profile, fluids: &fluids, a_f: &a_f })
            }
        }
    }

    /// The problem of the next step of a one-particle scene: the particle, the fluid and the
    /// forces, linearised.
    fn problem(&self) -> Problem {
        let particle = self.particle().expect("only a one-particle scene's step has one particle's problem");
        Problem::new(&particle, &self.fluid(), &self.forces(), self.fluid_acceleration())
    }

    /// What the instance moves, now: the particle's position and velocity, or the cloud.
    pub fn body(&self) -> &Body {
        &self.body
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

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last completed step.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}

pub mod derivatives;
pub mod start;
pub mod step;
pub mod values;

#[cfg(test)]
mod tests;
