//! What the FMU says it is and can do: version and types platform, the functions the model
//! description declares unsupported (refused), and the status queries.

mod common;
#[path = "support/packaged.rs"]
mod packaged;
mod support;

use std::ffi::CStr;
use std::ptr::{null, null_mut};

use fmi_sys::fmi2::*;
use packaged::*;
use particle_drag_fmu::fmi2::*;
use support::{Master, discard, error, ok};

#[test]
fn version_and_types_platform() {
    let version = unsafe { CStr::from_ptr(fmi2GetVersion()) };
    let platform = unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) };
    assert_eq!(version.to_str().unwrap(), "2.0");
    assert_eq!(platform.to_str().unwrap(), "default");
    // The same as the standard header's macros.
    assert_eq!(version.to_bytes_with_nul(), fmi2Version);
    assert_eq!(platform.to_bytes_with_nul(), fmi2TypesPlatform);
    // Static strings: stable across calls and instances.
    let m = Master::new();
    let _i = m.instantiate(c"v", false);
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }, version);
}

#[test]
fn unsupported_functions_are_errors() {
    let m = Master::new();
    let cs = m.md.co_simulation.as_ref().expect("a CoSimulation interface");
    let real = m.vr("particle.velocity.x");
    let input = m.vr("fluid.velocity.x");
    // What the model description declares unsupported must be refused. (Capabilities the
    // description declares are not this test's business.)
    let no_state = !cs.can_get_and_set_fmu_state.unwrap_or(false);
    let no_serialize = !cs.can_serialize_fmu_state.unwrap_or(false);
    let no_directional = !cs.provides_directional_derivative.unwrap_or(false);
    let no_input_derivatives = !cs.can_interpolate_inputs.unwrap_or(false);
    let no_output_derivatives = cs.max_output_derivative_order.unwrap_or(0) == 0;
    let synchronous = !cs.can_run_asynchronuously.unwrap_or(false);
    type Call = unsafe fn(fmi2Component, fmi2ValueReference, fmi2ValueReference) -> fmi2Status;
    let calls: [(&str, bool, Call); 10] = [
        ("fmi2GetFMUstate", no_state, |c, _, _| unsafe {
            let mut s: fmi2FMUstate = null_mut();
            fmi2GetFMUstate(c, &mut s)
        }),
        ("fmi2SetFMUstate", no_state, |c, _, _| unsafe { fmi2SetFMUstate(c, null_mut()) }),
        ("fmi2FreeFMUstate", no_state, |c, _, _| unsafe {
            let mut s: fmi2FMUstate = null_mut();
            fmi2FreeFMUstate(c, &mut s)
        }),
        ("fmi2SerializedFMUstateSize", no_serialize, |c, _, _| unsafe {
            let mut size = 0;
            fmi2SerializedFMUstateSize(c, null_mut(), &mut size)
        }),
        ("fmi2SerializeFMUstate", no_serialize, |c, _, _| unsafe {
            let mut buf = [0 as fmi2Byte; 64];
            fmi2SerializeFMUstate(c, null_mut(), buf.as_mut_ptr(), buf.len())
        }),
        ("fmi2DeSerializeFMUstate", no_serialize, |c, _, _| unsafe {
            let buf = [0 as fmi2Byte; 64];
            let mut s: fmi2FMUstate = null_mut();
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), buf.len(), &mut s)
        }),
        ("fmi2GetDirectionalDerivative", no_directional, |c, out, inp| unsafe {
            let (dv, mut du) = (1.0, 0.0);
            fmi2GetDirectionalDerivative(c, &out, 1, &inp, 1, &dv, &mut du)
        }),
        ("fmi2SetRealInputDerivatives", no_input_derivatives, |c, _, inp| unsafe {
            let (order, value) = (1, 0.5);
            fmi2SetRealInputDerivatives(c, &inp, 1, &order, &value)
        }),
        ("fmi2GetRealOutputDerivatives", no_output_derivatives, |c, out, _| unsafe {
            let (order, mut value) = (1, 0.0);
            fmi2GetRealOutputDerivatives(c, &out, 1, &order, &mut value)
        }),
        // Without asynchronous stepping there is never a step in progress to cancel.
        ("fmi2CancelStep", synchronous, |c, _, _| unsafe { fmi2CancelStep(c) }),
    ];
    let mut skipped = Vec::new();
    for (what, unsupported, call) in calls {
        if !unsupported {
            skipped.push(what);
            continue;
        }
        let i = m.initialized(c"unsupported");
        unsafe { ok(fmi2DoStep(i.c, 0.0, 0.01, 1), "a first step") };
        m.clear();
        error(unsafe { call(i.c, real, input) }, what);
        assert!(m.records().iter().any(|r| r.status == fmi2Status_fmi2Error), "{what}: refused without a log message");
        m.assert_recovers(&i, what);
    }
    if !skipped.is_empty() {
        eprintln!("declared supported by modelDescription.xml, not checked here: {skipped:?}");
    }
}

#[test]
fn status_queries() {
    let m = Master::new();
    let i = m.initialized(c"status");
    let mut t = 0.0;
    for _ in 0..3 {
        unsafe { ok(fmi2DoStep(i.c, t, 0.01, 1), "step") };
        t += 0.01;
    }
    unsafe {
        // fmi2DoStep never returns fmi2Pending, so there is no asynchronous status to give.
        let mut st: fmi2Status = 99;
        discard(fmi2GetStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut st), "fmi2GetStatus(fmi2DoStepStatus)");
        discard(fmi2GetStatus(i.c, fmi2StatusKind_fmi2PendingStatus, &mut st), "fmi2GetStatus(fmi2PendingStatus)");
        let mut s: fmi2String = null();
        discard(fmi2GetStringStatus(i.c, fmi2StatusKind_fmi2PendingStatus, &mut s), "fmi2GetStringStatus");
        let mut n = 0;
        discard(fmi2GetIntegerStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut n), "fmi2GetIntegerStatus");
        // Kinds asked of the wrong type.
        let mut r = f64::NAN;
        discard(fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2Terminated, &mut r), "fmi2GetRealStatus(fmi2Terminated)");
        let mut b = 7;
        discard(
            fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut b),
            "fmi2GetBooleanStatus(fmi2LastSuccessfulTime)",
        );

        // The kinds that are available.
        ok(
            fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r),
            "fmi2GetRealStatus(fmi2LastSuccessfulTime)",
        );
        assert_eq!(r.to_bits(), t.to_bits(), "fmi2LastSuccessfulTime");
        b = 7;
        ok(fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2Terminated, &mut b), "fmi2GetBooleanStatus(fmi2Terminated)");
        assert_eq!(b, fmi2False as fmi2Boolean, "fmi2Terminated");

        // fmi2Discard from a status query is not an error: the run goes on.
        ok(fmi2DoStep(i.c, t, 0.01, 1), "step after the status queries");
        t += 0.01;
        ok(fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r), "fmi2GetRealStatus");
        assert_eq!(r.to_bits(), t.to_bits());

        // A NULL value pointer is an error (and does not crash).
        error(fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()), "fmi2GetRealStatus(NULL)");
    }
    let i = m.initialized(c"status-null");
    unsafe {
        error(fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2Terminated, null_mut()), "fmi2GetBooleanStatus(NULL)")
    };
    let i = m.initialized(c"status-null");
    unsafe { error(fmi2GetStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, null_mut()), "fmi2GetStatus(NULL)") };
    m.assert_recovers(&i, "fmi2GetStatus(NULL)");
}

#[test]
fn status_queries_report_the_last_successful_time() {
    let fmu = Fmu::load();
    let start = 2.5;
    let mut inst = fmu.instance("status");
    fmu.init(&mut inst, &Run { start, ..Run::default().initial_velocity([1.0, 0.0, 0.0]) }).unwrap();
    assert_eq!(inst.last_successful_time().unwrap(), start, "before the first step");
    assert!(!inst.terminated().unwrap());
    let mut t = start;
    for (i, &h) in variable_steps(0.37, 0.001, 0.02, 1).iter().chain(&fixed_steps(H, 37)).enumerate() {
        inst.do_step(t, h, true).unwrap();
        t += h;
        assert_eq!(inst.last_successful_time().unwrap().to_bits(), t.to_bits(), "after step {i}");
        assert!(!inst.terminated().unwrap(), "fmi2Terminated after step {i}");
    }
    let mut x = [0.0];
    inst.get_real(&[fmu.vr("particle.position.x")], &mut x).unwrap();
    assert!(x[0] > 0.0, "the particle did not move: x = {}", x[0]);
}
