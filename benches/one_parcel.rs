//! What a cloud of one parcel costs per doStep against the one-particle scene of the same grain
//! (issue M: at most 1.2×), side by side in one run, for exponential Euler at a fixed step and for
//! the default method.
//!
//! ```text
//! cargo bench --bench one_parcel              # 31 pairs of 2000 doSteps
//! cargo bench --bench one_parcel -- --quick   # 7 pairs of 500
//! ```
//!
//! The grain: 60 µm sand thrown at 2 m/s into a 0.3 m/s updraft, drag, gravity and buoyancy;
//! doSteps of 1 ms, exponential Euler at 1e-4 s (10 internal steps per doStep). The two instances
//! alternate blocks of doSteps, each block restarted from its instance's start; each figure is
//! the median over the pairs of ns per doStep, and the ratio the median of the pairs' ratios.

use std::time::Instant;

use particle_drag_fmu::model::{Instance, Status};

#[path = "support/instance.rs"]
mod support;
use support::{instance, median};

/// The communication step \[s\].
const INTERVAL: f64 = 1e-3;

/// The grain as a one-particle scene (`cloud` false) or as a cloud of one parcel, by `method`.
fn scene(cloud: bool, method: &str) -> String {
    let grain = if cloud {
        "[cloud]\ncount = 1\nradius = 3e-5\ndensity = 2650.0\ninitial_velocity = [2.0, 0.0, 0.0]\n"
    } else {
        "[particle]\nradius = 3e-5\ndensity = 2650.0\ninitial_velocity = [2.0, 0.0, 0.0]\n"
    };
    format!(
        "[model]\nname = \"OneGrain\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n{grain}\
         [effects.gravity]\n[effects.buoyancy]\n[solver]\n{method}\n"
    )
}

/// `calls` doSteps of `i` from its start state `start`: seconds.
fn block(i: &mut Instance, start: u64, calls: usize) -> f64 {
    i.set_fmu_state(start).unwrap();
    let begin = Instant::now();
    for _ in 0..calls {
        let t = i.last_successful_time();
        assert_eq!(i.do_step(t, INTERVAL).unwrap(), Status::Ok);
    }
    begin.elapsed().as_secs_f64()
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (pairs, calls) = if quick { (7, 500) } else { (31, 2000) };
    println!(
        "A cloud of one parcel against the one-particle scene of the same grain: ns per doStep of {} ms, \
         the median of {pairs} pairs of {calls} doSteps each (all cores: {} rayon threads)",
        INTERVAL * 1e3,
        rayon::current_num_threads()
    );
    println!();
    println!("| method | one-particle scene | cloud of one parcel | ratio (median of pairs) [min, max] |");
    println!("|---|---|---|---|");
    for (name, method) in [
        ("exponential Euler, step 1e-4 s", "method = \"exponential_euler\"\nstep = 1e-4"),
        ("default (exponential_rosenbrock)", ""),
    ] {
        let mut particle = instance(&scene(false, method));
        let mut cloud = instance(&scene(true, method));
        let starts = (particle.get_fmu_state(None).unwrap(), cloud.get_fmu_state(None).unwrap());
        // One block each first, so that both are warm.
        block(&mut particle, starts.0, calls);
        block(&mut cloud, starts.1, calls);
        let (mut a, mut b, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..pairs {
            let x = block(&mut particle, starts.0, calls) / calls as f64 * 1e9;
            let y = block(&mut cloud, starts.1, calls) / calls as f64 * 1e9;
            a.push(x);
            b.push(y);
            ratios.push(y / x);
        }
        let (lo, hi) = ratios.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), r| (lo.min(*r), hi.max(*r)));
        println!("| {name} | {:.0} ns | {:.0} ns | {:.3} [{lo:.3}, {hi:.3}] |", median(a), median(b), median(ratios));
    }
}
