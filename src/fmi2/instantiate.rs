//! Creation and destruction, debug logging, and the life cycle from initialization to reset.

use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;

use fmi_sys::fmi2::*;

use crate::decimal::Decimal;
use crate::description::{self, Description};
use crate::model::layout::Layout;
use crate::model::{Call, Failure, Instance, LogCategory, LogSink, Status};

use super::guard::*;
use super::logger::CallbackLogger;
use super::resources;

// ---------------------------------------------------------------------------------------------
// Inquire platform and version; creation and destruction.

/// fmi2GetTypesPlatform: "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// fmi2GetVersion: "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2Instantiate: a Co-Simulation instance of the scene in `resources/scene.toml` (the default
/// scene when `fmuResourceLocation` is NULL), or NULL after logging why: a wrong type, a GUID that
/// is not the scene's, a missing or invalid scene.
///
/// # Safety
/// Pointer arguments must be NULL or valid C strings / a valid callback struct.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // Without callbacks and a logger there is no way to say what went wrong.
        let functions = unsafe { functions.as_ref() }?;
        functions.logger?;
        let text = |p: fmi2String| (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        let name = text(instanceName).unwrap_or_default();
        let sink = CallbackLogger {
            logger: functions.logger,
            environment: functions.componentEnvironment,
            instance_name: CString::new(if name.is_empty() { "(unnamed)" } else { name.as_str() }).ok()?,
        };
        let refuse = |message: String| {
            sink.log(Status::Error, LogCategory::StatusError, &format!("fmi2Instantiate: {message}"));
            None
        };
        if name.is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if fmuType != fmi2Type_fmi2CoSimulation {
            return refuse(format!("fmuType = {fmuType}: this FMU supports Co-Simulation (fmi2CoSimulation = 1) only"));
        }
        // The scene: the FMU's resources/scene.toml, or the default scene when the master gives
        // no resource location (then only the default FMU's GUID is accepted below).
        let (layout, expected) = match text(fmuResourceLocation) {
            None => (Arc::clone(description::default_layout()), description::guid().to_string()),
            Some(uri) => match resources::read_scene(&uri)
                .and_then(|scene| Layout::build(&scene).map_err(resources::ResourceError::Scene))
            {
                Ok(layout) => {
                    let guid = Description::guid_of(&layout);
                    (Arc::new(layout), guid)
                }
                Err(e) => return refuse(format!("fmuResourceLocation \"{uri}\": {e}")),
            },
        };
        let given = text(fmuGUID);
        if given.as_deref() != Some(expected.as_str()) {
            return refuse(format!(
                "fmuGUID {:?} does not match {expected}, the GUID of {}: the FMU's modelDescription.xml and its \
                 scene disagree, or the GUID belongs to another FMU",
                given.unwrap_or_else(|| "NULL".into()),
                if fmuResourceLocation.is_null() {
                    "the default scene (no fmuResourceLocation given)".to_string()
                } else {
                    format!("the scene {} in resources/scene.toml", layout.name)
                }
            ));
        }
        let instance = Instance::new(layout, expected, loggingOn != 0, Box::new(sink));
        instance.log(Status::Ok, LogCategory::Calls, || format!("fmi2Instantiate(\"{name}\")"));
        Some(Box::into_raw(Box::new(instance)) as fmi2Component)
    }));
    made.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// fmi2FreeInstance.
///
/// # Safety
/// `c` must be NULL or a live instance; it is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    unsafe { guard(c, Call::FreeInstance, |_| String::new(), |_| Ok(Status::Ok)) };
    // SAFETY: `c` came from Box::into_raw in fmi2Instantiate.
    let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance) }));
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// `categories` must be NULL or point to `nCategories` C strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        let args = |_: &Layout| {
            let names = match elements(categories, nCategories) {
                None => "NULL".to_string(),
                Some(ps) => ps
                    .iter()
                    .map(|&p| if p.is_null() { "NULL".into() } else { format!("{:?}", CStr::from_ptr(p)) })
                    .collect::<Vec<_>>()
                    .join(", "),
            };
            format!("loggingOn = {}, categories = [{names}]", loggingOn != 0)
        };
        guard(c, Call::SetDebugLogging, args, |m| {
            let names = slice(categories, nCategories, "categories[]")?;
            let mut owned = Vec::with_capacity(names.len());
            for &p in names {
                if p.is_null() {
                    return Err(Failure::error("a category name is NULL"));
                }
                owned.push(CStr::from_ptr(p).to_string_lossy().into_owned());
            }
            let refs: Vec<&str> = owned.iter().map(String::as_str).collect();
            m.set_debug_logging(loggingOn != 0, &refs)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Initialization, termination, reset.

/// fmi2SetupExperiment.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    unsafe {
        let args = |_: &Layout| {
            let optional = |defined: fmi2Boolean, x: f64, unit: &str| {
                if defined != 0 { format!("{}{unit}", Decimal(x)) } else { "undefined".to_string() }
            };
            format!(
                "tolerance = {}, startTime = {} s, stopTime = {}",
                optional(toleranceDefined, tolerance, ""),
                Decimal(startTime),
                optional(stopTimeDefined, stopTime, " s")
            )
        };
        guard(c, Call::SetupExperiment, args, |m| {
            m.setup_experiment(
                (toleranceDefined != 0).then_some(tolerance),
                startTime,
                (stopTimeDefined != 0).then_some(stopTime),
            )
        })
    }
}

/// fmi2EnterInitializationMode.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { guard(c, Call::EnterInitializationMode, |_| String::new(), Instance::enter_initialization_mode) }
}

/// fmi2ExitInitializationMode.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { guard(c, Call::ExitInitializationMode, |_| String::new(), Instance::exit_initialization_mode) }
}

/// fmi2Terminate.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { guard(c, Call::Terminate, |_| String::new(), Instance::terminate) }
}

/// fmi2Reset.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe { guard(c, Call::Reset, |_| String::new(), Instance::reset) }
}
