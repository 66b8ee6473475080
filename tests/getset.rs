//! Getting and setting values: refused parameter and input values (through the packaged FMU),
//! outputs that cannot be set, unknown value references, and NULL arrays (through the C ABI
//! in-process).

mod common;
#[path = "support/packaged.rs"]
mod packaged;
mod support;

use std::ptr::{null, null_mut};

use fmi_sys::fmi2::*;
use packaged::*;
use particle_drag_fmu::fmi2::*;
use support::{Master, error, ok};

// ---------------------------------------------------------------------------------------------
// Through the packaged FMU.

#[test]
fn bad_parameter_values_are_refused() {
    let fmu = Fmu::load();
    let bad: &[(&str, f64)] = &[
        ("particle.radius", 0.0),
        ("particle.radius", -0.0),
        ("particle.radius", -50e-6),
        ("particle.radius", f64::NAN),
        ("particle.radius", f64::INFINITY),
        ("particle.density", 0.0),
        ("particle.density", -2650.0),
        ("particle.density", f64::NAN),
        ("particle.initial_position.x", f64::NAN),
        ("particle.initial_velocity.z", f64::NEG_INFINITY),
        ("gravity.y", f64::NAN),
        ("gravity.z", f64::INFINITY),
        ("solver.tolerance", 0.0),
        ("solver.tolerance", -1e-9),
        ("solver.tolerance", f64::NAN),
    ];
    for &(name, value) in bad {
        // Before and in Initialization Mode.
        for in_init_mode in [false, true] {
            let mut inst = fmu.instance("bad-param");
            inst.setup_experiment(None, 0.0, None).unwrap();
            if in_init_mode {
                inst.enter_initialization_mode().unwrap();
            }
            let what = format!("{name} = {value} (initialization mode: {in_init_mode})");
            assert_set_real_refused_then_recovers(&fmu, &mut inst, name, value, 0.0, &what);
        }
    }
}

#[test]
fn bad_input_values_are_refused() {
    let fmu = Fmu::load();
    let bad: &[(&str, f64)] = &[
        ("fluid.density", 0.0),
        ("fluid.density", -1.2),
        ("fluid.density", f64::INFINITY),
        ("fluid.viscosity", 0.0),
        ("fluid.viscosity", -1.8e-5),
        ("fluid.viscosity", f64::NAN),
        ("fluid.velocity.x", f64::NAN),
        ("fluid.velocity.y", f64::INFINITY),
        ("fluid.velocity.z", f64::NEG_INFINITY),
    ];
    for &(name, value) in bad {
        for stage in ["Instantiated", "InitializationMode", "StepComplete"] {
            let mut inst = fmu.instance("bad-input");
            let what = format!("{name} = {value} in {stage}");
            let mut t = 0.0;
            inst.setup_experiment(None, 0.0, None).unwrap();
            match stage {
                "Instantiated" => {}
                "InitializationMode" => inst.enter_initialization_mode().map(drop).unwrap(),
                _ => {
                    inst.enter_initialization_mode().unwrap();
                    inst.exit_initialization_mode().unwrap();
                    inst.do_step(0.0, H, true).unwrap();
                    t = H;
                }
            }
            assert_set_real_refused_then_recovers(&fmu, &mut inst, name, value, t, &what);
        }
    }
}

#[test]
fn a_refused_set_changes_none_of_its_values() {
    let fmu = Fmu::load();
    let names = ["fluid.density", "particle.radius", "particle.density"];
    let vrs = names.map(|n| fmu.vr(n));
    let mut inst = fmu.instance("all-or-none");
    inst.setup_experiment(None, 0.0, None).unwrap();
    assert_error(inst.set_real(&vrs, &[2.0, 1e-3, -1.0]), "set with one bad value of three");
    let mut got = [f64::NAN; 3];
    inst.get_real(&vrs, &mut got).unwrap();
    for (name, got) in names.iter().zip(got) {
        assert_eq!(got.to_bits(), fmu.start_real(name).to_bits(), "{name} was changed by a refused fmi2SetReal");
    }
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "a partly bad fmi2SetReal");
}

#[test]
fn setting_an_output_is_an_error() {
    let fmu = Fmu::load();
    // Before initialization.
    let mut inst = fmu.instance("set-output");
    inst.setup_experiment(None, 0.0, None).unwrap();
    assert_error(inst.set_real(&[fmu.vr("particle.velocity.x")], &[1.0]), "set particle.velocity.x in Instantiated");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "set an output before initialization");
    // After initialization, Real and Integer outputs.
    for name in ["particle.position.z", "particle.drag_force.y", "particle.reynolds"] {
        let mut inst = fmu.instance("set-output");
        fmu.init(&mut inst, &Run::default()).unwrap();
        assert_error(inst.set_real(&[fmu.vr(name)], &[1.0]), &format!("set {name}"));
        let mut got = [f64::NAN];
        inst.get_real(&[fmu.vr(name)], &mut got).unwrap();
        assert_eq!(got[0], 0.0, "{name} changed although the set was refused");
        assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, &format!("set {name}"));
    }
    let mut inst = fmu.instance("set-output");
    fmu.init(&mut inst, &Run::default()).unwrap();
    assert_error(inst.set_integer(&[fmu.steps_vr], &[3]), "set solver.steps");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "set solver.steps");
}

#[test]
fn unknown_value_references_are_errors() {
    let fmu = Fmu::load();
    let unknown = fmu.unknown_vr();
    type Call = fn(&mut InstanceCS, u32) -> Result<(), Fmi2Error>;
    let calls: [(&str, Call); 6] = [
        ("get_real", |i, vr| i.get_real(&[vr], &mut [0.0]).map(drop)),
        ("set_real", |i, vr| i.set_real(&[vr], &[0.0]).map(drop)),
        ("get_integer", |i, vr| i.get_integer(&[vr], &mut [0]).map(drop)),
        ("set_integer", |i, vr| i.set_integer(&[vr], &[0]).map(drop)),
        ("get_boolean", |i, vr| i.get_boolean(&[vr], &mut [0]).map(drop)),
        ("set_boolean", |i, vr| i.set_boolean(&[vr], &[0]).map(drop)),
    ];
    for (what, call) in calls {
        for vr in [unknown, unknown + 1000, u32::MAX] {
            let mut inst = fmu.instance("unknown-vr");
            fmu.init(&mut inst, &Run::default()).unwrap();
            assert_error(call(&mut inst, vr), &format!("{what}(vr = {vr})"));
            assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, &format!("{what} of unknown vr {vr}"));
        }
    }
    // A known value reference of the wrong type is no better.
    let mut inst = fmu.instance("wrong-type");
    fmu.init(&mut inst, &Run::default()).unwrap();
    assert_error(inst.get_integer(&[fmu.vr("particle.velocity.x")], &mut [0]), "get_integer of a Real");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "get_integer of a Real");
    let mut inst = fmu.instance("wrong-type");
    inst.setup_experiment(None, 0.0, None).unwrap();
    assert_error(inst.set_real(&[fmu.vr("gravity.enabled")], &[1.0]), "set_real of a Boolean");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "set_real of a Boolean");
}

// ---------------------------------------------------------------------------------------------
// Through the C ABI in-process.

#[test]
fn null_arrays_with_nvr_above_zero_are_errors() {
    let m = Master::new();
    let real = m.vr("particle.velocity.x");
    let int = m.vr("solver.steps");
    let flag = m.vr("gravity.enabled");
    let radius = m.vr("particle.radius");
    type Get = unsafe fn(fmi2Component, *const fmi2ValueReference, bool) -> fmi2Status;
    // Getters in StepComplete; `null_vr` picks which array is NULL (the other is valid).
    let getters: [(&str, fmi2ValueReference, Get); 4] = [
        ("fmi2GetReal", real, |c, vr, null_vr| unsafe {
            let mut v = [0.0; 2];
            fmi2GetReal(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
        ("fmi2GetInteger", int, |c, vr, null_vr| unsafe {
            let mut v = [0; 2];
            fmi2GetInteger(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
        ("fmi2GetBoolean", flag, |c, vr, null_vr| unsafe {
            let mut v = [0; 2];
            fmi2GetBoolean(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
        ("fmi2GetString", real, |c, vr, null_vr| unsafe {
            let mut v = [null(); 2];
            fmi2GetString(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
    ];
    for (what, vr, call) in getters {
        let vrs = [vr, vr];
        for null_vr in [true, false] {
            let i = m.initialized(c"null-get");
            let which = if null_vr { "vr" } else { "value" };
            error(unsafe { call(i.c, vrs.as_ptr(), null_vr) }, &format!("{what} with NULL {which}[] and nvr = 2"));
            m.assert_recovers(&i, &format!("{what} with NULL {which}[]"));
        }
        // Both NULL.
        let i = m.initialized(c"null-get");
        let status = unsafe {
            match what {
                "fmi2GetReal" => fmi2GetReal(i.c, null(), 1, null_mut()),
                "fmi2GetInteger" => fmi2GetInteger(i.c, null(), 1, null_mut()),
                "fmi2GetBoolean" => fmi2GetBoolean(i.c, null(), 1, null_mut()),
                _ => fmi2GetString(i.c, null(), 1, null_mut()),
            }
        };
        error(status, &format!("{what} with both arrays NULL"));
        m.assert_recovers(&i, &format!("{what} with both arrays NULL"));
    }
    // The same getters with valid arrays are fine (so the errors above are the NULLs').
    let i = m.initialized(c"valid-get");
    unsafe {
        let (mut r, mut n, mut b) = ([0.0; 2], [0; 2], [0; 2]);
        ok(fmi2GetReal(i.c, [real, real].as_ptr(), 2, r.as_mut_ptr()), "fmi2GetReal");
        ok(fmi2GetInteger(i.c, [int, int].as_ptr(), 2, n.as_mut_ptr()), "fmi2GetInteger");
        ok(fmi2GetBoolean(i.c, [flag, flag].as_ptr(), 2, b.as_mut_ptr()), "fmi2GetBoolean");
    }

    // Setters, before initialization (when parameters may be set).
    type Set = unsafe fn(fmi2Component, *const fmi2ValueReference, bool) -> fmi2Status;
    let setters: [(&str, fmi2ValueReference, Set); 4] = [
        ("fmi2SetReal", radius, |c, vr, null_vr| unsafe {
            let v = [1e-4; 2];
            fmi2SetReal(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
        ("fmi2SetInteger", int, |c, vr, null_vr| unsafe {
            let v = [1; 2];
            fmi2SetInteger(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
        ("fmi2SetBoolean", flag, |c, vr, null_vr| unsafe {
            let v = [1; 2];
            fmi2SetBoolean(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
        ("fmi2SetString", radius, |c, vr, null_vr| unsafe {
            let v = [c"x".as_ptr(); 2];
            fmi2SetString(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
    ];
    for (what, vr, call) in setters {
        let vrs = [vr, vr];
        for null_vr in [true, false] {
            let i = m.instantiate(c"null-set", false);
            let which = if null_vr { "vr" } else { "value" };
            error(unsafe { call(i.c, vrs.as_ptr(), null_vr) }, &format!("{what} with NULL {which}[] and nvr = 2"));
            m.assert_recovers(&i, &format!("{what} with NULL {which}[]"));
        }
    }
    let i = m.instantiate(c"valid-set", false);
    unsafe {
        ok(fmi2SetReal(i.c, [radius, radius].as_ptr(), 2, [1e-4, 1e-4].as_ptr()), "fmi2SetReal");
        ok(fmi2SetBoolean(i.c, [flag, flag].as_ptr(), 2, [1, 0].as_ptr()), "fmi2SetBoolean");
    }
}

#[test]
fn nvr_zero_with_null_arrays_is_ok() {
    let m = Master::new();
    for stage in ["Instantiated", "StepComplete"] {
        let i = if stage == "Instantiated" { m.instantiate(c"zero", false) } else { m.initialized(c"zero") };
        unsafe {
            ok(fmi2SetReal(i.c, null(), 0, null()), &format!("fmi2SetReal nvr = 0 in {stage}"));
            ok(fmi2SetInteger(i.c, null(), 0, null()), &format!("fmi2SetInteger nvr = 0 in {stage}"));
            ok(fmi2SetBoolean(i.c, null(), 0, null()), &format!("fmi2SetBoolean nvr = 0 in {stage}"));
            ok(fmi2SetString(i.c, null(), 0, null()), &format!("fmi2SetString nvr = 0 in {stage}"));
            if stage == "StepComplete" {
                ok(fmi2GetReal(i.c, null(), 0, null_mut()), "fmi2GetReal nvr = 0");
                ok(fmi2GetInteger(i.c, null(), 0, null_mut()), "fmi2GetInteger nvr = 0");
                ok(fmi2GetBoolean(i.c, null(), 0, null_mut()), "fmi2GetBoolean nvr = 0");
                ok(fmi2GetString(i.c, null(), 0, null_mut()), "fmi2GetString nvr = 0");
                // Nothing went wrong: stepping goes on.
                ok(fmi2DoStep(i.c, 0.0, 0.01, 1), "fmi2DoStep after the empty calls");
            } else {
                ok(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), "setup after the empty calls");
            }
        }
    }
}
