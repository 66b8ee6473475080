//! The test harness.
//!
//! This module: the exported C functions called in-process, as a C master calls them, with the
//! collecting C logger of `particle-drag-test-support` (a real variadic function, so the log
//! checks run on every target).
//!
//! - [`Fmu`]: one instance with callbacks of its own; what it logs is read back with
//!   [`messages`].
//! - [`Master`]: callbacks shared by the instances it makes (with memory callbacks), the
//!   model description parsed as a master parses it, value references looked up by name, and
//!   every message checked against the declared log categories.
//!
//! `packaged.rs` next to this file is the other half: the packaged `.fmu` through the `fmi`
//! crate. It uses `common` (the reference physics), so a test file that needs it declares
//! `mod common;` and `#[path = "support/packaged.rs"] mod packaged;`.
#![allow(dead_code)]

mod var;
pub use var::Var;

use std::ffi::{CStr, CString, c_void};
use std::ptr::{null, null_mut};
use std::str::FromStr;

use fmi_schema::fmi2::Fmi2ModelDescription;
use fmi_sys::fmi2::*;
use particle_drag_fmu::description::guid;
use particle_drag_fmu::fmi2::*;
pub use particle_drag_test_support::Record;
use particle_drag_test_support::{Log, foreign_environments, logger};

/// The log of every [`Fmu::new`] instance.
static MESSAGES: Log = Log::new();

/// The messages logged so far by the [`Fmu::new`] instance named `name`.
pub fn messages(name: &str) -> Vec<String> {
    MESSAGES.records().into_iter().filter(|r| r.instance == name).map(|r| r.message).collect()
}

/// fmi2OK.
pub const OK: fmi2Status = fmi2Status_fmi2OK;
/// fmi2Error.
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Asserts fmi2OK.
pub fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2OK, "{what}");
}

/// Asserts fmi2Error.
pub fn error(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2Error, "{what}: expected fmi2Error");
}

/// Asserts fmi2Discard.
pub fn discard(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2Discard, "{what}");
}

/// An instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    /// The callbacks of an instance made by [`Fmu::new`]; a [`Master`]'s instances use the
    /// master's.
    _callbacks: Option<Box<fmi2CallbackFunctions>>,
}

impl Fmu {
    /// A Co-Simulation instance with callbacks of its own: the collecting logger (read back with
    /// [`messages`]) and no memory callbacks.
    pub fn new(name: &str) -> Self {
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: MESSAGES.environment(),
        });
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), null(), &*callbacks, 0, 0)
        };
        assert!(!c.is_null());
        Fmu { c, _callbacks: Some(callbacks) }
    }

    pub fn set(&self, var: Var, value: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &var.vr(), 1, &value) }
    }

    pub fn set_flag(&self, var: Var, value: bool) -> fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &var.vr(), 1, &(value as fmi2Boolean)) }
    }

    pub fn get(&self, var: Var) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &var.vr(), 1, &mut v) }, OK);
        v
    }

    /// Sets the integer-valued `var` (Integer or Enumeration).
    pub fn set_int(&self, var: Var, value: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &var.vr(), 1, &value) }
    }

    /// Sets `reals` and `flags`, then initializes at t = 0 (no stop time).
    pub fn start(&self, reals: &[(Var, f64)], flags: &[(Var, bool)]) {
        for &(var, value) in reals {
            assert_eq!(self.set(var, value), OK, "{var:?} = {value}");
        }
        for &(var, value) in flags {
            assert_eq!(self.set_flag(var, value), OK, "{var:?} = {value}");
        }
        unsafe {
            ok(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
            ok(fmi2EnterInitializationMode(self.c), "fmi2EnterInitializationMode");
            ok(fmi2ExitInitializationMode(self.c), "fmi2ExitInitializationMode");
        }
    }

    /// Velocity of the particle now.
    pub fn velocity(&self) -> [f64; 3] {
        [self.get(Var::VelocityX), self.get(Var::VelocityY), self.get(Var::VelocityZ)]
    }

    /// A sand grain thrown sideways into a crossflow, with gravity and buoyancy.
    pub fn initialise(&self) {
        self.start(
            &[(Var::ParticleRadius, 80e-6), (Var::InitialVelocityX, 2.0), (Var::InitialVelocityZ, 1.0)],
            &[(Var::GravityEnabled, true), (Var::BuoyancyEnabled, true)],
        );
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }

    /// Runs `n` steps of 10 ms from `t0` with a crossflow that changes every step, returning
    /// every output after every step (as bits, for exact comparison).
    pub fn run(&self, t0: f64, n: usize) -> Vec<[u64; 6]> {
        (0..n)
            .map(|i| {
                let t = t0 + 0.01 * i as f64;
                assert_eq!(self.set(Var::FluidVelocityX, (3.0 * t).sin()), OK);
                assert_eq!(self.step(t, 0.01), OK, "step at {t}");
                [Var::PositionX, Var::PositionY, Var::PositionZ, Var::VelocityX, Var::VelocityY, Var::VelocityZ]
                    .map(|v| self.get(v).to_bits())
            })
            .collect()
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        assert!(!s.is_null());
        s
    }

    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) }, OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) }, OK);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = null_mut();
        match unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) } {
            OK => Ok(s),
            status => Err(status),
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// A master: callbacks with the collecting logger and the C library's memory functions, and the
/// FMU's model description.
pub struct Master {
    log: Box<Log>,
    pub callbacks: Box<fmi2CallbackFunctions>,
    pub guid: CString,
    pub md: Fmi2ModelDescription,
}

impl Master {
    pub fn new() -> Master {
        let log = Box::new(Log::new());
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: log.environment(),
        });
        let md = Fmi2ModelDescription::from_str(particle_drag_fmu::description::model_description())
            .expect("the FMU's modelDescription.xml parses");
        assert_eq!(md.guid, guid());
        Master { log, callbacks, guid: CString::new(guid()).unwrap(), md }
    }

    /// The value reference of the variable named `name` in the model description.
    pub fn vr(&self, name: &str) -> fmi2ValueReference {
        self.md.model_variable_by_name(name).unwrap_or_else(|_| panic!("no variable {name}")).value_reference
    }

    /// The log categories the model description declares.
    pub fn categories(&self) -> Vec<String> {
        self.md
            .log_categories
            .as_ref()
            .map(|c| c.categories.iter().map(|c| c.name.clone()).collect())
            .unwrap_or_default()
    }

    /// The messages so far, each checked: a declared category, and the text passed as the
    /// argument of a "%s" format (never as the format itself).
    pub fn records(&self) -> Vec<Record> {
        assert_eq!(foreign_environments(), 0, "the logger got a componentEnvironment it was not given");
        let records = self.log.records();
        let declared = self.categories();
        for r in &records {
            assert!(declared.contains(&r.category), "logged with undeclared category {:?}: {r:?}", r.category);
            assert_eq!(r.format, "%s", "the logger was called with a format other than \"%s\": {r:?}");
        }
        records
    }

    pub fn clear(&self) {
        self.log.clear();
    }

    pub fn raw_instantiate(
        &self,
        name: fmi2String,
        kind: fmi2Type,
        guid: fmi2String,
        resources: fmi2String,
        callbacks: *const fmi2CallbackFunctions,
        logging_on: bool,
    ) -> fmi2Component {
        unsafe {
            fmi2Instantiate(name, kind, guid, resources, callbacks, fmi2False as fmi2Boolean, logging_on as fmi2Boolean)
        }
    }

    /// Takes ownership of `c` (non-NULL), an instance using this master's callbacks.
    pub fn adopt(&self, c: fmi2Component) -> Fmu {
        assert!(!c.is_null());
        Fmu { c, _callbacks: None }
    }

    /// A Co-Simulation instance with the right GUID and no resources.
    pub fn instantiate(&self, name: &CStr, logging_on: bool) -> Fmu {
        let c = self.raw_instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            self.guid.as_ptr(),
            null(),
            &*self.callbacks,
            logging_on,
        );
        assert!(!c.is_null(), "fmi2Instantiate({name:?}) returned NULL: {:?}", self.records());
        self.adopt(c)
    }

    /// An instance in StepComplete at t = 0.
    pub fn initialized(&self, name: &CStr) -> Fmu {
        let i = self.instantiate(name, false);
        i.start(&[], &[]);
        i
    }

    /// After an fmi2Error: fmi2DoStep is refused, fmi2Reset works and a run then succeeds.
    pub fn assert_recovers(&self, i: &Fmu, what: &str) {
        unsafe {
            error(fmi2DoStep(i.c, 0.0, 0.01, 1), &format!("{what}, then fmi2DoStep"));
            ok(fmi2Reset(i.c), &format!("{what}, then fmi2Reset"));
            ok(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), what);
            ok(fmi2EnterInitializationMode(i.c), what);
            let v0 = 1.0;
            ok(fmi2SetReal(i.c, &self.vr("particle.initial_velocity.x"), 1, &v0), what);
            ok(fmi2ExitInitializationMode(i.c), what);
            let mut t = 0.0;
            for _ in 0..10 {
                ok(fmi2DoStep(i.c, t, 0.01, 1), what);
                t += 0.01;
            }
            let mut v = f64::NAN;
            ok(fmi2GetReal(i.c, &self.vr("particle.velocity.x"), 1, &mut v), what);
            assert!(v > 0.0 && v < v0, "{what}: after recovery v.x = {v}");
        }
    }
}
