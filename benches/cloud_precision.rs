//! The cloud's work–precision table (issue M): a polydisperse cloud of 10⁴ parcels over 1 s, the
//! error against a tight reference versus the cost, for the default method at tolerances 1e-3 to
//! 1e-10 and for exponential Euler at fixed steps, side by side in one run.
//!
//! ```text
//! cargo bench --bench cloud_precision              # 10⁴ parcels, the full sweep
//! cargo bench --bench cloud_precision -- --quick   # 10³ parcels, fewer points
//! ```
//!
//! The cloud: quartz sand, radii log-normal between 10 and 100 µm, thrown at up to 5 m/s into a
//! 0.3 m/s updraft of air, drag, gravity and buoyancy; doSteps of 10 ms, all cores (the instance's
//! default threads). The reference is the default method at tolerance 1e-13, and dopri5 at 1e-13
//! says how far that reference is from another method's. The error of a run: the largest distance
//! of a parcel's position from the reference's at 1 s, over the largest distance a parcel travelled
//! (and the same for the velocity over the largest speed); its cost: the wall time of the 100
//! doSteps, the median of three runs. Writes `target/bench/cloud_precision.csv`;
//! `benches/plot_cloud_precision.py` draws it.

use std::io::Write;
use std::time::Instant;

use particle_drag_fmu::model::Instance;
use particle_drag_fmu::model::layout::Quantity;

#[path = "support/machine.rs"]
mod machine;
#[path = "support/instance.rs"]
mod support;
use support::{instance, median};

/// The communication step \[s\].
const INTERVAL: f64 = 1e-2;
/// The doSteps of one run (1 s).
const CALLS: usize = 100;

/// The cloud of `n` parcels, integrated by `solver` (the lines of a `[solver]` table).
fn scene(n: usize, solver: &str) -> String {
    format!(
        "[model]\nname = \"CloudPrecision\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = {n}\nseed = 5\n\
         radius = {{ lognormal = {{ median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 }} }}\n\
         density = 2650.0\n\
         initial_velocity = {{ box = {{ min = [-5.0, -5.0, -5.0], max = [5.0, 5.0, 5.0] }} }}\n\
         [effects.gravity]\n[effects.buoyancy]\n[solver]\n{solver}\n\
         [outputs]\nparticle = [\"position\", \"velocity\"]\nsolver = [\"steps\"]\n"
    )
}

/// The positions and velocities of every parcel, in parcel order.
struct State {
    position: Vec<[f64; 3]>,
    velocity: Vec<[f64; 3]>,
}

/// `quantity` (3 components) of each of the `n` parcels of `i`.
fn read(i: &mut Instance, quantity: Quantity, n: usize) -> Vec<[f64; 3]> {
    let layout = i.layout();
    let vrs: Vec<u32> = (0..n)
        .flat_map(|p| (0..3).map(move |c| (p, c)))
        .map(|(p, c)| layout.parcel_vr(quantity, p, c).unwrap())
        .collect();
    let mut values = vec![0.0; vrs.len()];
    i.get_real(&vrs, &mut values).unwrap();
    values.chunks(3).map(|v| [v[0], v[1], v[2]]).collect()
}

/// One run of the cloud of `n` parcels by `solver`: its state at the start and at 1 s, the
/// median wall time of `repeats` runs \[s\] and the internal particle-steps of one run.
fn run(n: usize, solver: &str, repeats: usize) -> (State, State, f64, u64) {
    let mut i = instance(&scene(n, solver));
    let start = State {
        position: read(&mut i, Quantity::ParcelPosition, n),
        velocity: read(&mut i, Quantity::ParcelVelocity, n),
    };
    let snapshot = i.get_fmu_state(None).unwrap();
    let steps_vr = i.layout().find("solver.steps").unwrap();
    let mut times = Vec::new();
    let mut steps = 0;
    for _ in 0..repeats {
        i.set_fmu_state(snapshot).unwrap();
        steps = 0;
        let begin = Instant::now();
        for _ in 0..CALLS {
            let t = i.last_successful_time();
            i.do_step(t, INTERVAL).unwrap();
            let mut out = [0];
            i.get_integer(&[steps_vr], &mut out).unwrap();
            steps += out[0] as u64;
        }
        times.push(begin.elapsed().as_secs_f64());
    }
    let end = State {
        position: read(&mut i, Quantity::ParcelPosition, n),
        velocity: read(&mut i, Quantity::ParcelVelocity, n),
    };
    (start, end, median(times), steps)
}

/// The largest |a − b| over parcels (Euclidean per parcel).
fn largest_distance(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt())
        .fold(0.0, f64::max)
}

/// A run's errors against `reference`: position over the largest distance travelled, velocity
/// over the largest speed at 1 s.
fn errors(end: &State, reference: &State, start: &State) -> (f64, f64) {
    let travelled = largest_distance(&reference.position, &start.position);
    let speed = largest_distance(&reference.velocity, &vec![[0.0; 3]; reference.velocity.len()]);
    (
        largest_distance(&end.position, &reference.position) / travelled,
        largest_distance(&end.velocity, &reference.velocity) / speed,
    )
}

fn main() {
    println!("{}", machine::describe());
    let quick = std::env::args().any(|a| a == "--quick");
    let n = if quick { 1_000 } else { 10_000 };
    let repeats = if quick { 1 } else { 3 };
    let tolerances: Vec<f64> = if quick { vec![1e-3, 1e-6, 1e-9] } else { (3..=10).map(|k| 10f64.powi(-k)).collect() };
    let steps: Vec<f64> = if quick { vec![1e-2, 1e-3, 1e-4] } else { vec![1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5] };
    println!(
        "The cloud's work-precision: {n} parcels over 1 s in doSteps of {} ms, {} threads; the median of {repeats} runs",
        INTERVAL * 1e3,
        rayon::current_num_threads()
    );
    let (start, reference, ..) = run(n, "tolerance = 1e-13", 1);
    let (_, other, ..) = run(n, "method = \"dopri5\"\ntolerance = 1e-13", 1);
    let (p, v) = errors(&other, &reference, &start);
    println!(
        "reference: the default method at 1e-13; dopri5 at 1e-13 differs from it by {p:.1e} (position), {v:.1e} (velocity)"
    );
    println!();
    println!(
        "| method | tolerance or step | position error | velocity error | wall time [ms] | particle-steps | ns per particle-step |"
    );
    println!("|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    let cases = tolerances.iter().map(|t| ("exponential_rosenbrock", *t, format!("tolerance = {t:e}"))).chain(
        steps.iter().map(|h| ("exponential_euler", *h, format!("method = \"exponential_euler\"\nstep = {h:e}"))),
    );
    for (method, setting, solver) in cases {
        let (_, end, seconds, particle_steps) = run(n, &solver, repeats);
        let (p, v) = errors(&end, &reference, &start);
        let ns = seconds * 1e9 / particle_steps as f64;
        println!("| {method} | {setting:e} | {p:.2e} | {v:.2e} | {:.1} | {particle_steps} | {ns:.1} |", seconds * 1e3);
        rows.push(format!("{method},{setting:e},{p:e},{v:e},{seconds:e},{particle_steps}"));
    }
    std::fs::create_dir_all("target/bench").unwrap();
    let path = "target/bench/cloud_precision.csv";
    let mut file = std::fs::File::create(path).unwrap();
    writeln!(file, "method,setting,position_error,velocity_error,seconds,particle_steps").unwrap();
    for row in rows {
        writeln!(file, "{row}").unwrap();
    }
    println!();
    println!("wrote {path}");
}
