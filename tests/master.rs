//! The packaged FMU driven as a co-simulation master drives it: through the `fmi` crate, from
//! `target/fmu/ParticleDrag.fmu` (or `$PARTICLE_DRAG_FMU`), with value references looked up by
//! name in the FMU's own `modelDescription.xml`.
//!
//! Every expected number is derived independently in `common` (closed forms, a bisection, a
//! quadrature); nothing is copied from the FMU's output.

mod common;

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Barrier;

use common::*;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::fmi2::{Fmi2Error, import::Fmi2Import};
use fmi::traits::FmiImport;

/// Communication step of most tests [s] (the FMU's default experiment step as well).
const H: f64 = 0.01;

// ---------------------------------------------------------------------------------------------
// The master.

/// Names of the Real outputs a sample reads, in [`Sample`] order.
const REAL_OUTPUTS: [&str; 10] = [
    "particle.position.x",
    "particle.position.y",
    "particle.position.z",
    "particle.velocity.x",
    "particle.velocity.y",
    "particle.velocity.z",
    "particle.drag_force.x",
    "particle.drag_force.y",
    "particle.drag_force.z",
    "particle.reynolds",
];

fn fmu_path() -> PathBuf {
    match std::env::var_os("PARTICLE_DRAG_FMU") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/ParticleDrag.fmu"),
    }
}

/// The imported FMU and its variables by name.
struct Fmu {
    import: Fmi2Import,
    by_name: HashMap<String, (u32, ScalarVariableElement)>,
    outputs: Vec<u32>,
    steps_vr: u32,
}

impl Fmu {
    fn load() -> Fmu {
        let path = fmu_path();
        assert!(
            path.is_file(),
            "{} does not exist: run `cargo xtask package` first (or set PARTICLE_DRAG_FMU)",
            path.display()
        );
        let import: Fmi2Import =
            fmi::import::from_path(&path).unwrap_or_else(|e| panic!("cannot import {}: {e}", path.display()));
        let md = import.model_description();
        assert_eq!(md.fmi_version, "2.0");
        assert!(md.co_simulation.is_some(), "the FMU declares no CoSimulation interface");
        let by_name: HashMap<_, _> = md
            .model_variables
            .variables
            .iter()
            .map(|v| (v.name.clone(), (v.value_reference, v.elem.clone())))
            .collect();
        assert_eq!(by_name.len(), md.model_variables.variables.len(), "variable names are not unique");
        let mut fmu = Fmu { import, by_name, outputs: Vec::new(), steps_vr: 0 };
        fmu.outputs = REAL_OUTPUTS.iter().map(|n| fmu.vr(n)).collect();
        fmu.steps_vr = fmu.vr("solver.steps");
        fmu
    }

    fn vr(&self, name: &str) -> u32 {
        self.by_name.get(name).unwrap_or_else(|| panic!("modelDescription.xml has no variable {name:?}")).0
    }

    fn vr3(&self, stem: &str) -> [u32; 3] {
        ["x", "y", "z"].map(|c| self.vr(&format!("{stem}.{c}")))
    }

    /// The start value of a Real variable, as the model description declares it.
    fn start_real(&self, name: &str) -> f64 {
        match &self.by_name[name].1 {
            ScalarVariableElement::Real(r) => r.start.unwrap_or_else(|| panic!("{name} has no start value")),
            other => panic!("{name} is not a Real: {other:?}"),
        }
    }

    /// A value reference no variable has.
    fn unknown_vr(&self) -> u32 {
        self.by_name.values().map(|(vr, _)| *vr).max().unwrap() + 1
    }

    fn instance(&self, name: &str) -> InstanceCS {
        self.import.instantiate_cs(name, false, false).unwrap_or_else(|e| panic!("instantiate_cs({name}): {e}"))
    }

    fn set(&self, inst: &mut InstanceCS, values: &[(&str, Value)]) -> Result<(), Fmi2Error> {
        for (name, value) in values {
            match *value {
                Value::Real(x) => inst.set_real(&[self.vr(name)], &[x])?,
                Value::Bool(b) => inst.set_boolean(&[self.vr(name)], &[b as i32])?,
            };
        }
        Ok(())
    }

    /// setupExperiment, parameters, enterInitializationMode, inputs, exitInitializationMode.
    fn init(&self, inst: &mut InstanceCS, run: &Run) -> Result<(), Fmi2Error> {
        inst.setup_experiment(run.tolerance, run.start, run.stop)?;
        self.set(inst, &run.params)?;
        inst.enter_initialization_mode()?;
        self.set(inst, &run.inputs)?;
        inst.exit_initialization_mode()?;
        Ok(())
    }

    fn sample(&self, inst: &mut InstanceCS, t: f64) -> Sample {
        let mut r = [0.0; 10];
        inst.get_real(&self.outputs, &mut r).expect("get_real of the outputs");
        let mut steps = [0];
        inst.get_integer(&[self.steps_vr], &mut steps).expect("get_integer(solver.steps)");
        Sample { t, x: [r[0], r[1], r[2]], v: [r[3], r[4], r[5]], f: [r[6], r[7], r[8]], re: r[9], steps: steps[0] }
    }

    /// Initializes `inst` for `run`, then steps it by each of `steps`; returns the sample after
    /// initialization followed by one per step.
    fn simulate(&self, inst: &mut InstanceCS, run: &Run, steps: &[f64]) -> Vec<Sample> {
        self.init(inst, run).expect("initialization");
        let mut t = run.start;
        let mut out = vec![self.sample(inst, t)];
        for (i, &h) in steps.iter().enumerate() {
            inst.do_step(t, h, true).unwrap_or_else(|e| panic!("do_step #{i} from t = {t} by {h}: {e}"));
            t += h;
            out.push(self.sample(inst, t));
        }
        out
    }

    /// [`Fmu::simulate`] on a fresh instance, freed afterwards.
    fn simulate_fresh(&self, run: &Run, steps: &[f64]) -> Vec<Sample> {
        let mut inst = self.instance("fresh");
        self.simulate(&mut inst, run, steps)
    }
}

#[derive(Clone, Copy, Debug)]
enum Value {
    Real(f64),
    Bool(bool),
}
use Value::{Bool, Real};

/// What a master sets up for one run.
#[derive(Clone, Debug, Default)]
struct Run {
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
    /// Set after fmi2SetupExperiment, before fmi2EnterInitializationMode.
    params: Vec<(&'static str, Value)>,
    /// Set in Initialization Mode.
    inputs: Vec<(&'static str, Value)>,
}

impl Run {
    /// A run with the particle and fluid of `case`.
    fn of(case: &Case) -> Run {
        Run {
            params: vec![("particle.radius", Real(case.radius)), ("particle.density", Real(case.particle_density))],
            inputs: vec![("fluid.density", Real(case.fluid_density)), ("fluid.viscosity", Real(case.viscosity))],
            ..Run::default()
        }
    }

    fn param(mut self, name: &'static str, value: Value) -> Run {
        self.params.push((name, value));
        self
    }

    fn input(mut self, name: &'static str, value: Value) -> Run {
        self.inputs.push((name, value));
        self
    }

    fn vec_param(self, stem: &str, v: [f64; 3]) -> Run {
        let names = vec3_names(stem);
        self.param(names[0], Real(v[0])).param(names[1], Real(v[1])).param(names[2], Real(v[2]))
    }

    fn vec_input(self, stem: &str, v: [f64; 3]) -> Run {
        let names = vec3_names(stem);
        self.input(names[0], Real(v[0])).input(names[1], Real(v[1])).input(names[2], Real(v[2]))
    }

    fn initial_velocity(self, v: [f64; 3]) -> Run {
        self.vec_param("particle.initial_velocity", v)
    }

    fn initial_position(self, x: [f64; 3]) -> Run {
        self.vec_param("particle.initial_position", x)
    }

    fn gravity(self, g: [f64; 3]) -> Run {
        self.param("gravity.enabled", Bool(true)).vec_param("gravity", g)
    }
}

/// The three component names of a vector variable (leaked: a handful per test run).
fn vec3_names(stem: &str) -> [&'static str; 3] {
    ["x", "y", "z"].map(|c| &*Box::leak(format!("{stem}.{c}").into_boxed_str()))
}

/// The outputs at one communication point.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Sample {
    t: f64,
    x: [f64; 3],
    v: [f64; 3],
    f: [f64; 3],
    re: f64,
    steps: i32,
}

impl Sample {
    /// Every value as its bit pattern, for bit-for-bit comparisons (0.0 ≠ −0.0, NaN = NaN).
    fn bits(&self) -> Vec<u64> {
        let mut b = vec![self.t.to_bits()];
        b.extend(self.x.iter().chain(&self.v).chain(&self.f).map(|c| c.to_bits()));
        b.push(self.re.to_bits());
        b.push(self.steps as u64);
        b
    }
}

fn bits(samples: &[Sample]) -> Vec<Vec<u64>> {
    samples.iter().map(Sample::bits).collect()
}

fn fixed_steps(h: f64, n: usize) -> Vec<f64> {
    vec![h; n]
}

/// Deterministic pseudo-random communication steps in [h_min, h_max] that end exactly on
/// `total` (the last step takes what remains).
fn variable_steps(total: f64, h_min: f64, h_max: f64, seed: u64) -> Vec<f64> {
    let mut state = seed;
    let mut next = || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut t, mut steps) = (0.0, Vec::new());
    loop {
        let h = h_min + (h_max - h_min) * next();
        if t + h >= total - h_min {
            steps.push(total - t);
            return steps;
        }
        steps.push(h);
        t += h;
    }
}

fn assert_error<T: std::fmt::Debug>(result: Result<T, Fmi2Error>, what: &str) {
    match result {
        Err(Fmi2Error::Error) => {}
        other => panic!("{what}: expected Err(Fmi2Error::Error), got {other:?}"),
    }
}

/// The reference run used to check that an instance works again after reset.
fn recovery_run() -> Run {
    Run::of(&Case::sand_in_air(40e-6)).initial_velocity([1.0, -2.0, 0.5]).gravity([0.0, 0.0, -G0])
}

/// After an fmi2Error: fmi2DoStep is refused, getters still answer, fmi2Reset brings the
/// instance back and a normal run gives exactly what a fresh instance gives.
fn assert_refuses_steps_then_recovers(fmu: &Fmu, inst: &mut InstanceCS, t: f64, what: &str) {
    assert_error(inst.do_step(t, H, true), &format!("{what}, then fmi2DoStep"));
    let mut x = [0.0; 3];
    inst.get_real(&fmu.vr3("particle.position"), &mut x)
        .unwrap_or_else(|e| panic!("{what}: fmi2GetReal must still be allowed after fmi2Error, got {e:?}"));
    inst.reset().unwrap_or_else(|e| panic!("{what}: fmi2Reset after fmi2Error failed: {e:?}"));
    let steps = fixed_steps(H, 50);
    let again = fmu.simulate(inst, &recovery_run(), &steps);
    let fresh = fmu.simulate_fresh(&recovery_run(), &steps);
    assert_eq!(bits(&again), bits(&fresh), "{what}: the run after reset differs from a fresh instance");
    inst.terminate().expect("terminate after the recovered run");
}

// ---------------------------------------------------------------------------------------------
// Physics.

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

// ---------------------------------------------------------------------------------------------
// Call sequence.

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

// ---------------------------------------------------------------------------------------------
// Values.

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
            assert_error(inst.set_real(&[fmu.vr(name)], &[value]), &what);
            let mut got = [f64::NAN];
            inst.get_real(&[fmu.vr(name)], &mut got).unwrap();
            assert_eq!(
                got[0].to_bits(),
                fmu.start_real(name).to_bits(),
                "{what}: the value was stored although refused"
            );
            assert_refuses_steps_then_recovers(&fmu, &mut inst, 0.0, &what);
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
            assert_error(inst.set_real(&[fmu.vr(name)], &[value]), &what);
            let mut got = [f64::NAN];
            inst.get_real(&[fmu.vr(name)], &mut got).unwrap();
            assert_eq!(
                got[0].to_bits(),
                fmu.start_real(name).to_bits(),
                "{what}: the value was stored although refused"
            );
            assert_refuses_steps_then_recovers(&fmu, &mut inst, t, &what);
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

// ---------------------------------------------------------------------------------------------
// Instances.

/// Eight different runs: sizes, densities, fluids, gravity and initial velocities all differ.
fn eight_runs() -> Vec<Run> {
    (0..8)
        .map(|i| {
            let f = i as f64;
            let case =
                if i % 2 == 0 { Case::sand_in_air(20e-6 * (f + 1.0)) } else { Case::glass_in_water(50e-6 * (f + 1.0)) };
            let mut run = Run::of(&case)
                .initial_velocity([0.1 * f, -0.2 * f + 0.3, 1.0 - 0.1 * f])
                .initial_position([f, 0.0, -f]);
            if i % 3 != 0 {
                run = run.gravity([0.1 * f, 0.0, -G0]);
            }
            if i % 4 == 1 {
                run = run.param("buoyancy.enabled", Bool(true));
            }
            run
        })
        .collect()
}

#[test]
fn two_instances_do_not_share_state() {
    let fmu = Fmu::load();
    let runs = eight_runs();
    let (ra, rb) = (&runs[0], &runs[5]);
    let n = 200;
    let alone_a = fmu.simulate_fresh(ra, &fixed_steps(H, n));
    let alone_b = fmu.simulate_fresh(rb, &fixed_steps(H, n));
    assert_ne!(bits(&alone_a), bits(&alone_b));

    // Both alive at once, stepped alternately, with B created and initialized in the middle of
    // A's initialization.
    let mut a = fmu.instance("A");
    a.setup_experiment(None, 0.0, None).unwrap();
    fmu.set(&mut a, &ra.params).unwrap();
    let mut b = fmu.instance("B");
    a.enter_initialization_mode().unwrap();
    fmu.init(&mut b, rb).unwrap();
    fmu.set(&mut a, &ra.inputs).unwrap();
    a.exit_initialization_mode().unwrap();
    let (mut sa, mut sb) = (vec![fmu.sample(&mut a, 0.0)], vec![fmu.sample(&mut b, 0.0)]);
    let mut t = 0.0;
    for _ in 0..n {
        a.do_step(t, H, true).unwrap();
        b.do_step(t, H, true).unwrap();
        t += H;
        sa.push(fmu.sample(&mut a, t));
        sb.push(fmu.sample(&mut b, t));
    }
    assert_eq!(bits(&sa), bits(&alone_a), "instance A was disturbed by instance B");
    assert_eq!(bits(&sb), bits(&alone_b), "instance B was disturbed by instance A");

    // An error in one does not touch the other; freeing one leaves the other running.
    assert_error(b.do_step(0.0, -1.0, true), "bad step on B");
    drop(b);
    a.reset().unwrap();
    let again = fmu.simulate(&mut a, ra, &fixed_steps(H, n));
    assert_eq!(bits(&again), bits(&alone_a));
}

#[test]
fn eight_instances_on_eight_threads_match_each_alone() {
    let fmu = Fmu::load();
    let runs = eight_runs();
    let steps = variable_steps(2.0, 0.001, 0.02, 99);
    let alone: Vec<_> = runs.iter().map(|r| fmu.simulate_fresh(r, &steps)).collect();
    for i in 0..alone.len() {
        for j in 0..i {
            assert_ne!(bits(&alone[i]), bits(&alone[j]), "runs {i} and {j} are not different");
        }
    }
    for round in 0..3 {
        let barrier = Barrier::new(runs.len());
        let together: Vec<Vec<Sample>> = std::thread::scope(|s| {
            let handles: Vec<_> = runs
                .iter()
                .enumerate()
                .map(|(i, run)| {
                    let (fmu, barrier, steps) = (&fmu, &barrier, &steps);
                    s.spawn(move || {
                        let mut inst = fmu.instance(&format!("thread-{i}"));
                        fmu.init(&mut inst, run).unwrap();
                        barrier.wait();
                        let mut t = 0.0;
                        let mut out = vec![fmu.sample(&mut inst, t)];
                        for &h in steps {
                            inst.do_step(t, h, true).unwrap();
                            t += h;
                            out.push(fmu.sample(&mut inst, t));
                        }
                        out
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().expect("a stepping thread panicked")).collect()
        });
        for (i, (t, a)) in together.iter().zip(&alone).enumerate() {
            assert_eq!(bits(t), bits(a), "round {round}: thread {i} differs from the same run alone");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Status.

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
