//! A fed riser at 10⁵ parcels in flight: what injection, located crossings and walls cost over
//! the same cloud without them, measured side by side in one run.
//!
//! ```text
//! cargo bench --bench fed_cost              # 10⁵ parcels
//! cargo bench --bench fed_cost -- --quick   # 10⁴ parcels, fewer repetitions
//! ```
//!
//! Both clouds: 20 µm sand (log-normal radius, 5–60 µm) in a 1 m/s updraft with gravity, drawn
//! over a 0.1 m × 0.1 m × 2 m riser, moving with the gas ± 0.3 m/s. The closed cloud has no domain:
//! nothing leaves, nothing enters. The fed riser has the same N parcels at the start in a cloud
//! of 1.3 N slots, outlets at the top and the bottom, reflecting side walls, and a feed at the
//! rate that replaces what leaves (N over the rise time), its newcomers thrown at ± 2 m/s
//! sideways so that they hit the walls. The two alternate, doStep by doStep (10 ms), after both
//! have run 1 s (the fed riser towards its steady state); each figure is the median over the pairs of
//! ns per parcel in flight per doStep, on all cores.

use std::time::Instant;

use particle_drag_fmu::model::{Instance, Status};

#[path = "support/instance.rs"]
mod support;
use support::{instance, median};

/// The communication step \[s\].
const INTERVAL: f64 = 1e-2;

/// The closed cloud of `n` parcels by `method`.
fn closed(n: usize, method: &str) -> String {
    format!(
        "[model]\nname = \"Closed\"\n[fluid]\nvelocity = [0.0, 0.0, 1.0]\n[cloud]\ncount = {n}\nseed = 3\n\
         radius = {{ lognormal = {{ median = 2e-5, geometric_std = 1.5, min = 5e-6, max = 6e-5 }} }}\n\
         initial_position = {{ box = {{ min = [-0.05, -0.05, 0.0], max = [0.05, 0.05, 2.0] }} }}\n\
         initial_velocity = {{ box = {{ min = [-0.3, -0.3, 0.7], max = [0.3, 0.3, 1.3] }} }}\n\
         [effects.gravity]\n[solver]\n{method}\n[outputs]\ncloud = [\"count\", \"mass\"]\nsolver = [\"steps\"]\n"
    )
}

/// The fed riser: the closed cloud's `n` parcels in 1.3 `n` slots, fed at `n` per 2 s.
fn fed(n: usize, method: &str) -> String {
    let capacity = n + 3 * n / 10;
    closed(n, method)
        .replace("name = \"Closed\"", "name = \"Fed\"")
        .replace(&format!("count = {n}\n"), &format!("count = {capacity}\ninitial = {n}\n"))
        .replace("cloud = [\"count\", \"mass\"]", "cloud = [\"count\", \"mass\", \"escaped\"]")
        + &format!(
            "[cloud.domain]\nmin = [-0.05, -0.05, 0.0]\nmax = [0.05, 0.05, 2.0]\nfaces = [\"top\", \"bottom\"]\n\
             walls = {{ west = \"reflect\", east = \"reflect\", south = \"reflect\", north = \"reflect\" }}\n\
             restitution = 0.8\nfriction = 0.1\n\
             [cloud.injection]\nmass_flow = 1e-3\nparcels_per_second = {}\n\
             position = {{ box = {{ min = [-0.04, -0.04, 0.05], max = [0.04, 0.04, 0.1] }} }}\n\
             velocity = {{ box = {{ min = [-2.0, -2.0, 0.5], max = [2.0, 2.0, 1.5] }} }}\n\
             radius = {{ lognormal = {{ median = 2e-5, geometric_std = 1.5, min = 5e-6, max = 6e-5 }} }}\n",
            n as f64 / 2.0
        )
}

/// The Integer `name` of `i`.
fn integer(i: &mut Instance, name: &str) -> i32 {
    let vr = i.layout().find(name).unwrap();
    let mut out = [0];
    i.get_integer(&[vr], &mut out).unwrap();
    out[0]
}

/// One doStep of `i`: seconds, the parcels in flight during it (the mean of before and after),
/// and the internal steps its parcels took (`solver.steps`: a newcomer's from its injection on;
/// a crossing's trial integrations are not counted).
fn step(i: &mut Instance) -> (f64, f64, f64) {
    let before = integer(i, "cloud.count");
    let t = i.last_successful_time();
    let begin = Instant::now();
    assert_eq!(i.do_step(t, INTERVAL).unwrap(), Status::Ok);
    let seconds = begin.elapsed().as_secs_f64();
    (seconds, 0.5 * f64::from(before + integer(i, "cloud.count")), f64::from(integer(i, "solver.steps")))
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (n, pairs) = if quick { (10_000, 10) } else { (100_000, 20) };
    println!(
        "A fed riser ({n} parcels at the start, fed at {} parcels/s, outlets at the top and bottom, reflecting side \
         walls) against the same cloud closed (no domain, no feed), alternating doSteps of {} ms on {} threads: \
         ns per parcel in flight per doStep, median of {pairs} pairs.",
        n / 2,
        INTERVAL * 1e3,
        rayon::current_num_threads()
    );
    println!();
    println!(
        "| method | closed: ns per parcel-step | fed: ns per parcel-step | fed / closed | closed: ns per parcel per \
         doStep | fed: ns per parcel per doStep | fed / closed | parcels in flight (fed) | injected, left per doStep |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for method in ["method = \"exponential_euler\"\nstep = 1e-3", "method = \"exponential_rosenbrock\""] {
        let mut closed = instance(&closed(n, method));
        let mut fed = instance(&fed(n, method));
        // A second of each first: towards the fed riser's steady state, and past the start's
        // relaxation in both (the default method's steps grow as the slips settle).
        for _ in 0..(1.0 / INTERVAL) as usize {
            step(&mut closed);
            step(&mut fed);
        }
        let escaped = |i: &mut Instance| integer(i, "cloud.escaped_count");
        let left_before = escaped(&mut fed);
        let (mut per_step, mut per_parcel, mut flight) =
            ([Vec::new(), Vec::new()], [Vec::new(), Vec::new()], Vec::new());
        for _ in 0..pairs {
            for (k, i) in [&mut closed, &mut fed].into_iter().enumerate() {
                let (seconds, count, steps) = step(i);
                per_step[k].push(seconds / steps * 1e9);
                per_parcel[k].push(seconds / count * 1e9);
                if k == 1 {
                    flight.push(count);
                }
            }
        }
        let left = f64::from(escaped(&mut fed) - left_before) / pairs as f64;
        let ratio = |x: &[Vec<f64>; 2]| median(x[0].iter().zip(&x[1]).map(|(a, b)| b / a).collect());
        let name = method.lines().next().unwrap().trim_start_matches("method = ").trim_matches('"');
        println!(
            "| {name} | {:.1} | {:.1} | {:.3} | {:.1} | {:.1} | {:.3} | {:.0} | {:.0}, {left:.0} |",
            median(per_step[0].clone()),
            median(per_step[1].clone()),
            ratio(&per_step),
            median(per_parcel[0].clone()),
            median(per_parcel[1].clone()),
            ratio(&per_parcel),
            median(flight),
            n as f64 / 2.0 * INTERVAL
        );
    }
}
