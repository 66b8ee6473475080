//! The default `ParticleDrag.fmu` computes what it computed before scenes existed, to the bit.
//!
//! A regression pin: the fixture is this code's own earlier output, not an independent
//! reference (the physics is checked against references in `tests/physics.rs`, `hard_cases.rs`
//! and the Python tests). It holds existing users' results still, bit for bit.
//!
//! `tests/fixtures/default-scene-trajectories.txt` holds every Real output and `solver.steps`
//! after every step of the scenarios below, as the last build before scenes computed them (the
//! build with the one static variable table; `write_fixture` generated the file there). A test
//! here replays the scenarios on today's code: existing users' results must not move by one bit.

mod support;

use particle_drag_fmu::fmi2::*;
use support::{Fmu, OK, Var};

const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/default-scene-trajectories.txt");

const OUTPUTS: [Var; 10] = [
    Var::PositionX,
    Var::PositionY,
    Var::PositionZ,
    Var::VelocityX,
    Var::VelocityY,
    Var::VelocityZ,
    Var::DragForceX,
    Var::DragForceY,
    Var::DragForceZ,
    Var::Reynolds,
];

/// One line per step: the scenario's name, then the outputs' bits in hex.
fn record(fmu: &Fmu, name: &str, lines: &mut Vec<String>) {
    let mut steps = 0;
    let vr = Var::SolverSteps.vr();
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &vr, 1, &mut steps) }, OK);
    let bits: Vec<String> = OUTPUTS.iter().map(|v| format!("{:016x}", fmu.get(*v).to_bits())).collect();
    lines.push(format!("{name} {} {steps}", bits.join(" ")));
}

/// A crossflow that changes every step, from `t0`, for `n` steps of 10 ms.
fn run(fmu: &Fmu, name: &str, n: usize, lines: &mut Vec<String>) {
    for i in 0..n {
        let t = 0.01 * i as f64;
        assert_eq!(fmu.set(Var::FluidVelocityX, (3.0 * t).sin()), OK);
        assert_eq!(fmu.step(t, 0.01), OK, "{name} at {t}");
        record(fmu, name, lines);
    }
}

fn scenarios() -> Vec<String> {
    let mut lines = Vec::new();
    for method in 1..=7 {
        // The harness's grain: 80 µm, thrown at (2, 0, 1) m/s, gravity and buoyancy on.
        let fmu = Fmu::new("compat");
        assert_eq!(fmu.set_int(Var::SolverMethod, method), OK);
        fmu.initialise();
        run(&fmu, &format!("method{method}"), 40, &mut lines);
    }
    // Start values as shipped, but for a throw: drag only.
    let fmu = Fmu::new("compat");
    fmu.start(&[(Var::InitialVelocityX, 1.5), (Var::InitialVelocityY, -0.5)], &[]);
    run(&fmu, "drag-only", 40, &mut lines);
    // Velocity Verlet with a fixed internal step, gravity without buoyancy.
    let fmu = Fmu::new("compat");
    assert_eq!(fmu.set_int(Var::SolverMethod, 3), OK);
    fmu.start(&[(Var::SolverStep, 1e-4), (Var::InitialVelocityZ, 1.0)], &[(Var::GravityEnabled, true)]);
    run(&fmu, "verlet-fixed", 20, &mut lines);
    // A fluid velocity varying linearly over each step through its input derivative.
    let fmu = Fmu::new("compat");
    fmu.initialise();
    for i in 0..30 {
        let t = 0.01 * i as f64;
        let vr = Var::FluidVelocityX.vr();
        assert_eq!(fmu.set(Var::FluidVelocityX, 0.5 * t), OK);
        assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr, 1, &1, &(4.0 - 20.0 * t)) }, OK);
        assert_eq!(fmu.step(t, 0.01), OK);
        record(&fmu, "derivatives", &mut lines);
    }
    lines
}

#[test]
fn the_default_fmu_gives_the_trajectories_of_the_build_before_scenes_bit_for_bit() {
    let want = std::fs::read_to_string(FIXTURE).expect("the fixture exists");
    let got = scenarios();
    let want: Vec<&str> = want.lines().collect();
    assert_eq!(got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(g, w, "line {}", i + 1);
    }
}

/// Writes the fixture from the code as it is: run once on the build before scenes.
#[test]
#[ignore]
fn write_fixture() {
    std::fs::write(FIXTURE, scenarios().join("\n") + "\n").unwrap();
}
