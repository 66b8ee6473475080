//! Cost of one communication step per method, early in a run and after a long settled run.
//!
//! ```text
//! cargo bench --bench step_cost
//! ```
//!
//! A 100 µm sand grain thrown into an upward air stream (gravity, buoyancy), 10 ms steps at
//! the default tolerance 1e-9 / one step per communication step. Printed: nanoseconds per communication
//! step over the first 20 s and over 2000 s, when the slip has long settled (this is where
//! subnormal slip components would slow every step down without
//! `Problem::without_negligible_slip`).

use std::time::Instant;

use particle_drag_fmu::physics::{Fluid, Forces, Particle, Vec3};
use particle_drag_fmu::solver::{Integrator, Method, MethodKind, Problem, State};

fn nanoseconds_per_step(kind: MethodKind, steps: usize) -> (f64, f64) {
    let particle = Particle { radius: 100e-6, density: 2650.0 };
    let fluid = Fluid { velocity: Vec3::new(0.0, 0.0, 1.0), density: 1.2, viscosity: 1.8e-5 };
    let body = Forces { gravity: Some(Vec3::new(0.0, 0.0, -9.80665)), buoyancy: true, ..Forces::DRAG_ONLY };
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

fn main() {
    println!("{:>26} {:>22} {:>22}", "method", "first 20 s [ns/step]", "2000 s [ns/step]");
    for kind in MethodKind::ALL {
        let (short, _) = nanoseconds_per_step(kind, 2_000);
        let (long, internal) = nanoseconds_per_step(kind, 200_000);
        println!("{:>26} {short:>22.0} {long:>22.0}   ({internal:.2} internal steps per step)", kind.name());
    }
}
