//! Hard cases that must stay numerically stable (issue B), through the C ABI, each checked
//! against an independent reference from `common` (closed forms, bisection) where one exists.

mod common;
mod support;

use common::{Case, G0};
use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use particle_drag_fmu::solver::MethodKind;
use support::{Fmu, OK, Var};

const DISCARD: fmi2Status = fmi2Status_fmi2Discard;

fn case_reals(case: &Case) -> Vec<(Var, f64)> {
    vec![
        (Var::ParticleRadius, case.radius),
        (Var::ParticleDensity, case.particle_density),
        (Var::FluidDensity, case.fluid_density),
        (Var::FluidViscosity, case.viscosity),
    ]
}

fn finite(v: [f64; 3]) -> bool {
    v.iter().all(|c| c.is_finite())
}

/// A particle falling from a sideways throw: vertical terminal velocity from bisection.
fn terminal_velocity_z(case: &Case, buoyancy: bool) -> f64 {
    let g_eff = if buoyancy { G0 * (1.0 - case.fluid_density / case.particle_density) } else { G0 };
    // Falling (g_eff > 0) gives a downward velocity; a bubble (g_eff < 0) rises.
    -g_eff.signum() * case.terminal_speed(g_eff.abs())
}

#[test]
fn communication_steps_from_a_thousandth_to_a_billion_relaxation_times() {
    let case = Case::sand_in_air(0.1e-6);
    let tau = case.mass() / case.stokes_coefficient();
    let terminal = terminal_velocity_z(&case, true);
    for exponent in [-3, -1, 1, 3, 5, 7, 9] {
        let h = tau * 10f64.powi(exponent);
        let fmu = Fmu::new("hard-ratio");
        let mut reals = case_reals(&case);
        reals.push((Var::InitialVelocityX, 1.0));
        fmu.start(&reals, &[(Var::GravityEnabled, true), (Var::BuoyancyEnabled, true)]);
        // Long enough to settle: at least 40 relaxation times and 3 steps.
        let steps = ((40.0 * tau / h).ceil() as usize).max(3);
        let mut distance = f64::INFINITY;
        for i in 0..steps {
            assert_eq!(fmu.step(i as f64 * h, h), OK, "h/tau = 1e{exponent}, step {i}");
            let v = fmu.velocity();
            assert!(finite(v), "h/tau = 1e{exponent}: {v:?}");
            let d = (v[0].powi(2) + v[1].powi(2) + (v[2] - terminal).powi(2)).sqrt();
            // A monotone approach to the terminal velocity (to rounding).
            assert!(
                d <= distance * (1.0 + 1e-12) + 1e-12 * terminal.abs(),
                "h/tau = 1e{exponent}: {d} after {distance}"
            );
            distance = d;
        }
        let v = fmu.velocity();
        assert!((v[2] / terminal - 1.0).abs() < 1e-9, "h/tau = 1e{exponent}: {} vs {terminal}", v[2]);
        assert!(v[0].abs() < 1e-9 * terminal.abs());
    }
}

#[test]
fn zero_and_subnormal_relative_velocities_give_no_nan_and_vanishing_drag() {
    let case = Case::sand_in_air(50e-6);
    for slip in [0.0, 1e-300, 1e-320] {
        let fmu = Fmu::new("hard-subnormal");
        let mut reals = case_reals(&case);
        reals.extend([
            (Var::FluidVelocityX, 0.25),
            (Var::InitialVelocityX, 0.25 + slip),
            (Var::InitialVelocityY, slip),
        ]);
        fmu.start(&reals, &[]);
        for i in 0..10 {
            assert_eq!(fmu.step(i as f64 * 0.01, 0.01), OK);
        }
        let drag = [fmu.get(Var::DragForceX), fmu.get(Var::DragForceY), fmu.get(Var::DragForceZ)];
        assert!(finite(drag) && finite(fmu.velocity()));
        // The slip only shrinks: the drag is at most the Stokes drag on the initial slip.
        let bound = case.stokes_coefficient() * slip * 2.0;
        assert!(drag.iter().all(|f| f.abs() <= bound), "slip {slip:e}: drag {drag:?}");
        assert!(fmu.get(Var::Reynolds) <= case.reynolds(slip * 2.0));
        if slip == 0.0 {
            assert_eq!(fmu.velocity(), [0.25, 0.0, 0.0]);
            assert_eq!(drag, [0.0; 3]);
        }
    }
}

#[test]
fn slip_of_a_million_metres_per_second_stays_finite_and_matches_the_closed_form() {
    let case = Case::sand_in_air(50e-6);
    let w0 = 1e6;
    assert!(case.reynolds(w0) > 1e6);
    let fmu = Fmu::new("hard-fast");
    let mut reals = case_reals(&case);
    reals.push((Var::InitialVelocityX, w0));
    fmu.start(&reals, &[]);
    let h = 1e-4;
    for i in 0..50 {
        assert_eq!(fmu.step(i as f64 * h, h), OK);
        let v = fmu.velocity();
        let want = case.slip_speed(w0, (i + 1) as f64 * h);
        assert!(finite(v) && (v[0] / want - 1.0).abs() < 1e-8, "t = {}: {} vs {want}", (i + 1) as f64 * h, v[0]);
    }
}

#[test]
fn bubbles_to_heavy_particles_and_thin_to_viscous_fluids() {
    for density_ratio in [1e-3, 1e-1, 1.0, 10.0, 1e4] {
        for viscosity in [1e-12, 1e-6, 1e-3, 1.0, 1e3] {
            let case =
                Case { radius: 100e-6, particle_density: 1000.0 * density_ratio, fluid_density: 1000.0, viscosity };
            let tau = case.mass() / case.stokes_coefficient();
            let fmu = Fmu::new("hard-grid");
            fmu.start(&case_reals(&case), &[(Var::GravityEnabled, true), (Var::BuoyancyEnabled, true)]);
            let label = format!("rho_p/rho_f = {density_ratio:e}, mu = {viscosity:e}");
            if density_ratio == 1.0 {
                // Neutrally buoyant: an exact equilibrium at rest.
                assert_eq!(fmu.step(0.0, 1.0), OK);
                assert_eq!(fmu.velocity(), [0.0; 3], "{label}");
                continue;
            }
            let terminal = terminal_velocity_z(&case, true);
            // Time to settle: the Stokes time, or the inertial time |v_t|/g for fast settling.
            let settle = tau.min(terminal.abs() / G0 * 10.0).max(1e-12);
            let h = 10.0 * settle;
            for i in 0..20 {
                assert_eq!(fmu.step(i as f64 * h, h), OK, "{label}, step {i}");
                assert!(finite(fmu.velocity()), "{label}");
            }
            let vz = fmu.get(Var::VelocityZ);
            assert!((vz / terminal - 1.0).abs() < 1e-9, "{label}: {vz} vs terminal {terminal}");
        }
    }
}

#[test]
fn a_million_tiny_steps_keep_the_equilibrium_and_the_clock() {
    let case = Case::sand_in_air(50e-6);
    let fmu = Fmu::new("hard-tiny");
    let mut reals = case_reals(&case);
    reals.extend([(Var::FluidVelocityZ, 0.7), (Var::InitialVelocityZ, 0.7)]);
    fmu.start(&reals, &[]);
    let h = 1e-12;
    let mut t = 0.0;
    for _ in 0..1_000_000 {
        assert_eq!(fmu.step(t, h), OK);
        t += h;
    }
    // Moving with the fluid is an exact equilibrium: no drift at all.
    assert_eq!(fmu.velocity(), [0.0, 0.0, 0.7]);
    let mut last = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) }, OK);
    assert_eq!(last, t);
    assert!((fmu.get(Var::PositionZ) - 0.7 * t).abs() <= 1e-9 * 0.7 * t);
}

#[test]
fn a_fluid_velocity_that_reverses_every_step_matches_the_reference() {
    let case = Case::sand_in_air(20e-6); // τ ≈ 13 ms, comparable to the 10 ms reversal period
    let fmu = Fmu::new("hard-reverse");
    let mut reals = case_reals(&case);
    reals.push((Var::InitialVelocityZ, 0.3));
    fmu.start(&reals, &[]);
    let (u, h) = (2.0, 0.01);
    let mut segments = Vec::new();
    for i in 0..100 {
        let ux = if i % 2 == 0 { u } else { -u };
        assert_eq!(fmu.set(Var::FluidVelocityX, ux), OK);
        assert_eq!(fmu.step(i as f64 * h, h), OK);
        assert!(finite(fmu.velocity()));
        segments.push(([ux, 0.0, 0.0], h));
    }
    let (x, v) = common::reference_trajectory(&case, [0.0; 3], [0.0; 3], [0.0, 0.0, 0.3], &segments, 2000);
    let got_v = fmu.velocity();
    let got_x = [fmu.get(Var::PositionX), fmu.get(Var::PositionY), fmu.get(Var::PositionZ)];
    for j in 0..3 {
        assert!((got_v[j] - v[j]).abs() <= 1e-8 * u, "v[{j}]: {} vs {}", got_v[j], v[j]);
        assert!((got_x[j] - x[j]).abs() <= 1e-8 * u * h * 100.0, "x[{j}]: {} vs {}", got_x[j], x[j]);
    }
    // The particle never outruns the fluid.
    assert!(got_v[0].abs() < u);
}

#[test]
fn every_method_converges_or_discards_never_a_nan() {
    let case = Case::sand_in_air(2e-6); // τ ≈ 33 ms: 0.1 s steps are stiff for the explicit methods
    let terminal = terminal_velocity_z(&case, true);
    for method in MethodKind::ALL {
        // Automatic sub-stepping (solver.step = 0): finite, and it settles on the terminal velocity.
        let fmu = Fmu::new("hard-methods");
        assert_eq!(fmu.set_int(Var::SolverMethod, method as i32), OK);
        let mut reals = case_reals(&case);
        reals.push((Var::InitialVelocityX, 0.5));
        fmu.start(&reals, &[(Var::GravityEnabled, true), (Var::BuoyancyEnabled, true)]);
        for i in 0..30 {
            assert_eq!(fmu.step(i as f64 * 0.1, 0.1), OK, "{method:?}");
            assert!(finite(fmu.velocity()), "{method:?}");
        }
        let vz = fmu.get(Var::VelocityZ);
        // Fixed-step methods with one step per communication step are only first order at
        // best; they must still settle on the right equilibrium.
        assert!((vz / terminal - 1.0).abs() < 1e-6, "{method:?}: {vz} vs {terminal}");
        if method.is_adaptive() || method == MethodKind::ExponentialEuler {
            continue;
        }
        // A fixed step above the stability limit: fmi2Discard, the state kept, the time reported.
        let fixed = Fmu::new("hard-discard");
        assert_eq!(fixed.set_int(Var::SolverMethod, method as i32), OK);
        let mut reals = case_reals(&case);
        reals.extend([(Var::InitialVelocityX, 0.5), (Var::SolverStep, 0.1)]);
        fixed.start(&reals, &[(Var::GravityEnabled, true)]);
        assert_eq!(fixed.step(0.0, 0.1), DISCARD, "{method:?}");
        assert_eq!(fixed.velocity(), [0.5, 0.0, 0.0], "{method:?}");
        let mut last = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealStatus(fixed.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) }, OK);
        assert_eq!(last, 0.0);
        let log = support::messages("hard-discard");
        assert!(log.iter().any(|m| m.contains("stability limit")), "{log:?}");
        // After fmi2Discard the master may terminate (FMI 2.0: StepFailed state).
        assert_eq!(unsafe { fmi2Terminate(fixed.c) }, OK);
    }
}
