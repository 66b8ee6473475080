//! Property-based fuzzing of the C ABI: random call sequences with random arguments (NaN, inf,
//! negative and zero steps, unknown value references, NULL arrays, freed and foreign FMU states)
//! against an oracle written here from the FMI 2.0 standard, independent of the crate's own
//! life-cycle table.
//!
//! The oracle is two-sided. Before every call it predicts the exact status: a call that the
//! standard's calling-sequence table allows in the current state must give fmi2OK (or fmi2Discard
//! where the oracle predicts one), a call it forbids must give fmi2Error, and so must a refused
//! value (an unknown or mistyped value reference, an output, a fixed parameter after
//! initialization, a value outside the variable's domain). The oracle's state then follows the
//! status: fmi2Error leads to the Error state, fmi2Discard from fmi2DoStep to StepFailed, fmi2Fatal
//! (only with the test-only `fault-injection` feature) to Fatal. Values read back must be the ones
//! set, restored or reset, and every Real output (and output derivative) read with fmi2OK must be
//! finite.
//!
//! Two properties share the oracle:
//! - `random_call_sequences_get_exactly_the_status_fmi2_prescribes` sets valid values only inside
//!   a box where the physics is known (see [`real_value`]), so even fmi2DoStep is predicted
//!   exactly: fmi2Discard for an explicit fixed-step method whose fixed `solver.step` is far beyond
//!   the stability limit of a tiny particle, fmi2OK otherwise. It also checks that the runs reached
//!   every function in every state.
//! - `extreme_values_never_leak_non_finite_outputs` sets extreme valid values (1e300, 1e-320 …)
//!   with the unconditionally stable methods. Where the outcome then depends on the physics
//!   (fmi2DoStep, Real outputs) the oracle accepts fmi2OK or fmi2Error, never anything else;
//!   everything else is still exact.
//!
//! `PROPTEST_CASES` sets the number of sequences: CI runs the default (1000); the full run is
//! `PROPTEST_CASES=100000 cargo test --release --test fuzz`.

mod support;

use std::cell::RefCell;
use std::collections::BTreeSet;
use std::ffi::CString;
use std::fmt::Debug;
use std::ptr::{null, null_mut};

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use support::{ERROR, Fmu, OK};

const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

/// Sequences per property unless `PROPTEST_CASES` says otherwise.
const DEFAULT_CASES: u32 = 1000;

/// The seed of the drawn call sequences unless PROPTEST_RNG_SEED gives another.
const FIXED_SEED: u64 = 0x005e_edf1_2026;

/// The communication step that makes fmi2DoStep panic (test-only feature).
#[cfg(feature = "fault-injection")]
const FAULT_STEP: Option<f64> = Some(particle_drag_fmu::model::instance::INJECTED_FAULT_STEP);
#[cfg(not(feature = "fault-injection"))]
const FAULT_STEP: Option<f64> = None;

// ---------------------------------------------------------------------------------------------
// The FMI 2.0 rules.

/// The states of an FMI 2.0 Co-Simulation slave (FMI 2.0.4, section 4.2.4). StepInProgress and
/// StepCanceled are left out: a synchronous FMU (canRunAsynchronuously = false) never enters them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Life {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

/// Every state an instance can be in without fault injection.
const LIVES: [Life; 6] =
    [Life::Instantiated, Life::InitializationMode, Life::StepComplete, Life::StepFailed, Life::Terminated, Life::Error];

/// The rows of the standard's calling-sequence table. Get and Set stand for the four functions of
/// each kind and GetStatus for the five status functions: each group shares one row.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Func {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

const FUNCS: [Func; 20] = [
    Func::SetDebugLogging,
    Func::SetupExperiment,
    Func::EnterInitializationMode,
    Func::ExitInitializationMode,
    Func::Terminate,
    Func::Reset,
    Func::Get,
    Func::Set,
    Func::GetFMUstate,
    Func::SetFMUstate,
    Func::FreeFMUstate,
    Func::SerializedFMUstateSize,
    Func::SerializeFMUstate,
    Func::DeSerializeFMUstate,
    Func::GetDirectionalDerivative,
    Func::SetRealInputDerivatives,
    Func::GetRealOutputDerivatives,
    Func::DoStep,
    Func::CancelStep,
    Func::GetStatus,
];

/// Whether `f` may be called in `life`: the table of FMI 2.0.4 section 4.2.4 (Co-Simulation),
/// columns instantiated, initializationMode, stepComplete, stepFailed, terminated, error. After
/// fmi2Fatal nothing but fmi2FreeInstance may be called (section 2.1.3).
fn allowed(f: Func, life: Life) -> bool {
    use Life::*;
    match f {
        Func::SetDebugLogging
        | Func::Reset
        | Func::SetFMUstate
        | Func::FreeFMUstate
        | Func::SerializedFMUstateSize
        | Func::SerializeFMUstate
        | Func::DeSerializeFMUstate
        | Func::GetFMUstate => life != Fatal,
        Func::SetupExperiment | Func::EnterInitializationMode => life == Instantiated,
        Func::ExitInitializationMode => life == InitializationMode,
        Func::Terminate => matches!(life, StepComplete | StepFailed),
        Func::Get | Func::GetDirectionalDerivative => {
            matches!(life, InitializationMode | StepComplete | StepFailed | Terminated | Error)
        }
        Func::Set | Func::SetRealInputDerivatives => matches!(life, Instantiated | InitializationMode | StepComplete),
        Func::GetRealOutputDerivatives => matches!(life, StepComplete | StepFailed | Terminated | Error),
        Func::DoStep => life == StepComplete,
        // Only in stepInProgress, which this FMU never enters.
        Func::CancelStep => false,
        Func::GetStatus => matches!(life, StepComplete | StepFailed | Terminated),
    }
}

// ---------------------------------------------------------------------------------------------
// The model's variables, from modelDescription.xml (value reference = index).

/// The fmi2Get/fmi2Set type that accesses a variable (an Enumeration is accessed as Integer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ty {
    Real,
    Integer,
    Boolean,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    Input,
    /// Fixed: settable before fmi2ExitInitializationMode only.
    Parameter,
    Output,
}

/// The values the FMU accepts for a variable.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Dom {
    Finite,
    /// > 0 (the descriptions say "(> 0)").
    Positive,
    NonNegative,
    Between(f64, f64),
    /// An enumeration item, 1 to the number of items.
    Item(u32),
    Flag,
    Output,
}

impl Dom {
    fn accepts(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Dom::Finite | Dom::Flag => true,
                Dom::Positive => v > 0.0,
                Dom::NonNegative => v >= 0.0,
                Dom::Between(lo, hi) => (lo..=hi).contains(&v),
                Dom::Item(n) => v.fract() == 0.0 && (1.0..=n as f64).contains(&v),
                Dom::Output => false,
            }
    }
}

#[derive(Clone, Copy, Debug)]
struct Var {
    ty: Ty,
    role: Role,
    dom: Dom,
    start: f64,
}

const fn input(dom: Dom, start: f64) -> Var {
    Var { ty: Ty::Real, role: Role::Input, dom, start }
}
const fn parameter(ty: Ty, dom: Dom, start: f64) -> Var {
    Var { ty, role: Role::Parameter, dom, start }
}
const fn output(ty: Ty) -> Var {
    Var { ty, role: Role::Output, dom: Dom::Output, start: f64::NAN }
}

const REAL_OUT: Var = output(Ty::Real);
const ORIGIN: Var = parameter(Ty::Real, Dom::Finite, 0.0);

/// Every variable: inputs and parameters first (0..=20), then the outputs.
const VARS: [Var; 32] = [
    input(Dom::Finite, 0.0),                             // fluid.velocity.x
    input(Dom::Finite, 0.0),                             // fluid.velocity.y
    input(Dom::Finite, 0.0),                             // fluid.velocity.z
    input(Dom::Positive, 1.2),                           // fluid.density
    input(Dom::Positive, 1.8e-5),                        // fluid.viscosity
    parameter(Ty::Real, Dom::Positive, 50e-6),           // particle.radius
    parameter(Ty::Real, Dom::Positive, 2650.0),          // particle.density
    ORIGIN,                                              // particle.initial_position.x
    ORIGIN,                                              // particle.initial_position.y
    ORIGIN,                                              // particle.initial_position.z
    ORIGIN,                                              // particle.initial_velocity.x
    ORIGIN,                                              // particle.initial_velocity.y
    ORIGIN,                                              // particle.initial_velocity.z
    parameter(Ty::Boolean, Dom::Flag, 0.0),              // gravity.enabled
    ORIGIN,                                              // gravity.x
    ORIGIN,                                              // gravity.y
    parameter(Ty::Real, Dom::Finite, -9.80665),          // gravity.z
    parameter(Ty::Boolean, Dom::Flag, 0.0),              // buoyancy.enabled
    parameter(Ty::Integer, Dom::Item(7), 1.0),           // solver.method
    parameter(Ty::Real, Dom::Between(1e-14, 0.1), 1e-9), // solver.tolerance
    parameter(Ty::Real, Dom::NonNegative, 0.0),          // solver.step
    REAL_OUT,                                            // particle.position.x
    REAL_OUT,                                            // particle.position.y
    REAL_OUT,                                            // particle.position.z
    REAL_OUT,                                            // particle.velocity.x
    REAL_OUT,                                            // particle.velocity.y
    REAL_OUT,                                            // particle.velocity.z
    REAL_OUT,                                            // particle.drag_force.x
    REAL_OUT,                                            // particle.drag_force.y
    REAL_OUT,                                            // particle.drag_force.z
    REAL_OUT,                                            // particle.reynolds
    output(Ty::Integer),                                 // solver.steps
];

/// Inputs and parameters, whose values the oracle tracks.
const SETTABLE: usize = 21;
const VISCOSITY: usize = 4;
const RADIUS: u32 = 5;
const METHOD: u32 = 18;
const STEP: u32 = 20;
/// A particle so small (τ ≈ 0.3 µs) that any fixed step of the generator is far beyond the
/// explicit methods' stability limit.
const TINY_RADIUS: f64 = 1e-7;

// ---------------------------------------------------------------------------------------------
// The oracle's state.

/// What the oracle knows of an instance: everything an FMU state holds, as far as it is visible.
#[derive(Clone, Debug)]
struct Model {
    life: Life,
    /// Inputs and parameters, by value reference (Booleans as 0/1).
    values: [f64; SETTABLE],
    /// Derivatives of the fluid velocity inputs (fmi2SetRealInputDerivatives).
    derivatives: [f64; 3],
    start: f64,
    time: f64,
    stop: Option<f64>,
}

impl Model {
    fn fresh() -> Self {
        Model {
            life: Life::Instantiated,
            values: std::array::from_fn(|i| VARS[i].start),
            derivatives: [0.0; 3],
            start: 0.0,
            time: 0.0,
            stop: None,
        }
    }

    /// Whether the FMU would accept this state back (fmi2SetFMUstate, fmi2DeSerializeFMUstate
    /// check every value).
    fn restorable(&self) -> bool {
        self.values.iter().zip(&VARS).all(|(&v, var)| var.dom.accepts(v))
            && self.derivatives.iter().all(|d| d.is_finite())
    }
}

/// The status the oracle predicts for a call.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Want {
    Is(fmi2Status),
    /// Where extreme values make the outcome a matter of the physics: fmi2OK or fmi2Error.
    OkOrError,
}

fn ok_if(ok: bool) -> Want {
    Want::Is(if ok { OK } else { ERROR })
}

fn status_name(s: fmi2Status) -> &'static str {
    // fmi2OK = 0 … fmi2Pending = 5 (fmi2FunctionTypes.h).
    const NAMES: [&str; 6] = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"];
    NAMES.get(s as usize).copied().unwrap_or("(not an fmi2Status)")
}

// ---------------------------------------------------------------------------------------------
// The calls.

#[derive(Clone, Copy, Debug)]
enum StatusOf {
    Status,
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Clone, Copy, Debug)]
enum Category {
    /// nCategories = 0: all of them (generated with loggingOn = false only, so that the runs do
    /// not log every call).
    All,
    Named(&'static str),
    /// A NULL category name.
    Null,
}

#[derive(Clone, Debug)]
enum Op {
    Setup {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Enter,
    Exit,
    Terminate,
    Reset,
    SetReal {
        vr: u32,
        value: f64,
    },
    SetInteger {
        vr: u32,
        value: i32,
    },
    SetBoolean {
        vr: u32,
        value: bool,
    },
    /// fmi2SetInteger of `solver.method`.
    Method {
        value: i32,
    },
    /// One fmi2SetReal of `particle.radius` = [`TINY_RADIUS`] and `solver.step` = `step`.
    Stiffen {
        step: f64,
    },
    /// nvr = 2 with NULL arrays.
    SetNull {
        ty: Ty,
    },
    Get {
        ty: Ty,
        vr: u32,
    },
    GetNull {
        ty: Ty,
    },
    /// fmi2GetString / fmi2SetString: nvr = 0 (`vr` None), or one value reference (the model has
    /// no String variable).
    Strings {
        get: bool,
        vr: Option<u32>,
    },
    DoStep {
        offset: f64,
        h: f64,
    },
    InputDerivative {
        vr: u32,
        order: i32,
        value: f64,
    },
    OutputDerivative {
        vr: u32,
        order: i32,
    },
    DirectionalDerivative,
    CancelStep,
    Status {
        of: StatusOf,
        kind: fmi2StatusKind,
    },
    Logging {
        on: bool,
        category: Category,
    },
    /// A new FMU state, or (`into` an earlier one) an update of that state.
    GetState {
        into: Option<usize>,
    },
    /// Indices past the states taken pass NULL.
    SetState {
        which: usize,
    },
    FreeState {
        which: usize,
    },
    /// Size, serialize, (corrupt one bit,) deserialize into a new state.
    RoundTrip {
        which: usize,
        corrupt: Option<usize>,
    },
    SetForeignState,
    /// fmi2FreeInstance, whatever the state, and a new fmi2Instantiate.
    Reinstantiate,
}

/// A held FMU state: the master's handle and what the oracle expects it to hold (None: freed).
type Held = (fmi2FMUstate, Option<Model>);

/// A (function, state before the call, status) cell of the calling-sequence table.
type Cell = (Func, Life, fmi2Status);

struct Harness {
    fmu: Fmu,
    m: Model,
    states: Vec<Held>,
    /// Extreme values: the physics is not predicted.
    wild: bool,
    seen: BTreeSet<Cell>,
}

impl Harness {
    fn new(wild: bool) -> Self {
        Harness { fmu: Fmu::new("fuzz"), m: Model::fresh(), states: Vec::new(), wild, seen: BTreeSet::new() }
    }

    /// The prediction for `f` now: `if_allowed` when the table allows it, else fmi2Error.
    fn want(&self, f: Func, if_allowed: Want) -> Want {
        if allowed(f, self.m.life) { if_allowed } else { Want::Is(ERROR) }
    }

    /// Checks the status `got` of `f` (called for `op`) against the prediction and moves the
    /// oracle to the Error or Fatal state on failure. Returns whether the call succeeded.
    fn settle(&mut self, f: Func, op: &Op, want: Want, got: fmi2Status) -> bool {
        let before = self.m.life;
        let fits = match want {
            Want::Is(s) => got == s,
            Want::OkOrError => got == OK || got == ERROR,
        };
        assert!(
            fits,
            "{op:?} ({f:?}) in state {before:?} returned {}, the oracle expected {}",
            status_name(got),
            match want {
                Want::Is(s) => status_name(s),
                Want::OkOrError => "fmi2OK or fmi2Error",
            }
        );
        self.seen.insert((f, before, got));
        match got {
            ERROR if before != Life::Fatal => self.m.life = Life::Error,
            FATAL => self.m.life = Life::Fatal,
            _ => {}
        }
        got == OK || got == DISCARD
    }

    /// Whether fmi2Set<ty> of `value` to `vr` is accepted now (the call itself being allowed).
    fn settable(&self, ty: Ty, vr: u32, value: f64) -> bool {
        VARS.get(vr as usize).is_some_and(|var| {
            var.ty == ty
                && match var.role {
                    Role::Input => true,
                    Role::Parameter => self.m.life != Life::StepComplete,
                    Role::Output => false,
                }
                && var.dom.accepts(value)
        })
    }

    fn store(&mut self, vr: u32, value: f64) {
        self.m.values[vr as usize] = value;
        // Setting a fluid velocity clears its derivative.
        if let Some(d) = self.m.derivatives.get_mut(vr as usize) {
            *d = 0.0;
        }
    }

    fn set(&mut self, op: &Op, ty: Ty, vr: u32, value: f64) {
        let want = self.want(Func::Set, ok_if(self.settable(ty, vr, value)));
        let c = self.fmu.c;
        let s = unsafe {
            match ty {
                Ty::Real => fmi2SetReal(c, &vr, 1, &value),
                Ty::Integer => fmi2SetInteger(c, &vr, 1, &(value as fmi2Integer)),
                Ty::Boolean => fmi2SetBoolean(c, &vr, 1, &((value != 0.0) as fmi2Boolean)),
            }
        };
        if self.settle(Func::Set, op, want, s) {
            self.store(vr, value);
        }
    }

    fn get(&mut self, op: &Op, ty: Ty, vr: u32) {
        let var = VARS.get(vr as usize).filter(|var| var.ty == ty);
        let want = self.want(
            Func::Get,
            match var {
                None => Want::Is(ERROR),
                Some(var) if var.role == Role::Output => {
                    if self.wild && ty == Ty::Real {
                        Want::OkOrError
                    } else {
                        Want::Is(OK)
                    }
                }
                Some(_) => ok_if(self.m.values[vr as usize].is_finite()),
            },
        );
        let c = self.fmu.c;
        let (s, got) = unsafe {
            match ty {
                Ty::Real => {
                    let mut v = f64::NAN;
                    (fmi2GetReal(c, &vr, 1, &mut v), v)
                }
                Ty::Integer => {
                    let mut v: fmi2Integer = -1;
                    (fmi2GetInteger(c, &vr, 1, &mut v), v as f64)
                }
                Ty::Boolean => {
                    let mut v: fmi2Boolean = -1;
                    let s = fmi2GetBoolean(c, &vr, 1, &mut v);
                    assert!(s != OK || v == fmi2True as fmi2Boolean || v == fmi2False as fmi2Boolean, "{op:?}: {v}");
                    (s, v as f64)
                }
            }
        };
        if self.settle(Func::Get, op, want, s) {
            let var = var.expect("a successful get has a variable");
            if var.role == Role::Output {
                assert!(got.is_finite() && (ty == Ty::Real || got >= 0.0), "{op:?} returned fmi2OK with {got}");
            } else {
                assert_eq!(got, self.m.values[vr as usize], "{op:?}: not the value set, restored or reset");
            }
        }
    }

    /// The outcome of fmi2DoStep(t, h), the call itself being allowed.
    fn step_outcome(&self, t: f64, h: f64) -> Want {
        if FAULT_STEP == Some(h) {
            return Want::Is(FATAL);
        }
        let m = &self.m;
        // docs/fmi.md: h must be > 0, t the FMU's time within 1e-9 relative (a NaN t is not), t + h not
        // past stopTime; the inputs must be valid.
        let accepted = h.is_finite()
            && h > 0.0
            && (t - m.time).abs() <= 1e-9 * m.time.abs().max(h)
            && m.stop.is_none_or(|stop| t + h <= stop + 1e-9 * stop.abs().max(h))
            && (0..=VISCOSITY).all(|i| VARS[i].dom.accepts(m.values[i]));
        if !accepted {
            return Want::Is(ERROR);
        }
        if self.wild {
            return Want::OkOrError;
        }
        // Inside the generator's box every method is stable at every step it takes, except an
        // explicit one (velocity_verlet, explicit_euler, rk4) with the tiny particle: its stability
        // limit c/(β(1+α)) is 0.2 to 1.3 µs there, so a fixed solver.step (0.5 or 1 ms) is refused
        // with fmi2Discard unless the communication step itself is far below the limit.
        let explicit = matches!(m.values[METHOD as usize] as i32, 3..=5);
        if explicit && m.values[RADIUS as usize] == TINY_RADIUS {
            let step = m.values[STEP as usize];
            assert!(step > 0.0, "generator: the tiny particle comes with a fixed solver.step");
            let first = step.min(h);
            assert!(!(1e-10..1e-4).contains(&first), "generator: an internal step of {first} s is too near the limit");
            if first >= 1e-4 {
                return Want::Is(DISCARD);
            }
        }
        Want::Is(OK)
    }

    fn held(&self, which: usize) -> Option<&Held> {
        self.states.get(which)
    }

    /// Applies `op`: predicts, calls, checks, and updates the oracle.
    fn apply(&mut self, op: &Op) {
        let c = self.fmu.c;
        match *op {
            Op::Setup { tolerance, start, stop } => {
                let valid = start.is_finite()
                    && stop.is_none_or(|stop| stop.is_finite() && stop >= start)
                    && tolerance.is_none_or(|tol| tol.is_finite() && tol > 0.0);
                let want = self.want(Func::SetupExperiment, ok_if(valid));
                let s = unsafe {
                    fmi2SetupExperiment(
                        c,
                        tolerance.is_some() as fmi2Boolean,
                        tolerance.unwrap_or(0.0),
                        start,
                        stop.is_some() as fmi2Boolean,
                        stop.unwrap_or(0.0),
                    )
                };
                if self.settle(Func::SetupExperiment, op, want, s) {
                    (self.m.start, self.m.time, self.m.stop) = (start, start, stop);
                }
            }
            Op::Enter => {
                let want = self.want(Func::EnterInitializationMode, Want::Is(OK));
                if self.settle(Func::EnterInitializationMode, op, want, unsafe { fmi2EnterInitializationMode(c) }) {
                    self.m.life = Life::InitializationMode;
                }
            }
            Op::Exit => {
                let want = self.want(Func::ExitInitializationMode, Want::Is(OK));
                if self.settle(Func::ExitInitializationMode, op, want, unsafe { fmi2ExitInitializationMode(c) }) {
                    self.m.life = Life::StepComplete;
                    self.m.time = self.m.start;
                }
            }
            Op::Terminate => {
                let want = self.want(Func::Terminate, Want::Is(OK));
                if self.settle(Func::Terminate, op, want, unsafe { fmi2Terminate(c) }) {
                    self.m.life = Life::Terminated;
                }
            }
            Op::Reset => {
                let want = self.want(Func::Reset, Want::Is(OK));
                if self.settle(Func::Reset, op, want, unsafe { fmi2Reset(c) }) {
                    self.m = Model::fresh();
                }
            }
            Op::SetReal { vr, value } => self.set(op, Ty::Real, vr, value),
            Op::SetInteger { vr, value } => self.set(op, Ty::Integer, vr, value as f64),
            Op::SetBoolean { vr, value } => self.set(op, Ty::Boolean, vr, value as u8 as f64),
            Op::Method { value } => self.set(op, Ty::Integer, METHOD, value as f64),
            Op::Stiffen { step } => {
                let ok = self.settable(Ty::Real, RADIUS, TINY_RADIUS) && self.settable(Ty::Real, STEP, step);
                let want = self.want(Func::Set, ok_if(ok));
                let s = unsafe { fmi2SetReal(c, [RADIUS, STEP].as_ptr(), 2, [TINY_RADIUS, step].as_ptr()) };
                if self.settle(Func::Set, op, want, s) {
                    self.store(RADIUS, TINY_RADIUS);
                    self.store(STEP, step);
                }
            }
            Op::SetNull { ty } => {
                let want = self.want(Func::Set, Want::Is(ERROR));
                let s = unsafe {
                    match ty {
                        Ty::Real => fmi2SetReal(c, null(), 2, null()),
                        Ty::Integer => fmi2SetInteger(c, null(), 2, null()),
                        Ty::Boolean => fmi2SetBoolean(c, null(), 2, null()),
                    }
                };
                self.settle(Func::Set, op, want, s);
            }
            Op::Get { ty, vr } => self.get(op, ty, vr),
            Op::GetNull { ty } => {
                let want = self.want(Func::Get, Want::Is(ERROR));
                let s = unsafe {
                    match ty {
                        Ty::Real => fmi2GetReal(c, null(), 3, null_mut()),
                        Ty::Integer => fmi2GetInteger(c, null(), 3, null_mut()),
                        Ty::Boolean => fmi2GetBoolean(c, null(), 3, null_mut()),
                    }
                };
                self.settle(Func::Get, op, want, s);
            }
            Op::Strings { get, vr } => {
                let f = if get { Func::Get } else { Func::Set };
                let want = self.want(f, ok_if(vr.is_none()));
                let n = vr.is_some() as usize;
                let vr = vr.unwrap_or(0);
                let s = unsafe {
                    if get {
                        let mut v: fmi2String = null();
                        fmi2GetString(c, &vr, n, &mut v)
                    } else {
                        fmi2SetString(c, &vr, n, &c"x".as_ptr())
                    }
                };
                self.settle(f, op, want, s);
            }
            Op::DoStep { offset, h } => {
                let t = self.m.time + offset;
                let want = self.want(Func::DoStep, self.step_outcome(t, h));
                let s = unsafe { fmi2DoStep(c, t, h, fmi2False as fmi2Boolean) };
                if self.settle(Func::DoStep, op, want, s) {
                    if s == DISCARD {
                        // The state stays at t (fmi2LastSuccessfulTime).
                        self.m.life = Life::StepFailed;
                    } else {
                        self.m.time = t + h;
                        // The inputs as the FMU extrapolated them to the end of the step.
                        for i in 0..3 {
                            self.m.values[i] += self.m.derivatives[i] * h;
                        }
                    }
                }
            }
            Op::InputDerivative { vr, order, value } => {
                // First derivatives of Real inputs; the density and viscosity are held constant.
                let ok = VARS.get(vr as usize).is_some_and(|var| var.ty == Ty::Real && var.role == Role::Input)
                    && order == 1
                    && value.is_finite()
                    && (vr < 3 || value == 0.0);
                let want = self.want(Func::SetRealInputDerivatives, ok_if(ok));
                let s = unsafe { fmi2SetRealInputDerivatives(c, &vr, 1, &order, &value) };
                if self.settle(Func::SetRealInputDerivatives, op, want, s)
                    && let Some(d) = self.m.derivatives.get_mut(vr as usize)
                {
                    *d = value;
                }
            }
            Op::OutputDerivative { vr, order } => {
                // First derivatives of Real outputs (maxOutputDerivativeOrder = 1).
                let ok = VARS.get(vr as usize).is_some_and(|var| var.ty == Ty::Real && var.role == Role::Output)
                    && order == 1;
                // Extreme values may overflow a derivative as they overflow an output: then it
                // is an fmi2Error naming it, like fmi2GetReal's.
                let outcome = if ok && self.wild { Want::OkOrError } else { ok_if(ok) };
                let want = self.want(Func::GetRealOutputDerivatives, outcome);
                let mut v = f64::NAN;
                let s = unsafe { fmi2GetRealOutputDerivatives(c, &vr, 1, &order, &mut v) };
                if self.settle(Func::GetRealOutputDerivatives, op, want, s) {
                    assert!(v.is_finite(), "{op:?} returned fmi2OK with {v}");
                }
            }
            Op::DirectionalDerivative => {
                // providesDirectionalDerivative = false.
                let want = self.want(Func::GetDirectionalDerivative, Want::Is(ERROR));
                let (unknown, known, dv) = (24u32, 10u32, 1.0);
                let mut out = f64::NAN;
                let s = unsafe { fmi2GetDirectionalDerivative(c, &unknown, 1, &known, 1, &dv, &mut out) };
                self.settle(Func::GetDirectionalDerivative, op, want, s);
            }
            Op::CancelStep => {
                let want = self.want(Func::CancelStep, Want::Is(ERROR));
                self.settle(Func::CancelStep, op, want, unsafe { fmi2CancelStep(c) });
            }
            Op::Status { of, kind } => {
                // Section 4.2.3: fmi2LastSuccessfulTime is a Real status, fmi2Terminated a Boolean
                // one; fmi2DoStepStatus and fmi2PendingStatus exist only after fmi2Pending, and a
                // slave that cannot give a status answers fmi2Discard.
                let answers = match of {
                    StatusOf::Real => kind == fmi2StatusKind_fmi2LastSuccessfulTime,
                    StatusOf::Boolean => kind == fmi2StatusKind_fmi2Terminated,
                    _ => false,
                };
                let want = self.want(Func::GetStatus, Want::Is(if answers { OK } else { DISCARD }));
                let (mut real, mut flag, mut int, mut status, mut text) = (f64::NAN, -1, -1, 99, null());
                let s = unsafe {
                    match of {
                        StatusOf::Status => fmi2GetStatus(c, kind, &mut status),
                        StatusOf::Real => fmi2GetRealStatus(c, kind, &mut real),
                        StatusOf::Integer => fmi2GetIntegerStatus(c, kind, &mut int),
                        StatusOf::Boolean => fmi2GetBooleanStatus(c, kind, &mut flag),
                        StatusOf::String => fmi2GetStringStatus(c, kind, &mut text),
                    }
                };
                if self.settle(Func::GetStatus, op, want, s) && s == OK {
                    match of {
                        StatusOf::Real => assert_eq!(real, self.m.time, "fmi2LastSuccessfulTime"),
                        _ => assert_eq!(flag, fmi2False as fmi2Boolean, "fmi2Terminated: the FMU never asks to stop"),
                    }
                }
            }
            Op::Logging { on, category } => {
                // Categories declared in modelDescription.xml's LogCategories.
                let declared = [
                    "logStatusWarning",
                    "logStatusDiscard",
                    "logStatusError",
                    "logStatusFatal",
                    "logCalls",
                    "logSolver",
                ];
                let ok = match category {
                    Category::All => true,
                    Category::Named(name) => declared.contains(&name),
                    Category::Null => false,
                };
                let want = self.want(Func::SetDebugLogging, ok_if(ok));
                let name = match category {
                    Category::Named(name) => Some(CString::new(name).unwrap()),
                    _ => None,
                };
                let names = [name.as_ref().map_or(null(), |n| n.as_ptr())];
                let n = !matches!(category, Category::All) as usize;
                let s = unsafe { fmi2SetDebugLogging(c, on as fmi2Boolean, n, names.as_ptr()) };
                self.settle(Func::SetDebugLogging, op, want, s);
            }
            Op::GetState { into } => {
                let target = into.and_then(|i| self.held(i).map(|held| (i, held.clone())));
                let want =
                    self.want(Func::GetFMUstate, ok_if(target.as_ref().is_none_or(|(_, (_, model))| model.is_some())));
                let mut st: fmi2FMUstate = target.as_ref().map_or(null_mut(), |(_, (h, _))| *h);
                let s = unsafe { fmi2GetFMUstate(c, &mut st) };
                if self.settle(Func::GetFMUstate, op, want, s) {
                    match target {
                        Some((i, (h, _))) => {
                            assert_eq!(st, h, "fmi2GetFMUstate into an existing state keeps its handle");
                            self.states[i].1 = Some(self.m.clone());
                        }
                        None => {
                            assert!(!st.is_null(), "fmi2GetFMUstate returned fmi2OK and NULL");
                            self.states.push((st, Some(self.m.clone())));
                        }
                    }
                }
            }
            Op::SetState { which } => {
                let held = self.held(which).cloned();
                let ok = held.as_ref().is_some_and(|(_, model)| model.as_ref().is_some_and(Model::restorable));
                let want = self.want(Func::SetFMUstate, ok_if(ok));
                let s = unsafe { fmi2SetFMUstate(c, held.as_ref().map_or(null_mut(), |(h, _)| *h)) };
                if self.settle(Func::SetFMUstate, op, want, s) {
                    self.m = held.and_then(|(_, model)| model).expect("restored a held state");
                }
            }
            Op::FreeState { which } => {
                let held = self.held(which).cloned();
                // Freeing NULL is a no-op; freeing a freed state is an error.
                let ok = held.as_ref().is_none_or(|(_, model)| model.is_some());
                let want = self.want(Func::FreeFMUstate, ok_if(ok));
                let mut st = held.as_ref().map_or(null_mut(), |(h, _)| *h);
                let s = unsafe { fmi2FreeFMUstate(c, &mut st) };
                if self.settle(Func::FreeFMUstate, op, want, s) {
                    assert!(st.is_null(), "fmi2FreeFMUstate sets the state to NULL");
                    if let Some(entry) = self.states.get_mut(which) {
                        entry.1 = None;
                    }
                }
            }
            Op::RoundTrip { which, corrupt } => {
                let held = self.held(which).cloned();
                let source = held.as_ref().map_or(null_mut(), |(h, _)| *h);
                let model = held.and_then(|(_, model)| model);
                let mut size = 0usize;
                let want = self.want(Func::SerializedFMUstateSize, ok_if(model.is_some()));
                let s = unsafe { fmi2SerializedFMUstateSize(c, source, &mut size) };
                let sized = self.settle(Func::SerializedFMUstateSize, op, want, s);
                // Without a size the other two calls go on with no bytes, and must be refused.
                let mut bytes = vec![0u8; if sized { size } else { 0 }];
                let want = self.want(Func::SerializeFMUstate, ok_if(sized));
                let s = unsafe { fmi2SerializeFMUstate(c, source, bytes.as_mut_ptr() as *mut fmi2Byte, bytes.len()) };
                let serialized = self.settle(Func::SerializeFMUstate, op, want, s);
                if let Some(i) = corrupt.filter(|_| serialized) {
                    bytes[i % size] ^= 0x01;
                }
                // A flipped bit is caught (magic, version, GUID, checksum); an intact state is
                // taken back whole.
                let valid = serialized && corrupt.is_none() && model.as_ref().is_some_and(Model::restorable);
                let want = self.want(Func::DeSerializeFMUstate, ok_if(valid));
                let mut back: fmi2FMUstate = null_mut();
                let s =
                    unsafe { fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut back) };
                if self.settle(Func::DeSerializeFMUstate, op, want, s) {
                    assert!(!back.is_null() && back != source, "fmi2DeSerializeFMUstate gives a new state");
                    self.states.push((back, model));
                }
            }
            Op::SetForeignState => {
                let want = self.want(Func::SetFMUstate, Want::Is(ERROR));
                let s = unsafe { fmi2SetFMUstate(c, 0x1234_5678_usize as fmi2FMUstate) };
                self.settle(Func::SetFMUstate, op, want, s);
            }
            Op::Reinstantiate => {
                // Dropping the old instance frees it, in whatever state it is.
                self.fmu = Fmu::new("fuzz");
                self.m = Model::fresh();
                self.states.clear();
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The generator.

/// Values a careless or hostile master might send.
fn special() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-1.0),
        Just(1e-320),
        Just(1e300),
        -10.0..10.0f64,
        1e-7..1e-3f64,
    ]
}

/// Mostly `valid`, else one of `invalid` or a non-finite number.
fn mostly(valid: impl Strategy<Value = f64> + 'static, invalid: &'static [f64]) -> BoxedStrategy<f64> {
    let mut bad = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    bad.extend_from_slice(invalid);
    prop_oneof![5 => valid, 1 => prop::sample::select(bad)].boxed()
}

/// A value for fmi2SetReal of `vr`. Not wild: valid values lie in a box (gas-like fluid, grains of
/// 50 to 150 µm and 1000 to 3000 kg/m3, speeds up to 5 m/s, |g| up to 17 m/s2) where the slip
/// stays below 23 m/s, so β(1+α) stays below 320 /s and every method is stable at the fixed steps
/// of at most 1 ms (limit ≥ 6 ms). Wild: anything, extreme or not.
fn real_value(vr: u32, wild: bool) -> BoxedStrategy<f64> {
    const POSITIVE: &[f64] = &[0.0, -1.0, -1e-320];
    if wild {
        return special().boxed();
    }
    match vr {
        0..=2 | 10..=12 => mostly(-5.0..5.0f64, &[]),
        3 => mostly(1.0..1.3f64, POSITIVE),
        4 => mostly(1.5e-5..2e-5f64, POSITIVE),
        5 => mostly(5e-5..1.5e-4f64, POSITIVE),
        6 => mostly(1000.0..3000.0f64, POSITIVE),
        7..=9 | 14..=16 => mostly(-10.0..10.0f64, &[]),
        19 => mostly((-12.0..-3.0f64).prop_map(|e| 10f64.powf(e)), &[0.0, -1.0, 1e-15, 0.2]),
        20 => mostly(prop::sample::select(vec![5e-4, 1e-3]), &[-1e-3]),
        // Booleans, the enumeration, outputs and unknown references: refused whatever the value.
        _ => special().boxed(),
    }
}

/// Values for fmi2SetInteger of `solver.method`: the items (not dopri5, 6, which takes ~1e6
/// steps on a tiny particle) and values outside the enumeration. Wild: the exponential
/// Rosenbrock methods only, which are stable and error-controlled whatever the values.
fn method(wild: bool) -> BoxedStrategy<i32> {
    let valid = if wild { vec![1, 7] } else { vec![1, 2, 3, 4, 5, 7] };
    prop_oneof![3 => prop::sample::select(valid), 1 => prop::sample::select(vec![0, 8, -1])].boxed()
}

fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        1 => Just(-0.01),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(1e-12),
        4 => 1e-4..0.2f64,
        1 => Just(2.0),
        1 => Just(FAULT_STEP.unwrap_or(0.0)),
    ]
}

fn ty() -> impl Strategy<Value = Ty> {
    prop_oneof![3 => Just(Ty::Real), 1 => Just(Ty::Integer), 1 => Just(Ty::Boolean)]
}

fn op(wild: bool) -> impl Strategy<Value = Op> {
    let vr = || 0u32..(VARS.len() as u32 + 3);
    // Mostly states that exist; now and then one past them (NULL).
    let which = || prop_oneof![4 => 0usize..2, 1 => 0usize..5];
    let tolerance = prop_oneof![
        3 => Just(None),
        2 => (-12.0..-3.0f64).prop_map(|e| Some(10f64.powf(e))),
        1 => prop::sample::select(vec![0.0, -1.0, f64::NAN]).prop_map(Some),
    ];
    let start = prop_oneof![9 => -1.0..1.0f64, 1 => prop::sample::select(vec![f64::NAN, f64::INFINITY])];
    let stop = prop_oneof![
        2 => Just(None),
        2 => (0.0..2.0f64).prop_map(Some),
        1 => prop::sample::select(vec![-1.0, f64::NAN]).prop_map(Some),
    ];
    let setup = (tolerance, start, stop).prop_map(|(tolerance, start, stop)| Op::Setup {
        tolerance,
        start,
        stop: stop.map(|d| start + d),
    });
    let set_real = vr().prop_flat_map(move |vr| real_value(vr, wild).prop_map(move |value| Op::SetReal { vr, value }));
    let set_integer = vr().prop_flat_map(move |vr| {
        if vr == METHOD { method(wild) } else { (-2..10i32).boxed() }
            .prop_map(move |value| Op::SetInteger { vr, value })
    });
    let derivative_value = if wild {
        special().boxed()
    } else {
        // Small enough that the fluid velocity stays in the box over a run.
        mostly(prop::sample::select(vec![0.0, 1e-3, -1e-3, 5e-4]), &[])
    };
    let status_of = prop::sample::select(vec![
        StatusOf::Status,
        StatusOf::Real,
        StatusOf::Integer,
        StatusOf::Boolean,
        StatusOf::String,
    ]);
    let category = prop::sample::select(vec![
        Category::All,
        Category::Named("logStatusError"),
        Category::Named("logStatusDiscard"),
        Category::Named("logSolver"),
        Category::Named("logEverything"),
        Category::Null,
    ]);
    // Wild: no tiny particle with a fixed step, but any radius.
    let stiffen = if wild {
        special().prop_map(|value| Op::SetReal { vr: RADIUS, value }).boxed()
    } else {
        prop::sample::select(vec![5e-4, 1e-3]).prop_map(|step| Op::Stiffen { step }).boxed()
    };
    prop_oneof![
        3 => setup,
        4 => Just(Op::Enter),
        4 => Just(Op::Exit),
        3 => Just(Op::Terminate),
        2 => Just(Op::Reset),
        6 => set_real,
        2 => set_integer,
        2 => (vr(), any::<bool>()).prop_map(|(vr, value)| Op::SetBoolean { vr, value }),
        2 => method(wild).prop_map(|value| Op::Method { value }),
        2 => stiffen,
        1 => ty().prop_map(|ty| Op::SetNull { ty }),
        5 => (ty(), vr()).prop_map(|(ty, vr)| Op::Get { ty, vr }),
        1 => ty().prop_map(|ty| Op::GetNull { ty }),
        2 => (any::<bool>(), prop::option::of(vr())).prop_map(|(get, vr)| Op::Strings { get, vr }),
        8 => (prop_oneof![8 => Just(0.0), 1 => Just(1e-3), 1 => Just(-1.0), 1 => Just(1e-12)], step_size())
            .prop_map(|(offset, h)| Op::DoStep { offset, h }),
        3 => (0u32..8, prop_oneof![5 => Just(1), 1 => Just(0), 1 => Just(2)], derivative_value)
            .prop_map(|(vr, order, value)| Op::InputDerivative { vr, order, value }),
        3 => (18u32..34, prop_oneof![5 => Just(1), 1 => Just(0), 1 => Just(2)])
            .prop_map(|(vr, order)| Op::OutputDerivative { vr, order }),
        2 => Just(Op::DirectionalDerivative),
        2 => Just(Op::CancelStep),
        4 => (status_of, 0u32..5).prop_map(|(of, kind)| Op::Status { of, kind }),
        3 => (any::<bool>(), category).prop_map(|(on, category)| Op::Logging {
            // Switching everything (or logSolver) on would log every call of every run.
            on: on && matches!(category, Category::Named(n) if n != "logSolver"),
            category,
        }),
        3 => prop::option::weighted(0.2, which()).prop_map(|into| Op::GetState { into }),
        3 => which().prop_map(|which| Op::SetState { which }),
        3 => which().prop_map(|which| Op::FreeState { which }),
        4 => (which(), prop::option::weighted(0.3, 0usize..400))
            .prop_map(|(which, corrupt)| Op::RoundTrip { which, corrupt }),
        1 => Just(Op::SetForeignState),
        1 => Just(Op::Reinstantiate),
    ]
}

/// Call sequences: a few episodes, each of a fresh start (fmi2Reset, now and then a new instance)
/// and a run of random calls. Most episodes begin with the calls that bring the instance deep into
/// the life cycle (initialization, stepping, StepFailed after a discarded step, terminated), so
/// that the random calls after them meet every state often rather than the absorbing Error state
/// alone. FMU states survive fmi2Reset, so later episodes restore states of earlier ones.
fn sequence(wild: bool) -> impl Strategy<Value = Vec<Op>> {
    let start = || Op::Setup { tolerance: None, start: 0.0, stop: None };
    let step = || Op::DoStep { offset: 0.0, h: 0.01 };
    let save = || Op::GetState { into: None };
    let terminated = vec![start(), Op::Enter, Op::Exit, step(), Op::Terminate, save()];
    let mut prefixes = vec![
        vec![],
        vec![save()],
        vec![start(), Op::Enter, save()],
        vec![start(), Op::Enter, Op::Exit, step(), save()],
        terminated.clone(),
        terminated,
    ];
    if wild {
        // An initialized instance with an extreme parameter, or an extreme input.
        prefixes.push(vec![Op::SetReal { vr: 6, value: 1e-320 }, start(), Op::Enter, Op::Exit]);
        prefixes.push(vec![start(), Op::Enter, Op::Exit, Op::SetReal { vr: 0, value: 1e300 }]);
    } else {
        // Discarded steps: StepFailed.
        prefixes.push(vec![Op::Stiffen { step: 1e-3 }, Op::Method { value: 4 }, Op::Enter, Op::Exit, step()]);
        prefixes.push(vec![Op::Method { value: 5 }, Op::Stiffen { step: 5e-4 }, Op::Enter, Op::Exit, step(), save()]);
    }
    if let Some(h) = FAULT_STEP {
        // A panic inside the FMU: Fatal.
        prefixes.push(vec![start(), Op::Enter, Op::Exit, Op::DoStep { offset: 0.0, h }]);
    }
    let fresh = prop_oneof![4 => Just(Op::Reset), 1 => Just(Op::Reinstantiate)];
    let episode = (fresh, prop::sample::select(prefixes), prop::collection::vec(op(wild), 1..7));
    prop::collection::vec(episode, 2..8).prop_map(|episodes| {
        let mut ops = Vec::new();
        for (i, (fresh, prefix, rest)) in episodes.into_iter().enumerate() {
            if i > 0 {
                ops.push(fresh);
            }
            ops.extend(prefix);
            ops.extend(rest);
        }
        ops
    })
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(DEFAULT_CASES)
}

/// Runs the property over `cases()` sequences and returns the table cells the calls met.
fn run(wild: bool) -> BTreeSet<Cell> {
    #[cfg(feature = "fault-injection")]
    {
        // The injected panics are expected: keep them out of the output.
        let report = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !info.to_string().contains("injected fault") {
                report(info)
            }
        }));
    }
    let mut config = Config { cases: cases(), ..Config::default() };
    config.source_file = Some(file!());
    // The coverage the tests assert (every function in every state, the discarded step) is a
    // property of the sequences drawn, so CI draws the same ones every run: a random seed made it
    // fail about once in tens of runs. PROPTEST_RNG_SEED (read by Config::default) explores others.
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(FIXED_SEED);
    }
    let seen = RefCell::new(BTreeSet::new());
    let mut runner = TestRunner::new(config);
    let result = runner.run(&sequence(wild), |ops| {
        let mut h = Harness::new(wild);
        for op in &ops {
            h.apply(op);
        }
        seen.borrow_mut().extend(std::mem::take(&mut h.seen));
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}\n{runner}");
    }
    seen.into_inner()
}

#[test]
fn random_call_sequences_get_exactly_the_status_fmi2_prescribes() {
    let seen = run(false);
    if cases() < DEFAULT_CASES {
        return;
    }
    // Every function met every state, allowed or not, and the discarded step happened.
    let met: BTreeSet<(Func, Life)> = seen.iter().map(|&(f, life, _)| (f, life)).collect();
    let missing: Vec<_> =
        FUNCS.iter().flat_map(|&f| LIVES.map(|life| (f, life))).filter(|cell| !met.contains(cell)).collect();
    assert!(missing.is_empty(), "never called: {missing:?}");
    for cell in [
        (Func::DoStep, Life::StepComplete, DISCARD),
        (Func::DoStep, Life::StepComplete, OK),
        (Func::Terminate, Life::StepFailed, OK),
        (Func::GetStatus, Life::StepFailed, OK),
        (Func::SetFMUstate, Life::Error, OK),
    ] {
        assert!(seen.contains(&cell), "never seen: {cell:?}");
    }
    // With fault injection, fmi2Fatal happened and every function met the Fatal state too.
    #[cfg(feature = "fault-injection")]
    {
        assert!(seen.contains(&(Func::DoStep, Life::StepComplete, FATAL)), "never fatal");
        let missing: Vec<_> = FUNCS.iter().filter(|&&f| !met.contains(&(f, Life::Fatal))).collect();
        assert!(missing.is_empty(), "never called in the Fatal state: {missing:?}");
    }
}

#[test]
fn extreme_values_never_leak_non_finite_outputs() {
    run(true);
}

/// The oracle's variable table agrees with the checked-in modelDescription.xml: value references,
/// causalities, types, start values and bounds. A model that gains, loses or changes a variable
/// shows here rather than as puzzling mispredictions.
#[test]
fn the_oracle_knows_every_variable_of_the_model_description() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/modelDescription.xml");
    let xml = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let attr = |tag: &str, name: &str| {
        let key = format!(" {name}=\"");
        tag.find(&key).map(|at| {
            let rest = &tag[at + key.len()..];
            rest[..rest.find('"').unwrap()].to_string()
        })
    };
    let number = |s: String| match s.as_str() {
        "true" => 1.0,
        "false" => 0.0,
        _ => s.parse::<f64>().unwrap_or_else(|e| panic!("{s}: {e}")),
    };
    let blocks: Vec<&str> = xml.split("<ScalarVariable ").skip(1).collect();
    assert_eq!(blocks.len(), VARS.len(), "{path}: update VARS");
    for (i, (block, var)) in blocks.iter().zip(&VARS).enumerate() {
        let header = &block[..block.find('>').unwrap()];
        let element = block[block.find('<').unwrap() + 1..].split('>').next().unwrap().trim_end_matches('/');
        let (kind, tag) = element.split_once(' ').unwrap_or((element, ""));
        let tag = format!(" {tag}");
        assert_eq!(attr(header, "valueReference"), Some(i.to_string()), "{header}");
        let causality = match var.role {
            Role::Input => "input",
            Role::Parameter => "parameter",
            Role::Output => "output",
        };
        assert_eq!(attr(header, "causality").as_deref(), Some(causality), "{header}");
        let ty = match kind {
            "Real" => Ty::Real,
            "Integer" | "Enumeration" => Ty::Integer,
            "Boolean" => Ty::Boolean,
            other => panic!("{header}: type {other}"),
        };
        assert_eq!(ty, var.ty, "{header}");
        if var.role != Role::Output {
            assert_eq!(attr(&tag, "start").map(number), Some(var.start), "{header}");
        }
        let (min, max) = (attr(&tag, "min").map(number), attr(&tag, "max").map(number));
        let bounds = match var.dom {
            Dom::Positive | Dom::NonNegative => (Some(0.0), None),
            Dom::Between(lo, hi) => (Some(lo), Some(hi)),
            Dom::Item(n) => (Some(1.0), Some(n as f64)),
            _ => (min, max),
        };
        assert_eq!((min, max), bounds, "{header}");
    }
}

/// The oracle's StepFailed model on one known sequence, so that a change of the physics that
/// stops the discard is noticed here rather than as a silent loss of coverage.
#[test]
fn a_fixed_step_beyond_the_stability_limit_is_discarded_and_leaves_step_failed() {
    let mut h = Harness::new(false);
    let ops = [
        Op::Method { value: 3 },
        Op::Stiffen { step: 1e-3 },
        Op::Setup { tolerance: None, start: 0.5, stop: Some(2.0) },
        Op::Enter,
        Op::Exit,
        Op::DoStep { offset: 0.0, h: 1e-12 },
        Op::GetState { into: None },
        Op::DoStep { offset: 0.0, h: 0.01 },
    ];
    for op in &ops {
        h.apply(op);
    }
    assert_eq!(h.m.life, Life::StepFailed);
    assert_eq!(h.m.time, 0.5 + 1e-12);
    for op in [
        Op::Status { of: StatusOf::Real, kind: fmi2StatusKind_fmi2LastSuccessfulTime },
        Op::Status { of: StatusOf::Boolean, kind: fmi2StatusKind_fmi2Terminated },
        Op::Status { of: StatusOf::Status, kind: fmi2StatusKind_fmi2DoStepStatus },
        Op::Get { ty: Ty::Real, vr: 24 },
        Op::OutputDerivative { vr: 24, order: 1 },
        Op::GetState { into: None },
        Op::RoundTrip { which: 1, corrupt: None },
        Op::SetState { which: 0 },
    ] {
        h.apply(&op);
    }
    assert_eq!(h.m.life, Life::StepComplete, "restored the state taken before the failed step");
    h.apply(&Op::SetState { which: 2 });
    assert_eq!(h.m.life, Life::StepFailed, "restored the state taken after the failed step");
    h.apply(&Op::DoStep { offset: 0.0, h: 0.01 });
    assert_eq!(h.m.life, Life::Error, "no step from StepFailed");
    h.apply(&Op::SetState { which: 2 });
    h.apply(&Op::Terminate);
    assert_eq!(h.m.life, Life::Terminated);
    assert!(h.seen.contains(&(Func::DoStep, Life::StepComplete, DISCARD)));
}

/// Extreme values one at a time (the fuzzer found these): an output derivative that overflows is an
/// fmi2Error naming it, never fmi2OK with NaN or infinity.
#[test]
fn output_derivatives_are_finite_or_refused() {
    for (vr, value) in [(5u32, 1e-320), (6, 1e-320), (4, 1e-320), (0, 1e300), (10, 1e200)] {
        let fmu = Fmu::new("derivatives");
        let c = fmu.c;
        unsafe {
            assert_eq!(fmi2SetReal(c, &vr, 1, &value), OK);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
            for output in 21u32..=30 {
                let mut v = f64::NAN;
                let s = fmi2GetRealOutputDerivatives(c, &output, 1, &1, &mut v);
                assert!(
                    s == ERROR || (s == OK && v.is_finite()),
                    "value reference {vr} = {value:e}: d(value reference {output})/dt gave {} with {v}",
                    status_name(s)
                );
            }
        }
    }
}
