//! The arguments of an fmi2 call as the `logCalls` category writes them.
//!
//! Each function here reads the master's arrays only when `logCalls` is on (the shims pass them
//! inside closures) and never trusts a pointer it is not given a length for: a NULL array is
//! written as `NULL`, so a call the FMU will refuse for a NULL argument can still be logged.
//! Value references are written with the variable's name, because a log line that says
//! `vr 5 = -1` sends the reader to the model description.

use std::fmt::Display;

use super::guard::elements;
use crate::decimal::Decimal;
use crate::model::layout::Layout;

/// The name of value reference `vr`, or `vr N (unknown)`.
fn name(layout: &Layout, vr: u32) -> String {
    layout.name_of(vr).unwrap_or_else(|| format!("vr {vr} (unknown)"))
}

/// `d(name)/dt`, or `d^k(name)/dt^k` for order k ≠ 1.
fn derivative(layout: &Layout, order: i32, vr: u32) -> String {
    match order {
        1 => format!("d({})/dt", name(layout, vr)),
        k => format!("d^{k}({})/dt^{k}", name(layout, vr)),
    }
}

/// `name, name, …` of the value references in `vr[0..n]`.
///
/// # Safety
/// When not NULL, `vr` must point to `n` valid elements.
pub(super) unsafe fn names(layout: &Layout, vr: *const u32, n: usize) -> String {
    match unsafe { elements(vr, n) } {
        None => "vr = NULL".to_string(),
        Some(vrs) => vrs.iter().map(|&v| name(layout, v)).collect::<Vec<_>>().join(", "),
    }
}

/// `name = value, …` for the value references in `vr[0..n]` and the values in `value[0..n]`.
///
/// # Safety
/// When not NULL, `vr` and `value` must point to `n` valid elements.
pub(super) unsafe fn assignments<T: Copy, D: Display>(
    layout: &Layout,
    vr: *const u32,
    value: *const T,
    n: usize,
    show: impl Fn(T) -> D,
) -> String {
    match unsafe { (elements(vr, n), elements(value, n)) } {
        (Some(vrs), Some(values)) => vrs
            .iter()
            .zip(values)
            .map(|(&v, &x)| format!("{} = {}", name(layout, v), show(x)))
            .collect::<Vec<_>>()
            .join(", "),
        (None, _) => "vr = NULL".to_string(),
        (Some(_), None) => format!("{}, value = NULL", unsafe { names(layout, vr, n) }),
    }
}

/// `d(name)/dt = value, …` for input derivatives.
///
/// # Safety
/// When not NULL, `vr`, `order` and `value` must point to `n` valid elements.
pub(super) unsafe fn derivatives(
    layout: &Layout,
    vr: *const u32,
    order: *const i32,
    value: *const f64,
    n: usize,
) -> String {
    match unsafe { (elements(vr, n), elements(order, n), elements(value, n)) } {
        (Some(vrs), Some(orders), Some(values)) => vrs
            .iter()
            .zip(orders)
            .zip(values)
            .map(|((&v, &k), &x)| format!("{} = {}", derivative(layout, k, v), Decimal(x)))
            .collect::<Vec<_>>()
            .join(", "),
        _ => format!("{}, order or value = NULL", unsafe { names(layout, vr, n) }),
    }
}

/// `d(name)/dt, …`: the output derivatives a master asks for.
///
/// # Safety
/// When not NULL, `vr` and `order` must point to `n` valid elements.
pub(super) unsafe fn derivative_names(layout: &Layout, vr: *const u32, order: *const i32, n: usize) -> String {
    match unsafe { (elements(vr, n), elements(order, n)) } {
        (Some(vrs), Some(orders)) => {
            vrs.iter().zip(orders).map(|(&v, &k)| derivative(layout, k, v)).collect::<Vec<_>>().join(", ")
        }
        _ => format!("{}, order = NULL", unsafe { names(layout, vr, n) }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_values_and_null_arrays() {
        let l = crate::description::default_layout();
        let radius = l.find("particle.radius").unwrap();
        let vrs = [radius, 9999];
        let values = [5e-5, -1.0];
        let text = unsafe { assignments(l, vrs.as_ptr(), values.as_ptr(), 2, Decimal) };
        assert_eq!(text, "particle.radius = 5e-5, vr 9999 (unknown) = -1");
        assert_eq!(unsafe { names(l, std::ptr::null(), 3) }, "vr = NULL");
        assert_eq!(unsafe { names(l, std::ptr::null(), 0) }, "");
        let text = unsafe { assignments(l, vrs.as_ptr(), std::ptr::null::<f64>(), 2, Decimal) };
        assert_eq!(text, "particle.radius, vr 9999 (unknown), value = NULL");
        let vr = l.find("fluid.velocity.x").unwrap();
        assert_eq!(unsafe { derivatives(l, &vr, &1, &4.0, 1) }, "d(fluid.velocity.x)/dt = 4");
        assert_eq!(unsafe { derivative_names(l, &vr, &2, 1) }, "d^2(fluid.velocity.x)/dt^2");
    }
}
