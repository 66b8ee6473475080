//! A panic inside Rust becomes fmi2Fatal with a log line, and then only fmi2FreeInstance works.
//! Needs the test-only feature: `cargo test --features fault-injection --test fault`.
#![cfg(feature = "fault-injection")]

mod support;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use particle_drag_fmu::model::instance::INJECTED_FAULT_STEP;
use support::{ERROR, Fmu, OK, Var, messages};

#[test]
fn a_panic_becomes_fatal_and_leaves_only_free() {
    let fmu = Fmu::new("fault");
    fmu.initialise();
    assert_eq!(fmu.step(0.0, 0.01), OK);
    assert_eq!(fmu.step(0.01, INJECTED_FAULT_STEP), fmi2Status_fmi2Fatal);
    let log = messages("fault");
    assert!(
        log.iter().any(|m| m.contains("fmi2DoStep") && m.contains("panic") && m.contains("injected fault")),
        "{log:?}"
    );
    // After fmi2Fatal every call but fmi2FreeInstance is refused, reset included.
    assert_eq!(fmu.step(0.01, 0.01), ERROR);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, ERROR);
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &Var::PositionX.vr(), 1, &mut v) }, ERROR);
    // Drop frees the instance: that must still work.
}
