//! The packaged FMU against the physics: closed forms for rest, relaxation, the Stokes regime and
//! a shot into still fluid, terminal velocities from a bisection, and variable against fixed
//! communication steps.
//!
//! Every expected number is derived independently in `common` (closed forms, a bisection, a
//! quadrature); nothing is copied from the FMU's output.

mod common;
#[path = "support/packaged.rs"]
mod packaged;

use common::*;
use packaged::*;

#[test]
fn rest_in_still_fluid_stays_exactly_at_rest() {
    let fmu = Fmu::load();
    let x0 = [0.5, -1.5, 2.0];
    let cases = [
        ("defaults", Run::default().initial_position(x0)),
        ("buoyancy without gravity", Run::default().initial_position(x0).param("buoyancy.enabled", Bool(true))),
        (
            "neutrally buoyant under gravity",
            Run::of(&Case { radius: 1e-3, particle_density: 1000.0, fluid_density: 1000.0, viscosity: 1e-3 })
                .initial_position(x0)
                .gravity([0.3, -2.0, -G0])
                .param("buoyancy.enabled", Bool(true)),
        ),
    ];
    for (what, run) in cases {
        let samples = fmu.simulate_fresh(&run, &fixed_steps(H, 1000));
        assert_eq!(samples.len(), 1001);
        for s in &samples {
            assert_eq!(s.x, x0, "{what}: position moved at t = {}", s.t);
            assert_eq!(s.v, [0.0; 3], "{what}: velocity at t = {}", s.t);
            assert_eq!(s.f, [0.0; 3], "{what}: drag force at t = {}", s.t);
            assert_eq!(s.re, 0.0, "{what}: Reynolds number at t = {}", s.t);
        }
    }
}

#[test]
fn particle_relaxes_to_a_uniform_fluid_velocity() {
    let fmu = Fmu::load();
    let case = Case::sand_in_air(50e-6);
    let u = [0.3, -0.2, 0.1];
    let x0 = [1.0, 2.0, 3.0];
    let run = Run::of(&case).initial_position(x0).vec_input("fluid.velocity", u);
    let n = 300;
    let samples = fmu.simulate_fresh(&run, &fixed_steps(H, n));
    let speed = norm(u);
    // The particle starts at rest: the slip w = v − u starts at −u and keeps that direction,
    // with |w| following the closed form (Galilean invariance of the drag law).
    let dir = scale(-1.0 / speed, u);
    let mut previous = f64::INFINITY;
    for s in &samples {
        let slip = sub(s.v, u);
        let expected = scale(case.slip_speed(speed, s.t), dir);
        assert!(norm(sub(slip, expected)) <= 1e-8 * speed, "t = {}: slip {slip:?}, closed form {expected:?}", s.t);
        let w = norm(slip);
        assert!(w <= previous + 1e-15 * speed, "t = {}: slip speed grew from {previous} to {w}", s.t);
        previous = w;
        // Displacement relative to the fluid: −û·s(t).
        let expected_x = add(add(x0, scale(s.t, u)), scale(case.slip_distance(speed, s.t), dir));
        let travelled = norm(sub(s.x, x0)).max(1e-300);
        assert!(
            norm(sub(s.x, expected_x)) <= 1e-8 * travelled.max(speed * H),
            "t = {}: position {:?}, expected {expected_x:?}",
            s.t,
            s.x
        );
    }
    let last = samples.last().unwrap();
    assert!(rel_err(last.v, u) <= 1e-12, "after {} s the velocity is {:?}, fluid {u:?}", last.t, last.v);
    assert!(last.re <= 1e-10, "Re = {} after relaxation", last.re);
    assert!(norm(last.f) <= 1e-12 * case.mass() * case.c() * speed, "drag {:?} after relaxation", last.f);
}

#[test]
fn stokes_regime_matches_the_closed_form() {
    let fmu = Fmu::load();
    // (case, initial slip, communication step, number of steps)
    let cases = [
        // A 2 µm grain (τ = 0.13 ms) in steps of τ/8.
        (Case::sand_in_air(2e-6), [3e-13, -4e-13, 1.2e-12], 0.0, 80usize),
        // The default 50 µm grain in the default 10 ms steps.
        (Case::sand_in_air(50e-6), [-2e-14, 1e-14, 2e-14], H, 150),
    ];
    for (case, w0, h, n) in cases {
        let h = if h == 0.0 { 1.0 / case.c() / 8.0 } else { h };
        let q0 = case.correction(norm(w0));
        // The brief's Stokes regime: the Schiller–Naumann correction is negligible.
        assert!(q0 < 1e-7, "not in the Stokes regime: 0.15·Re^0.687 = {q0:e}");
        let run = Run::of(&case).initial_velocity(w0);
        let samples = fmu.simulate_fresh(&run, &fixed_steps(h, n));
        let c = case.c();
        for s in &samples {
            // Stokes: v = w0·e^(−ct), x = w0·(1 − e^(−ct))/c. The true slip decays at a rate
            // between c and c·(1 + q0), so the Stokes form is exact up to c·q0·t, relatively.
            let allowed = 1e-8 + c * q0 * s.t;
            let v = scale((-c * s.t).exp(), w0);
            let x = scale(-(-c * s.t).exp_m1() / c, w0);
            assert!(rel_err(s.v, v) <= allowed, "r = {}: t = {:e}: v = {:?}, Stokes {v:?}", case.radius, s.t, s.v);
            if s.t > 0.0 {
                assert!(rel_err(s.x, x) <= allowed, "r = {}: t = {:e}: x = {:?}, Stokes {x:?}", case.radius, s.t, s.x);
            }
            let f = scale(-case.stokes_coefficient(), s.v);
            assert!(
                rel_err(s.f, f) <= 1e-12 + q0,
                "r = {}: drag {:?} vs Stokes {f:?} at the FMU's v",
                case.radius,
                s.f
            );
        }
    }
}

#[test]
fn shot_into_still_fluid_matches_the_closed_form() {
    let fmu = Fmu::load();
    let case = Case::sand_in_air(50e-6);
    let v0 = [3.0, 0.0, -4.0];
    let x0 = [0.1, -0.2, 0.3];
    let w0 = norm(v0);
    let dir = scale(1.0 / w0, v0);
    // Default tolerance: neither setupExperiment nor solver.tolerance is given.
    let run = Run::of(&case).initial_velocity(v0).initial_position(x0);

    // In Initialization Mode the calculated outputs follow the start values.
    let mut inst = fmu.instance("shot");
    inst.setup_experiment(None, 0.0, None).unwrap();
    fmu.set(&mut inst, &run.params).unwrap();
    inst.enter_initialization_mode().unwrap();
    fmu.set(&mut inst, &run.inputs).unwrap();
    let at_start = fmu.sample(&mut inst, 0.0);
    assert_eq!(at_start.x, x0);
    assert_eq!(at_start.v, v0);
    assert!(rel_err(at_start.f, case.drag_force(v0)) <= 1e-13, "initial drag {:?}", at_start.f);
    assert!(rel(at_start.re, case.reynolds(w0)) <= 1e-13, "initial Re {}", at_start.re);
    drop(inst);

    let samples = fmu.simulate_fresh(&run, &fixed_steps(H, 100));
    for s in &samples {
        let w = case.slip_speed(w0, s.t);
        let v = scale(w, dir);
        assert!(rel_err(s.v, v) <= 1e-8, "t = {}: v = {:?}, closed form {v:?} (rel {:e})", s.t, s.v, rel_err(s.v, v));
        let d = case.slip_distance(w0, s.t);
        let x = add(x0, scale(d, dir));
        assert!(norm(sub(s.x, x)) <= 1e-8 * d.max(w0 * H), "t = {}: x = {:?}, expected {x:?} (distance {d})", s.t, s.x);
        // The outputs at the FMU's velocity: Re relative error equals the velocity's, the
        // drag's is at most (1 + 0.687) times it.
        assert!(rel(s.re, case.reynolds(w)) <= 1e-8, "t = {}: Re = {}, expected {}", s.t, s.re, case.reynolds(w));
        let f = case.drag_force(v);
        assert!(rel_err(s.f, f) <= (1.0 + SN_P) * 1e-8, "t = {}: drag {:?}, expected {f:?}", s.t, s.f);
        if s.t > 0.0 {
            assert!(s.steps >= 1, "t = {}: solver.steps = {}", s.t, s.steps);
        }
    }
}

/// Runs `run` with gravity `g` (magnitude g_eff after buoyancy) long enough to reach the
/// terminal velocity, and compares with the bisection root.
fn check_terminal(fmu: &Fmu, what: &str, case: &Case, run: &Run, g: [f64; 3], g_eff: f64) {
    // Near terminal velocity perturbations decay at least at the Stokes rate c.
    let n = (40.0 / case.c() / H).ceil() as usize;
    let samples = fmu.simulate_fresh(run, &fixed_steps(H, n));
    let s = samples.last().unwrap();
    let vt = case.terminal_speed(g_eff);
    let v = scale(vt / norm(g), g);
    assert!(
        rel_err(s.v, v) <= 1e-9,
        "{what}: after {} s v = {:?}, terminal {v:?} (rel {:e})",
        s.t,
        s.v,
        rel_err(s.v, v)
    );
    // Force balance: the drag carries the net weight m·g_eff.
    let f = scale(-case.mass() * g_eff / norm(g), g);
    assert!(rel_err(s.f, f) <= (1.0 + SN_P) * 1e-9, "{what}: drag {:?}, net weight {f:?}", s.f);
    assert!(rel(s.re, case.reynolds(vt)) <= 1e-9, "{what}: Re = {}, expected {}", s.re, case.reynolds(vt));
}

#[test]
fn terminal_velocity_with_gravity() {
    let fmu = Fmu::load();
    // The FMU's own gravity vector (its start values), only switched on.
    let g = ["gravity.x", "gravity.y", "gravity.z"].map(|n| fmu.start_real(n));
    assert!(norm(g) > 0.0);
    let case = Case::sand_in_air(50e-6);
    let run = Run::of(&case).param("gravity.enabled", Bool(true));
    check_terminal(&fmu, "sand in air, default gravity", &case, &run, g, norm(g));

    // An oblique gravity vector and a larger grain (Re ≈ 30 at terminal speed).
    let case = Case::sand_in_air(150e-6);
    let g = [1.0, -2.0, -9.0];
    let run = Run::of(&case).gravity(g).initial_velocity([0.5, 0.5, 0.0]);
    check_terminal(&fmu, "sand in air, oblique gravity", &case, &run, g, norm(g));
}

#[test]
fn terminal_velocity_with_gravity_and_buoyancy() {
    let fmu = Fmu::load();
    for (what, case) in [
        ("glass bead in water", Case::glass_in_water(0.25e-3)),
        ("sand in air", Case::sand_in_air(80e-6)),
        (
            "barely heavier than water",
            Case { radius: 0.1e-3, particle_density: 1050.0, fluid_density: 1000.0, viscosity: 1e-3 },
        ),
    ] {
        let g = [0.0, 0.0, -G0];
        let run = Run::of(&case).gravity(g).param("buoyancy.enabled", Bool(true));
        check_terminal(&fmu, what, &case, &run, g, G0 * (1.0 - case.fluid_density / case.particle_density));
    }
    // Buoyant (ρp < ρf): the terminal velocity points up, against gravity.
    let case = Case { radius: 0.2e-3, particle_density: 900.0, fluid_density: 1000.0, viscosity: 1e-3 };
    let g = [0.0, 0.0, -G0];
    let run = Run::of(&case).gravity(g).param("buoyancy.enabled", Bool(true));
    let g_eff = G0 * (case.fluid_density / case.particle_density - 1.0);
    check_terminal(&fmu, "rising bubble-like sphere", &case, &run, [0.0, 0.0, G0], g_eff);
}

#[test]
fn variable_step_sizes_agree_with_fixed_ones() {
    let fmu = Fmu::load();
    let case = Case::sand_in_air(50e-6);
    let v0 = [3.0, 0.0, -4.0];
    let runs = [
        ("shot into still fluid", Run::of(&case).initial_velocity(v0)),
        (
            "settling with buoyancy",
            Run::of(&case).initial_velocity(v0).gravity([0.0, 1.0, -G0]).param("buoyancy.enabled", Bool(true)),
        ),
        ("in a moving fluid", Run::of(&case).initial_velocity(v0).vec_input("fluid.velocity", [-1.0, 2.0, 0.5])),
    ];
    for (what, run) in runs {
        let fixed = fmu.simulate_fresh(&run, &fixed_steps(H, 100));
        let fixed = fixed.last().unwrap();
        for (label, steps) in [
            ("random steps in [0.5 ms, 30 ms]", variable_steps(1.0, 0.0005, 0.03, 7)),
            ("random steps in [0.01 ms, 0.2 s]", variable_steps(1.0, 0.00001, 0.2, 11)),
            ("one step of 1 s", vec![1.0]),
            ("1 µs, then 0.999999 s", vec![1e-6, 1.0 - 1e-6]),
        ] {
            let var = fmu.simulate_fresh(&run, &steps);
            let var = var.last().unwrap();
            assert!((var.t - 1.0).abs() < 1e-12);
            // Each is within 1e-8 of the exact solution (the closed-form tests), so they agree to
            // 2e-8.
            assert!(
                norm(sub(var.v, fixed.v)) <= 2e-8 * norm(fixed.v),
                "{what}, {label}: v = {:?}, with 10 ms steps {:?}",
                var.v,
                fixed.v
            );
            assert!(
                norm(sub(var.x, fixed.x)) <= 2e-8 * norm(fixed.x),
                "{what}, {label}: x = {:?}, with 10 ms steps {:?}",
                var.x,
                fixed.x
            );
        }
    }
    // And against the closed form, for the first run.
    let w0 = norm(v0);
    let steps = variable_steps(1.0, 0.0005, 0.03, 3);
    let samples = fmu.simulate_fresh(&Run::of(&case).initial_velocity(v0), &steps);
    for s in &samples {
        let v = scale(case.slip_speed(w0, s.t) / w0, v0);
        assert!(rel_err(s.v, v) <= 1e-8, "variable steps, t = {}: v = {:?}, closed form {v:?}", s.t, s.v);
    }
}
