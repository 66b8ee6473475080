//! What a gas given per cell (`[fluid.profile]`) costs over the same gas uniform: a riser of 10⁴
//! parcels, its gas the same in every cell (so that only the cells' machinery differs: the cell
//! of each parcel, the located crossings of faces, the momentum kept per cell), side by side in
//! one run.
//!
//! ```text
//! cargo bench --bench profile_cost              # 10⁴ parcels
//! cargo bench --bench profile_cost -- --quick   # 10³ parcels, fewer pairs
//! cargo bench --bench profile_cost -- exponential_rosenbrock cell 1 --pairs 300   # one row
//! ```
//!
//! Other words keep only the rows whose method, interpolation or K each of them names (for a
//! profiler, or an A/B run of one row); `--pairs N` sets the number of pairs.
//!
//! The cloud: sand (log-normal radius 10–100 µm) over a 0.1 m × 0.1 m × 2 m riser in a 0.3 m/s
//! updraft with gravity and buoyancy, moving ± 0.3 m/s at the start, outlets at the top and the
//! bottom. The uniform cloud and the cloud of K cells alternate doSteps of 10 ms, after both have
//! run 0.5 s; each figure is the median over the pairs of ns per parcel per doStep, on all
//! cores, with the per-cell outputs read after each doStep as a coupled master would.

use std::time::Instant;

use particle_drag_fmu::model::{Instance, Status};

#[path = "support/instance.rs"]
mod support;
use support::{instance, median};

/// The communication step \[s\].
const INTERVAL: f64 = 1e-2;

/// The riser of `n` parcels by `method`, its gas uniform (`cells` = 0) or in `cells` cells of
/// `interpolation`.
fn riser(n: usize, method: &str, cells: usize, interpolation: &str) -> String {
    let (fluid, outputs) = match cells {
        0 => ("[fluid]\nvelocity = [0.0, 0.0, 0.3]\n".to_string(), "\"force_on_fluid\""),
        k => (
            format!(
                "[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[fluid.profile]\naxis = \"z\"\ncells = {k}\n\
                 interpolation = \"{interpolation}\"\n"
            ),
            "\"force_on_fluid\", \"count\"",
        ),
    };
    format!(
        "[model]\nname = \"Riser\"\n{fluid}[cloud]\ncount = {n}\nparcel_size = 1e4\nseed = 5\n\
         radius = {{ lognormal = {{ median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 }} }}\n\
         initial_position = {{ box = {{ min = [-0.05, -0.05, 0.0], max = [0.05, 0.05, 2.0] }} }}\n\
         initial_velocity = {{ box = {{ min = [-0.3, -0.3, 0.0], max = [0.3, 0.3, 0.6] }} }}\n\
         [cloud.domain]\nmin = [-0.05, -0.05, 0.0]\nmax = [0.05, 0.05, 2.0]\nfaces = [\"top\", \"bottom\"]\n\
         [effects.gravity]\n[effects.buoyancy]\n[solver]\n{method}\n[outputs]\ncloud = [{outputs}]\n"
    )
}

/// One doStep of `i` and a read of every Real output (what a coupled master reads): seconds.
fn step(i: &mut Instance, outputs: &[u32], values: &mut [f64]) -> f64 {
    let t = i.last_successful_time();
    let begin = Instant::now();
    assert_eq!(i.do_step(t, INTERVAL).unwrap(), Status::Ok);
    i.get_real(outputs, values).unwrap();
    begin.elapsed().as_secs_f64()
}

/// The value references of `i`'s Real outputs.
fn real_outputs(i: &Instance) -> Vec<u32> {
    use particle_drag_fmu::model::variables::{BaseType, Causality};
    let layout = i.layout();
    (0..layout.len() as u32)
        .filter(|&vr| {
            let v = layout.variable(vr).unwrap();
            v.causality == Causality::Output && v.base == BaseType::Real
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let quick = args.iter().any(|a| a == "--quick");
    let (n, mut pairs) = if quick { (1_000, 10) } else { (10_000, 30) };
    let mut words = Vec::new();
    let mut rest = args.iter().filter(|a| *a != "--quick");
    while let Some(arg) = rest.next() {
        if arg == "--pairs" {
            pairs = rest.next().and_then(|p| p.parse().ok()).expect("--pairs takes a number");
        } else {
            words.push(arg.as_str());
        }
    }
    println!(
        "A riser of {n} parcels, its gas uniform against the same gas in K cells, alternating doSteps of {} ms on \
         {} threads (each followed by a read of every Real output): ns per parcel per doStep, median of {pairs} pairs.",
        INTERVAL * 1e3,
        rayon::current_num_threads()
    );
    println!();
    println!(
        "| method | interpolation | K | uniform: ns per parcel per doStep | K cells: ns per parcel per doStep | K cells / uniform |"
    );
    println!("|---|---|---|---|---|---|");
    let methods = ["method = \"exponential_rosenbrock\"", "method = \"exponential_euler\"\nstep = 1e-3"];
    for (method, interpolation) in methods.iter().flat_map(|m| [(*m, "cell"), (*m, "linear")]) {
        let name = method.lines().next().unwrap().trim_start_matches("method = ").trim_matches('"');
        for cells in [1, 4, 16, 64] {
            let k = cells.to_string();
            if !words.iter().all(|w| [name, interpolation, k.as_str()].contains(w)) {
                continue;
            }
            let mut clouds = [instance(&riser(n, method, 0, "")), instance(&riser(n, method, cells, interpolation))];
            let outputs = clouds.each_ref().map(real_outputs);
            let mut values = outputs.each_ref().map(|o| vec![0.0; o.len()]);
            for _ in 0..(0.5 / INTERVAL) as usize {
                for k in 0..2 {
                    step(&mut clouds[k], &outputs[k], &mut values[k]);
                }
            }
            let mut seconds = [Vec::new(), Vec::new()];
            for _ in 0..pairs {
                for k in 0..2 {
                    seconds[k].push(step(&mut clouds[k], &outputs[k], &mut values[k]));
                }
            }
            let ratio = median(seconds[0].iter().zip(&seconds[1]).map(|(a, b)| b / a).collect());
            println!(
                "| {name} | {interpolation} | {cells} | {:.1} | {:.1} | {ratio:.3} |",
                median(seconds[0].clone()) / n as f64 * 1e9,
                median(seconds[1].clone()) / n as f64 * 1e9
            );
        }
    }
}
