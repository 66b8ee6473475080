//! What a scene costs per step, and what each effect costs over drag alone.
//!
//! ```text
//! cargo bench --bench scene_cost [-- --blocks=31 --runs=4 --only=scenes|effects]
//! ```
//!
//! Every case is a run of 2000 communication steps of 10 ms (20 s) from the case's start
//! values, with a fresh integrator (or a reset instance). A block times `--runs` runs of every
//! case, the cases taking turns run by run; `--blocks` blocks (after one unmeasured warm-up
//! block) give each case as many samples, so that every case sees the same drift of the
//! machine's speed. Printed: the median over the blocks, and the spread as ±half the interquartile range
//! in per cent of the median. Internal steps are counted by the solver.
//!
//! **Scenes.** The default scene (`examples/scenes/particle-drag.toml`) with gravity and
//! buoyancy switched on, and every scene of `examples/scenes/` as it is written (start values,
//! switches, method and tolerance of the file). Each is parsed with [`Scene::parse`], its
//! [`Layout`] built, and run two ways:
//!
//! - solver: [`Problem::new`] with the [`Forces`] the scene declares, then
//!   [`Integrator::advance`], per communication step;
//! - FMU: the in-process C functions, an instance made by fmi2Instantiate from a resource
//!   folder holding the scene as `scene.toml` (and the GUID of its description), then
//!   fmi2DoStep and fmi2GetReal of every Real output of the scene per communication step.
//!
//! The two must end in the same state (checked once before timing).
//!
//! **Effects.** A 100 µm sand grain thrown at (2, 0, 3) m/s into an updraft of 1 m/s (the grain
//! of `step_cost`), with drag alone and with drag plus one effect, for the default method and
//! for exponential Euler, in two fluids: steady, and oscillating (u_f = (0.5·sin 2πt, 0, 1) m/s
//! with its derivative given at every communication point, as fmi2SetRealInputDerivatives
//! does, so the fluid acceleration acts through the pressure gradient and the added mass).
//! Printed per case: ns per communication step and per internal step, and the cost over drag
//! alone as the median over the blocks of (case / drag alone in the same block), with its
//! quartiles.

use std::ffi::CString;
use std::path::PathBuf;
use std::ptr::null_mut;
use std::time::Instant;

#[path = "support/fmi_loop.rs"]
mod fmi_loop;

use fmi_sys::fmi2::*;
use particle_drag_fmu::description::Description;
use particle_drag_fmu::fmi2::*;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::model::variables::{BaseType, Causality};
use particle_drag_fmu::physics::effects::{AddedMass, Buoyancy, Gravity, PressureGradient, SlipCorrection};
use particle_drag_fmu::physics::{DragLaw, Fluid, Forces, Particle, Vec3};
use particle_drag_fmu::scene::Scene;
use particle_drag_fmu::solver::{Integrator, Method, MethodKind, Problem, State};

use fmi_loop::{ok, timed_run};

/// Communication step \[s\].
const STEP: f64 = 0.01;
/// Communication steps per run (20 s).
const STEPS_PER_RUN: usize = 2_000;

// ---------------------------------------------------------------------------------------------
// Statistics

/// The `q`-quantile of `values` (linear between order statistics).
fn quantile(values: &[f64], q: f64) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let position = q * (sorted.len() - 1) as f64;
    let (below, above) = (position.floor() as usize, position.ceil() as usize);
    sorted[below] + (sorted[above] - sorted[below]) * (position - below as f64)
}

/// Median and ±half the interquartile range in per cent of the median.
fn median_spread(values: &[f64]) -> (f64, f64) {
    let median = quantile(values, 0.5);
    (median, 50.0 * (quantile(values, 0.75) - quantile(values, 0.25)) / median)
}

// ---------------------------------------------------------------------------------------------
// Cases

/// The fluid velocity over time, as a master gives it at each communication point.
#[derive(Clone, Copy)]
enum FluidMotion {
    /// The start value, held.
    Steady,
    /// u_f(t) = u_0 + (0.5·sin 2πt, 0, 0) m/s, with its derivative (the fluid acceleration).
    Oscillating,
}

impl FluidMotion {
    /// Fluid velocity and acceleration at time `t`, for a fluid that starts at `u0`.
    fn at(self, u0: Vec3, t: f64) -> (Vec3, Vec3) {
        match self {
            FluidMotion::Steady => (u0, Vec3::zeros()),
            FluidMotion::Oscillating => {
                let omega = 2.0 * std::f64::consts::PI;
                (
                    u0 + Vec3::new(0.5 * (omega * t).sin(), 0.0, 0.0),
                    Vec3::new(0.5 * omega * (omega * t).cos(), 0.0, 0.0),
                )
            }
        }
    }
}

/// A run through the solver.
#[derive(Clone, Copy)]
struct SolverCase {
    /// The particle.
    particle: Particle,
    /// The fluid at the start (its velocity then follows `motion`).
    fluid: Fluid,
    /// The effects.
    forces: Forces,
    /// Position and velocity at the start.
    start: State,
    /// The method, its tolerance and its fixed step (`None`: one per communication step).
    kind: MethodKind,
    tolerance: f64,
    step: Option<f64>,
    /// The fluid velocity over time.
    motion: FluidMotion,
}

impl SolverCase {
    /// One run: the end state, the internal steps, the seconds of the step loop.
    fn run(&self) -> (State, u64, f64) {
        let mut integrator = Integrator::new(self.kind, self.tolerance, self.step);
        let mut state = self.start;
        let mut fluid = self.fluid;
        let mut internal = 0;
        let start = Instant::now();
        for k in 0..STEPS_PER_RUN {
            let (velocity, acceleration) = self.motion.at(self.fluid.velocity, k as f64 * STEP);
            fluid.velocity = velocity;
            let problem = Problem::new(&self.particle, &fluid, &self.forces, acceleration);
            let (next, stats) = integrator.advance(&problem, &state, STEP).expect("the case integrates");
            state = std::hint::black_box(next);
            internal += stats.accepted;
        }
        (state, internal, start.elapsed().as_secs_f64())
    }
}

/// The solver case of `scene` as written, or with every switch on (`switches_on`).
fn solver_case(scene: &Scene, switches_on: bool) -> SolverCase {
    let forces = scene.effects.forces(switches_on);
    let (p, f, s) = (&scene.particle, &scene.fluid, &scene.solver);
    SolverCase {
        particle: Particle { radius: p.radius.value, density: p.density.value },
        fluid: Fluid { velocity: Vec3::from(f.velocity.value), density: f.density.value, viscosity: f.viscosity.value },
        forces,
        start: State { position: Vec3::from(p.initial_position.value), velocity: Vec3::from(p.initial_velocity.value) },
        kind: s.method,
        tolerance: s.tolerance.value,
        step: (s.step.value > 0.0).then_some(s.step.value),
        motion: FluidMotion::Steady,
    }
}

/// An instance of a scene's FMU through the in-process C functions, freed (with its resource
/// folder) on drop.
struct SceneFmu {
    /// The instance.
    c: fmi2Component,
    /// Its callbacks, which must outlive it.
    _callbacks: Box<fmi2CallbackFunctions>,
    /// The resource folder holding `scene.toml`.
    folder: PathBuf,
    /// Set to fmi2True after every reset (the switches of the default scene).
    switches: Vec<fmi2ValueReference>,
    /// Every Real output.
    outputs: Vec<fmi2ValueReference>,
    /// The position and velocity outputs, where the scene has them.
    position: Option<fmi2ValueReference>,
    velocity: Option<fmi2ValueReference>,
}

impl SceneFmu {
    fn new(scene: &Scene, layout: &Layout, switches_on: bool, index: usize) -> SceneFmu {
        let folder = std::env::temp_dir().join(format!("scene_cost-{}-{index}", std::process::id()));
        std::fs::create_dir_all(&folder).expect("a temporary folder");
        std::fs::write(folder.join("scene.toml"), &scene.text).expect("write scene.toml");
        let uri = CString::new(format!("file://{}", folder.display())).expect("a path without NUL");
        let guid = CString::new(Description::of(layout).guid).expect("a GUID has no NUL");
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        });
        let name = c"scene_cost";
        // SAFETY: valid C strings and callbacks that outlive the instance.
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), uri.as_ptr(), &*callbacks, 0, 0)
        };
        assert!(!c.is_null(), "{}: the scene's FMU instantiates", scene.file);
        let switches = if switches_on {
            ["gravity.enabled", "buoyancy.enabled"].iter().filter_map(|n| layout.find(n)).collect()
        } else {
            Vec::new()
        };
        let outputs = (0..layout.variables.len() as u32)
            .filter(|&vr| {
                let v = &layout.variables[vr as usize];
                v.causality == Causality::Output && v.base == BaseType::Real
            })
            .collect();
        SceneFmu {
            c,
            _callbacks: callbacks,
            folder,
            switches,
            outputs,
            position: layout.find("particle.position.x"),
            velocity: layout.find("particle.velocity.x"),
        }
    }

    /// One run: the end state (components the scene does not output are NaN) and the seconds
    /// of the step loop.
    fn run(&self) -> (State, f64) {
        let c = self.c;
        let mut values = vec![0.0; self.outputs.len()];
        let switch_on = |c| {
            for vr in &self.switches {
                // SAFETY: a live instance; one value.
                ok(unsafe { fmi2SetBoolean(c, vr, 1, &(fmi2True as fmi2Boolean)) }, "switch on");
            }
        };
        // SAFETY: a live instance; `values` has one slot per output.
        let seconds = unsafe { timed_run(c, switch_on, STEPS_PER_RUN, STEP, &self.outputs, &mut values) };
        // SAFETY: a live instance; arrays of the lengths passed.
        unsafe {
            let vector = |first: Option<fmi2ValueReference>| {
                let mut v = Vec3::repeat(f64::NAN);
                if let Some(first) = first {
                    let vrs = [first, first + 1, first + 2];
                    ok(fmi2GetReal(c, vrs.as_ptr(), 3, v.as_mut_ptr()), "fmi2GetReal");
                }
                v
            };
            (State { position: vector(self.position), velocity: vector(self.velocity) }, seconds)
        }
    }
}

impl Drop for SceneFmu {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(self.c) };
        let _ = std::fs::remove_dir_all(&self.folder);
    }
}

/// Samples of ns per communication step (one per block) of each job, and the internal steps
/// per communication step of each; a job runs one run and returns (internal steps, seconds).
///
/// Within a block the jobs take turns run by run (job 1, job 2, …, job 1, job 2, …, `runs`
/// times), so that every job of a block samples the same stretch of the machine's speed.
fn measure(jobs: &mut [Box<dyn FnMut() -> (u64, f64) + '_>], blocks: usize, runs: usize) -> (Vec<Vec<f64>>, Vec<f64>) {
    let mut samples = vec![Vec::with_capacity(blocks); jobs.len()];
    let mut internal = vec![0.0; jobs.len()];
    // Block 0 is an unmeasured warm-up.
    for block in 0..=blocks {
        let mut totals = vec![(0, 0.0); jobs.len()];
        for _ in 0..runs {
            for (job, total) in jobs.iter_mut().zip(&mut totals) {
                let (s, t) = job();
                total.0 += s;
                total.1 += t;
            }
        }
        for (i, (steps, seconds)) in totals.into_iter().enumerate() {
            internal[i] = steps as f64 / (runs * STEPS_PER_RUN) as f64;
            if block > 0 {
                samples[i].push(seconds / (runs * STEPS_PER_RUN) as f64 * 1e9);
            }
        }
    }
    (samples, internal)
}

/// The load average of the last minute, five and fifteen minutes, if the system says.
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

// ---------------------------------------------------------------------------------------------
// The tables

/// The scene table: the default scene with its switches on, and every example scene.
fn scenes_table(blocks: usize, runs: usize) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/scenes");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&root)
        .expect("examples/scenes")
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    let mut scenes = vec![("default scene, gravity+buoyancy on".to_string(), Scene::default_scene(), true)];
    for path in &files {
        let text = std::fs::read_to_string(path).expect("a scene file");
        let file = format!("examples/scenes/{}", path.file_name().expect("a file name").to_string_lossy());
        let scene = Scene::parse(&file, &text).unwrap_or_else(|e| panic!("{e}"));
        scenes.push((file, scene, false));
    }
    let mut cases = Vec::new();
    for (index, (label, scene, switches_on)) in scenes.iter().enumerate() {
        let layout = Layout::build(scene).unwrap_or_else(|e| panic!("{e}"));
        let solver = solver_case(scene, *switches_on);
        let fmu = SceneFmu::new(scene, &layout, *switches_on, index);
        // The FMU integrates what the solver case integrates.
        let (want, _, _) = solver.run();
        let (got, _) = fmu.run();
        for (w, g) in want.position.iter().chain(&want.velocity).zip(got.position.iter().chain(&got.velocity)) {
            assert!(
                g.is_nan() || (w - g).abs() <= 1e-12 * w.abs().max(1e-300),
                "{label}: FMU {got:?}, solver {want:?}"
            );
        }
        cases.push((label.clone(), solver, fmu));
    }
    let mut jobs: Vec<Box<dyn FnMut() -> (u64, f64)>> = Vec::new();
    for (_, solver, fmu) in &cases {
        jobs.push(Box::new(move || {
            let (_, steps, seconds) = solver.run();
            (steps, seconds)
        }));
        jobs.push(Box::new(move || (0, fmu.run().1)));
    }
    let before = load_average();
    let (samples, internal) = measure(&mut jobs, blocks, runs);
    println!("\n## Scenes: ns per step ({blocks} blocks of {runs} runs of {STEPS_PER_RUN} steps of {STEP} s)");
    println!("load average before {before}, after {}\n", load_average());
    println!(
        "| scene | method | internal steps / comm. step | solver ns / comm. step | solver ns / internal step | FMU ns / comm. step | FMU ns / internal step |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (i, (label, solver, _)) in cases.iter().enumerate() {
        let steps = internal[2 * i];
        let (s, s_spread) = median_spread(&samples[2 * i]);
        let (f, f_spread) = median_spread(&samples[2 * i + 1]);
        println!(
            "| {label} | {} | {steps:.3} | {s:.0} ±{s_spread:.1}% | {:.0} | {f:.0} ±{f_spread:.1}% | {:.0} |",
            solver.kind.name(),
            s / steps,
            f / steps
        );
    }
}

/// The effect tables: every effect over drag alone, per method and fluid.
fn effects_table(blocks: usize, runs: usize) {
    let g = Vec3::new(0.0, 0.0, -9.80665);
    let drag = Forces::DRAG_ONLY;
    let effects: [(&str, Forces); 10] = [
        ("drag alone (schiller_naumann)", drag),
        ("+ gravity", Forces { gravity: Some(Gravity(g)), ..drag }),
        ("+ gravity + buoyancy", Forces { gravity: Some(Gravity(g)), buoyancy: Some(Buoyancy), ..drag }),
        ("+ slip correction", Forces { slip_correction: Some(SlipCorrection(6.65e-8)), ..drag }),
        ("+ pressure gradient", Forces { pressure_gradient: Some(PressureGradient), ..drag }),
        ("+ added mass (0.5)", Forces { added_mass: Some(AddedMass(0.5)), ..drag }),
        (
            "+ pressure gradient + added mass",
            Forces { pressure_gradient: Some(PressureGradient), added_mass: Some(AddedMass(0.5)), ..drag },
        ),
        (
            "+ every effect",
            Forces {
                gravity: Some(Gravity(g)),
                buoyancy: Some(Buoyancy),
                slip_correction: Some(SlipCorrection(6.65e-8)),
                pressure_gradient: Some(PressureGradient),
                added_mass: Some(AddedMass(0.5)),
                ..drag
            },
        ),
        ("law stokes instead", Forces { drag: DragLaw::Stokes, ..drag }),
        ("law schiller_naumann_capped instead", Forces { drag: DragLaw::SchillerNaumannCapped, ..drag }),
    ];
    let groups: Vec<(MethodKind, FluidMotion)> = [MethodKind::ExponentialRosenbrock, MethodKind::ExponentialEuler]
        .into_iter()
        .flat_map(|kind| [(kind, FluidMotion::Steady), (kind, FluidMotion::Oscillating)])
        .collect();
    let mut cases = Vec::new();
    for &(kind, motion) in &groups {
        for &(_, forces) in &effects {
            cases.push(SolverCase {
                particle: Particle { radius: 100e-6, density: 2650.0 },
                fluid: Fluid { velocity: Vec3::new(0.0, 0.0, 1.0), density: 1.2, viscosity: 1.8e-5 },
                forces,
                start: State { position: Vec3::zeros(), velocity: Vec3::new(2.0, 0.0, 3.0) },
                kind,
                tolerance: 1e-9,
                step: None,
                motion,
            });
        }
    }
    let mut jobs: Vec<Box<dyn FnMut() -> (u64, f64)>> = cases
        .iter()
        .map(|case| {
            Box::new(move || {
                let (_, steps, seconds) = case.run();
                (steps, seconds)
            }) as Box<dyn FnMut() -> (u64, f64)>
        })
        .collect();
    let before = load_average();
    let (samples, internal) = measure(&mut jobs, blocks, runs);
    println!(
        "\n## Effects: cost over drag alone, 100 µm grain thrown into a 1 m/s updraft ({blocks} blocks of {runs} runs)"
    );
    println!("load average before {before}, after {}", load_average());
    for (group, &(kind, motion)) in groups.iter().enumerate() {
        let fluid = match motion {
            FluidMotion::Steady => "steady fluid",
            FluidMotion::Oscillating => "oscillating fluid, input derivatives",
        };
        println!("\n### {}, {fluid}\n", kind.name());
        println!(
            "| case | internal steps / comm. step | ns / comm. step | ns / internal step | ÷ drag alone, per comm. step [p25, p75] | ÷ drag alone, per internal step |"
        );
        println!("|---|---|---|---|---|---|");
        let base = group * effects.len();
        for (j, (label, _)) in effects.iter().enumerate() {
            let i = base + j;
            let (ns, spread) = median_spread(&samples[i]);
            let ratios: Vec<f64> = samples[i].iter().zip(&samples[base]).map(|(a, b)| a / b).collect();
            let per_internal = internal[base] / internal[i];
            println!(
                "| {label} | {:.3} | {ns:.0} ±{spread:.1}% | {:.0} | {:.4} [{:.4}, {:.4}] | {:.4} |",
                internal[i],
                ns / internal[i],
                quantile(&ratios, 0.5),
                quantile(&ratios, 0.25),
                quantile(&ratios, 0.75),
                quantile(&ratios, 0.5) * per_internal,
            );
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let number = |flag: &str, default: usize| {
        args.iter().find_map(|a| a.strip_prefix(flag)).map_or(default, |v| v.parse().expect("a whole number"))
    };
    let (blocks, runs) = (number("--blocks=", 31), number("--runs=", 4));
    let only = args.iter().find_map(|a| a.strip_prefix("--only="));
    if only.is_none_or(|o| o == "scenes") {
        scenes_table(blocks, runs);
    }
    if only.is_none_or(|o| o == "effects") {
        effects_table(blocks, runs);
    }
}
