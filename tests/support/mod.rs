//! In-process harness for the exported C functions: an instance with a logger whose messages
//! the test can read back.
#![allow(dead_code)]

use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};

use fmi_sys::fmi2::*;
use particle_drag_fmu::description::guid;
use particle_drag_fmu::fmi2::*;
use particle_drag_fmu::model::Var;

/// Every message the FMU logged through fmi-sys's logger: (instance name, message).
static MESSAGES: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Collector;

impl log::Log for Collector {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        MESSAGES.lock().unwrap().push((record.target().to_string(), record.args().to_string()));
    }
    fn flush(&self) {}
}

fn init_log_collector() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        log::set_boxed_logger(Box::new(Collector)).expect("one logger per test binary");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// The messages logged so far by the instance named `name`.
pub fn messages(name: &str) -> Vec<String> {
    MESSAGES.lock().unwrap().iter().filter(|(n, _)| n == name).map(|(_, m)| m.clone()).collect()
}

/// fmi2OK.
pub const OK: fmi2Status = fmi2Status_fmi2OK;
/// fmi2Error.
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// An instance with the fmi-sys logger (which forwards to the `log` crate).
pub struct Fmu {
    pub c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    pub fn new(name: &str) -> Self {
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        });
        init_log_collector();
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), null(), &*callbacks, 0, 0)
        };
        assert!(!c.is_null());
        Fmu { c, _callbacks: callbacks }
    }

    pub fn set(&self, var: Var, value: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &(var as u32), 1, &value) }
    }

    pub fn set_flag(&self, var: Var, value: bool) -> fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &(var as u32), 1, &(value as fmi2Boolean)) }
    }

    pub fn get(&self, var: Var) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &(var as u32), 1, &mut v) }, OK);
        v
    }

    /// Sets the integer-valued `var` (Integer or Enumeration).
    pub fn set_int(&self, var: Var, value: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &(var as u32), 1, &value) }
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
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), OK);
        }
    }

    /// Velocity of the particle now.
    pub fn velocity(&self) -> [f64; 3] {
        [self.get(Var::VelocityX), self.get(Var::VelocityY), self.get(Var::VelocityZ)]
    }

    /// A sand grain thrown sideways into a crossflow, with gravity and buoyancy.
    pub fn initialise(&self) {
        assert_eq!(self.set(Var::ParticleRadius, 80e-6), OK);
        assert_eq!(self.set(Var::InitialVelocityX, 2.0), OK);
        assert_eq!(self.set(Var::InitialVelocityZ, 1.0), OK);
        assert_eq!(self.set_flag(Var::GravityEnabled, true), OK);
        assert_eq!(self.set_flag(Var::BuoyancyEnabled, true), OK);
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), OK);
        }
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
