//! Clouds: nanoseconds per particle-step of the batch kernel, next to reference loops.
//!
//! ```text
//! cargo bench --bench cloud_cost              # N = 1, 10³, 10⁴, 10⁵
//! cargo bench --bench cloud_cost -- --quick   # N up to 10⁴, fewer and shorter repetitions
//! scripts/bench-cloud                         # both, for a baseline and a native build
//! ```
//!
//! Sand-like grains (radius 10–100 µm log-uniform, 2650 kg/m³, seeded) thrown at up to 5 m/s
//! into still air, drag only (Schiller–Naumann), exponential Euler with a fixed internal step of
//! 1 ms: one call advances every particle by a 10 ms communication step in 10 internal steps.
//! Rows:
//!
//! * (a) a reference scalar loop: plain Rust over the same arrays, std's `powf` and `exp_m1`, no
//!   slip dropping and no fallbacks;
//! * (b) the same, four particles at a time with `wide::f64x4` (its `powf` and `exp`; it has no
//!   `expm1`, so φ₁ = (eᶻ − 1)/z where |z| ≥ 1). `wide` picks its instruction set when it is
//!   compiled: SSE2 in a baseline build, AVX2 (and AVX-512VL, still four lanes) with
//!   `-C target-cpu=native`;
//! * (c) `solver::batch::exponential_euler`, one call for the whole cloud, on this thread (the
//!   kernel picks its instruction set at run time: the table says which). One particle still
//!   costs a group of 8 lanes. In a native build LLVM tunes every variant for the build
//!   machine, which on a Sapphire Rapids means 256-bit vectors in the AVX-512 variant too (its
//!   tuning prefers them), so the baseline build is the kernel's real figure;
//! * (d) the kernel per block of 256 particles, from rayon: on a 1-thread pool and on all cores
//!   (the N = 1 figure is mostly the cost of a parallel call).
//!
//! Then the cloud model (the instance's doStep) on one thread and on all, and, for N ≥ 10⁴, its
//! speed-up on all threads against this machine's own for two independent processes of (b) in
//! the same run (issue M: at least 0.9 of it), each process a fresh run of this binary.
//!
//! Each figure is the median of several repetitions of at least 50 ms each (10 ms with
//! `--quick`). A repetition starts the cloud from its initial state, and so does every tenth
//! communication step within it (a copy of 48 bytes per particle per 100 particle-steps, inside
//! the timing): the grains decelerate over the run, and left alone for minutes of simulated time
//! their slip would decay into the range where every method changes its cost (subnormal
//! arithmetic, the kernel's scalar fallback).

use std::time::Instant;

use particle_drag_fmu::physics::{Fluid, Forces, Particle, Vec3};
use particle_drag_fmu::solver::Problem;
use particle_drag_fmu::solver::batch::{self, BatchFluid, BatchProblem, BatchState};
use rayon::prelude::*;
use wide::{CmpLt, f64x4};

#[path = "support/machine.rs"]
mod machine;

/// The communication step \[s\].
const INTERVAL: f64 = 1e-2;
/// The internal step \[s\]: 10 per communication step.
const STEP: f64 = 1e-3;
/// Internal steps per communication step.
const STEPS: u64 = 10;
/// The block the rayon rows hand to the kernel.
const BLOCK: usize = 256;
/// Communication steps between two restarts from the initial state.
const RESTART: usize = 10;

/// How long and how often to measure.
#[derive(Clone, Copy)]
struct Options {
    quick: bool,
    repetitions: usize,
    min_seconds: f64,
}

impl Options {
    fn from_args() -> Self {
        // `cargo bench` passes `--bench`; anything but `--quick` is ignored.
        let quick = std::env::args().any(|a| a == "--quick");
        if quick {
            Options { quick, repetitions: 3, min_seconds: 0.01 }
        } else {
            Options { quick, repetitions: 7, min_seconds: 0.05 }
        }
    }

    fn sizes(&self) -> Vec<usize> {
        if self.quick { vec![1, 1_000, 10_000] } else { vec![1, 1_000, 10_000, 100_000] }
    }
}

/// The per-particle constants, structure of arrays, as the kernel takes them.
struct Constants {
    stokes_coefficient: Vec<f64>,
    reynolds_per_speed: Vec<f64>,
    inverse_mass: Vec<f64>,
    forcing: [Vec<f64>; 3],
}

/// Positions and velocities, structure of arrays.
#[derive(Clone)]
struct Motion {
    position: [Vec<f64>; 3],
    velocity: [Vec<f64>; 3],
}

/// A cloud of `n` particles in still air, and its fluid.
struct Cloud {
    constants: Constants,
    initial: Motion,
    motion: Motion,
    fluid_velocity: [f64; 3],
}

impl Cloud {
    fn new(n: usize) -> Self {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut uniform = move || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let fluid = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
        let mut constants = Constants {
            stokes_coefficient: Vec::with_capacity(n),
            reynolds_per_speed: Vec::with_capacity(n),
            inverse_mass: Vec::with_capacity(n),
            forcing: Default::default(),
        };
        let mut initial = Motion { position: Default::default(), velocity: Default::default() };
        for _ in 0..n {
            let radius = (10e-6f64.ln() + (100e-6f64.ln() - 10e-6f64.ln()) * uniform()).exp();
            let particle = Particle { radius, density: 2650.0 };
            let problem = Problem::new(&particle, &fluid, &Forces::DRAG_ONLY, Vec3::zeros());
            constants.stokes_coefficient.push(problem.drag.stokes_coefficient);
            constants.reynolds_per_speed.push(problem.drag.reynolds_per_speed);
            constants.inverse_mass.push(problem.drag.inverse_mass);
            for k in 0..3 {
                constants.forcing[k].push(problem.forcing[k]);
                initial.position[k].push(uniform() - 0.5);
                initial.velocity[k].push(5.0 * (2.0 * uniform() - 1.0));
            }
        }
        let motion = initial.clone();
        Cloud { constants, initial, motion, fluid_velocity: fluid.velocity.into() }
    }

    fn len(&self) -> usize {
        self.constants.inverse_mass.len()
    }

    fn restart(&mut self) {
        for k in 0..3 {
            self.motion.position[k].copy_from_slice(&self.initial.position[k]);
            self.motion.velocity[k].copy_from_slice(&self.initial.velocity[k]);
        }
    }

    /// Bytes per particle the kernel reads (constants) and reads and writes (state).
    fn bytes_per_particle() -> (usize, usize) {
        (6 * size_of::<f64>(), 6 * size_of::<f64>())
    }
}

// ---------------------------------------------------------------------------------------------
// (a) and (b): the reference loops.

/// The internal steps of one communication step (s, h), as the solver takes them.
fn steps() -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut s = 0.0;
    while s < INTERVAL {
        let remaining = INTERVAL - s;
        let h = STEP.min(remaining);
        let last = h >= remaining * (1.0 - 1e-9);
        let h = if last { remaining } else { h };
        out.push((s, h));
        s = if last { INTERVAL } else { s + h };
    }
    assert_eq!(out.len() as u64, STEPS);
    out
}

/// 1/(j+2)! for j = 0..17: φ₂(z) = Σ z^j/(j+2)!.
fn phi2_series() -> [f64; 17] {
    let mut c = [0.0; 17];
    let mut value = 0.5;
    for (j, c) in c.iter_mut().enumerate() {
        *c = value;
        value /= (j + 3) as f64;
    }
    c
}

/// (a): one particle after another, one step after another; std's powf and exp_m1.
fn reference_scalar(cloud: &mut Cloud, steps: &[(f64, f64)], series: &[f64; 17]) {
    let c = &cloud.constants;
    let u = cloud.fluid_velocity;
    let m = &mut cloud.motion;
    for i in 0..c.inverse_mass.len() {
        let mut x = [m.position[0][i], m.position[1][i], m.position[2][i]];
        let mut v = [m.velocity[0][i], m.velocity[1][i], m.velocity[2][i]];
        let forcing = [c.forcing[0][i], c.forcing[1][i], c.forcing[2][i]];
        for &(_, h) in steps {
            let w = [v[0] - u[0], v[1] - u[1], v[2] - u[2]];
            let speed = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
            let q = 0.15 * (c.reynolds_per_speed[i] * speed).powf(0.687);
            let beta = c.stokes_coefficient[i] * (1.0 + q) * c.inverse_mass[i];
            let z = -beta * h;
            let (phi1, phi2) = if z.abs() < 1.0 {
                let phi2 = series.iter().rev().fold(0.0, |p, c| p * z + c);
                (1.0 + z * phi2, phi2)
            } else {
                let phi1 = z.exp_m1() / z;
                (phi1, (phi1 - 1.0) / z)
            };
            for k in 0..3 {
                let f0 = forcing[k] - beta * w[k];
                x[k] += h * w[k] + h * h * phi2 * f0 + u[k] * h;
                v[k] = w[k] + h * phi1 * f0 + u[k];
            }
        }
        for k in 0..3 {
            m.position[k][i] = x[k];
            m.velocity[k][i] = v[k];
        }
    }
}

/// Four lanes of `slice` from `i`, padded with zeros.
fn load4(slice: &[f64], i: usize) -> f64x4 {
    let mut lanes = [0.0; 4];
    let len = 4.min(slice.len() - i);
    lanes[..len].copy_from_slice(&slice[i..i + len]);
    f64x4::new(lanes)
}

fn store4(value: f64x4, slice: &mut [f64], i: usize) {
    let len = 4.min(slice.len() - i);
    slice[i..i + len].copy_from_slice(&value.to_array()[..len]);
}

/// (b): (a) with `wide::f64x4`, four particles at a time; both φ branches, blended.
fn reference_wide(cloud: &mut Cloud, steps: &[(f64, f64)], series: &[f64; 17]) {
    let c = &cloud.constants;
    let u = cloud.fluid_velocity.map(f64x4::splat);
    let m = &mut cloud.motion;
    let one = f64x4::splat(1.0);
    for i in (0..c.inverse_mass.len()).step_by(4) {
        let (sc, rps, im) =
            (load4(&c.stokes_coefficient, i), load4(&c.reynolds_per_speed, i), load4(&c.inverse_mass, i));
        let forcing = [load4(&c.forcing[0], i), load4(&c.forcing[1], i), load4(&c.forcing[2], i)];
        let mut x = [load4(&m.position[0], i), load4(&m.position[1], i), load4(&m.position[2], i)];
        let mut v = [load4(&m.velocity[0], i), load4(&m.velocity[1], i), load4(&m.velocity[2], i)];
        for &(_, h) in steps {
            let h = f64x4::splat(h);
            let w = [v[0] - u[0], v[1] - u[1], v[2] - u[2]];
            let speed = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
            let q = f64x4::splat(0.15) * (rps * speed).powf(0.687);
            let beta = sc * (one + q) * im;
            let z = -beta * h;
            let phi2_small = series.iter().rev().fold(f64x4::splat(0.0), |p, &c| p * z + f64x4::splat(c));
            let phi1_small = one + z * phi2_small;
            let phi1_large = (z.exp() - one) / z;
            let phi2_large = (phi1_large - one) / z;
            let small = z.abs().cmp_lt(one);
            let (phi1, phi2) = (small.blend(phi1_small, phi1_large), small.blend(phi2_small, phi2_large));
            for k in 0..3 {
                let f0 = forcing[k] - beta * w[k];
                x[k] += h * w[k] + h * h * phi2 * f0 + u[k] * h;
                v[k] = w[k] + h * phi1 * f0 + u[k];
            }
        }
        for k in 0..3 {
            store4(x[k], &mut m.position[k], i);
            store4(v[k], &mut m.velocity[k], i);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (c) and (d): the kernel.

/// The kernel's view of particles `range` of `constants`.
fn batch_problem<'a>(
    constants: &'a Constants,
    fluid_velocity: [f64; 3],
    range: std::ops::Range<usize>,
) -> BatchProblem<'a> {
    BatchProblem {
        law: particle_drag_fmu::physics::DragLaw::SchillerNaumann,
        stokes_coefficient: &constants.stokes_coefficient[range.clone()],
        reynolds_per_speed: &constants.reynolds_per_speed[range.clone()],
        inverse_mass: &constants.inverse_mass[range.clone()],
        forcing: [
            &constants.forcing[0][range.clone()],
            &constants.forcing[1][range.clone()],
            &constants.forcing[2][range],
        ],
        fluid: BatchFluid::Uniform { velocity: fluid_velocity, acceleration: [0.0; 3] },
    }
}

/// (c): one call for the whole cloud.
fn kernel_whole(cloud: &mut Cloud) {
    let problem = batch_problem(&cloud.constants, cloud.fluid_velocity, 0..cloud.len());
    let [x, y, z] = &mut cloud.motion.position;
    let [u, v, w] = &mut cloud.motion.velocity;
    let state = BatchState { position: [x, y, z].map(Vec::as_mut_slice), velocity: [u, v, w].map(Vec::as_mut_slice) };
    let steps = batch::exponential_euler(&problem, state, INTERVAL, Some(STEP)).expect("the cloud integrates");
    assert_eq!(steps, STEPS);
}

/// (d): blocks of [`BLOCK`] particles, in parallel on the current rayon pool.
fn kernel_blocks(cloud: &mut Cloud) {
    let (constants, fluid_velocity) = (&cloud.constants, cloud.fluid_velocity);
    let [x, y, z] = &mut cloud.motion.position;
    let [u, v, w] = &mut cloud.motion.velocity;
    let blocks: Vec<_> = x
        .chunks_mut(BLOCK)
        .zip(y.chunks_mut(BLOCK))
        .zip(z.chunks_mut(BLOCK))
        .zip(u.chunks_mut(BLOCK))
        .zip(v.chunks_mut(BLOCK))
        .zip(w.chunks_mut(BLOCK))
        .enumerate()
        .map(|(b, (((((x, y), z), u), v), w))| (b * BLOCK, BatchState { position: [x, y, z], velocity: [u, v, w] }))
        .collect();
    blocks.into_par_iter().for_each(|(start, state)| {
        let range = start..start + state.position[0].len();
        let problem = batch_problem(constants, fluid_velocity, range);
        let steps = batch::exponential_euler(&problem, state, INTERVAL, Some(STEP)).expect("the cloud integrates");
        assert_eq!(steps, STEPS);
    });
}

// ---------------------------------------------------------------------------------------------
// The harness.

/// One row of the table: a way to advance a whole cloud by one communication step.
struct Case {
    name: String,
    advance: Box<dyn FnMut(&mut Cloud)>,
}

fn reference_cases() -> Vec<Case> {
    let (steps, series) = (steps(), phi2_series());
    let (steps_b, series_b) = (steps.clone(), series);
    vec![
        Case {
            name: "(a) reference scalar loop (std powf, exp_m1)".into(),
            advance: Box::new(move |c| reference_scalar(c, &steps, &series)),
        },
        Case {
            name: format!("(b) reference wide::f64x4 loop ({})", wide_instruction_set()),
            advance: Box::new(move |c| reference_wide(c, &steps_b, &series_b)),
        },
    ]
}

fn kernel_cases() -> Vec<Case> {
    let single = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a 1-thread pool");
    let all = rayon::ThreadPoolBuilder::new().build().expect("a pool on all cores");
    let threads = all.current_num_threads();
    vec![
        Case {
            name: format!("(c) batch kernel, one call ({})", batch::instruction_set()),
            advance: Box::new(kernel_whole),
        },
        Case {
            name: format!("(d) kernel, blocks of {BLOCK}, rayon 1 thread"),
            advance: Box::new(move |c| single.install(|| kernel_blocks(c))),
        },
        Case {
            name: format!("(d) kernel, blocks of {BLOCK}, rayon {threads} threads"),
            advance: Box::new(move |c| all.install(|| kernel_blocks(c))),
        },
    ]
}

/// The instruction set `wide` was compiled for (its `f64x4` is 256 bits wide at most).
fn wide_instruction_set() -> &'static str {
    if cfg!(target_feature = "avx512f") {
        "AVX-512 build"
    } else if cfg!(target_feature = "avx2") {
        "AVX2 build"
    } else if cfg!(target_feature = "sse4.1") {
        "SSE4.1 build"
    } else {
        "SSE2 build"
    }
}

/// Median nanoseconds per particle-step of `case` on a cloud of `n`.
fn measure(case: &mut Case, n: usize, options: Options) -> f64 {
    let mut cloud = Cloud::new(n);
    let mut run = |cloud: &mut Cloud, calls: usize| {
        cloud.restart();
        let start = Instant::now();
        for call in 0..calls {
            if call > 0 && call % RESTART == 0 {
                cloud.restart();
            }
            (case.advance)(cloud);
        }
        std::hint::black_box(&cloud.motion);
        start.elapsed().as_secs_f64()
    };
    // Warm up, then size a repetition to the minimum duration.
    let mut calls = 1;
    while run(&mut cloud, calls) < options.min_seconds / 4.0 {
        calls *= 2;
    }
    let per_call = run(&mut cloud, calls) / calls as f64;
    let calls = ((options.min_seconds / per_call).ceil() as usize).max(1);
    let mut times: Vec<f64> = (0..options.repetitions).map(|_| run(&mut cloud, calls)).collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2] / (calls as f64 * n as f64 * STEPS as f64) * 1e9
}

/// `--reference-child N CALLS`: the machine-speed-up child ([`machine_speedup`]): `CALLS` calls of
/// the (b) reference loop over N particles; prints the seconds they took.
fn reference_child(args: &[String]) {
    let (n, calls): (usize, usize) = (args[0].parse().expect("N"), args[1].parse().expect("CALLS"));
    let mut case = reference_cases().swap_remove(1);
    let mut cloud = Cloud::new(n);
    let start = Instant::now();
    for call in 0..calls {
        if call > 0 && call % RESTART == 0 {
            cloud.restart();
        }
        (case.advance)(&mut cloud);
    }
    std::hint::black_box(&cloud.motion);
    println!("{}", start.elapsed().as_secs_f64());
}

/// This machine's own speed-up for two independent processes: the (b) reference loop over `n`
/// particles for about half a second (`ns` per particle-step), alone and then as two processes at
/// once, each in a fresh process of this binary; 2 × alone / the slower of the pair, the median of
/// three. The cloud's two-thread speed-up is measured against it: a machine whose two cores share
/// one memory system and one power budget does not give two of anything.
fn machine_speedup(n: usize, ns: f64, options: Options) -> f64 {
    let calls = ((if options.quick { 0.1 } else { 0.5 }) / (ns * 1e-9 * n as f64 * STEPS as f64)).ceil() as usize;
    let exe = std::env::current_exe().expect("the bench's own path");
    let spawn = || {
        std::process::Command::new(&exe)
            .args(["--reference-child", &n.to_string(), &calls.to_string()])
            .stdout(std::process::Stdio::piped())
            .spawn()
            .expect("a child process")
    };
    let seconds = |child: std::process::Child| -> f64 {
        let out = child.wait_with_output().expect("the child's output");
        String::from_utf8_lossy(&out.stdout).trim().parse().expect("the child's seconds")
    };
    let mut ratios: Vec<f64> = (0..3)
        .map(|_| {
            let alone = seconds(spawn());
            let (a, b) = (spawn(), spawn());
            let pair = seconds(a).max(seconds(b));
            2.0 * alone / pair
        })
        .collect();
    ratios.sort_by(f64::total_cmp);
    ratios[1]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--reference-child") {
        return reference_child(&args[i + 1..]);
    }
    let options = Options::from_args();
    println!("{}", machine::describe());
    let sizes = options.sizes();
    let mut cases: Vec<Case> = reference_cases().into_iter().chain(kernel_cases()).collect();
    println!(
        "Cloud cost: ns per particle-step (median of {} repetitions of >= {} ms); sand 10-100 µm in air, drag only,",
        options.repetitions,
        options.min_seconds * 1e3
    );
    println!(
        "exponential Euler, {STEPS} internal steps of {} ms per call. Kernel instruction set: {}; build: {}.",
        STEP * 1e3,
        batch::instruction_set(),
        wide_instruction_set()
    );
    println!();
    let width = cases.iter().map(|c| c.name.len()).max().unwrap_or(0).max(24);
    let header: Vec<String> = sizes.iter().map(|n| format!("N = {n}")).collect();
    println!("| {:width$} | {} |", "", header.iter().map(|h| format!("{h:>10}")).collect::<Vec<_>>().join(" | "));
    println!("|{}|{}", "-".repeat(width + 2), sizes.iter().map(|_| format!("{}|", "-".repeat(12))).collect::<String>());
    let mut results = vec![vec![0.0; sizes.len()]; cases.len()];
    for (row, case) in cases.iter_mut().enumerate() {
        for (col, &n) in sizes.iter().enumerate() {
            results[row][col] = measure(case, n, options);
        }
        let cells: Vec<String> = results[row].iter().map(|ns| format!("{ns:>10.2}")).collect();
        println!("| {:width$} | {} |", case.name, cells.join(" | "));
    }
    // The ratios, by row position: (a), (b), (c), (d) 1 thread, (d) all threads.
    let ratio = |name: &str, num: usize, den: usize| {
        let cells: Vec<String> =
            (0..sizes.len()).map(|col| format!("{:>10.2}", results[num][col] / results[den][col])).collect();
        println!("| {name:width$} | {} |", cells.join(" | "));
    };
    ratio("c/b (time, <1 = kernel faster)", 2, 1);
    ratio("c/a", 2, 0);
    ratio("speed-up, (d) 1 thread / all threads", 3, 4);
    let (constants, state) = Cloud::bytes_per_particle();
    println!();
    println!(
        "Kernel memory per particle: {constants} B of constants (Stokes coefficient, Re per speed, 1/m, forcing) + {state} B of \
         state (position, velocity) = {} B; plus, during a call, a copy of the start state ({state} B per particle of the \
         batch) for the rare failing fallback.",
        constants + state
    );
    let speedups = model_rows(&sizes, options);
    println!();
    println!(
        "Two cores: the cloud's speed-up on all threads against this machine's own for two independent processes of \
         the (b) reference loop (N >= 10^4, where the cloud runs on its threads):"
    );
    println!();
    println!("| N | machine: two processes of (b) | cloud row | cloud on all threads | cloud / machine |");
    println!("|---|---|---|---|---|");
    for (col, &n) in sizes.iter().enumerate().filter(|(_, n)| **n >= 10_000) {
        let machine = machine_speedup(n, results[1][col], options);
        for (name, cloud) in &speedups {
            println!("| {n} | {machine:.2} | {name} | {:.2} | {:.2} |", cloud[col], cloud[col] / machine);
        }
    }
}

/// A cloud scene of `n` sand parcels in air, thrown at up to 5 m/s: drag alone, or every effect
/// (with a fluid acceleration input, so the pressure-gradient and added-mass forces act), on an
/// instance pool of `threads` threads.
fn scene(n: usize, full: bool, method: &str, threads: usize) -> String {
    let effects = if full {
        "[effects.gravity]\n[effects.buoyancy]\n[effects.pressure_gradient]\n[effects.added_mass]\n\
         [effects.slip_correction]\n"
    } else {
        ""
    };
    format!(
        "[model]\nname = \"Bench\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = {n}\nseed = 3\nthreads = {threads}\n\
         radius = {{ lognormal = {{ median = 3e-5, geometric_std = 1.5, min = 1e-5, max = 1e-4 }} }}\n\
         initial_velocity = {{ box = {{ min = [-5.0, -5.0, -5.0], max = [5.0, 5.0, 5.0] }} }}\n{effects}\
         [solver]\nmethod = \"{method}\"\nstep = {STEP:e}\n[outputs]\ncloud = [\"mass\"]\nsolver = [\"steps\"]\n"
    )
}

/// Median ns per parcel-step (per internal step of one parcel) of fmi2DoStep-sized steps of
/// [`INTERVAL`] through the model's safe instance on `threads` threads, restarted from its start
/// every few steps.
fn model_ns(n: usize, full: bool, method: &str, threads: usize, options: Options) -> f64 {
    use particle_drag_fmu::description::Description;
    use particle_drag_fmu::model::layout::Layout;
    use particle_drag_fmu::model::{Instance, LogCategory, LogSink, Status};
    use particle_drag_fmu::scene::Scene;
    use std::sync::Arc;
    struct Quiet;
    impl LogSink for Quiet {
        fn log(&self, _: Status, _: LogCategory, _: &str) {}
    }
    let layout =
        Arc::new(Layout::build(&Scene::parse("bench.toml", &scene(n, full, method, threads)).unwrap()).unwrap());
    let mut i = Instance::new(Arc::clone(&layout), Description::guid_of(&layout), false, Box::new(Quiet));
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    if full {
        let vr = layout.find("fluid.acceleration.z").unwrap();
        i.set_real(&[vr], &[0.5]).unwrap();
    }
    let steps_vr = layout.find("solver.steps").unwrap();
    let start = i.get_fmu_state(None).unwrap();
    let run = |i: &mut Instance, calls: usize| {
        let mut steps = 0u64;
        let begin = Instant::now();
        for call in 0..calls {
            if call % RESTART == 0 {
                i.set_fmu_state(start).unwrap();
            }
            let t = i.last_successful_time();
            i.do_step(t, INTERVAL).unwrap();
            let mut out = [0];
            i.get_integer(&[steps_vr], &mut out).unwrap();
            steps += out[0] as u64;
        }
        (begin.elapsed().as_secs_f64(), steps)
    };
    let mut calls = 1;
    while run(&mut i, calls).0 < options.min_seconds / 4.0 {
        calls *= 2;
    }
    let (seconds, _) = run(&mut i, calls);
    let calls = ((options.min_seconds / (seconds / calls as f64)).ceil() as usize).max(1);
    let mut per: Vec<f64> = (0..options.repetitions)
        .map(|_| {
            let (seconds, steps) = run(&mut i, calls);
            seconds / steps as f64 * 1e9
        })
        .collect();
    per.sort_by(f64::total_cmp);
    per[per.len() / 2]
}

/// The cloud model itself (the safe instance: what fmi2DoStep runs), drag only and every effect,
/// with exponential Euler at a fixed step ([`STEPS`] per doStep) and the default method; returns
/// each row's speed-up on all threads over one, by size.
fn model_rows(sizes: &[usize], options: Options) -> Vec<(String, Vec<f64>)> {
    let mut speedups = Vec::new();
    let threads = rayon::current_num_threads();
    println!();
    println!(
        "The cloud model (Instance::do_step of {} ms, what fmi2DoStep runs; ns per parcel per internal step; \
         exponential Euler takes {STEPS} internal steps per doStep, the default method as many as its tolerance needs):",
        INTERVAL * 1e3
    );
    println!();
    let header: Vec<String> = sizes.iter().map(|n| format!("{:>10}", format!("N = {n}"))).collect();
    println!("| {:58} | {} |", "", header.join(" | "));
    println!("|{}|{}", "-".repeat(60), sizes.iter().map(|_| format!("{}|", "-".repeat(12))).collect::<String>());
    for full in [false, true] {
        // Per method, the cells on 1 thread and on all.
        let mut by_method: Vec<Vec<Vec<f64>>> = Vec::new();
        for method in ["exponential_euler", "exponential_rosenbrock"] {
            let mut per_thread = Vec::new();
            // The instance runs on its own pool, sized by `cloud.threads` (never rayon's global
            // one, so a 1-thread `install` here would not reach it).
            for pool in [1, threads] {
                let cells: Vec<f64> = sizes.iter().map(|&n| model_ns(n, full, method, pool, options)).collect();
                let name = format!(
                    "{}, {method}, {}",
                    if full { "every effect" } else { "drag only" },
                    if pool == 1 { "1 thread".to_string() } else { format!("{threads} threads") }
                );
                let text: Vec<String> = cells.iter().map(|ns| format!("{ns:>10.2}")).collect();
                println!("| {name:58} | {} |", text.join(" | "));
                per_thread.push(cells);
            }
            let speedup: Vec<f64> = per_thread[0].iter().zip(&per_thread[1]).map(|(a, b)| a / b).collect();
            let text: Vec<String> = speedup.iter().map(|x| format!("{x:>10.2}")).collect();
            println!("| {:58} | {} |", "  speed-up on all threads", text.join(" | "));
            speedups.push((format!("{}, {method}", if full { "every effect" } else { "drag only" }), speedup));
            by_method.push(per_thread);
        }
        // Issue M's goal: the default method's internal step costs at most 5× exponential Euler's.
        for (t, name) in [(0, "1 thread".to_string()), (1, format!("{threads} threads"))] {
            let text: Vec<String> =
                by_method[1][t].iter().zip(&by_method[0][t]).map(|(d, e)| format!("{:>10.2}", d / e)).collect();
            println!("| {:58} | {} |", format!("  default / exponential Euler, {name} (goal <= 5)"), text.join(" | "));
        }
    }
    let motion = std::mem::size_of::<particle_drag_fmu::model::cloud::Motion>();
    println!();
    println!(
        "Model memory per parcel: motion {motion} B (position, velocity, next step, carried force) twice (the step's \
         second buffer), radius and density 16 B, weight and entry time 16 B, slot and parcel index 8 B: {} B.",
        2 * motion + 16 + 16 + 8
    );
    speedups
}
