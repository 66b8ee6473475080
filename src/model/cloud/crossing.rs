//! Where and when a parcel leaves the domain: located on the parcel's own integration, not on the
//! straight line between two communication points.
//!
//! A parcel that ends a step outside the box is integrated again, by the same method from the
//! same memory, to trial times inside the step: the crossing time is the root of its distance
//! beyond the face, bracketed between a time at which it is inside and one at which it is
//! outside. Each trial is the root of the cubic Hermite interpolant of that distance on the
//! bracket (the positions and velocities at its ends), then a trial just across the root from
//! the last, so that the bracket shrinks from both ends (a bisection where neither lands inside
//! it); each integrates on from the latest time known to be inside. Two to four trial
//! integrations narrow the bracket to 1e-13 of the step. The crossing therefore has the method's
//! own accuracy whatever the communication step: a residence time or a state at the face does
//! not move with h beyond the integration's tolerance. Only the parcels that leave in a step pay
//! for it, once each.

use crate::scene::{CloudDomain, Face};
use crate::solver::{Integrator, Problem};

use super::Motion;

/// The bracket is narrowed until it is this fraction of the step.
const RELATIVE_WIDTH: f64 = 1e-13;
/// At most this many trial integrations per crossing (two to four is usual).
const MAX_TRIALS: usize = 80;

/// A located crossing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Crossing {
    /// Time after the step's start \[s\] (0 < time ≤ h).
    pub time: f64,
    /// The face crossed.
    pub face: Face,
    /// The parcel's motion there (on the face to within the bracket's width), with the method's
    /// memory as it was then.
    pub motion: Motion,
}

/// The first face of `domain` that `position` is beyond, with how far beyond it (> 0): of the
/// faces it is beyond, the one it is furthest beyond.
fn beyond(domain: &CloudDomain, position: &[f64; 3]) -> Option<(Face, f64)> {
    let mut worst: Option<(Face, f64)> = None;
    for face in Face::ALL {
        let excess = domain.beyond(face, position);
        if excess > 0.0 && worst.is_none_or(|(_, w)| excess > w) {
            worst = Some((face, excess));
        }
    }
    worst
}

/// How fast the distance beyond `face` grows for `m` \[m/s\].
fn rate_beyond(face: Face, m: &Motion) -> f64 {
    let v = m.velocity[face.axis()];
    if face.is_high() { v } else { -v }
}

/// A root in (0, 1) of the cubic Hermite interpolant with values `g0` ≤ 0 and `g1` > 0 and
/// slopes `d0` and `d1` (per unit of the interval) at its ends, by Newton's method on the
/// polynomial kept inside a bracket of a sign change (a bisection where Newton would leave it; no
/// integration); `None` where the interpolant does not change sign as the values do. A handful of
/// evaluations where bisection to the same width took sixty.
fn hermite_root(g0: f64, d0: f64, g1: f64, d1: f64) -> Option<f64> {
    let p = |u: f64| {
        let (u2, u3) = (u * u, u * u * u);
        (2.0 * u3 - 3.0 * u2 + 1.0) * g0 + (u3 - 2.0 * u2 + u) * d0 + (-2.0 * u3 + 3.0 * u2) * g1 + (u3 - u2) * d1
    };
    let slope = |u: f64| {
        let u2 = u * u;
        (6.0 * u2 - 6.0 * u) * (g0 - g1) + (3.0 * u2 - 4.0 * u + 1.0) * d0 + (3.0 * u2 - 2.0 * u) * d1
    };
    if !(g0 <= 0.0 && g1 > 0.0 && d0.is_finite() && d1.is_finite()) {
        return None;
    }
    // From the secant's root; the bracket [a, b] keeps p(a) ≤ 0 < p(b).
    let (mut a, mut b) = (0.0, 1.0);
    let mut u = g0 / (g0 - g1);
    for _ in 0..60 {
        let value = p(u);
        if value > 0.0 {
            b = u
        } else {
            a = u
        }
        let newton = u - value / slope(u);
        let next = if newton > a && newton < b { newton } else { 0.5 * (a + b) };
        let converged = (next - u).abs() <= 1e-15 || b - a <= 1e-15;
        u = next;
        if converged {
            break;
        }
    }
    Some(u)
}

/// The crossing of the parcel that began the step of `h` at `start` (inside `domain`) and ended
/// it at `end` (outside), under `problem` with `template`'s method. `None` if an integration to
/// a trial time fails (the caller then falls back on the straight path).
pub(super) fn locate(
    start: &Motion,
    end: &Motion,
    problem: &Problem,
    template: Integrator,
    h: f64,
    domain: &CloudDomain,
) -> Option<Crossing> {
    // A trial integrates on from the latest time known to be inside, by the same method with the
    // memory it had there: ever shorter integrations as the bracket narrows.
    let from =
        |m: &Motion, span: f64| -> Option<Motion> { m.advanced(problem, template, span).ok().map(|(after, _)| after) };
    let (mut face, _) = beyond(domain, &end.position)?;
    let (mut lo, mut hi) = (0.0, h);
    let (mut lo_motion, mut hi_motion) = (*start, *end);
    let side = |face: Face, m: &Motion| (domain.beyond(face, &m.position), rate_beyond(face, m));
    let (mut g_lo, mut r_lo) = side(face, start);
    let (mut g_hi, mut r_hi) = side(face, end);
    // The next trial planned just across the root from the last (see below), and the bracket's
    // width two trials ago (a bisection where the bracket has not halved since).
    let mut planned: Option<f64> = None;
    let mut widths = [f64::INFINITY; 2];
    for _ in 0..MAX_TRIALS {
        let width = hi - lo;
        // Narrow enough: a fraction of the step, or the time the parcel takes to move a few units
        // of the last place of the face's coordinate, where the distance cannot resolve more.
        let resolution =
            4.0 * f64::EPSILON * domain.wall(face).abs() / r_hi.abs().max(r_lo.abs()).max(f64::MIN_POSITIVE);
        if width <= (RELATIVE_WIDTH * h).max(resolution) {
            break;
        }
        let inside = |t: &f64| *t > lo && *t < hi;
        let stalled = width > 0.5 * widths[0];
        widths = [widths[1], width];
        let time = if stalled {
            0.5 * (lo + hi)
        } else {
            planned
                .take()
                .filter(inside)
                .or_else(|| hermite_root(g_lo, r_lo * width, g_hi, r_hi * width).map(|u| lo + u * width).filter(inside))
                .unwrap_or(0.5 * (lo + hi))
        };
        let m = from(&lo_motion, time - lo)?;
        // The next trial goes past the root as this one's slope puts it, by a tenth more (and by
        // at least the resolution): on the other side, so that the bracket shrinks from both ends.
        let nudge = (0.25 * RELATIVE_WIDTH * h).max(resolution);
        match beyond(domain, &m.position) {
            Some((crossed, _)) => {
                if crossed != face {
                    // Beyond another face already: that one was crossed first.
                    face = crossed;
                    (g_lo, r_lo) = side(face, &lo_motion);
                }
                (hi, hi_motion) = (time, m);
                (g_hi, r_hi) = side(face, &m);
                planned = (r_hi > 0.0).then(|| hi - 1.1 * g_hi / r_hi - nudge);
            }
            None => {
                (lo, lo_motion) = (time, m);
                (g_lo, r_lo) = side(face, &m);
                planned = (r_lo > 0.0).then(|| lo - 1.1 * g_lo / r_lo + nudge);
            }
        }
    }
    Some(Crossing { time: hi, face, motion: hi_motion })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Fluid, Forces, Particle, Vec3};
    use crate::solver::MethodKind;

    #[test]
    fn the_hermite_root_is_a_sign_change_of_the_cubic_in_a_few_steps() {
        // Cubics through g0 ≤ 0 and g1 > 0 with slopes of every sign and size, some with three
        // roots in (0, 1): the returned u has the cubic change sign within 1e-13 of it.
        let cubic = |[g0, d0, g1, d1]: [f64; 4], u: f64| {
            let (u2, u3) = (u * u, u * u * u);
            (2.0 * u3 - 3.0 * u2 + 1.0) * g0 + (u3 - 2.0 * u2 + u) * d0 + (-2.0 * u3 + 3.0 * u2) * g1 + (u3 - u2) * d1
        };
        let mut cases =
            vec![[-1.0, 0.5, 1.0, 0.5], [-1e-9, 1.0, 1.0, -3.0], [0.0, 2.0, 1e-12, 1.0], [-2.0, 9.0, 0.1, 9.0]];
        let mut x = 0.123_f64;
        for _ in 0..2000 {
            let mut next = || {
                x = (x * 9301.0 + 0.49297).fract();
                x
            };
            let scale = 10f64.powf(6.0 * next() - 3.0);
            cases.push([-scale * next(), 20.0 * next() - 10.0, scale * next() + 1e-300, 20.0 * next() - 10.0]);
        }
        for c in cases {
            let u = hermite_root(c[0], c[1], c[2], c[3]).expect("the ends change sign");
            assert!((0.0..=1.0).contains(&u), "{c:?}: {u}");
            let (below, above) = ((u - 1e-13).max(0.0), (u + 1e-13).min(1.0));
            assert!(
                (cubic(c, below) <= 0.0 && cubic(c, above) >= 0.0)
                    || (cubic(c, below) >= 0.0 && cubic(c, above) <= 0.0),
                "{c:?}: no sign change around {u}: {} {}",
                cubic(c, below),
                cubic(c, above)
            );
        }
        assert_eq!(hermite_root(1.0, 0.0, 2.0, 0.0), None, "no sign change between the ends");
    }

    fn motion(position: [f64; 3], velocity: [f64; 3]) -> Motion {
        Motion { position, velocity, next_step: 0.0, carried: [f64::NAN; 3] }
    }

    #[test]
    fn a_parcel_in_still_fluid_crosses_where_its_closed_form_path_reaches_the_face() {
        // Drag alone, Stokes law: x(t) = x0 + v0·τ·(1 − e^(−t/τ)), τ = m/(6π·μ·r).
        let particle = Particle { radius: 1e-5, density: 2650.0 };
        let fluid = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
        let forces = Forces::drag(crate::physics::DragLaw::Stokes);
        let problem = Problem::new(&particle, &fluid, &forces, Vec3::zeros());
        let tau = particle.mass() / (6.0 * std::f64::consts::PI * fluid.viscosity * particle.radius);
        let domain = CloudDomain {
            min: [-1.0; 3],
            max: [0.5e-3, 1.0, 1.0],
            faces: vec![],
            walls: [crate::scene::WallLaw::Pass; 6],
            reflection: None,
            size_classes: vec![],
            residence_classes: vec![],
        };
        let v0 = 1.0;
        let start = motion([0.0; 3], [v0, 0.0, 0.0]);
        let h = 0.02;
        let template = Integrator::new(MethodKind::ExponentialRosenbrock, 1e-12, None);
        let (end, _) = start.advanced(&problem, template, h).unwrap();
        assert!(end.position[0] > domain.max[0], "the test's parcel must leave in the step");
        let crossing = locate(&start, &end, &problem, template, h, &domain).unwrap();
        let want = -tau * (1.0 - domain.max[0] / (v0 * tau)).ln();
        assert_eq!(crossing.face, Face::East);
        assert!((crossing.time / want - 1.0).abs() < 1e-10, "{} against {want}", crossing.time);
        assert!((crossing.motion.position[0] - domain.max[0]).abs() < 1e-12);
        let speed = v0 * (-crossing.time / tau).exp();
        assert!((crossing.motion.velocity[0] / speed - 1.0).abs() < 1e-10);
    }

    #[test]
    fn of_two_faces_the_one_crossed_first_is_found_even_if_the_end_is_further_beyond_the_other() {
        // Thrown fast sideways and slowly up, Stokes drag: it leaves through the top early in the
        // step and ends the step further beyond the east face than beyond the top.
        let particle = Particle { radius: 1e-6, density: 1000.0 };
        let fluid = Fluid { velocity: Vec3::zeros(), density: 1e-9, viscosity: 1e-12 };
        let problem = Problem::new(&particle, &fluid, &Forces::drag(crate::physics::DragLaw::Stokes), Vec3::zeros());
        let tau = particle.mass() / (6.0 * std::f64::consts::PI * fluid.viscosity * particle.radius);
        let domain = CloudDomain {
            min: [-1.0; 3],
            max: [0.5, 1.0, 0.01],
            faces: vec![],
            walls: [crate::scene::WallLaw::Pass; 6],
            reflection: None,
            size_classes: vec![],
            residence_classes: vec![],
        };
        let start = motion([0.0; 3], [10.0, 0.0, 1.0]);
        let template = Integrator::new(MethodKind::ExponentialRosenbrock, 1e-12, None);
        let h = 0.1;
        let end = motion([1.0, 0.0, 0.1], [10.0, 0.0, 1.0]);
        let crossing = locate(&start, &end, &problem, template, h, &domain).unwrap();
        assert_eq!(crossing.face, Face::Top);
        let want = -tau * (1.0 - domain.max[2] / (1.0 * tau)).ln();
        assert!((crossing.time / want - 1.0).abs() < 1e-10, "{} against {want}", crossing.time);
    }
}
