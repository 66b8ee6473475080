//! FMU state, serialization, reset and input derivatives, through the C ABI in-process.

mod support;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use support::{ERROR, Fmu, OK, Var, messages};

#[test]
fn a_state_taken_mid_run_replays_the_same_future_bit_for_bit() {
    let fmu = Fmu::new("state");
    fmu.initialise();
    fmu.run(0.0, 20);
    let state = fmu.get_state();
    let first = fmu.run(0.2, 30);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    let again = fmu.run(0.2, 30);
    assert_eq!(first, again);
    let mut s = state;
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, OK);
    assert!(s.is_null());
}

#[test]
fn serialized_bytes_restore_the_same_future_in_a_fresh_instance() {
    let fmu = Fmu::new("state");
    fmu.initialise();
    fmu.run(0.0, 20);
    let bytes = fmu.serialize(fmu.get_state());
    let first = fmu.run(0.2, 30);

    let fresh = Fmu::new("state-fresh");
    let state = fresh.deserialize(&bytes).expect("valid bytes deserialize");
    assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, state) }, OK);
    assert_eq!(fresh.run(0.2, 30), first);
}

#[test]
fn truncated_corrupted_or_foreign_bytes_are_refused_and_change_nothing() {
    let fmu = Fmu::new("state");
    fmu.initialise();
    fmu.run(0.0, 5);
    let bytes = fmu.serialize(fmu.get_state());
    let outputs =
        |f: &Fmu| [Var::PositionX, Var::PositionZ, Var::VelocityX, Var::VelocityZ].map(|v| f.get(v).to_bits());
    let mut cases: Vec<Vec<u8>> = vec![bytes[..bytes.len() / 2].to_vec(), Vec::new(), b"not a state at all".to_vec()];
    let mut flipped = bytes.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x5a;
    cases.push(flipped);
    for bad in &cases {
        let other = Fmu::new("state-other");
        other.initialise();
        other.run(0.0, 3);
        let before = outputs(&other);
        assert_eq!(other.deserialize(bad), Err(ERROR));
        // The values did not change, and (as FMI 2.0 allows after fmi2Error) a good state
        // restores the instance.
        assert_eq!(outputs(&other), before);
        let good = other.deserialize(&bytes).expect("good bytes after bad ones");
        assert_eq!(unsafe { fmi2SetFMUstate(other.c, good) }, OK);
        assert_eq!(other.step(0.05, 0.01), OK);
    }
}

#[test]
fn an_unknown_or_freed_state_handle_is_an_error_not_a_crash() {
    let fmu = Fmu::new("state");
    fmu.initialise();
    let foreign = 0xdead_beef_usize as fmi2FMUstate;
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, foreign) }, ERROR);
    let fmu = Fmu::new("state");
    fmu.initialise();
    let mut s = fmu.get_state();
    let kept = s;
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, kept) }, ERROR);
}

#[test]
fn reset_then_the_same_inputs_is_bit_identical_to_a_fresh_instance() {
    let fresh = Fmu::new("state-fresh");
    fresh.initialise();
    let want = fresh.run(0.0, 40);

    let reused = Fmu::new("state-reused");
    reused.initialise();
    reused.run(0.0, 17);
    assert_eq!(unsafe { fmi2Reset(reused.c) }, OK);
    reused.initialise();
    assert_eq!(reused.run(0.0, 40), want);
}

/// Reference for a linearly varying fluid velocity: classic RK4 with 20 000 steps over `t_end`
/// on dv/dt = −k(|v − u_f(t)|)(v − u_f(t))/m + g(1 − ρf/ρp), written here
/// independently of the FMU's exponential integrator.
fn rk4_reference(radius: f64, v0: [f64; 3], u0: f64, du: f64, t_end: f64) -> [f64; 3] {
    let (rho_p, rho_f, mu, g) = (2650.0, 1.2, 1.8e-5, -9.80665);
    let m = rho_p * 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
    let accel = |t: f64, v: [f64; 3]| {
        let w = [v[0] - (u0 + du * t), v[1], v[2]];
        let speed = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let re = rho_f * speed * 2.0 * radius / mu;
        let k = 6.0 * std::f64::consts::PI * mu * radius * (1.0 + 0.15 * re.powf(0.687));
        [-k * w[0] / m, -k * w[1] / m, -k * w[2] / m + g * (1.0 - rho_f / rho_p)]
    };
    let n = 20_000;
    let h = t_end / n as f64;
    let mut v = v0;
    for i in 0..n {
        let t = i as f64 * h;
        let add = |a: [f64; 3], b: [f64; 3], s: f64| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
        let k1 = accel(t, v);
        let k2 = accel(t + h / 2.0, add(v, k1, h / 2.0));
        let k3 = accel(t + h / 2.0, add(v, k2, h / 2.0));
        let k4 = accel(t + h, add(v, k3, h));
        for j in 0..3 {
            v[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    v
}

#[test]
fn input_derivatives_make_the_fluid_velocity_vary_linearly_over_a_step() {
    let fmu = Fmu::new("state-input-derivatives");
    fmu.initialise();
    // u_f,x(t) = 0.5 + 4·t over one 0.1 s step, given as value + derivative at t = 0.
    assert_eq!(fmu.set(Var::FluidVelocityX, 0.5), OK);
    let vr = Var::FluidVelocityX.vr();
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &1, &4.0) }, OK);
    assert_eq!(fmu.step(0.0, 0.1), OK);
    let want = rk4_reference(80e-6, [2.0, 0.0, 1.0], 0.5, 4.0, 0.1);
    let got = [fmu.get(Var::VelocityX), fmu.get(Var::VelocityY), fmu.get(Var::VelocityZ)];
    for j in 0..3 {
        assert!((got[j] - want[j]).abs() <= 1e-8 * 2.0, "component {j}: {} vs {}", got[j], want[j]);
    }
    // The FMU reports the input as it extrapolated it to the end of the step.
    assert!((fmu.get(Var::FluidVelocityX) - 0.9).abs() < 1e-15);
    // Second and higher derivatives are refused, with a message that says so.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &2, &1.0) }, ERROR);
    let log = messages("state-input-derivatives");
    assert!(log.iter().any(|m| m.contains("only first derivatives")), "{log:?}");
}

#[test]
fn an_input_derivative_of_an_output_is_refused() {
    // A fresh instance: after the fmi2Error above every further call would be refused for the
    // Error state alone, which would prove nothing about outputs.
    let fmu = Fmu::new("state-output-derivative");
    fmu.initialise();
    let vr = Var::PositionX.vr();
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &1, &1.0) }, ERROR);
    let log = messages("state-output-derivative");
    assert!(log.iter().any(|m| m.contains("particle.position.x is not an input")), "{log:?}");
}

#[test]
fn output_derivatives_are_the_time_derivatives_of_the_outputs() {
    let fmu = Fmu::new("state");
    fmu.initialise();
    fmu.run(0.0, 3);
    let vrs = [Var::PositionX.vr(), Var::VelocityZ.vr(), Var::Reynolds.vr()];
    let orders = [1, 1, 1];
    let mut d = [0.0; 3];
    assert_eq!(unsafe { fmi2GetRealOutputDerivatives(fmu.c, vrs.as_ptr(), 3, orders.as_ptr(), d.as_mut_ptr()) }, OK);
    assert_eq!(d[0], fmu.get(Var::VelocityX));
    // Compare with a forward difference of the FMU's own trajectory from t = 0.03 s over
    // dt = 1e-5 s: its error is about dt/2 times the second derivative, well inside 1e-3.
    let t = 0.03;
    let probe = |dt: f64| {
        let s = fmu.get_state();
        assert_eq!(fmu.step(t, dt), OK);
        let values = (fmu.get(Var::VelocityZ), fmu.get(Var::Reynolds));
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, OK);
        values
    };
    let dt = 1e-5;
    let (vz1, re1) = probe(dt);
    let (vz0, re0) = (fmu.get(Var::VelocityZ), fmu.get(Var::Reynolds));
    assert!(((vz1 - vz0) / dt - d[1]).abs() < 1e-3 * d[1].abs().max(1.0), "{} vs {}", (vz1 - vz0) / dt, d[1]);
    assert!(((re1 - re0) / dt - d[2]).abs() < 1e-3 * d[2].abs().max(1e-3), "{} vs {}", (re1 - re0) / dt, d[2]);
}
