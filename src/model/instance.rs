//! The safe instance API: everything an FMI call does, with Rust types and `Result`s.

use crate::decimal::{Decimal, Decimals};
use crate::physics::{BodyForces, DragModel, Fluid, Particle, Vec3};
use crate::solver::{Integrator, Method, MethodKind, Problem, SolveError, State};

use std::collections::BTreeMap;

use super::lifecycle::{Call, States};
use super::logging::{LogCategory, LogSink, Status};
use super::snapshot::{self, Snapshot};
use super::variables::{BaseType, COUNT, Causality, VARIABLES, Var, Variable};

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

/// One instance of the model.
pub struct Instance {
    /// The GUID of the model description this instance was created for; it tags serialized
    /// FMU states, so that bytes of another model are refused.
    guid: String,
    sink: Box<dyn LogSink>,
    logging: [bool; LogCategory::ALL.len()],
    state: States,
    /// Current value of every variable, indexed by value reference (Booleans as 0/1).
    values: [f64; COUNT],
    start_time: f64,
    time: f64,
    stop_time: Option<f64>,
    master_tolerance: Option<f64>,
    solver: Integrator,
    /// du_f/dt of the fluid velocity inputs over the next step (fmi2SetRealInputDerivatives).
    input_derivatives: Vec3,
    /// FMU states held for the master, by handle. The handle is what the master sees as its
    /// `fmi2FMUstate` pointer, so a foreign or freed pointer is an unknown handle, never memory.
    fmu_states: BTreeMap<u64, Snapshot>,
    last_handle: u64,
}

/// The FMU states an instance keeps at most, so that a master that never frees them cannot
/// exhaust memory.
pub const MAX_FMU_STATES: usize = 100_000;

const FLUID_VELOCITY: [Var; 3] = [Var::FluidVelocityX, Var::FluidVelocityY, Var::FluidVelocityZ];

fn start_values() -> [f64; COUNT] {
    std::array::from_fn(|i| VARIABLES[i].start.unwrap_or(0.0))
}

fn fmt_value(var: &Variable, value: f64) -> String {
    match var.unit {
        Some(unit) if unit != super::variables::Unit::One => format!("{} {}", Decimal(value), unit.symbol()),
        _ => Decimal(value).to_string(),
    }
}

impl Instance {
    /// A freshly instantiated instance of the model with GUID `guid`, with start values,
    /// logging to `sink`.
    pub fn new(guid: impl Into<String>, logging_on: bool, sink: Box<dyn LogSink>) -> Self {
        let mut instance = Instance {
            guid: guid.into(),
            sink,
            logging: LogCategory::ALL.map(|c| c.on_by_default(logging_on)),
            state: States::INSTANTIATED,
            values: start_values(),
            start_time: 0.0,
            time: 0.0,
            stop_time: None,
            master_tolerance: None,
            solver: Integrator::new(MethodKind::ExponentialRosenbrock, 1e-9, None),
            input_derivatives: Vec3::zeros(),
            fmu_states: BTreeMap::new(),
            last_handle: 0,
        };
        instance.restore_start();
        instance
    }

    fn restore_start(&mut self) {
        self.values = start_values();
        self.state = States::INSTANTIATED;
        self.start_time = 0.0;
        self.time = 0.0;
        self.stop_time = None;
        self.master_tolerance = None;
        self.solver = self.configured_integrator();
        self.input_derivatives = Vec3::zeros();
        self.load_initial_state();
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
    /// when logCalls is on), checks it against the life cycle, logs the failure (prefixed with
    /// the function's name) and moves to the Error or Fatal state when the call fails.
    pub fn run<T>(
        &mut self,
        call: Call,
        args: impl FnOnce() -> String,
        body: impl FnOnce(&mut Self) -> CallResult<T>,
    ) -> CallResult<T> {
        self.log(Status::Ok, LogCategory::Calls, || format!("{}({})", call.name(), args()));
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
        for var in Var::ALL {
            self.check_value(*var, self.value(*var))?;
        }
        self.load_initial_state();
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

    fn variable(&self, vr: u32, base: BaseType) -> CallResult<Var> {
        let var = Var::from_vr(vr)
            .ok_or_else(|| Failure::error(format!("unknown value reference {vr} (the model has 0..{})", COUNT - 1)))?;
        let def = var.def();
        if def.base.access() != base {
            return Err(Failure::error(format!(
                "value reference {vr} ({}) is a {:?}, not a {base:?}",
                def.name, def.base
            )));
        }
        Ok(var)
    }

    /// The stored value of `var` (Booleans as 0/1): what was set, or what the last step or
    /// initialization left. The drag force and the Reynolds number are not stored; the getters
    /// compute them from the state and the inputs as they are at the call.
    pub fn value(&self, var: Var) -> f64 {
        self.values[var as usize]
    }

    /// Reads `vrs` of type `base` into `out` through `convert`.
    fn get<T>(&mut self, vrs: &[u32], out: &mut [T], base: BaseType, convert: impl Fn(f64) -> T) -> CallResult {
        if self.state == States::INITIALIZATION_MODE {
            // Outputs are "calculated" from the start values as they are now.
            self.load_initial_state();
        }
        let vars = vrs.iter().map(|&vr| self.variable(vr, base)).collect::<CallResult<Vec<_>>>()?;
        // The drag force and Reynolds number depend on the inputs as they are now, so they are
        // computed here, once per call, and only when asked for.
        let mut drag = None;
        for (slot, var) in out.iter_mut().zip(vars) {
            let mut drag_output = || *drag.get_or_insert_with(|| self.drag_outputs());
            let value = match var {
                Var::DragForceX => drag_output().0.x,
                Var::DragForceY => drag_output().0.y,
                Var::DragForceZ => drag_output().0.z,
                Var::Reynolds => drag_output().1,
                _ => self.value(var),
            };
            if !value.is_finite() {
                return Err(Failure::error(format!(
                    "{} = {value} overflows f64 at the current state and inputs (velocity {} m/s, fluid velocity {} m/s)",
                    var.def().name,
                    Decimals(self.vec3(Var::VelocityX).as_slice()),
                    Decimals(self.vec3(Var::FluidVelocityX).as_slice())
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
    fn check_value(&self, var: Var, value: f64) -> CallResult<()> {
        let def = var.def();
        if let Some(reason) = def.domain.violation(value) {
            return Err(Failure::error(format!(
                "{} = {} is invalid: {reason}{}",
                def.name,
                fmt_value(def, value),
                match def.domain.bounds() {
                    (Some(lo), Some(hi)) => format!(" [{}, {}]", Decimal(lo), Decimal(hi)),
                    _ => String::new(),
                }
            )));
        }
        Ok(())
    }

    fn check_settable(&self, var: Var) -> CallResult<()> {
        let def = var.def();
        let ok = match def.causality {
            Causality::Output => false,
            Causality::Input => true,
            Causality::Parameter => self.state != States::STEP_COMPLETE,
        };
        if ok {
            Ok(())
        } else {
            let what = match def.causality {
                Causality::Output => "an output, computed by the FMU",
                _ => "a fixed parameter, which cannot change after initialization",
            };
            Err(Failure::error(format!("{} cannot be set: it is {what}", def.name)))
        }
    }

    /// Writes `values` to `vrs`: all of them or, when one is refused, none.
    fn set(&mut self, vrs: &[u32], values: &[f64], base: BaseType) -> CallResult {
        let mut vars = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = self.variable(vr, base)?;
            self.check_settable(var)?;
            self.check_value(var, value)?;
            vars.push(var);
        }
        for (var, &value) in vars.into_iter().zip(values) {
            self.values[var as usize] = value;
            // A value set without a derivative holds until the next communication point.
            if let Some(i) = FLUID_VELOCITY.iter().position(|v| *v == var) {
                self.input_derivatives[i] = 0.0;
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

    fn vec3(&self, x: Var) -> Vec3 {
        let i = x as usize;
        Vec3::new(self.values[i], self.values[i + 1], self.values[i + 2])
    }

    fn set_vec3(&mut self, x: Var, v: &Vec3) {
        self.values[x as usize..x as usize + 3].copy_from_slice(v.as_slice());
    }

    /// The particle as the parameters describe it.
    pub fn particle(&self) -> Particle {
        Particle { radius: self.value(Var::ParticleRadius), density: self.value(Var::ParticleDensity) }
    }

    /// The fluid as the inputs describe it now.
    pub fn fluid(&self) -> Fluid {
        Fluid {
            velocity: self.vec3(Var::FluidVelocityX),
            density: self.value(Var::FluidDensity),
            viscosity: self.value(Var::FluidViscosity),
        }
    }

    /// The body forces the parameters switch on.
    pub fn body_forces(&self) -> BodyForces {
        BodyForces {
            gravity: (self.value(Var::GravityEnabled) != 0.0).then(|| self.vec3(Var::GravityX)),
            buoyancy: self.value(Var::BuoyancyEnabled) != 0.0,
        }
    }

    /// Position and velocity of the particle now.
    pub fn particle_state(&self) -> State {
        State { position: self.vec3(Var::PositionX), velocity: self.vec3(Var::VelocityX) }
    }

    fn load_initial_state(&mut self) {
        let (x, v) = (self.vec3(Var::InitialPositionX), self.vec3(Var::InitialVelocityX));
        self.set_vec3(Var::PositionX, &x);
        self.set_vec3(Var::VelocityX, &v);
        self.values[Var::SolverSteps as usize] = 0.0;
    }

    /// Drag force and Reynolds number at the current state and inputs.
    fn drag_outputs(&self) -> (Vec3, f64) {
        let fluid = self.fluid();
        let law = DragModel::new(&self.particle(), &fluid);
        let w = self.vec3(Var::VelocityX) - fluid.velocity;
        let e = law.evaluate(&w);
        (-e.coefficient * w, e.reynolds)
    }

    /// The method the parameters choose, fresh (no step size carried yet).
    fn configured_integrator(&self) -> Integrator {
        let kind =
            MethodKind::from_value(self.value(Var::SolverMethod) as i64).unwrap_or(MethodKind::ExponentialRosenbrock);
        let step = self.value(Var::SolverStep);
        Integrator::new(kind, self.effective_tolerance(), (step > 0.0).then_some(step))
    }

    /// The tolerance the integrator uses: `solver.tolerance`, or the master's tighter one.
    pub fn effective_tolerance(&self) -> f64 {
        let own = self.value(Var::SolverTolerance);
        self.master_tolerance.map_or(own, |m| own.min(m))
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
        for var in
            [Var::FluidVelocityX, Var::FluidVelocityY, Var::FluidVelocityZ, Var::FluidDensity, Var::FluidViscosity]
        {
            self.check_value(var, self.value(var))?;
        }
        let problem = Problem::new(&self.particle(), &self.fluid(), &self.body_forces(), self.input_derivatives);
        let mut solver = self.solver;
        let (next, stats) = match solver.advance(&problem, &self.particle_state(), h) {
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
        self.solver = solver;
        self.set_vec3(Var::PositionX, &next.position);
        self.set_vec3(Var::VelocityX, &next.velocity);
        self.values[Var::SolverSteps as usize] = stats.accepted.min(i32::MAX as u64) as f64;
        // The inputs as the FMU extrapolated them to the end of the step.
        let fluid_end = problem.fluid_velocity_at(h);
        self.set_vec3(Var::FluidVelocityX, &fluid_end);
        self.time = t + h;
        self.log(Status::Ok, LogCategory::Solver, || {
            format!(
                "t = {} s, {}: {} steps accepted, {} rejected, {} drag evaluations, next step {}",
                Decimal(self.time),
                MethodKind::from_value(self.value(Var::SolverMethod) as i64).map_or("?", |m| m.name()),
                stats.accepted,
                stats.rejected,
                stats.drag_evaluations,
                self.solver.next_step().map_or_else(|| "fixed".to_string(), |h| format!("{} s", Decimal(h)))
            )
        });
        Ok(Status::Ok)
    }

    /// The Real variable `vr` of `causality`, whose derivative of `order` is asked for; only
    /// first derivatives exist (canInterpolateInputs, maxOutputDerivativeOrder = 1).
    fn first_derivative_of(&self, vr: u32, order: i32, causality: Causality) -> CallResult<Var> {
        let var = self.variable(vr, BaseType::Real)?;
        let name = var.def().name;
        if var.def().causality != causality {
            let what = match causality {
                Causality::Input => "an input",
                Causality::Output => "an output",
                Causality::Parameter => "a parameter",
            };
            return Err(Failure::error(format!("{name} is not {what}")));
        }
        if order != 1 {
            return Err(Failure::error(format!(
                "derivative order {order} of {name}: only first derivatives are supported"
            )));
        }
        Ok(var)
    }

    /// fmi2SetRealInputDerivatives: first derivatives of the fluid velocity inputs, applied
    /// over the next step(s) until the input is set again. Derivatives of the fluid density and
    /// viscosity can only be zero: those inputs are held constant over a step.
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> CallResult {
        let mut updates = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let var = self.first_derivative_of(vr, order, Causality::Input)?;
            let name = var.def().name;
            if !value.is_finite() {
                return Err(Failure::error(format!("d({name})/dt = {} must be finite", Decimal(value))));
            }
            match FLUID_VELOCITY.iter().position(|v| *v == var) {
                Some(i) => updates.push((i, value)),
                None if value == 0.0 => {}
                None => {
                    return Err(Failure::error(format!(
                        "d({name})/dt = {}: {name} is held constant over a step; only the fluid velocity can vary",
                        Decimal(value)
                    )));
                }
            }
        }
        for (i, value) in updates {
            self.input_derivatives[i] = value;
        }
        Ok(Status::Ok)
    }

    /// fmi2GetRealOutputDerivatives: first time derivatives of the Real outputs at the current
    /// time (the position's is the velocity, the velocity's the acceleration, and so on).
    pub fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> CallResult {
        let fluid = self.fluid();
        let problem = Problem::new(&self.particle(), &fluid, &self.body_forces(), self.input_derivatives);
        let v = self.vec3(Var::VelocityX);
        let w = v - fluid.velocity;
        let e = problem.drag.evaluate(&w);
        // dw/dt = a − β·w, and dv/dt = dw/dt + du_f/dt.
        let w_rate = problem.forcing - e.rate(problem.drag.inverse_mass) * w;
        let acceleration = w_rate + self.input_derivatives;
        let direction = if e.speed > 0.0 { w / e.speed } else { Vec3::zeros() };
        let speed_rate = direction.dot(&w_rate);
        // d(−k(|w|)·w)/dt = −k·(ẇ + α·(ŵ·ẇ)·ŵ).
        let force_rate = -e.coefficient * (w_rate + e.anisotropy() * speed_rate * direction);
        for ((&vr, &order), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let var = self.first_derivative_of(vr, order, Causality::Output)?;
            let i = var as usize;
            let component = |first: Var| i - first as usize;
            *slot = match var {
                Var::PositionX | Var::PositionY | Var::PositionZ => v[component(Var::PositionX)],
                Var::VelocityX | Var::VelocityY | Var::VelocityZ => acceleration[component(Var::VelocityX)],
                Var::DragForceX | Var::DragForceY | Var::DragForceZ => force_rate[component(Var::DragForceX)],
                Var::Reynolds => problem.drag.reynolds_per_speed * speed_rate,
                _ => unreachable!("every Real output is listed"),
            };
        }
        Ok(Status::Ok)
    }

    /// The instance's future as plain values.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            state: self.state.bits(),
            values: self.values.to_vec(),
            input_derivatives: self.input_derivatives.into(),
            start_time: self.start_time,
            time: self.time,
            stop_time: self.stop_time,
            master_tolerance: self.master_tolerance,
            solver_next_step: self.solver.next_step(),
            solver_carried_acceleration: self.solver.carried_acceleration().map(Into::into),
        }
    }

    /// Checks everything in `s` before any of it is used.
    fn check_snapshot(s: &Snapshot) -> CallResult<(States, [f64; COUNT])> {
        let bad = |why: String| Err(Failure::error(format!("invalid FMU state: {why}")));
        let Some(state) = States::from_bits(s.state).filter(|st| {
            [
                States::INSTANTIATED,
                States::INITIALIZATION_MODE,
                States::STEP_COMPLETE,
                States::STEP_FAILED,
                States::TERMINATED,
            ]
            .contains(st)
        }) else {
            return bad(format!("life-cycle state bits {:#x}", s.state));
        };
        let Ok(values) = <[f64; COUNT]>::try_from(s.values.as_slice()) else {
            return bad(format!("{} values for {COUNT} variables", s.values.len()));
        };
        for var in Var::ALL {
            let value = values[*var as usize];
            let def = var.def();
            let wrong = match def.causality {
                Causality::Output => !value.is_finite(),
                _ => def.domain.violation(value).is_some(),
            } || (def.base == BaseType::Boolean && value != 0.0 && value != 1.0);
            if wrong {
                return bad(format!("{} = {value}", def.name));
            }
        }
        let times_ok = s.start_time.is_finite()
            && s.time.is_finite()
            && s.stop_time.is_none_or(f64::is_finite)
            && s.master_tolerance.is_none_or(|t| t.is_finite() && t > 0.0)
            && s.solver_next_step.is_none_or(|h| h.is_finite() && h > 0.0)
            && s.input_derivatives.iter().all(|d| d.is_finite());
        if !times_ok {
            return bad("non-finite or non-positive time, tolerance, step or derivative".into());
        }
        if let Some(a) = s.solver_carried_acceleration {
            if !a.iter().all(|c| c.is_finite()) {
                return bad(format!("non-finite carried velocity-Verlet acceleration {} m/s2", Decimals(&a)));
            }
            let method = MethodKind::from_value(values[Var::SolverMethod as usize] as i64);
            if method != Some(MethodKind::VelocityVerlet) {
                return bad(format!(
                    "a carried acceleration, but solver.method = {} carries none",
                    method.map_or("?", MethodKind::name)
                ));
            }
        }
        Ok((state, values))
    }

    /// Makes `s` the instance's state (fmi2SetFMUstate, and the second half of
    /// fmi2DeSerializeFMUstate + fmi2SetFMUstate). Nothing changes when `s` is invalid.
    pub fn restore(&mut self, s: &Snapshot) -> CallResult {
        let (state, values) = Self::check_snapshot(s)?;
        self.state = state;
        self.values = values;
        self.input_derivatives = Vec3::from(s.input_derivatives);
        self.start_time = s.start_time;
        self.time = s.time;
        self.stop_time = s.stop_time;
        self.master_tolerance = s.master_tolerance;
        self.solver = self.configured_integrator();
        self.solver.set_next_step(s.solver_next_step);
        self.solver.set_carried_acceleration(s.solver_carried_acceleration.map(Vec3::from));
        Ok(Status::Ok)
    }

    fn store_state(&mut self, existing: Option<u64>, s: Snapshot) -> CallResult<u64> {
        if let Some(handle) = existing {
            let slot = self.held_state(handle)?;
            *slot = s;
            return Ok(handle);
        }
        if self.fmu_states.len() >= MAX_FMU_STATES {
            return Err(Failure::error(format!("{MAX_FMU_STATES} FMU states are held already: free some first")));
        }
        self.last_handle += 1;
        self.fmu_states.insert(self.last_handle, s);
        Ok(self.last_handle)
    }

    fn held_state(&mut self, handle: u64) -> CallResult<&mut Snapshot> {
        self.fmu_states.get_mut(&handle).ok_or_else(|| {
            Failure::error(format!("FMUstate {handle:#x} is not a state of this instance (freed, or from elsewhere)"))
        })
    }

    /// fmi2GetFMUstate: stores the current state under a new handle, or over `existing`.
    pub fn get_fmu_state(&mut self, existing: Option<u64>) -> CallResult<u64> {
        let s = self.snapshot();
        self.store_state(existing, s)
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&mut self, handle: u64) -> CallResult {
        let s = self.held_state(handle)?.clone();
        self.restore(&s)
    }

    /// fmi2FreeFMUstate.
    pub fn free_fmu_state(&mut self, handle: u64) -> CallResult {
        self.fmu_states.remove(&handle).map(|_| Status::Ok).ok_or_else(|| {
            Failure::error(format!("FMUstate {handle:#x} is not a state of this instance (freed already?)"))
        })
    }

    /// fmi2SerializeFMUstate / fmi2SerializedFMUstateSize: the bytes of a held state.
    pub fn serialize_fmu_state(&mut self, handle: u64) -> CallResult<Vec<u8>> {
        let s = self.held_state(handle)?.clone();
        Ok(snapshot::encode(&s, &self.guid))
    }

    /// fmi2DeSerializeFMUstate: a held state from bytes, checked whole before it is kept.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], existing: Option<u64>) -> CallResult<u64> {
        let s = snapshot::decode(bytes, &self.guid).map_err(Failure::error)?;
        Self::check_snapshot(&s)?;
        self.store_state(existing, s)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last completed step.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}
