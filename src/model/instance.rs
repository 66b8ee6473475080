//! The safe instance API: everything an FMI call does, with Rust types and `Result`s.

use crate::physics::{BodyForces, DragModel, Fluid, Particle, Vec3};
use crate::solver::{ExponentialRosenbrock, Method, Problem, State};

use super::lifecycle::{Call, States};
use super::logging::{LogCategory, LogSink, Status};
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

/// Relative tolerance when comparing a master's communication point with the FMU's time.
const TIME_TOLERANCE: f64 = 1e-9;

/// One instance of the model.
pub struct Instance {
    sink: Box<dyn LogSink>,
    logging: [bool; LogCategory::ALL.len()],
    state: States,
    /// Current value of every variable, indexed by value reference (Booleans as 0/1).
    values: [f64; COUNT],
    start_time: f64,
    time: f64,
    stop_time: Option<f64>,
    master_tolerance: Option<f64>,
    solver: ExponentialRosenbrock,
}

fn start_values() -> [f64; COUNT] {
    std::array::from_fn(|i| VARIABLES[i].start.unwrap_or(0.0))
}

fn fmt_value(var: &Variable, value: f64) -> String {
    match var.unit {
        Some(unit) => format!("{value:e} {}", unit.symbol()),
        None => format!("{value}"),
    }
}

impl Instance {
    /// A freshly instantiated instance with start values, logging to `sink`.
    pub fn new(logging_on: bool, sink: Box<dyn LogSink>) -> Self {
        let mut instance = Instance {
            sink,
            logging: LogCategory::ALL.map(|c| c.on_by_default(logging_on)),
            state: States::INSTANTIATED,
            values: start_values(),
            start_time: 0.0,
            time: 0.0,
            stop_time: None,
            master_tolerance: None,
            solver: ExponentialRosenbrock::new(1e-9),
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
        self.solver = ExponentialRosenbrock::new(self.value(Var::SolverTolerance));
        self.load_initial_state();
    }

    /// The current life-cycle state.
    pub fn state(&self) -> States {
        self.state
    }

    /// The FMU's current time [s].
    pub fn time(&self) -> f64 {
        self.time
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

    /// Runs `body` as FMI function `call`: checks the call against the life cycle, logs the
    /// failure (prefixed with the function's name) and moves to the Error or Fatal state when
    /// the call fails.
    pub fn run<T>(&mut self, call: Call, body: impl FnOnce(&mut Self) -> CallResult<T>) -> CallResult<T> {
        self.log(Status::Ok, LogCategory::Calls, || call.name().to_string());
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
            return Err(Failure::error(format!("startTime = {start} must be finite")));
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return Err(Failure::error(format!("stopTime = {stop} must be finite and >= startTime = {start}")));
        }
        if let Some(tol) = tolerance
            && !(tol.is_finite() && tol > 0.0)
        {
            return Err(Failure::error(format!("tolerance = {tol} must be a finite number > 0")));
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
        self.solver = ExponentialRosenbrock::new(self.effective_tolerance());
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
        let var = Var::from_vr(vr).ok_or_else(|| {
            Failure::error(format!("unknown value reference {vr} (the model has 0..{})", COUNT - 1))
        })?;
        let def = var.def();
        if def.base != base {
            return Err(Failure::error(format!(
                "value reference {vr} ({}) is a {:?}, not a {base:?}",
                def.name, def.base
            )));
        }
        Ok(var)
    }

    /// The current value of `var` (Booleans as 0/1), with outputs brought up to date.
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
        let drag = self.drag_outputs();
        for (slot, var) in out.iter_mut().zip(vars) {
            let value = match var {
                Var::DragForceX => drag.0.x,
                Var::DragForceY => drag.0.y,
                Var::DragForceZ => drag.0.z,
                Var::Reynolds => drag.1,
                _ => self.value(var),
            };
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
                    (Some(lo), Some(hi)) => format!(" [{lo:e}, {hi:e}]"),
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

    /// The tolerance the integrator uses: `solver.tolerance`, or the master's tighter one.
    pub fn effective_tolerance(&self) -> f64 {
        let own = self.value(Var::SolverTolerance);
        self.master_tolerance.map_or(own, |m| own.min(m))
    }

    /// fmi2DoStep: advances from `t` (which must be the FMU's time) by `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!("communicationStepSize = {h:e} must be a finite number > 0")));
        }
        let slack = TIME_TOLERANCE * self.time.abs().max(h);
        if !((t - self.time).abs() <= slack) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t:e} s is not the FMU's current time {:e} s",
                self.time
            )));
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + TIME_TOLERANCE * stop.abs().max(h)
        {
            return Err(Failure::error(format!(
                "the step from {t:e} s by {h:e} s ends after stopTime = {stop:e} s"
            )));
        }
        for var in [Var::FluidVelocityX, Var::FluidVelocityY, Var::FluidVelocityZ, Var::FluidDensity, Var::FluidViscosity] {
            self.check_value(var, self.value(var))?;
        }
        let problem = Problem::new(&self.particle(), &self.fluid(), &self.body_forces(), Vec3::zeros());
        let mut solver = self.solver;
        let (next, stats) = solver
            .advance(&problem, &self.particle_state(), h)
            .map_err(|e| Failure::error(format!("integration from t = {t:e} s failed: {e}")))?;
        self.solver = solver;
        self.set_vec3(Var::PositionX, &next.position);
        self.set_vec3(Var::VelocityX, &next.velocity);
        self.values[Var::SolverSteps as usize] = stats.accepted.min(i32::MAX as u64) as f64;
        self.time = t + h;
        self.log(Status::Ok, LogCategory::Solver, || {
            format!(
                "t = {:e} s: {} steps accepted, {} rejected, {} drag evaluations, next step {:e} s",
                self.time,
                stats.accepted,
                stats.rejected,
                stats.drag_evaluations,
                self.solver.next_step.unwrap_or(f64::NAN)
            )
        });
        Ok(Status::Ok)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last completed step.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}
