//! FMU states: get, set, free, serialize and deserialize.

use fmi_sys::fmi2::*;

use crate::model::{Call, CallResult, Failure, Status};

use super::guard::*;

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
                buffer.copy_from_slice(bytes);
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
