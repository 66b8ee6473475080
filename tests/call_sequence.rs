//! The packaged FMU's life cycle as a master drives it: calls out of order, bad experiment
//! setups, communication points and step sizes that are refused, the stop time, and reset. Every
//! refusal is an fmi2Error after which the instance refuses to step until fmi2Reset brings it
//! back to a run bit-identical to a fresh instance's.

mod common;
#[path = "support/packaged.rs"]
mod packaged;

use common::*;
use packaged::*;

#[test]
fn do_step_before_initialization_is_an_error() {
    let fmu = Fmu::load();
    let mut inst = fmu.instance("early");
    assert_error(inst.do_step(0.0, H, true), "do_step right after instantiation");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "do_step before initialization");

    // In Initialization Mode it is refused as well.
    let mut inst = fmu.instance("early2");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert_error(inst.do_step(0.0, H, true), "do_step in Initialization Mode");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "do_step in Initialization Mode");
}

#[test]
fn get_real_before_enter_initialization_mode_is_an_error() {
    let fmu = Fmu::load();
    let mut inst = fmu.instance("early-get");
    inst.setup_experiment(None, 0.0, None).unwrap();
    let mut v = [0.0; 3];
    assert_error(inst.get_real(&fmu.vr3("particle.velocity"), &mut v), "get_real in Instantiated");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "get_real before initialization");
}

#[test]
fn exit_initialization_mode_twice_is_an_error() {
    let fmu = Fmu::load();
    let mut inst = fmu.instance("exit-twice");
    fmu.init(&mut inst, &Run::default()).unwrap();
    assert_error(inst.exit_initialization_mode(), "second exit_initialization_mode");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "exit_initialization_mode twice");
}

#[test]
fn other_out_of_order_calls_are_errors() {
    let fmu = Fmu::load();
    type Call = fn(&Fmu, &mut InstanceCS) -> Result<(), Fmi2Error>;
    let cases: [(&str, Call); 5] = [
        ("enter_initialization_mode twice", |_, i| {
            i.setup_experiment(None, 0.0, None)?;
            i.enter_initialization_mode()?;
            i.enter_initialization_mode().map(drop)
        }),
        ("setup_experiment in Initialization Mode", |_, i| {
            i.setup_experiment(None, 0.0, None)?;
            i.enter_initialization_mode()?;
            i.setup_experiment(None, 0.0, None).map(drop)
        }),
        ("exit_initialization_mode before enter", |_, i| {
            i.setup_experiment(None, 0.0, None)?;
            i.exit_initialization_mode().map(drop)
        }),
        ("terminate before initialization", |_, i| i.terminate().map(drop)),
        ("do_step after terminate", |f, i| {
            f.init(i, &Run::default())?;
            i.do_step(0.0, H, true)?;
            i.terminate()?;
            i.do_step(H, H, true).map(drop)
        }),
    ];
    for (what, call) in cases {
        let mut inst = fmu.instance(what);
        assert_error(call(&fmu, &mut inst), what);
        assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, what);
    }
}

#[test]
fn setting_a_fixed_parameter_after_initialization_is_an_error() {
    let fmu = Fmu::load();
    for (name, value) in
        [("particle.radius", Real(1e-3)), ("particle.initial_velocity.x", Real(1.0)), ("gravity.enabled", Bool(true))]
    {
        let mut inst = fmu.instance("late-param");
        let run = Run::default();
        fmu.init(&mut inst, &run).unwrap();
        inst.do_step(0.0, H, true).unwrap();
        assert_error(fmu.set(&mut inst, &[(name, value)]), &format!("set {name} in StepComplete"));
        // The refused value did not change the parameter.
        if let Real(_) = value {
            let mut got = [f64::NAN];
            inst.get_real(&[fmu.vr(name)], &mut got).unwrap();
            assert_eq!(got[0].to_bits(), fmu.start_real(name).to_bits(), "{name} changed although refused");
        } else {
            let mut got = [7];
            inst.get_boolean(&[fmu.vr(name)], &mut got).unwrap();
            assert_eq!(got[0], 0, "{name} changed although refused");
        }
        assert_refuses_steps_then_recovers(&fmu, &mut inst, H, &format!("set {name} after initialization"));
    }
    // Inputs, on the other hand, may change between steps.
    let mut inst = fmu.instance("late-input");
    fmu.init(&mut inst, &Run::default()).unwrap();
    inst.do_step(0.0, H, true).unwrap();
    inst.set_real(&[fmu.vr("fluid.velocity.x"), fmu.vr("fluid.density")], &[1.0, 1.1]).unwrap();
    inst.do_step(H, H, true).unwrap();
    let mut v = [0.0];
    inst.get_real(&[fmu.vr("particle.velocity.x")], &mut v).unwrap();
    assert!(v[0] > 0.0, "the particle did not follow the fluid after the input changed: v.x = {}", v[0]);
}

#[test]
fn bad_experiment_setups_are_refused() {
    let fmu = Fmu::load();
    let cases: [(&str, Option<f64>, f64, Option<f64>); 6] = [
        ("stopTime before startTime", None, 1.0, Some(0.5)),
        ("NaN startTime", None, f64::NAN, None),
        ("infinite startTime", None, f64::INFINITY, None),
        ("NaN stopTime", None, 0.0, Some(f64::NAN)),
        ("zero tolerance", Some(0.0), 0.0, None),
        ("negative tolerance", Some(-1e-6), 0.0, None),
    ];
    for (what, tol, start, stop) in cases {
        let mut inst = fmu.instance("bad-setup");
        assert_error(inst.setup_experiment(tol, start, stop), what);
        assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, what);
    }
}

#[test]
fn non_positive_step_sizes_are_errors() {
    let fmu = Fmu::load();
    for h in [0.0, -0.0, -H, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut inst = fmu.instance("bad-h");
        fmu.init(&mut inst, &Run::default().initial_velocity([1.0, 0.0, 0.0])).unwrap();
        inst.do_step(0.0, H, true).unwrap();
        let before = fmu.sample(&mut inst, H);
        assert_error(inst.do_step(H, h, true), &format!("do_step with h = {h}"));
        // The state did not move.
        assert_eq!(fmu.sample(&mut inst, H).bits(), before.bits(), "h = {h} changed the state");
        assert_refuses_steps_then_recovers(&fmu, &mut inst, H, &format!("h = {h}"));
    }
}

#[test]
fn a_communication_point_that_is_not_the_current_time_is_an_error() {
    let fmu = Fmu::load();
    for (label, t) in [("behind", 0.0), ("ahead", 2.0 * H), ("half a step ahead", 1.5 * H), ("NaN", f64::NAN)] {
        let mut inst = fmu.instance("bad-t");
        fmu.init(&mut inst, &Run::default()).unwrap();
        inst.do_step(0.0, H, true).unwrap();
        assert_error(inst.do_step(t, H, true), &format!("do_step from t = {t} ({label}) when the FMU is at {H}"));
        assert_refuses_steps_then_recovers(&fmu, &mut inst, H, &format!("communication point {label}"));
    }
    // With a start time other than 0, the first point is the start time.
    let mut inst = fmu.instance("bad-t0");
    fmu.init(&mut inst, &Run { start: 5.0, ..Run::default() }).unwrap();
    assert_error(inst.do_step(0.0, H, true), "do_step from 0 when the start time is 5");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 5.0, "communication point 0 with start time 5");
}

#[test]
fn stepping_past_a_defined_stop_time_is_an_error() {
    let fmu = Fmu::load();
    let run = Run { stop: Some(0.05), ..Run::default() };
    // Five 10 ms steps reach stopTime = 50 ms; a sixth goes past it.
    let mut inst = fmu.instance("stop");
    fmu.init(&mut inst, &run).unwrap();
    let mut t = 0.0;
    for _ in 0..5 {
        inst.do_step(t, H, true).unwrap_or_else(|e| panic!("step from {t} up to stopTime: {e:?}"));
        t += H;
    }
    assert_error(inst.do_step(t, H, true), "do_step past stopTime");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, t, "do_step past stopTime");

    // One step landing exactly on stopTime is fine; one step beyond is not.
    let mut inst = fmu.instance("stop");
    fmu.init(&mut inst, &run).unwrap();
    inst.do_step(0.0, 0.05, true).expect("a step ending on stopTime");
    let mut inst = fmu.instance("stop");
    fmu.init(&mut inst, &run).unwrap();
    assert_error(inst.do_step(0.0, 0.06, true), "one step past stopTime");
    assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, "one step past stopTime");

    // Without a defined stop time the default experiment's stopTime (1 s) is no limit.
    let mut inst = fmu.instance("no-stop");
    fmu.init(&mut inst, &Run::default()).unwrap();
    inst.do_step(0.0, 5.0, true).expect("no stopTime was defined");
}

#[test]
fn reset_then_rerun_is_bit_identical_to_a_fresh_instance() {
    let fmu = Fmu::load();
    let run = Run::of(&Case::sand_in_air(60e-6))
        .initial_velocity([2.0, -1.0, 0.5])
        .initial_position([0.0, 0.0, 1.0])
        .gravity([0.0, 0.0, -G0])
        .vec_input("fluid.velocity", [0.5, 0.0, 0.0]);
    let steps = variable_steps(0.8, 0.001, 0.02, 5);
    let fresh = fmu.simulate_fresh(&run, &steps);

    let mut inst = fmu.instance("reused");
    // A first, different run: other parameters, a master tolerance, another start time, inputs
    // changed between steps and the solver's step-size memory warmed up.
    let other = Run {
        tolerance: Some(1e-6),
        start: 3.0,
        stop: Some(10.0),
        ..Run::of(&Case::glass_in_water(0.3e-3)).initial_velocity([0.0, 0.0, 1.0]).gravity([0.0, -G0, 0.0])
    }
    .param("buoyancy.enabled", Bool(true))
    .param("solver.tolerance", Real(1e-5));
    fmu.init(&mut inst, &other).unwrap();
    let mut t = 3.0;
    for i in 0..40 {
        inst.set_real(&[fmu.vr("fluid.velocity.x")], &[0.01 * i as f64]).unwrap();
        inst.do_step(t, 0.05, true).unwrap();
        t += 0.05;
    }
    let before_terminate = fmu.sample(&mut inst, t);
    inst.terminate().unwrap();
    // After fmi2Terminate the final values can still be read.
    assert_eq!(fmu.sample(&mut inst, t).bits(), before_terminate.bits());
    inst.reset().unwrap();

    let after_reset = fmu.simulate(&mut inst, &run, &steps);
    assert_eq!(bits(&after_reset), bits(&fresh), "a run after reset differs from a fresh instance");
    // Reset again straight from StepComplete (without terminate), and re-run.
    inst.reset().unwrap();
    let again = fmu.simulate(&mut inst, &run, &steps);
    assert_eq!(bits(&again), bits(&fresh), "a second run after reset differs from a fresh instance");
    inst.terminate().unwrap();
    // After reset every variable is back at its start value.
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for name in
        ["particle.radius", "particle.density", "fluid.velocity.x", "particle.initial_velocity.x", "solver.tolerance"]
    {
        let mut value = [f64::NAN];
        inst.get_real(&[fmu.vr(name)], &mut value).unwrap();
        assert_eq!(value[0].to_bits(), fmu.start_real(name).to_bits(), "{name} after reset");
    }
    let mut flags = [7];
    inst.get_boolean(&[fmu.vr("gravity.enabled")], &mut flags).unwrap();
    assert_eq!(flags[0], 0, "gravity.enabled after reset");
}
