//! The 34 exported functions of the FMI 2.0 Co-Simulation API.
//!
//! Each is a thin shim: it turns pointers into slices and strings, catches any panic (which
//! becomes fmi2Fatal with a log line, never an unwind into the master), checks the call against
//! the life cycle through [`Instance::run`] and delegates to the safe [`Instance`] API.
//! The signatures are checked at compile time against the `fmi2…TYPE` typedefs of the standard
//! headers, as bound by `fmi-sys`.

#![allow(non_snake_case, non_upper_case_globals)]

mod call_log;
mod logger;
pub mod resources;

use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;

use fmi_sys::fmi2::*;

use crate::decimal::Decimal;
use crate::description::{self, Description};
use crate::model::layout::Layout;
use crate::model::{Call, CallResult, Failure, Instance, LogCategory, LogSink, Status};

use logger::CallbackLogger;

pub(crate) fn to_c_status(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
        Status::Fatal => fmi2Status_fmi2Fatal,
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Runs `body` on the instance behind `c` as FMI function `call`, and returns its status.
/// `args` writes the call's arguments for the logCalls category; it runs only when that is on.
///
/// # Safety
/// `c` must be NULL or a pointer returned by [`fmi2Instantiate`] and not yet freed.
unsafe fn guard(
    c: fmi2Component,
    call: Call,
    args: impl FnOnce(&Layout) -> String,
    body: impl FnOnce(&mut Instance) -> CallResult,
) -> fmi2Status {
    let Some(ptr) = std::ptr::NonNull::new(c as *mut Instance) else {
        return fmi2Status_fmi2Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller guarantees `c` is a live instance; the master calls one instance
        // from one thread at a time (FMI 2.0, section 2.1.6).
        let instance = unsafe { &mut *ptr.as_ptr() };
        instance.run(call, args, body)
    }));
    match result {
        Ok(Ok(status)) => to_c_status(status),
        Ok(Err(failure)) => to_c_status(failure.status),
        Err(payload) => {
            let message =
                format!("{}: internal error (panic: {}); the instance is unusable", call.name(), panic_text(&*payload));
            // The body unwound, so nothing borrows the instance any more.
            let _ = catch_unwind(AssertUnwindSafe(|| unsafe { &mut *ptr.as_ptr() }.fail(Status::Fatal, &message)));
            fmi2Status_fmi2Fatal
        }
    }
}

/// The `n` elements of a C array, or `None` for a NULL array with `n` > 0.
///
/// # Safety
/// When not NULL, `ptr` must point to `n` valid elements.
unsafe fn elements<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller guarantees `n` valid elements behind a non-NULL `ptr`.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A slice from a C array, or a Failure naming the NULL argument.
///
/// # Safety
/// When not NULL, `ptr` must point to `n` valid elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    unsafe { elements(ptr, n) }.ok_or_else(|| Failure::error(format!("{what} is NULL but {n} values were requested")))
}

/// A mutable slice from a C array, or a Failure naming the NULL argument.
///
/// # Safety
/// When not NULL, `ptr` must point to `n` valid, writable elements.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(Failure::error(format!("{what} is NULL but {n} values were requested")))
    } else {
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// A required output pointer, or a Failure naming it.
fn out<'a, T>(ptr: *mut T, what: &str) -> CallResult<&'a mut T> {
    // SAFETY: a non-NULL output pointer from the master points to a writable value.
    unsafe { ptr.as_mut() }.ok_or_else(|| Failure::error(format!("{what} is NULL")))
}

/// Logs, under logCalls, what a getter hands back to the master.
fn log_returned(m: &Instance, call: Call, text: impl FnOnce(&Layout) -> String) {
    m.log(Status::Ok, LogCategory::Calls, || format!("{} returned {}", call.name(), text(m.layout())));
}

/// The `fmi2StatusKind` argument of a status query, by name.
fn status_kind(kind: fmi2StatusKind) -> String {
    let name = match kind {
        fmi2StatusKind_fmi2DoStepStatus => "fmi2DoStepStatus",
        fmi2StatusKind_fmi2PendingStatus => "fmi2PendingStatus",
        fmi2StatusKind_fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
        fmi2StatusKind_fmi2Terminated => "fmi2Terminated",
        _ => return format!("s = {kind} (unknown)"),
    };
    format!("s = {name}")
}

/// The in/out `fmi2FMUstate*` argument: NULL, or the handle it holds (NULL: a new state).
///
/// # Safety
/// `slot` must be NULL or readable.
unsafe fn state_slot(slot: *const fmi2FMUstate) -> String {
    match unsafe { slot.as_ref() } {
        None => "FMUstate = NULL".to_string(),
        Some(state) => format!("*FMUstate = {state:?}"),
    }
}

fn unsupported(what: &str) -> CallResult {
    Err(Failure::error(format!("not supported by this FMU ({what} in modelDescription.xml)")))
}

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

// ---------------------------------------------------------------------------------------------
// Getters and setters.

/// fmi2GetReal.
///
/// # Safety
/// `vr` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetReal,
            |l| call_log::names(l, vr, nvr),
            |m| {
                let status = m.get_real(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?)?;
                log_returned(m, Call::GetReal, |l| call_log::assignments(l, vr, value, nvr, Decimal));
                Ok(status)
            },
        )
    }
}

/// fmi2GetInteger.
///
/// # Safety
/// `vr` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetInteger,
            |l| call_log::names(l, vr, nvr),
            |m| {
                let status = m.get_integer(slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?)?;
                log_returned(m, Call::GetInteger, |l| call_log::assignments(l, vr, value, nvr, |x| x));
                Ok(status)
            },
        )
    }
}

/// fmi2GetBoolean.
///
/// # Safety
/// `vr` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetBoolean,
            |l| call_log::names(l, vr, nvr),
            |m| {
                let vrs = slice(vr, nvr, "vr[]")?;
                let out = slice_mut(value, nvr, "value[]")?;
                let mut flags = vec![false; nvr];
                let status = m.get_boolean(vrs, &mut flags)?;
                for (o, f) in out.iter_mut().zip(flags) {
                    *o = f as fmi2Boolean;
                }
                log_returned(m, Call::GetBoolean, |l| call_log::assignments(l, vr, value, nvr, |b| b != 0));
                Ok(status)
            },
        )
    }
}

/// fmi2GetString: the model has no String variables.
///
/// # Safety
/// `vr` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetString,
            |l| call_log::names(l, vr, nvr),
            |m| {
                slice_mut(value, nvr, "value[]")?;
                m.no_strings(slice(vr, nvr, "vr[]")?)
            },
        )
    }
}

/// fmi2SetReal.
///
/// # Safety
/// `vr` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::SetReal,
            |l| call_log::assignments(l, vr, value, nvr, Decimal),
            |m| m.set_real(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?),
        )
    }
}

/// fmi2SetInteger.
///
/// # Safety
/// `vr` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::SetInteger,
            |l| call_log::assignments(l, vr, value, nvr, |x| x),
            |m| m.set_integer(slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?),
        )
    }
}

/// fmi2SetBoolean.
///
/// # Safety
/// `vr` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::SetBoolean,
            |l| call_log::assignments(l, vr, value, nvr, |b| b != 0),
            |m| {
                let flags: Vec<bool> = slice(value, nvr, "value[]")?.iter().map(|&b| b != 0).collect();
                m.set_boolean(slice(vr, nvr, "vr[]")?, &flags)
            },
        )
    }
}

/// fmi2SetString: the model has no String variables.
///
/// # Safety
/// `vr` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::SetString,
            |l| call_log::names(l, vr, nvr),
            |m| {
                slice(value, nvr, "value[]")?;
                m.no_strings(slice(vr, nvr, "vr[]")?)
            },
        )
    }
}

// ---------------------------------------------------------------------------------------------
// FMU state. The instance keeps the states; the master's fmi2FMUstate is a handle into them.

fn handle(state: fmi2FMUstate) -> Option<u64> {
    (!state.is_null()).then_some(state as usize as u64)
}

fn as_state(handle: u64) -> fmi2FMUstate {
    handle as usize as fmi2FMUstate
}

fn required(state: fmi2FMUstate) -> CallResult<u64> {
    handle(state).ok_or_else(|| Failure::error("FMUstate is NULL"))
}

/// fmi2GetFMUstate: a new state, or an update of `*FMUstate` when it is not NULL.
///
/// # Safety
/// `c` must be a live instance; `FMUstate` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetFMUstate,
            |_| state_slot(FMUstate),
            |m| {
                let slot = out(FMUstate, "FMUstate")?;
                *slot = as_state(m.get_fmu_state(handle(*slot))?);
                Ok(Status::Ok)
            },
        )
    }
}

/// fmi2SetFMUstate.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        guard(c, Call::SetFMUstate, |_| format!("FMUstate = {FMUstate:?}"), |m| m.set_fmu_state(required(FMUstate)?))
    }
}

/// fmi2FreeFMUstate: frees `*FMUstate` and sets it to NULL (NULL is a no-op).
///
/// # Safety
/// `c` must be a live instance; `FMUstate` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::FreeFMUstate,
            |_| state_slot(FMUstate),
            |m| {
                let slot = out(FMUstate, "FMUstate")?;
                let Some(h) = handle(*slot) else { return Ok(Status::Ok) };
                m.free_fmu_state(h)?;
                *slot = std::ptr::null_mut();
                Ok(Status::Ok)
            },
        )
    }
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// `c` must be a live instance; `size` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::SerializedFMUstateSize,
            |_| format!("FMUstate = {FMUstate:?}"),
            |m| {
                let size = out(size, "size")?;
                *size = m.serialize_fmu_state(required(FMUstate)?)?.len();
                Ok(Status::Ok)
            },
        )
    }
}

/// fmi2SerializeFMUstate: writes the state's bytes into `serializedState[0..size]`.
///
/// # Safety
/// `c` must be a live instance; `serializedState` NULL or `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::SerializeFMUstate,
            |_| format!("FMUstate = {FMUstate:?}, size = {size}"),
            |m| {
                let bytes = m.serialize_fmu_state(required(FMUstate)?)?;
                if size < bytes.len() {
                    return Err(Failure::error(format!(
                        "size = {size} is smaller than the {} bytes fmi2SerializedFMUstateSize gives",
                        bytes.len()
                    )));
                }
                let buffer = slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")?;
                buffer.copy_from_slice(&bytes);
                Ok(Status::Ok)
            },
        )
    }
}

/// fmi2DeSerializeFMUstate: a state from bytes (new, or over `*FMUstate` when not NULL).
///
/// # Safety
/// `c` must be a live instance; `serializedState` NULL or `size` readable bytes; `FMUstate`
/// NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::DeSerializeFMUstate,
            |_| format!("size = {size}, {}", state_slot(FMUstate)),
            |m| {
                let slot = out(FMUstate, "FMUstate")?;
                let bytes = slice(serializedState as *const u8, size, "serializedState")?;
                *slot = as_state(m.deserialize_fmu_state(bytes, handle(*slot))?);
                Ok(Status::Ok)
            },
        )
    }
}

/// fmi2GetDirectionalDerivative: not supported.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetDirectionalDerivative,
            |_| format!("nUnknown = {_nUnknown}, nKnown = {_nKnown}"),
            |_| unsupported("providesDirectionalDerivative=\"false\""),
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Co-Simulation.

/// fmi2SetRealInputDerivatives: first derivatives of the fluid velocity inputs.
///
/// # Safety
/// `vr`, `order` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::SetRealInputDerivatives,
            |l| call_log::derivatives(l, vr, order, value, nvr),
            |m| {
                m.set_real_input_derivatives(
                    slice(vr, nvr, "vr[]")?,
                    slice(order, nvr, "order[]")?,
                    slice(value, nvr, "value[]")?,
                )
            },
        )
    }
}

/// fmi2GetRealOutputDerivatives: first derivatives of the Real outputs.
///
/// # Safety
/// `vr`, `order` and `value` must be NULL or point to `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetRealOutputDerivatives,
            |l| call_log::derivative_names(l, vr, order, nvr),
            |m| {
                let status = m.get_real_output_derivatives(
                    slice(vr, nvr, "vr[]")?,
                    slice(order, nvr, "order[]")?,
                    slice_mut(value, nvr, "value[]")?,
                )?;
                log_returned(m, Call::GetRealOutputDerivatives, |l| call_log::derivatives(l, vr, order, value, nvr));
                Ok(status)
            },
        )
    }
}

/// fmi2DoStep.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // noSetFMUStatePriorToCurrentPoint needs nothing: the instance keeps no history.
    let args = |_: &Layout| {
        format!(
            "currentCommunicationPoint = {} s, communicationStepSize = {} s, noSetFMUStatePriorToCurrentPoint = {}",
            Decimal(currentCommunicationPoint),
            Decimal(communicationStepSize),
            noSetFMUStatePriorToCurrentPoint != 0
        )
    };
    unsafe { guard(c, Call::DoStep, args, |m| m.do_step(currentCommunicationPoint, communicationStepSize)) }
}

/// fmi2CancelStep: the FMU runs synchronously, so there is never a step to cancel.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::CancelStep,
            |_| String::new(),
            |_| {
                Err(Failure::error(
                    "no step is in progress: fmi2DoStep never returns fmi2Pending (canRunAsynchronuously=\"false\")",
                ))
            },
        )
    }
}

/// Answer of a status query this FMU cannot give: fmi2Discard with a log line (FMI 2.0,
/// section 4.2.3).
fn status_unavailable(m: &Instance, kind: fmi2StatusKind) -> CallResult {
    let what = match kind {
        fmi2StatusKind_fmi2DoStepStatus => "fmi2DoStepStatus is only available after fmi2DoStep returned fmi2Pending",
        fmi2StatusKind_fmi2PendingStatus => "fmi2PendingStatus is only available after fmi2DoStep returned fmi2Pending",
        fmi2StatusKind_fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime is a Real status",
        fmi2StatusKind_fmi2Terminated => "fmi2Terminated is a Boolean status",
        _ => "unknown fmi2StatusKind",
    };
    m.log(Status::Discard, LogCategory::StatusDiscard, || format!("status kind {kind}: {what}"));
    Ok(Status::Discard)
}

/// fmi2GetStatus.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetStatus,
            |_| status_kind(s),
            |m| {
                out(value, "value")?;
                status_unavailable(m, s)
            },
        )
    }
}

/// fmi2GetRealStatus: answers fmi2LastSuccessfulTime.
///
/// # Safety
/// `c` must be a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetRealStatus,
            |_| status_kind(s),
            |m| {
                let value = out(value, "value")?;
                if s == fmi2StatusKind_fmi2LastSuccessfulTime {
                    *value = m.last_successful_time();
                    Ok(Status::Ok)
                } else {
                    status_unavailable(m, s)
                }
            },
        )
    }
}

/// fmi2GetIntegerStatus: no Integer status exists in FMI 2.0.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetIntegerStatus,
            |_| status_kind(s),
            |m| {
                out(value, "value")?;
                status_unavailable(m, s)
            },
        )
    }
}

/// fmi2GetBooleanStatus: answers fmi2Terminated (the FMU never asks to stop).
///
/// # Safety
/// `c` must be a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetBooleanStatus,
            |_| status_kind(s),
            |m| {
                let value = out(value, "value")?;
                if s == fmi2StatusKind_fmi2Terminated {
                    *value = fmi2False as fmi2Boolean;
                    Ok(Status::Ok)
                } else {
                    status_unavailable(m, s)
                }
            },
        )
    }
}

/// fmi2GetStringStatus: there is never a pending step to describe.
///
/// # Safety
/// `c` must be a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::GetStringStatus,
            |_| status_kind(s),
            |m| {
                out(value, "value")?;
                status_unavailable(m, s)
            },
        )
    }
}

// Every export has exactly the signature of the standard header's typedef.
const _: () = {
    let _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    let _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
    let _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: fmi2ResetTYPE = Some(fmi2Reset);
    let _: fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: fmi2GetStringTYPE = Some(fmi2GetString);
    let _: fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: fmi2SetStringTYPE = Some(fmi2SetString);
    let _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
};
