//! Cost of one communication step per method, early in a run and after a long settled run.
//!
//! ```text
//! cargo bench --bench step_cost                # the table below
//! cargo bench --bench step_cost -- --paired    # one line per case, to compare two builds
//! ```
//!
//! A 100 µm sand grain thrown into an upward air stream (gravity, buoyancy), 10 ms steps at
//! the default tolerance 1e-9 / one step per communication step. Printed: nanoseconds per communication
//! step over the first 20 s and over 2000 s, when the slip has long settled (this is where
//! subnormal slip components would slow every step down without
//! `Problem::without_negligible_slip`).
//!
//! `--paired` measures a few cases (the solver called directly, and the default FMU through its
//! C functions) and prints, per case, the median over blocks of nanoseconds per communication
//! step. It names nothing that the build before scenes (commit e2adc43) lacks but the force type
//! in [`forces`], so the same file, with that one function changed, measures the old build:
//! running the two binaries alternately (A B A B …) and comparing the medians of the runs
//! compares the builds with the machine's drift cancelled. `benches/compare_builds.py` does that.

use std::ffi::CString;
use std::ptr::null;
use std::time::Instant;

#[path = "support/fmi_loop.rs"]
mod fmi_loop;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use particle_drag_fmu::physics::effects::{Buoyancy, Gravity};
use particle_drag_fmu::physics::{Fluid, Forces, Particle, Vec3};

use fmi_loop::{ok, timed_run};
use particle_drag_fmu::solver::{Integrator, Method, MethodKind, Problem, State};

/// Standard gravity along −z \[m/s²\].
const GRAVITY: Vec3 = Vec3::new(0.0, 0.0, -9.80665);

/// The forces of the bench: drag, and gravity with or without buoyancy. The one function that
/// differs in older builds: `BodyForces { gravity, buoyancy }` before scenes, plain
/// `gravity: Option<Vec3>, buoyancy: bool` fields before one file per effect.
fn forces(gravity: Option<Vec3>, buoyancy: bool) -> Forces {
    Forces { gravity: gravity.map(Gravity), buoyancy: buoyancy.then_some(Buoyancy), ..Forces::DRAG_ONLY }
}

fn nanoseconds_per_step(kind: MethodKind, steps: usize) -> (f64, f64) {
    let particle = Particle { radius: 100e-6, density: 2650.0 };
    let fluid = Fluid { velocity: Vec3::new(0.0, 0.0, 1.0), density: 1.2, viscosity: 1.8e-5 };
    let body = forces(Some(GRAVITY), true);
    let mut integrator = Integrator::new(kind, 1e-9, None);
    let mut state = State { position: Vec3::zeros(), velocity: Vec3::new(2.0, 0.0, 3.0) };
    let mut internal = 0;
    let start = Instant::now();
    for _ in 0..steps {
        let problem = Problem::new(&particle, &fluid, &body, Vec3::zeros());
        let (next, stats) = integrator.advance(&problem, &state, 0.01).expect("the scene integrates");
        state = std::hint::black_box(next);
        internal += stats.accepted;
    }
    (start.elapsed().as_secs_f64() / steps as f64 * 1e9, internal as f64 / steps as f64)
}

// ---------------------------------------------------------------------------------------------
// --paired

/// Communication step of the paired cases \[s\].
const STEP: f64 = 0.01;
/// Communication steps per run of the paired cases (20 s).
const STEPS_PER_RUN: usize = 2_000;

// Value references of the default FMU: the same before and after scenes (a test keeps the
// default scene's model description equal to the one before scenes).
/// `gravity.enabled`.
const VR_GRAVITY_ENABLED: fmi2ValueReference = 13;
/// `buoyancy.enabled`.
const VR_BUOYANCY_ENABLED: fmi2ValueReference = 17;
/// `solver.method`.
const VR_SOLVER_METHOD: fmi2ValueReference = 18;
/// Every Real output: position, velocity, drag force, Reynolds number.
const VR_REAL_OUTPUTS: [fmi2ValueReference; 10] = [21, 22, 23, 24, 25, 26, 27, 28, 29, 30];

/// Where a case runs.
#[derive(Clone, Copy)]
enum Path {
    /// `Problem::new` + `Integrator::advance` per communication step.
    Solver,
    /// fmi2DoStep + fmi2GetReal of every Real output per communication step, through the
    /// in-process C functions of the default FMU.
    Fmu,
}

/// One measured case.
struct Case {
    /// What the output line calls it.
    name: &'static str,
    /// Through the solver or through the FMU.
    path: Path,
    /// The method (default tolerance 1e-9; fixed-step methods one step per communication step).
    kind: MethodKind,
    /// The step_cost grain (100 µm, 1 m/s updraft, thrown at (2, 0, 3) m/s) rather than the
    /// default scene's start values (50 µm at rest in still air).
    thrown: bool,
    gravity_and_buoyancy: bool,
    /// The problem built once per run rather than once per communication step (the same
    /// problem: the inputs are held), so that only the integrator is timed.
    hoisted: bool,
}

const PAIRED_CASES: [Case; 10] = [
    Case {
        name: "fmu/default_scene+gb/exponential_rosenbrock",
        path: Path::Fmu,
        kind: MethodKind::ExponentialRosenbrock,
        thrown: false,
        gravity_and_buoyancy: true,
        hoisted: false,
    },
    Case {
        name: "fmu/default_scene+gb/exponential_euler",
        path: Path::Fmu,
        kind: MethodKind::ExponentialEuler,
        thrown: false,
        gravity_and_buoyancy: true,
        hoisted: false,
    },
    Case {
        name: "solver/default_scene+gb/exponential_rosenbrock",
        path: Path::Solver,
        kind: MethodKind::ExponentialRosenbrock,
        thrown: false,
        gravity_and_buoyancy: true,
        hoisted: false,
    },
    Case {
        name: "solver/default_scene+gb/exponential_euler",
        path: Path::Solver,
        kind: MethodKind::ExponentialEuler,
        thrown: false,
        gravity_and_buoyancy: true,
        hoisted: false,
    },
    Case {
        name: "solver/thrown+gb/exponential_rosenbrock",
        path: Path::Solver,
        kind: MethodKind::ExponentialRosenbrock,
        thrown: true,
        gravity_and_buoyancy: true,
        hoisted: false,
    },
    Case {
        name: "solver/thrown+gb/exponential_euler",
        path: Path::Solver,
        kind: MethodKind::ExponentialEuler,
        thrown: true,
        gravity_and_buoyancy: true,
        hoisted: false,
    },
    Case {
        name: "solver/thrown_drag_only/exponential_rosenbrock",
        path: Path::Solver,
        kind: MethodKind::ExponentialRosenbrock,
        thrown: true,
        gravity_and_buoyancy: false,
        hoisted: false,
    },
    Case {
        name: "solver/thrown_drag_only/exponential_euler",
        path: Path::Solver,
        kind: MethodKind::ExponentialEuler,
        thrown: true,
        gravity_and_buoyancy: false,
        hoisted: false,
    },
    Case {
        name: "advance_only/thrown+gb/exponential_rosenbrock",
        path: Path::Solver,
        kind: MethodKind::ExponentialRosenbrock,
        thrown: true,
        gravity_and_buoyancy: true,
        hoisted: true,
    },
    Case {
        name: "advance_only/thrown+gb/exponential_euler",
        path: Path::Solver,
        kind: MethodKind::ExponentialEuler,
        thrown: true,
        gravity_and_buoyancy: true,
        hoisted: true,
    },
];

/// Seconds of `runs` runs of `case` through the solver (the loop only), and the internal steps.
fn solver_runs(case: &Case, runs: usize) -> (f64, u64) {
    let (particle, fluid, v0) = if case.thrown {
        (
            Particle { radius: 100e-6, density: 2650.0 },
            Fluid { velocity: Vec3::new(0.0, 0.0, 1.0), density: 1.2, viscosity: 1.8e-5 },
            Vec3::new(2.0, 0.0, 3.0),
        )
    } else {
        (
            Particle { radius: 50e-6, density: 2650.0 },
            Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 },
            Vec3::zeros(),
        )
    };
    let body = if case.gravity_and_buoyancy { forces(Some(GRAVITY), true) } else { forces(None, false) };
    let (mut seconds, mut internal) = (0.0, 0);
    for _ in 0..runs {
        let mut integrator = Integrator::new(case.kind, 1e-9, None);
        let mut state = State { position: Vec3::zeros(), velocity: v0 };
        let once = Problem::new(&particle, &fluid, &body, Vec3::zeros());
        let start = Instant::now();
        for _ in 0..STEPS_PER_RUN {
            let problem = if case.hoisted {
                std::hint::black_box(once)
            } else {
                Problem::new(&particle, &fluid, &body, Vec3::zeros())
            };
            let (next, stats) = integrator.advance(&problem, &state, STEP).expect("the case integrates");
            state = std::hint::black_box(next);
            internal += stats.accepted;
        }
        seconds += start.elapsed().as_secs_f64();
    }
    (seconds, internal)
}

/// An instance of the default FMU (no resource location: the default scene), freed on drop.
struct DefaultFmu {
    c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl DefaultFmu {
    fn new() -> DefaultFmu {
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let name = c"step_cost";
        let guid = CString::new(particle_drag_fmu::description::guid()).expect("a GUID has no NUL");
        // SAFETY: valid C strings and callbacks that outlive the instance.
        let c = unsafe {
            fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), null(), &*callbacks, 0, 0)
        };
        assert!(!c.is_null(), "the default FMU instantiates");
        DefaultFmu { c, _callbacks: callbacks }
    }
}

impl Drop for DefaultFmu {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// Seconds of `runs` runs of `case` through the default FMU (the step loop only).
fn fmu_runs(fmu: &DefaultFmu, case: &Case, runs: usize) -> f64 {
    assert!(!case.thrown, "the FMU cases use the default scene's start values");
    let c = fmu.c;
    let mut outputs = [0.0; VR_REAL_OUTPUTS.len()];
    let configure = |c| {
        let on = fmi2Boolean::from(case.gravity_and_buoyancy);
        // SAFETY: a live instance; arrays of the lengths passed.
        unsafe {
            ok(fmi2SetBoolean(c, [VR_GRAVITY_ENABLED, VR_BUOYANCY_ENABLED].as_ptr(), 2, [on, on].as_ptr()), "switches");
            ok(fmi2SetInteger(c, &VR_SOLVER_METHOD, 1, &(case.kind as fmi2Integer)), "solver.method");
        }
    };
    // SAFETY: a live instance; `outputs` has one slot per output.
    (0..runs).map(|_| unsafe { timed_run(c, configure, STEPS_PER_RUN, STEP, &VR_REAL_OUTPUTS, &mut outputs) }).sum()
}

/// The median of `values` (sorted in place).
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 { values[n / 2] } else { 0.5 * (values[n / 2 - 1] + values[n / 2]) }
}

/// `--paired [--blocks=N] [--runs=N]`: per case, the median over N blocks (cases interleaved
/// within each block) of ns per communication step, one line per case:
/// `name ns_per_communication_step internal_steps_per_communication_step`.
fn paired(args: &[String]) {
    let number = |flag: &str, default: usize| {
        args.iter().find_map(|a| a.strip_prefix(flag)).map_or(default, |v| v.parse().expect("a whole number"))
    };
    let (blocks, runs) = (number("--blocks=", 21), number("--runs=", 8));
    let fmu = DefaultFmu::new();
    let mut samples = vec![Vec::with_capacity(blocks); PAIRED_CASES.len()];
    let mut internal = vec![0.0; PAIRED_CASES.len()];
    // One unmeasured block warms caches and branch predictors. Within a block the cases take
    // turns run by run, so that all of them sample the same stretch of the machine's speed.
    for block in 0..=blocks {
        let mut seconds = vec![0.0; PAIRED_CASES.len()];
        for _ in 0..runs {
            for (i, case) in PAIRED_CASES.iter().enumerate() {
                seconds[i] += match case.path {
                    Path::Solver => {
                        let (seconds, steps) = solver_runs(case, 1);
                        internal[i] = steps as f64 / STEPS_PER_RUN as f64;
                        seconds
                    }
                    Path::Fmu => fmu_runs(&fmu, case, 1),
                };
            }
        }
        if block > 0 {
            for (sample, s) in samples.iter_mut().zip(seconds) {
                sample.push(s / (runs * STEPS_PER_RUN) as f64 * 1e9);
            }
        }
    }
    for (i, case) in PAIRED_CASES.iter().enumerate() {
        // The FMU runs the solver's trajectory: its internal steps are those of the solver case.
        let steps = PAIRED_CASES
            .iter()
            .position(|s| {
                matches!(s.path, Path::Solver)
                    && !s.hoisted
                    && (s.thrown, s.gravity_and_buoyancy, s.kind) == (case.thrown, case.gravity_and_buoyancy, case.kind)
            })
            .map_or(f64::NAN, |j| internal[j]);
        println!("{} {:.3} {steps:.4}", case.name, median(&mut samples[i]));
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    if args.iter().any(|a| a == "--paired") {
        paired(&args);
        return;
    }
    println!("{:>26} {:>22} {:>22}", "method", "first 20 s [ns/step]", "2000 s [ns/step]");
    for kind in MethodKind::ALL {
        let (short, _) = nanoseconds_per_step(kind, 2_000);
        let (long, internal) = nanoseconds_per_step(kind, 200_000);
        println!("{:>26} {short:>22.0} {long:>22.0}   ({internal:.2} internal steps per step)", kind.name());
    }
}
