//! Log categories through the C ABI: fmi2SetDebugLogging per category, the solver's
//! statistics, and messages that reach the master intact.

mod support;

use std::ffi::CString;

use particle_drag_fmu::fmi2::*;
use support::{ERROR, Fmu, OK, Var, messages};

fn set_logging(fmu: &Fmu, on: bool, categories: &[&str]) -> u32 {
    let names: Vec<CString> = categories.iter().map(|c| CString::new(*c).unwrap()).collect();
    let ptrs: Vec<*const std::ffi::c_char> = names.iter().map(|c| c.as_ptr()).collect();
    unsafe { fmi2SetDebugLogging(fmu.c, on as i32, ptrs.len(), ptrs.as_ptr()) }
}

#[test]
fn debug_categories_are_off_until_switched_on_one_by_one() {
    let fmu = Fmu::new("log-solver");
    fmu.initialise();
    assert_eq!(fmu.step(0.0, 0.01), OK);
    assert!(messages("log-solver").is_empty(), "{:?}", messages("log-solver"));

    assert_eq!(set_logging(&fmu, true, &["logSolver"]), OK);
    assert_eq!(fmu.step(0.01, 0.01), OK);
    let log = messages("log-solver");
    assert_eq!(log.len(), 1, "{log:?}");
    assert!(log[0].contains("accepted") && log[0].contains("rejected"), "{log:?}");

    assert_eq!(set_logging(&fmu, true, &["logCalls"]), OK);
    assert_eq!(set_logging(&fmu, false, &["logSolver"]), OK);
    assert_eq!(fmu.step(0.02, 0.01), OK);
    let log = messages("log-solver");
    assert!(log.iter().skip(1).any(|m| m.contains("fmi2DoStep")), "{log:?}");
    assert!(!log.iter().skip(1).any(|m| m.contains("accepted")), "{log:?}");
}

#[test]
fn solver_log_reports_rejections_after_an_input_jump() {
    let fmu = Fmu::new("log-reject");
    fmu.initialise();
    assert_eq!(set_logging(&fmu, true, &["logSolver"]), OK);
    for i in 0..10 {
        assert_eq!(fmu.step(i as f64 * 0.1, 0.1), OK);
    }
    // A sudden 30 m/s gust: the step size the controller carried over is far too long.
    assert_eq!(fmu.set(Var::FluidVelocityX, 30.0), OK);
    assert_eq!(fmu.step(1.0, 0.1), OK);
    let last = messages("log-reject").pop().unwrap();
    let rejected: u64 = last.split(" rejected").next().unwrap().rsplit(' ').next().unwrap().parse().unwrap();
    assert!(rejected > 0, "{last}");
}

#[test]
fn unknown_category_is_an_error_naming_it() {
    let fmu = Fmu::new("log-unknown");
    assert_eq!(set_logging(&fmu, true, &["logEverything%s%n"]), ERROR);
    let log = messages("log-unknown");
    // The name arrives verbatim: the message is passed as an argument to "%s", not as format.
    assert!(log.iter().any(|m| m.contains("logEverything%s%n") && m.contains("logSolver")), "{log:?}");
}

#[test]
fn error_messages_name_the_function_the_variable_and_the_value() {
    let fmu = Fmu::new("log-error");
    assert_eq!(fmu.set(Var::ParticleRadius, -2e-6), ERROR);
    let log = messages("log-error");
    assert!(
        log.iter().any(|m| m.contains("fmi2SetReal") && m.contains("particle.radius") && m.contains("-2e-6")),
        "{log:?}"
    );
}

#[test]
fn log_calls_writes_every_call_with_its_arguments_and_what_a_getter_returned() {
    let fmu = Fmu::new("log-calls");
    // The call that switches logCalls on is not logged (it was off then); the next one is.
    assert_eq!(set_logging(&fmu, true, &["logCalls"]), OK);
    assert_eq!(set_logging(&fmu, true, &["logCalls"]), OK);
    assert_eq!(fmu.set(Var::ParticleRadius, 2.5e-5), OK);
    fmu.initialise();
    assert_eq!(fmu.step(0.0, 0.01), OK);
    let z = fmu.get(Var::PositionZ);
    let log = messages("log-calls");
    let has = |line: &str| log.iter().any(|m| m == line);
    assert!(has("fmi2SetDebugLogging(loggingOn = true, categories = [\"logCalls\"])"), "{log:?}");
    assert!(has("fmi2SetReal(particle.radius = 2.5e-5)"), "{log:?}");
    assert!(has("fmi2SetBoolean(gravity.enabled = true)"), "{log:?}");
    assert!(has("fmi2SetupExperiment(tolerance = undefined, startTime = 0 s, stopTime = undefined)"), "{log:?}");
    assert!(has("fmi2ExitInitializationMode()"), "{log:?}");
    assert!(
        has("fmi2DoStep(currentCommunicationPoint = 0 s, communicationStepSize = 0.01 s, \
             noSetFMUStatePriorToCurrentPoint = false)"),
        "{log:?}"
    );
    assert!(has("fmi2GetReal(particle.position.z)"), "{log:?}");
    // The value handed back is written exactly: it parses to the same bits.
    let returned = log
        .iter()
        .find_map(|m| m.strip_prefix("fmi2GetReal returned particle.position.z = "))
        .unwrap_or_else(|| panic!("no returned value in {log:?}"));
    assert_eq!(returned.parse::<f64>().unwrap().to_bits(), z.to_bits(), "{returned}");
    // Arguments of a refused call are logged as well, NULL arrays included.
    assert_eq!(unsafe { fmi2GetReal(fmu.c, std::ptr::null(), 2, std::ptr::null_mut()) }, ERROR);
    assert!(messages("log-calls").iter().any(|m| m == "fmi2GetReal(vr = NULL)"), "{:?}", messages("log-calls"));
}
