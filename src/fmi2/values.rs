//! fmi2Get and fmi2Set of every base type.

use fmi_sys::fmi2::*;

use crate::decimal::Decimal;
use crate::model::Call;

use super::call_log;
use super::guard::*;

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
