//! Co-Simulation: input and output derivatives, the step, its status, and the directional
//! derivative this FMU does not provide.

use fmi_sys::fmi2::*;

use crate::decimal::Decimal;
use crate::model::layout::Layout;
use crate::model::{Call, CallResult, Failure, Instance, LogCategory, Status};

use super::call_log;
use super::guard::*;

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
