//! fmi2GetRealOutputDerivatives against finite differences of the outputs themselves, through
//! the C ABI in-process, for every Real output the default scene's layout declares (a new output is
//! covered without touching this file).

mod support;

use particle_drag_fmu::description::default_layout;
use particle_drag_fmu::fmi2::*;
use particle_drag_fmu::model::variables::{BaseType, Causality};
use support::{Fmu, OK, Var};

/// Half-width of the finite-difference stencil [s].
const DELTA: f64 = 2.5e-4;

/// Allowed |derivative − finite difference|, relative to the size of the output's derivative
/// (of the whole vector for a vector's component).
///
/// The finite difference is centred at the communication point t where the derivatives are
/// asked for, from the outputs at t ± δ and t ± 2δ: the instance is simply stepped by δ four
/// times, so the values before and after t are those of one trajectory, nothing restored. It
/// is Richardson extrapolated: D(h) = (y(t + h) − y(t − h))/2h = y' + h²·y⁽³⁾/6 + O(h⁴), so
/// (4·D(δ) − D(2δ))/3 = y' − δ⁴·y⁽⁵⁾/30 + O(δ⁶). Each time derivative brings a factor of the
/// rate r at which the slip relaxes (r ≈ 23/s here), so the truncation is about (r·δ)⁴/30 ≈
/// 4e-11 of y' with δ = 0.25 ms. It is what remains: measured at most 3.5e-11 (printed with
/// `--nocapture`), 16 times more for each doubling of δ as δ⁴ says. The integrator runs at
/// solver.tolerance = 1e-12 over each step of δ, and rounding costs ε·|y|/δ ≲ 1e-13 of y'.
///
/// 1e-8 is some 300 times what is measured, while a wrong sign (an error of 2·|y'|) or a
/// dropped anisotropy term α·(ŵ·ẇ)·ŵ in the force rate (0.17 to 0.26 of |dF/dt| in these
/// cases, asserted) is more than a million times larger.
const TOLERANCE: f64 = 1e-8;

/// Every Real output of the default scene's layout: (value reference, name).
fn real_outputs() -> Vec<(u32, &'static str)> {
    default_layout()
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.base == BaseType::Real)
        .map(|(vr, v)| (vr as u32, v.name.as_str()))
        .collect()
}

/// The vector a component output belongs to ("particle.velocity" for "particle.velocity.y"),
/// or the output itself for a scalar.
fn group(name: &str) -> &str {
    match name.rsplit_once('.') {
        Some((stem, "x" | "y" | "z")) => stem,
        _ => name,
    }
}

fn get_all(fmu: &Fmu, vrs: &[u32]) -> Vec<f64> {
    let mut values = vec![f64::NAN; vrs.len()];
    assert_eq!(unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }, OK);
    values
}

fn output_derivatives(fmu: &Fmu, vrs: &[u32]) -> Vec<f64> {
    let orders = vec![1; vrs.len()];
    let mut d = vec![f64::NAN; vrs.len()];
    let status =
        unsafe { fmi2GetRealOutputDerivatives(fmu.c, vrs.as_ptr(), vrs.len(), orders.as_ptr(), d.as_mut_ptr()) };
    assert_eq!(status, OK, "fmi2GetRealOutputDerivatives of every Real output");
    d
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

/// Sand in air under oblique gravity with buoyancy, in a moving fluid (accelerating at
/// `fluid_acceleration` if given, through fmi2SetRealInputDerivatives), slipping in all three
/// components at Re ≈ 20, where the drag law is far from linear (α ≈ 0.4). Checks every Real
/// output's derivative at two times, 30 ms and 100 ms in.
fn check(what: &str, fluid_acceleration: Option<[f64; 3]>) {
    let outputs = real_outputs();
    let names: Vec<&str> = outputs.iter().map(|&(_, n)| n).collect();
    for expected in ["particle.position.x", "particle.velocity.y", "particle.drag_force.z", "particle.reynolds"] {
        assert!(names.contains(&expected), "{expected} is not among the Real outputs {names:?}");
    }
    let vrs: Vec<u32> = outputs.iter().map(|&(vr, _)| vr).collect();
    let index = |name: &str| names.iter().position(|n| *n == name).unwrap_or_else(|| panic!("no output {name}"));

    let fmu = Fmu::new(what);
    fmu.start(
        &[
            (Var::ParticleRadius, 80e-6),
            (Var::InitialVelocityX, 2.0),
            (Var::InitialVelocityY, 1.0),
            (Var::InitialVelocityZ, -1.5),
            (Var::GravityX, 0.6),
            (Var::GravityY, -1.1),
            (Var::GravityZ, -9.81),
            (Var::SolverTolerance, 1e-12),
            (Var::FluidVelocityX, 0.8),
            (Var::FluidVelocityY, -0.5),
            (Var::FluidVelocityZ, 0.3),
        ],
        &[(Var::GravityEnabled, true), (Var::BuoyancyEnabled, true)],
    );
    let fluid = [Var::FluidVelocityX, Var::FluidVelocityY, Var::FluidVelocityZ];
    let du = fluid_acceleration.unwrap_or([0.0; 3]);
    if fluid_acceleration.is_some() {
        let fluid_vrs = fluid.map(|v| v as u32);
        let status = unsafe { fmi2SetRealInputDerivatives(fmu.c, fluid_vrs.as_ptr(), 3, [1; 3].as_ptr(), du.as_ptr()) };
        assert_eq!(status, OK, "fmi2SetRealInputDerivatives");
    }

    let mut t = 0.0;
    for steps_before in [3, 7] {
        for _ in 0..steps_before {
            assert_eq!(fmu.step(t, 0.01), OK, "{what}: step from {t}");
            t += 0.01;
        }
        // y[0..5] = y(t − 2δ), y(t − δ), y(t), y(t + δ), y(t + 2δ); the derivatives at t.
        let mut y = vec![get_all(&fmu, &vrs)];
        let mut d = Vec::new();
        for k in 0..4 {
            assert_eq!(fmu.step(t, DELTA), OK, "{what}: step from {t} by δ");
            t += DELTA;
            y.push(get_all(&fmu, &vrs));
            if k == 1 {
                d = output_derivatives(&fmu, &vrs);
            }
        }
        let at = t - 2.0 * DELTA;
        let central = |i: usize, k: usize| (y[2 + k][i] - y[2 - k][i]) / (2.0 * k as f64 * DELTA);
        let fd: Vec<f64> = (0..vrs.len()).map(|i| (4.0 * central(i, 1) - central(i, 2)) / 3.0).collect();
        let size = |i: usize| {
            let members: Vec<f64> =
                (0..vrs.len()).filter(|&j| group(names[j]) == group(names[i])).map(|j| fd[j]).collect();
            norm(&members)
        };
        for i in 0..vrs.len() {
            let (name, error) = (names[i], (d[i] - fd[i]).abs() / size(i));
            eprintln!(
                "{what}, t = {at:.4}: d/dt {name} = {:e}, finite difference {:e}, error {error:.1e}",
                d[i], fd[i]
            );
            assert!(size(i) > 0.0, "{what}: {name} does not change at t = {at}: nothing to check");
            assert!(
                error <= TOLERANCE,
                "{what}, t = {at}: d/dt {name} = {:e} but the output changes at {:e} (error {error:.1e} of {:e})",
                d[i],
                fd[i],
                size(i)
            );
        }

        // The case is one that a wrong force rate cannot pass: the slip is non-trivial in every
        // component, and the anisotropy term is far above the tolerance. From the outputs alone:
        // with F = −k·w and k = |F|/|w|, the isotropic part of dF/dt is −k·ẇ (ẇ = v̇ − u̇_f), and
        // the rest is the term −k·α·(ŵ·ẇ)·ŵ a derivative without it would miss.
        let component = |stem: &str, c: usize| index(&format!("{stem}.{}", ["x", "y", "z"][c]));
        let (force, velocity) = ("particle.drag_force", "particle.velocity");
        // The FMU reports the fluid velocity extrapolated to now, t + 2δ.
        let w: Vec<f64> =
            (0..3).map(|c| y[2][component(velocity, c)] - (fmu.get(fluid[c]) - du[c] * 2.0 * DELTA)).collect();
        assert!(w.iter().all(|c| c.abs() > 0.1), "{what}, t = {at}: the slip {w:?} is small in some component");
        let k = norm(&(0..3).map(|c| y[2][component(force, c)]).collect::<Vec<_>>()) / norm(&w);
        let rest: Vec<f64> =
            (0..3).map(|c| fd[component(force, c)] + k * (fd[component(velocity, c)] - du[c])).collect();
        let anisotropy = norm(&rest) / size(component(force, 0));
        eprintln!("{what}, t = {at:.4}: slip {w:?}, anisotropy term {anisotropy:.2} of |dF/dt|");
        assert!(
            anisotropy > 1e6 * TOLERANCE,
            "{what}, t = {at}: the anisotropy term is only {anisotropy:e} of |dF/dt|: the check is blind to it"
        );
    }
}

#[test]
fn every_real_output_derivative_matches_a_finite_difference_of_the_output() {
    check("fd-constant-inputs", None);
}

#[test]
fn every_real_output_derivative_matches_a_finite_difference_with_input_derivatives() {
    // The fluid accelerates at u̇_f = (3, −2, 1.5) m/s² over every step.
    check("fd-input-derivatives", Some([3.0, -2.0, 1.5]));
}
