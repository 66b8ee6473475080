//! Work–precision runs of every integration method on the scenes of `benches/scenes.json`.
//!
//! ```text
//! cargo bench --bench work_precision -- <reference dir> <output csv> [--quick]
//!     [--scenes=a,b] [--methods=x,y]
//! ```
//!
//! For every scene, method and tolerance (adaptive methods) or internal step (fixed-step
//! methods), it simulates the scene as a co-simulation master would (fluid velocity held at its
//! value at the left end of each communication step), measures the wall time per communication
//! step, and the error against the reference trajectory that `benches/work_precision.py`
//! computed with scipy. Error = max over communication points of
//! max(|x − x_ref|∞ / P, |v − v_ref|∞ / V), P and V the largest |x_ref|∞ and |v_ref|∞.
//!
//! A scene declares its effects as the FMU's `Forces` has them: gravity and buoyancy, and, if
//! it says so, `added_mass` (the coefficient C_vm) and `pressure_gradient`. With
//! `input_derivatives` the master also gives the fluid velocity's time derivative at every
//! communication point (as fmi2SetRealInputDerivatives does): the fluid velocity then varies
//! linearly over the step, and that fluid acceleration is what the pressure gradient and the
//! added mass act with. Without these keys a scene is what it always was.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use particle_drag_fmu::physics::effects::{AddedMass, Buoyancy, Gravity, PressureGradient};
use particle_drag_fmu::physics::{Fluid, Forces, Particle, Vec3};
use particle_drag_fmu::solver::{Integrator, Method, MethodKind, Problem, SolveError, State};
use serde::Deserialize;

#[derive(Deserialize)]
struct ParticleSpec {
    radius: f64,
    density: f64,
}

#[derive(Deserialize)]
struct FluidSpec {
    density: f64,
    viscosity: f64,
}

#[derive(Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
enum FluidVelocity {
    Constant { value: [f64; 3] },
    Sine { offset: [f64; 3], amplitude: [f64; 3], omega: f64 },
}

impl FluidVelocity {
    fn at(&self, t: f64) -> Vec3 {
        match self {
            FluidVelocity::Constant { value } => Vec3::from(*value),
            FluidVelocity::Sine { offset, amplitude, omega } => {
                Vec3::from(*offset) + Vec3::from(*amplitude) * (omega * t).sin()
            }
        }
    }

    /// du_f/dt at `t`.
    fn derivative_at(&self, t: f64) -> Vec3 {
        match self {
            FluidVelocity::Constant { .. } => Vec3::zeros(),
            FluidVelocity::Sine { amplitude, omega, .. } => Vec3::from(*amplitude) * (omega * (omega * t).cos()),
        }
    }
}

#[derive(Deserialize)]
struct Scene {
    name: String,
    particle: ParticleSpec,
    fluid: FluidSpec,
    gravity: Option<[f64; 3]>,
    buoyancy: bool,
    initial_position: [f64; 3],
    initial_velocity: [f64; 3],
    comm_step: f64,
    duration: f64,
    fluid_velocity: FluidVelocity,
    /// Added mass with this coefficient C_vm (absent: none).
    #[serde(default)]
    added_mass: Option<f64>,
    /// The pressure-gradient force ρf·V·a_f (absent: off).
    #[serde(default)]
    pressure_gradient: bool,
    /// Whether the master gives du_f/dt at every communication point (absent: no, the fluid
    /// velocity is held over each step).
    #[serde(default)]
    input_derivatives: bool,
}

/// Reference states at every communication point: (position, velocity).
fn read_reference(path: &Path) -> Vec<(Vec3, Vec3)> {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e} (run benches/work_precision.py)", path.display()));
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let v: Vec<f64> = line.split(',').map(|c| c.trim().parse().expect("a number")).collect();
            (Vec3::new(v[1], v[2], v[3]), Vec3::new(v[4], v[5], v[6]))
        })
        .collect()
}

struct Outcome {
    error: f64,
    internal_steps: u64,
    status: &'static str,
}

/// Runs the scene once with `integrator`.
fn simulate(scene: &Scene, mut integrator: Integrator, reference: &[(Vec3, Vec3)]) -> Outcome {
    let particle = Particle { radius: scene.particle.radius, density: scene.particle.density };
    let forces = Forces {
        gravity: scene.gravity.map(|g| Gravity(Vec3::from(g))),
        buoyancy: scene.buoyancy.then_some(Buoyancy),
        added_mass: scene.added_mass.map(AddedMass),
        pressure_gradient: scene.pressure_gradient.then_some(PressureGradient),
        ..Forces::DRAG_ONLY
    };
    let scale_x = reference.iter().map(|r| r.0.amax()).fold(f64::MIN_POSITIVE, f64::max);
    let scale_v = reference.iter().map(|r| r.1.amax()).fold(f64::MIN_POSITIVE, f64::max);
    let mut state =
        State { position: Vec3::from(scene.initial_position), velocity: Vec3::from(scene.initial_velocity) };
    let (mut error, mut internal_steps) = (0.0_f64, 0);
    for (k, want) in reference.iter().enumerate().skip(1) {
        let t = (k - 1) as f64 * scene.comm_step;
        let fluid = Fluid {
            velocity: scene.fluid_velocity.at(t),
            density: scene.fluid.density,
            viscosity: scene.fluid.viscosity,
        };
        let fluid_acceleration =
            if scene.input_derivatives { scene.fluid_velocity.derivative_at(t) } else { Vec3::zeros() };
        let problem = Problem::new(&particle, &fluid, &forces, fluid_acceleration);
        match integrator.advance(&problem, &state, scene.comm_step) {
            Ok((next, stats)) => {
                state = next;
                internal_steps += stats.accepted;
            }
            Err(SolveError::Unstable { .. }) => return Outcome { error: f64::NAN, internal_steps, status: "discard" },
            Err(_) => return Outcome { error: f64::NAN, internal_steps, status: "error" },
        }
        let e = ((state.position - want.0).amax() / scale_x).max((state.velocity - want.1).amax() / scale_v);
        error = error.max(e);
    }
    Outcome { error, internal_steps, status: "ok" }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let quick = args.iter().any(|a| a == "--quick");
    let only = |flag: &str| -> Option<Vec<String>> {
        args.iter().find_map(|a| a.strip_prefix(flag)).map(|list| list.split(',').map(str::to_string).collect())
    };
    let (only_scenes, only_methods) = (only("--scenes="), only("--methods="));
    let paths: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    let [reference_dir, out] = paths[..] else {
        eprintln!("usage: cargo bench --bench work_precision -- <reference dir> <output csv> [--quick]");
        std::process::exit(2);
    };
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let scenes: Vec<Scene> =
        serde_json::from_str(&std::fs::read_to_string(root.join("benches/scenes.json")).expect("benches/scenes.json"))
            .expect("valid scenes.json");
    let min_seconds = if quick { 0.005 } else { 0.03 };
    let mut csv =
        String::from("scene,method,parameter_kind,parameter,error,seconds_per_step,internal_steps_per_step,status\n");
    for scene in &scenes {
        if only_scenes.as_ref().is_some_and(|s| !s.contains(&scene.name)) {
            continue;
        }
        let path = Path::new(reference_dir).join(format!("{}.csv", scene.name));
        if !path.exists() {
            eprintln!("skipping {}: no reference {}", scene.name, path.display());
            continue;
        }
        let reference = read_reference(&path);
        let n_steps = (reference.len() - 1) as f64;
        assert_eq!(
            n_steps,
            (scene.duration / scene.comm_step).round(),
            "{}: reference does not cover the duration",
            scene.name
        );
        for kind in MethodKind::ALL {
            if only_methods.as_ref().is_some_and(|m| !m.iter().any(|n| n == kind.name())) {
                continue;
            }
            let sweep: Vec<f64> = if kind.is_adaptive() {
                let decades = if quick { 3..=12 } else { 3..=13 };
                decades.step_by(if quick { 3 } else { 1 }).map(|d| 10f64.powi(-d)).collect()
            } else {
                // 0 = one step per communication step, sub-stepped for stability; then halvings.
                std::iter::once(0.0)
                    .chain(
                        (0..=if quick { 12 } else { 18 })
                            .step_by(if quick { 3 } else { 1 })
                            .map(|k| scene.comm_step / 2f64.powi(k)),
                    )
                    .collect()
            };
            for parameter in sweep {
                let make = || {
                    if kind.is_adaptive() {
                        Integrator::new(kind, parameter, None)
                    } else {
                        Integrator::new(kind, 1e-9, (parameter > 0.0).then_some(parameter))
                    }
                };
                let first = Instant::now();
                let outcome = simulate(scene, make(), &reference);
                let mut elapsed = first.elapsed().as_secs_f64();
                let mut repeats = 1;
                if outcome.status == "ok" {
                    while elapsed < min_seconds {
                        let start = Instant::now();
                        std::hint::black_box(simulate(scene, make(), &reference));
                        elapsed += start.elapsed().as_secs_f64();
                        repeats += 1;
                    }
                }
                let per_step = elapsed / (repeats as f64 * n_steps);
                let kind_name = if kind.is_adaptive() { "tolerance" } else { "step" };
                writeln!(
                    csv,
                    "{},{},{kind_name},{parameter:e},{:e},{per_step:e},{},{}",
                    scene.name,
                    kind.name(),
                    outcome.error,
                    outcome.internal_steps as f64 / n_steps,
                    outcome.status
                )
                .unwrap();
                eprintln!(
                    "{:>13} {:>23} {kind_name} {parameter:9.2e}: error {:9.2e}, {:9.2e} s/step, {:8.1} steps/step, {}",
                    scene.name,
                    kind.name(),
                    outcome.error,
                    per_step,
                    outcome.internal_steps as f64 / n_steps,
                    outcome.status
                );
                // A finer sweep only costs more once a run is this slow.
                if elapsed / repeats as f64 > if quick { 0.5 } else { 3.0 } {
                    break;
                }
            }
        }
    }
    std::fs::create_dir_all(Path::new(out).parent().unwrap_or(Path::new("."))).ok();
    std::fs::write(out, csv).expect("write the output csv");
    eprintln!("wrote {out}");
}
