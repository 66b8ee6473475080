//! What every exported function shares: the guard that catches panics and checks the call
//! against the life cycle, and the conversions of C arguments into slices, references and text.

use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi_sys::fmi2::*;

use crate::model::layout::Layout;
use crate::model::{Call, CallResult, Failure, Instance, LogCategory, Status};

pub(crate) fn to_c_status(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
        Status::Fatal => fmi2Status_fmi2Fatal,
    }
}

pub(super) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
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
pub(super) unsafe fn guard(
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

/// Whether `n` elements of `T` fit in one allocation: `slice::from_raw_parts` requires
/// `n · size_of::<T>() ≤ isize::MAX`, which no real array exceeds but a master's `n` may claim.
pub(super) fn fits<T>(n: usize) -> bool {
    n.checked_mul(std::mem::size_of::<T>()).is_some_and(|bytes| bytes <= isize::MAX as usize)
}

/// The `n` elements of a C array, or `None` for a NULL array with `n` > 0 (or an `n` no array
/// can have).
///
/// # Safety
/// When not NULL, `ptr` must point to `n` valid elements that stay valid and unchanged for `'a`.
pub(super) unsafe fn elements<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() || !fits::<T>(n) {
        None
    } else {
        // SAFETY: the caller guarantees `n` valid elements behind a non-NULL `ptr`, and their
        // size fits in isize (checked above).
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A slice from a C array, or a Failure naming the NULL argument.
///
/// # Safety
/// When not NULL, `ptr` must point to `n` valid elements that stay valid for `'a`.
pub(super) unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if !fits::<T>(n) {
        return Err(Failure::error(format!("{n} values were requested in {what}: more than memory can hold")));
    }
    unsafe { elements(ptr, n) }.ok_or_else(|| Failure::error(format!("{what} is NULL but {n} values were requested")))
}

/// A mutable slice from a C array, or a Failure naming the NULL argument.
///
/// # Safety
/// When not NULL, `ptr` must point to `n` valid, writable elements that nothing else accesses
/// for `'a`.
pub(super) unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(Failure::error(format!("{what} is NULL but {n} values were requested")))
    } else if !fits::<T>(n) {
        Err(Failure::error(format!("{n} values were requested in {what}: more than memory can hold")))
    } else {
        // SAFETY: the caller guarantees `n` writable elements behind a non-NULL `ptr`, and their
        // size fits in isize (checked above).
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// A required output pointer, or a Failure naming it.
///
/// # Safety
/// When not NULL, `ptr` must point to a writable, initialised `T` that nothing else accesses for
/// `'a` (an output argument of the FMI call).
pub(super) unsafe fn out<'a, T>(ptr: *mut T, what: &str) -> CallResult<&'a mut T> {
    // SAFETY: the caller guarantees a non-NULL `ptr` points to a writable value.
    unsafe { ptr.as_mut() }.ok_or_else(|| Failure::error(format!("{what} is NULL")))
}

/// Logs, under logCalls, what a getter hands back to the master.
pub(super) fn log_returned(m: &Instance, call: Call, text: impl FnOnce(&Layout) -> String) {
    m.log(Status::Ok, LogCategory::Calls, || format!("{} returned {}", call.name(), text(m.layout())));
}

/// The `fmi2StatusKind` argument of a status query, by name.
pub(super) fn status_kind(kind: fmi2StatusKind) -> String {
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
pub(super) unsafe fn state_slot(slot: *const fmi2FMUstate) -> String {
    match unsafe { slot.as_ref() } {
        None => "FMUstate = NULL".to_string(),
        Some(state) => format!("*FMUstate = {state:?}"),
    }
}

pub(super) fn unsupported(what: &str) -> CallResult {
    Err(Failure::error(format!("not supported by this FMU ({what} in modelDescription.xml)")))
}
