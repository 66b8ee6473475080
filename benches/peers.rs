//! Peer (d) of `benches/peers.py`: the Rust core with no FMI in between.
//!
//! ```text
//! cargo bench --bench peers -- [--steps=N] [--step=H] [--samples=S] [--sample-seconds=T]
//!                              [--trajectories=DIR] SCENE.toml...
//! ```
//!
//! Each scene file is read as `cargo xtask scene` reads it ([`Scene::parse`]) and integrated at
//! its start values, the way its FMU does at the default method and tolerance: a fresh
//! [`Integrator`] per run, a [`Problem`] per communication step (built as `fmi2DoStep` builds
//! it: the particle, the fluid inputs held, the forces the scene declares with their switches at
//! their start values, no fluid acceleration), `N` communication steps of `H` seconds (default
//! 100 of 0.01 s). So its trajectory is the FMU's to the bit, which `benches/peers.py` checks.
//!
//! Timing: one unmeasured run per scene (it warms the caches and writes the trajectory, with
//! `--trajectories`, to `DIR/<model name>.csv`: `t,x,y,z,vx,vy,vz`, shortest round-trip
//! decimals), then `S` samples (default 31), the scenes interleaved within each round so that a
//! shared machine's drift hits every scene alike; a sample is as many back-to-back runs as last
//! at least `T` seconds (default 0.02). Printed on stdout as CSV, one line per scene: the median,
//! quartiles and extremes over the samples of seconds per communication step.

use std::time::Instant;

use particle_drag_fmu::physics::{Fluid, Forces, Particle, Vec3};
use particle_drag_fmu::scene::Scene;
use particle_drag_fmu::solver::{Integrator, Method, MethodKind, Problem, State};

/// The CSV columns of stdout.
const HEADER: &str = "scene,method,tolerance,comm_step,steps,samples,runs_per_sample,median_s_per_step,\
                      q1_s_per_step,q3_s_per_step,min_s_per_step,max_s_per_step,internal_steps_per_step";

/// A scene at its start values, ready to integrate.
struct Case {
    name: String,
    particle: Particle,
    fluid: Fluid,
    forces: Forces,
    initial: State,
    method: MethodKind,
    tolerance: f64,
    /// `solver.step`: `None` = one step per communication step (fixed-step methods only).
    step: Option<f64>,
}

fn vec3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

impl Case {
    /// The scene in file `path`, as its FMU has it after fmi2ExitInitializationMode with every
    /// start value kept.
    fn read(path: &str) -> Case {
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let scene = Scene::parse(path, &text).unwrap_or_else(|e| panic!("{e}"));
        // A declared switch acts at its start value; an effect without a switch always acts.
        let forces = scene.effects.forces(false);
        let p = &scene.particle;
        let f = &scene.fluid;
        Case {
            name: scene.name.clone(),
            particle: Particle { radius: p.radius.value, density: p.density.value },
            fluid: Fluid { velocity: vec3(f.velocity.value), density: f.density.value, viscosity: f.viscosity.value },
            forces,
            initial: State { position: vec3(p.initial_position.value), velocity: vec3(p.initial_velocity.value) },
            method: scene.solver.method,
            tolerance: scene.solver.tolerance.value,
            step: (scene.solver.step.value > 0.0).then_some(scene.solver.step.value),
        }
    }

    /// One run of `steps` communication steps of `h`: the states at the communication points
    /// (when `record`) and the internal steps accepted.
    fn run(&self, steps: usize, h: f64, record: bool) -> (Vec<State>, u64) {
        let mut integrator = Integrator::new(self.method, self.tolerance, self.step);
        let mut state = self.initial;
        let mut states = Vec::with_capacity(if record { steps + 1 } else { 0 });
        if record {
            states.push(state);
        }
        let mut internal = 0;
        for _ in 0..steps {
            let problem = Problem::new(&self.particle, &self.fluid, &self.forces, Vec3::zeros());
            let (next, stats) = integrator.advance(&problem, &state, h).expect("the scene integrates");
            state = std::hint::black_box(next);
            internal += stats.accepted;
            if record {
                states.push(state);
            }
        }
        (states, internal)
    }
}

/// `t,x,y,z,vx,vy,vz` at the communication points, in shortest round-trip decimals.
fn write_trajectory(path: &std::path::Path, states: &[State], h: f64) {
    let mut text = String::from("t,x,y,z,vx,vy,vz\n");
    for (k, s) in states.iter().enumerate() {
        let (x, v) = (s.position, s.velocity);
        text += &format!("{:?},{:?},{:?},{:?},{:?},{:?},{:?}\n", k as f64 * h, x.x, x.y, x.z, v.x, v.y, v.z);
    }
    std::fs::write(path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

/// The q-quantile of sorted `values` (linear between order statistics).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let at = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (at.floor() as usize, at.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo as f64)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let flag = |name: &str| args.iter().find_map(|a| a.strip_prefix(name));
    let number = |name: &str, default: f64| flag(name).map_or(default, |v| v.parse().expect("a number"));
    let steps = number("--steps=", 100.0) as usize;
    let h = number("--step=", 0.01);
    let samples = (number("--samples=", 31.0) as usize).max(1);
    let sample_seconds = number("--sample-seconds=", 0.02);
    let trajectories = flag("--trajectories=").map(std::path::PathBuf::from);
    let cases: Vec<Case> = args.iter().filter(|a| !a.starts_with("--")).map(|p| Case::read(p)).collect();
    assert!(!cases.is_empty(), "usage: peers [--steps=N] [--step=H] [--samples=S] SCENE.toml...");
    assert!(steps > 0 && h > 0.0, "--steps and --step must be > 0");

    // The unmeasured run: trajectory, internal steps, and how many runs make a sample.
    let mut runs_per_sample = Vec::new();
    let mut internal = Vec::new();
    for case in &cases {
        let start = Instant::now();
        let (states, accepted) = case.run(steps, h, true);
        let seconds = start.elapsed().as_secs_f64().max(1e-9);
        if let Some(dir) = &trajectories {
            std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
            write_trajectory(&dir.join(format!("{}.csv", case.name)), &states, h);
        }
        runs_per_sample.push((sample_seconds / seconds).ceil().max(1.0) as usize);
        internal.push(accepted as f64 / steps as f64);
    }

    let mut per_step = vec![Vec::with_capacity(samples); cases.len()];
    for _ in 0..samples {
        for (i, case) in cases.iter().enumerate() {
            let start = Instant::now();
            for _ in 0..runs_per_sample[i] {
                std::hint::black_box(case.run(steps, h, false));
            }
            per_step[i].push(start.elapsed().as_secs_f64() / (runs_per_sample[i] * steps) as f64);
        }
    }

    println!("{HEADER}");
    for (i, case) in cases.iter().enumerate() {
        let sorted = &mut per_step[i];
        sorted.sort_by(f64::total_cmp);
        println!(
            "{},{},{:?},{h:?},{steps},{samples},{},{:e},{:e},{:e},{:e},{:e},{:?}",
            case.name,
            case.method.name(),
            case.tolerance,
            runs_per_sample[i],
            quantile(sorted, 0.5),
            quantile(sorted, 0.25),
            quantile(sorted, 0.75),
            sorted[0],
            sorted[sorted.len() - 1],
            internal[i],
        );
    }
}
