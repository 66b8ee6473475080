//! The packaged FMU driven as a co-simulation master drives it: through the `fmi` crate, from
//! `target/fmu/ParticleDrag.fmu` (or `$PARTICLE_DRAG_FMU`), with value references looked up by
//! name in the FMU's own `modelDescription.xml`.
//!
//! Needs `common` at the crate root: a test file declares `mod common;` and
//! `#[path = "support/packaged.rs"] mod packaged;`.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::PathBuf;

use crate::common::{Case, G0};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;

/// What the tests call on an instance.
pub use fmi::fmi2::Fmi2Error;
pub use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

/// Communication step of most tests [s] (the FMU's default experiment step as well).
pub const H: f64 = 0.01;

/// Names of the Real outputs a sample reads, in [`Sample`] order.
pub const REAL_OUTPUTS: [&str; 10] = [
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

pub fn fmu_path() -> PathBuf {
    match std::env::var_os("PARTICLE_DRAG_FMU") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/ParticleDrag.fmu"),
    }
}

/// The imported FMU and its variables by name.
pub struct Fmu {
    import: Fmi2Import,
    by_name: HashMap<String, (u32, ScalarVariableElement)>,
    outputs: Vec<u32>,
    pub steps_vr: u32,
}

impl Fmu {
    pub fn load() -> Fmu {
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

    pub fn vr(&self, name: &str) -> u32 {
        self.by_name.get(name).unwrap_or_else(|| panic!("modelDescription.xml has no variable {name:?}")).0
    }

    pub fn vr3(&self, stem: &str) -> [u32; 3] {
        ["x", "y", "z"].map(|c| self.vr(&format!("{stem}.{c}")))
    }

    /// The start value of a Real variable, as the model description declares it.
    pub fn start_real(&self, name: &str) -> f64 {
        match &self.by_name[name].1 {
            ScalarVariableElement::Real(r) => r.start.unwrap_or_else(|| panic!("{name} has no start value")),
            other => panic!("{name} is not a Real: {other:?}"),
        }
    }

    /// A value reference no variable has.
    pub fn unknown_vr(&self) -> u32 {
        self.by_name.values().map(|(vr, _)| *vr).max().unwrap() + 1
    }

    pub fn instance(&self, name: &str) -> InstanceCS {
        self.import.instantiate_cs(name, false, false).unwrap_or_else(|e| panic!("instantiate_cs({name}): {e}"))
    }

    pub fn set(&self, inst: &mut InstanceCS, values: &[(&str, Value)]) -> Result<(), Fmi2Error> {
        for (name, value) in values {
            match *value {
                Value::Real(x) => inst.set_real(&[self.vr(name)], &[x])?,
                Value::Bool(b) => inst.set_boolean(&[self.vr(name)], &[b as i32])?,
            };
        }
        Ok(())
    }

    /// setupExperiment, parameters, enterInitializationMode, inputs, exitInitializationMode.
    pub fn init(&self, inst: &mut InstanceCS, run: &Run) -> Result<(), Fmi2Error> {
        inst.setup_experiment(run.tolerance, run.start, run.stop)?;
        self.set(inst, &run.params)?;
        inst.enter_initialization_mode()?;
        self.set(inst, &run.inputs)?;
        inst.exit_initialization_mode()?;
        Ok(())
    }

    pub fn sample(&self, inst: &mut InstanceCS, t: f64) -> Sample {
        let mut r = [0.0; 10];
        inst.get_real(&self.outputs, &mut r).expect("get_real of the outputs");
        let mut steps = [0];
        inst.get_integer(&[self.steps_vr], &mut steps).expect("get_integer(solver.steps)");
        Sample { t, x: [r[0], r[1], r[2]], v: [r[3], r[4], r[5]], f: [r[6], r[7], r[8]], re: r[9], steps: steps[0] }
    }

    /// Initializes `inst` for `run`, then steps it by each of `steps`; returns the sample after
    /// initialization followed by one per step.
    pub fn simulate(&self, inst: &mut InstanceCS, run: &Run, steps: &[f64]) -> Vec<Sample> {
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
    pub fn simulate_fresh(&self, run: &Run, steps: &[f64]) -> Vec<Sample> {
        let mut inst = self.instance("fresh");
        self.simulate(&mut inst, run, steps)
    }
}

#[derive(Clone, Copy, Debug)]
pub enum Value {
    Real(f64),
    Bool(bool),
}
pub use Value::{Bool, Real};

/// What a master sets up for one run.
#[derive(Clone, Debug, Default)]
pub struct Run {
    pub tolerance: Option<f64>,
    pub start: f64,
    pub stop: Option<f64>,
    /// Set after fmi2SetupExperiment, before fmi2EnterInitializationMode.
    pub params: Vec<(&'static str, Value)>,
    /// Set in Initialization Mode.
    pub inputs: Vec<(&'static str, Value)>,
}

impl Run {
    /// A run with the particle and fluid of `case`.
    pub fn of(case: &Case) -> Run {
        Run {
            params: vec![("particle.radius", Real(case.radius)), ("particle.density", Real(case.particle_density))],
            inputs: vec![("fluid.density", Real(case.fluid_density)), ("fluid.viscosity", Real(case.viscosity))],
            ..Run::default()
        }
    }

    pub fn param(mut self, name: &'static str, value: Value) -> Run {
        self.params.push((name, value));
        self
    }

    pub fn input(mut self, name: &'static str, value: Value) -> Run {
        self.inputs.push((name, value));
        self
    }

    pub fn vec_param(self, stem: &str, v: [f64; 3]) -> Run {
        let names = vec3_names(stem);
        self.param(names[0], Real(v[0])).param(names[1], Real(v[1])).param(names[2], Real(v[2]))
    }

    pub fn vec_input(self, stem: &str, v: [f64; 3]) -> Run {
        let names = vec3_names(stem);
        self.input(names[0], Real(v[0])).input(names[1], Real(v[1])).input(names[2], Real(v[2]))
    }

    pub fn initial_velocity(self, v: [f64; 3]) -> Run {
        self.vec_param("particle.initial_velocity", v)
    }

    pub fn initial_position(self, x: [f64; 3]) -> Run {
        self.vec_param("particle.initial_position", x)
    }

    pub fn gravity(self, g: [f64; 3]) -> Run {
        self.param("gravity.enabled", Bool(true)).vec_param("gravity", g)
    }
}

/// The three component names of a vector variable (leaked: a handful per test run).
pub fn vec3_names(stem: &str) -> [&'static str; 3] {
    ["x", "y", "z"].map(|c| &*Box::leak(format!("{stem}.{c}").into_boxed_str()))
}

/// The outputs at one communication point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub x: [f64; 3],
    pub v: [f64; 3],
    pub f: [f64; 3],
    pub re: f64,
    pub steps: i32,
}

impl Sample {
    /// Every value as its bit pattern, for bit-for-bit comparisons (0.0 ≠ −0.0, NaN = NaN).
    pub fn bits(&self) -> Vec<u64> {
        let mut b = vec![self.t.to_bits()];
        b.extend(self.x.iter().chain(&self.v).chain(&self.f).map(|c| c.to_bits()));
        b.push(self.re.to_bits());
        b.push(self.steps as u64);
        b
    }
}

pub fn bits(samples: &[Sample]) -> Vec<Vec<u64>> {
    samples.iter().map(Sample::bits).collect()
}

pub fn fixed_steps(h: f64, n: usize) -> Vec<f64> {
    vec![h; n]
}

/// Deterministic pseudo-random communication steps in [h_min, h_max] that end exactly on
/// `total` (the last step takes what remains).
pub fn variable_steps(total: f64, h_min: f64, h_max: f64, seed: u64) -> Vec<f64> {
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

pub fn assert_error<T: std::fmt::Debug>(result: Result<T, Fmi2Error>, what: &str) {
    match result {
        Err(Fmi2Error::Error) => {}
        other => panic!("{what}: expected Err(Fmi2Error::Error), got {other:?}"),
    }
}

/// The reference run used to check that an instance works again after reset.
pub fn recovery_run() -> Run {
    Run::of(&Case::sand_in_air(40e-6)).initial_velocity([1.0, -2.0, 0.5]).gravity([0.0, 0.0, -G0])
}

/// After an fmi2Error: fmi2DoStep is refused, getters still answer, fmi2Reset brings the
/// instance back and a normal run gives exactly what a fresh instance gives.
pub fn assert_refuses_steps_then_recovers(fmu: &Fmu, inst: &mut InstanceCS, t: f64, what: &str) {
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

/// Setting the Real `name` to `value` is refused with fmi2Error and the start value stays; then
/// as [`assert_refuses_steps_then_recovers`] from the communication point `t`.
pub fn assert_set_real_refused_then_recovers(
    fmu: &Fmu,
    inst: &mut InstanceCS,
    name: &str,
    value: f64,
    t: f64,
    what: &str,
) {
    assert_error(inst.set_real(&[fmu.vr(name)], &[value]), what);
    let mut got = [f64::NAN];
    inst.get_real(&[fmu.vr(name)], &mut got).unwrap();
    assert_eq!(got[0].to_bits(), fmu.start_real(name).to_bits(), "{what}: the value was stored although refused");
    assert_refuses_steps_then_recovers(fmu, inst, t, what);
}
