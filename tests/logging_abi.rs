//! fmi2SetDebugLogging and the messages a master's logger receives, through the C ABI in-process:
//! every declared category can be switched, unknown ones are refused by name, debug messages
//! follow the switches and loggingOn, and errors are logged whatever the switches.

mod support;

use std::ffi::{CStr, CString};
use std::ptr::null;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use support::{Fmu, Master, error, ok};

#[test]
fn set_debug_logging_checks_categories() {
    let m = Master::new();
    let declared = m.categories();
    assert!(!declared.is_empty(), "the model description declares no LogCategories");
    let set = |i: &Fmu, on: bool, names: &[&CStr]| {
        let ptrs: Vec<fmi2String> = names.iter().map(|n| n.as_ptr()).collect();
        unsafe {
            fmi2SetDebugLogging(
                i.c,
                on as fmi2Boolean,
                ptrs.len(),
                if ptrs.is_empty() { null() } else { ptrs.as_ptr() },
            )
        }
    };
    let owned: Vec<CString> = declared.iter().map(|n| CString::new(n.as_str()).unwrap()).collect();
    let all: Vec<&CStr> = owned.iter().map(CString::as_c_str).collect();

    // Unknown names are refused, also next to known ones and with printf conversions in them.
    for names in [vec![c"logNothing"], vec![all[0], c"logNothing"], vec![c"%s%s%s%n%n"], vec![c""]] {
        let i = m.instantiate(c"log", false);
        m.clear();
        error(set(&i, true, &names), &format!("fmi2SetDebugLogging({names:?})"));
        if !names[names.len() - 1].is_empty() {
            let last = names[names.len() - 1].to_str().unwrap();
            assert!(
                m.records().iter().any(|r| r.status == fmi2Status_fmi2Error && r.message.contains(last)),
                "no error message naming {last:?}: {:?}",
                m.records()
            );
        }
        unsafe { ok(fmi2Reset(i.c), "reset after a refused fmi2SetDebugLogging") };
    }
    // NULL array or a NULL name.
    let i = m.instantiate(c"log", false);
    error(unsafe { fmi2SetDebugLogging(i.c, 1, 2, null()) }, "fmi2SetDebugLogging with NULL categories and n = 2");
    let i = m.instantiate(c"log", false);
    let with_null = [all[0].as_ptr(), null()];
    error(unsafe { fmi2SetDebugLogging(i.c, 1, 2, with_null.as_ptr()) }, "fmi2SetDebugLogging with a NULL name");

    // Every declared category, one at a time, all together and none (= all), on and off.
    let i = m.instantiate(c"log", false);
    for on in [true, false] {
        for name in &all {
            ok(set(&i, on, &[name]), &format!("fmi2SetDebugLogging({on}, {name:?})"));
        }
        ok(set(&i, on, &all), &format!("fmi2SetDebugLogging({on}, all declared)"));
        ok(set(&i, on, &[]), &format!("fmi2SetDebugLogging({on}, none)"));
    }
    // And in every other state.
    let i = m.initialized(c"log");
    ok(set(&i, true, &all), "fmi2SetDebugLogging in StepComplete");
}

#[test]
fn debug_logging_switches_call_messages() {
    let m = Master::new();
    let calls_of =
        |name: &str| -> usize { m.records().iter().filter(|r| r.category == "logCalls" && r.instance == name).count() };
    let step = |i: &Fmu, t: f64| unsafe { ok(fmi2DoStep(i.c, t, 0.01, 1), "fmi2DoStep") };

    // loggingOn = false: no debug messages.
    let quiet = m.initialized(c"quiet");
    m.clear();
    step(&quiet, 0.0);
    assert_eq!(calls_of("quiet"), 0, "debug messages with loggingOn = false: {:?}", m.records());
    // Switched on by category.
    unsafe { ok(fmi2SetDebugLogging(quiet.c, 1, 1, [c"logCalls".as_ptr()].as_ptr()), "on") };
    step(&quiet, 0.01);
    assert!(calls_of("quiet") >= 1, "no logCalls message after switching it on: {:?}", m.records());
    // And off again.
    unsafe { ok(fmi2SetDebugLogging(quiet.c, 0, 1, [c"logCalls".as_ptr()].as_ptr()), "off") };
    m.clear();
    step(&quiet, 0.02);
    assert_eq!(calls_of("quiet"), 0, "logCalls messages after switching it off: {:?}", m.records());

    // loggingOn = true at instantiation: debug messages from the start, under the instance's
    // own name.
    let loud = m.instantiate(c"loud", true);
    unsafe {
        ok(fmi2SetupExperiment(loud.c, 0, 0.0, 0.0, 0, 0.0), "setup");
        ok(fmi2EnterInitializationMode(loud.c), "enter");
        ok(fmi2ExitInitializationMode(loud.c), "exit");
    }
    m.clear();
    step(&loud, 0.0);
    assert!(calls_of("loud") >= 1, "no logCalls message with loggingOn = true: {:?}", m.records());
    assert_eq!(calls_of("quiet"), 0);
    // Errors are logged whatever the debug settings, under the instance's name.
    m.clear();
    error(unsafe { fmi2DoStep(quiet.c, 99.0, 0.01, 1) }, "step from a wrong time");
    let records = m.records();
    assert!(
        records
            .iter()
            .any(|r| r.status == fmi2Status_fmi2Error && r.instance == "quiet" && r.category == "logStatusError"),
        "fmi2Error without a logStatusError message: {records:?}"
    );
}
