//! The default method across vector lanes (issue M): nanoseconds per internal particle-step of
//! the adaptive lane kernel (`batch::exponential_rosenbrock_in`), of exponential Euler's lane
//! kernel at a fixed step, and of the scalar exponential Rosenbrock method particle by particle
//! (what every cloud ran before the adaptive lanes), each alone on one thread, no model around it.
//!
//! The cloud: 10⁴ quartz-sand particles, radius uniform in 10–100 µm, in still air, drag only,
//! each thrown at up to 1 m/s per component; 20 communication steps of 10 ms per run, each
//! particle remembering its next step between them, as a cloud's parcels do; the median of 7 runs.
//! Exponential Euler takes 10 internal steps of 1 ms per communication step. The goal: the default
//! method's step at most 5× exponential Euler's.
//!
//! `cargo bench --bench lanes_adaptive [-- [exprb43|exprb54s4] [--no-scalar]]`: a scheme's name
//! keeps only its row (exponential Euler's is always measured); `--no-scalar` leaves out the
//! scalar path, for quick A/B runs of the lanes.

use std::time::Instant;

use particle_drag_fmu::physics::{Fluid, Forces, Particle, Vec3};
use particle_drag_fmu::solver::batch::{self, BatchFluid, BatchProblem, BatchState, Buffers};
use particle_drag_fmu::solver::{ExponentialRosenbrock, Method, Problem, RosenbrockScheme, State};

#[path = "support/machine.rs"]
mod machine;

/// Particles.
const N: usize = 10_000;
/// The communication step \[s\], and how many a run takes.
const INTERVAL: f64 = 1e-2;
const INTERVALS: usize = 20;

/// The cloud's constants and start, structure of arrays.
struct Cloud {
    problems: Vec<Problem>,
    stokes_coefficient: Vec<f64>,
    reynolds_per_speed: Vec<f64>,
    inverse_mass: Vec<f64>,
    forcing: [Vec<f64>; 3],
    velocity: [Vec<f64>; 3],
}

impl Cloud {
    fn new() -> Self {
        let fluid = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
        let mut seed = 12_345u64;
        let mut uniform = || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut cloud = Cloud {
            problems: Vec::new(),
            stokes_coefficient: Vec::new(),
            reynolds_per_speed: Vec::new(),
            inverse_mass: Vec::new(),
            forcing: Default::default(),
            velocity: Default::default(),
        };
        for _ in 0..N {
            let sand = Particle { radius: 1e-5 + 9e-5 * uniform(), density: 2650.0 };
            let problem = Problem::new(&sand, &fluid, &Forces::DRAG_ONLY, Vec3::zeros());
            cloud.stokes_coefficient.push(problem.drag.stokes_coefficient);
            cloud.reynolds_per_speed.push(problem.drag.reynolds_per_speed);
            cloud.inverse_mass.push(problem.drag.inverse_mass);
            for k in 0..3 {
                cloud.forcing[k].push(problem.forcing[k]);
                cloud.velocity[k].push(2.0 * uniform() - 1.0);
            }
            cloud.problems.push(problem);
        }
        cloud
    }

    fn batch_problem(&self) -> BatchProblem<'_> {
        BatchProblem {
            law: Forces::DRAG_ONLY.drag,
            stokes_coefficient: &self.stokes_coefficient,
            reynolds_per_speed: &self.reynolds_per_speed,
            inverse_mass: &self.inverse_mass,
            forcing: [&self.forcing[0], &self.forcing[1], &self.forcing[2]],
            fluid: BatchFluid::Uniform { velocity: [0.0; 3], acceleration: [0.0; 3] },
        }
    }
}

/// How a run advances the cloud: `None` exponential Euler in lanes, `Some((method, lanes))`
/// the adaptive method in lanes or particle by particle.
type Way = Option<(ExponentialRosenbrock, bool)>;

/// One run of [`INTERVALS`] communication steps from the start: (seconds, internal particle-steps).
fn run(cloud: &Cloud, way: Way, buffers: &mut Buffers) -> (f64, u64) {
    let problem = cloud.batch_problem();
    let mut position: [Vec<f64>; 3] = [vec![0.0; N], vec![0.0; N], vec![0.0; N]];
    let mut velocity = cloud.velocity.clone();
    let mut next_step = vec![0.0; N];
    let mut steps = 0;
    let start = Instant::now();
    for _ in 0..INTERVALS {
        let [x, y, z] = &mut position;
        let [u, v, w] = &mut velocity;
        let state = BatchState { position: [x, y, z], velocity: [u, v, w] };
        steps += match way {
            None => {
                batch::exponential_euler_in(&problem, state, INTERVAL, Some(1e-3), buffers).expect("advances")
                    * N as u64
            }
            Some((method, true)) => {
                batch::exponential_rosenbrock_in(&problem, state, &mut next_step, &method, INTERVAL, buffers)
                    .expect("advances")
            }
            Some((method, false)) => {
                let mut taken = 0;
                for (i, next) in next_step.iter_mut().enumerate() {
                    let mut scalar = method;
                    scalar.next_step = (*next > 0.0).then_some(*next);
                    let from = State {
                        position: Vec3::new(state.position[0][i], state.position[1][i], state.position[2][i]),
                        velocity: Vec3::new(state.velocity[0][i], state.velocity[1][i], state.velocity[2][i]),
                    };
                    let (end, stats) = scalar.advance(&cloud.problems[i], &from, INTERVAL).expect("advances");
                    for k in 0..3 {
                        state.position[k][i] = end.position[k];
                        state.velocity[k][i] = end.velocity[k];
                    }
                    *next = scalar.next_step.unwrap_or(0.0);
                    taken += stats.accepted;
                }
                taken
            }
        };
    }
    (start.elapsed().as_secs_f64(), steps)
}

/// Median ns per internal particle-step of 7 runs, and the internal steps per particle per
/// communication step.
fn measure(cloud: &Cloud, way: Way) -> (f64, f64) {
    let mut buffers = Buffers::default();
    run(cloud, way, &mut buffers);
    let mut runs: Vec<(f64, u64)> = (0..7).map(|_| run(cloud, way, &mut buffers)).collect();
    runs.sort_by(|a, b| (a.0 / a.1 as f64).total_cmp(&(b.0 / b.1 as f64)));
    let (seconds, steps) = runs[3];
    (seconds / steps as f64 * 1e9, steps as f64 / (N * INTERVALS) as f64)
}

fn main() {
    println!("{}", machine::describe());
    println!(
        "The default method across vector lanes: ns per internal particle-step, {N} sand particles of 10-100 µm in \
         still air, drag only, {INTERVALS} steps of {} ms, one thread, median of 7 runs; kernel instruction set {}.",
        INTERVAL * 1e3,
        batch::instruction_set()
    );
    println!();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let scalar_too = !args.iter().any(|a| a == "--no-scalar");
    let schemes: Vec<&String> = args.iter().filter(|a| a.starts_with("exprb")).collect();
    let cloud = Cloud::new();
    let (euler, _) = measure(&cloud, None);
    println!(
        "| method | lanes [ns] | steps per doStep | / exponential Euler (goal <= 5) | scalar path [ns] | scalar / lanes |"
    );
    println!("|---|---|---|---|---|---|");
    println!("| exponential Euler, step 1 ms | {euler:.1} | 10 | 1 | | |");
    for (scheme, tolerance, name) in [
        (RosenbrockScheme::Exprb43, 1e-6, "default at tolerance 1e-6 (exprb43)"),
        (RosenbrockScheme::Exprb54s4, 1e-9, "default at tolerance 1e-9 (exprb54s4)"),
    ] {
        if !schemes.is_empty() && !schemes.iter().any(|s| name.contains(s.as_str())) {
            continue;
        }
        let method = ExponentialRosenbrock::new(scheme, tolerance);
        let (lanes, steps) = measure(&cloud, Some((method, true)));
        let ratio = lanes / euler;
        if scalar_too {
            let (scalar, _) = measure(&cloud, Some((method, false)));
            println!("| {name} | {lanes:.1} | {steps:.2} | {ratio:.2} | {scalar:.1} | {:.2} |", scalar / lanes);
        } else {
            println!("| {name} | {lanes:.1} | {steps:.2} | {ratio:.2} | | |");
        }
    }
}
