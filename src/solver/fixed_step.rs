//! The fixed-step methods: exponential Euler, velocity Verlet, explicit Euler and RK4.
//!
//! They take the internal step the user fixes (`solver.step`), or one step per communication
//! step. The explicit ones are stable only for h·β·(1+α) below a method constant; when the step
//! would exceed that, they either sub-step automatically to 0.9 of the limit (when the user did
//! not fix the step) or refuse with [`SolveError::Unstable`] (when the user did), so that no
//! NaN or infinity ever reaches the master.
//!
//! Velocity Verlet keeps one value between calls of [`Method::advance`]: the acceleration it
//! evaluated at the half-step velocity of its last internal step ([`FixedStep::carried`]),
//! which the first half kick of the next call uses, as a continuous LAMMPS run carries the
//! force of timestep n into timestep n + 1. Several communication steps therefore give the
//! same trajectory as one long one.

use super::phi::phi_1_to_5;
use super::{Method, Problem, SolveError, State, Stats};
use crate::physics::Vec3;

/// The fixed-step methods.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    /// Frozen drag coefficient over the step, linear part solved exactly (OpenFOAM's
    /// "analytical" scheme): unconditionally stable, first order.
    ExponentialEuler,
    /// LAMMPS `fix nve/sphere` with `fix viscous/nonlinear`: half kick, drift, drag at the
    /// half-step velocity, half kick. Second order in position, first in the drag.
    ///
    /// The acceleration of the last half-step is carried over to the next communication step
    /// (see [`FixedStep::carried`]); the first step of a fresh method evaluates it at the
    /// initial velocity, as LAMMPS's `run` setup does.
    VelocityVerlet,
    /// Forward Euler: first order.
    ExplicitEuler,
    /// The classic fourth-order Runge–Kutta method.
    Rk4,
}

impl Scheme {
    /// The stability bound h·λ_max < c of the scheme on dv/dt = −λ·v, if it has one.
    pub const fn stability_constant(self) -> Option<f64> {
        match self {
            Scheme::ExponentialEuler => None,
            Scheme::VelocityVerlet | Scheme::ExplicitEuler => Some(2.0),
            // The real-axis end of RK4's stability region.
            Scheme::Rk4 => Some(2.785_293_563_405_282),
        }
    }
}

/// A fixed-step method with its step size, and the force velocity Verlet carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedStep {
    /// The scheme.
    pub scheme: Scheme,
    /// The internal step the user fixed \[s\]; `None`: one step per communication step.
    pub step: Option<f64>,
    /// Velocity Verlet only: the acceleration F/m \[m/s²\] evaluated at the half-step velocity
    /// of the last internal step, with the inputs of the step that computed it. The next
    /// [`Method::advance`] starts its first half kick with it, as a continuous LAMMPS run
    /// (`fix nve/sphere`) uses the force of timestep n in the first half kick of timestep
    /// n + 1, so an input the master changes at a communication point acts from the drag of
    /// the first half-step on, not in the first half kick. `None` before the first step
    /// (after instantiation, reset or initialization): the first step evaluates it at the
    /// initial velocity, as LAMMPS's setup does. The other schemes leave it `None` and pay no
    /// drag evaluation for it.
    pub carried: Option<Vec3>,
}

/// Safety factor on the stability limit when sub-stepping automatically.
const STABILITY_SAFETY: f64 = 0.9;

impl FixedStep {
    /// `scheme` with internal `step` (`None`: one step per communication step), fresh: no
    /// force carried yet.
    pub const fn new(scheme: Scheme, step: Option<f64>) -> Self {
        FixedStep { scheme, step, carried: None }
    }

    /// One step of `h` from `y` at local time `s`; `acc` carries the velocity-Verlet force
    /// from the end of the previous step. Returns the new state and the drag evaluations.
    fn step(&self, problem: &Problem, y: &State, s: f64, h: f64, acc: &mut Vec3) -> (State, u64) {
        match self.scheme {
            Scheme::ExponentialEuler => {
                let w0 = y.velocity - problem.fluid_velocity_at(s);
                let beta = problem.drag.evaluate(&w0).rate(problem.drag.inverse_mass);
                let f0 = problem.forcing - beta * w0;
                let p = phi_1_to_5(-beta * h);
                let dw = h * p[0] * f0;
                let position = y.position + h * w0 + h * h * p[1] * f0 + problem.fluid_displacement(s, h);
                let velocity = w0 + dw + problem.fluid_velocity_at(s + h);
                (State { position, velocity }, 1)
            }
            Scheme::VelocityVerlet => {
                let half = y.velocity + 0.5 * h * *acc;
                let position = y.position + h * half;
                *acc = problem.acceleration(&half, s + h);
                (State { position, velocity: half + 0.5 * h * *acc }, 1)
            }
            Scheme::ExplicitEuler => {
                let a = problem.acceleration(&y.velocity, s);
                (State { position: y.position + h * y.velocity, velocity: y.velocity + h * a }, 1)
            }
            Scheme::Rk4 => {
                let f = |v: &Vec3, t: f64| problem.acceleration(v, t);
                let (v1, a1) = (y.velocity, f(&y.velocity, s));
                let v2 = y.velocity + 0.5 * h * a1;
                let a2 = f(&v2, s + 0.5 * h);
                let v3 = y.velocity + 0.5 * h * a2;
                let a3 = f(&v3, s + 0.5 * h);
                let v4 = y.velocity + h * a3;
                let a4 = f(&v4, s + h);
                let position = y.position + h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
                let velocity = y.velocity + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
                (State { position, velocity }, 4)
            }
        }
    }
}

/// The step `h` with `remaining` of the interval left, and whether it is the last: within 1e-9
/// of the end it lands exactly on the end rather than leave a sliver. The one rule of every
/// fixed-step loop, the vector lanes' included ([`super::batch`]), so that both take the same
/// steps.
#[inline(always)]
pub(crate) fn landing(h: f64, remaining: f64) -> (f64, bool) {
    let last = h >= remaining * (1.0 - 1e-9);
    (if last { remaining } else { h }, last)
}

impl Method for FixedStep {
    fn advance(&mut self, problem: &Problem, state: &State, interval: f64) -> Result<(State, Stats), SolveError> {
        let mut stats = Stats::default();
        let mut current = *state;
        let mut s = 0.0;
        // Velocity Verlet goes on with the force carried from its last step; a fresh one starts,
        // as a LAMMPS run does, from the force at the initial velocity. The other schemes never
        // read it, so they do not pay for the evaluation.
        let mut acc = match (self.scheme, self.carried) {
            (Scheme::VelocityVerlet, Some(carried)) => carried,
            (Scheme::VelocityVerlet, None) => {
                stats.drag_evaluations += 1;
                problem.acceleration(&state.velocity, 0.0)
            }
            _ => Vec3::zeros(),
        };
        // The length of a sub-step that was just refused at its end (automatic sub-steps only).
        let mut shortened: Option<f64> = None;
        while s < interval {
            current = problem.without_negligible_slip(&current, s);
            let remaining = interval - s;
            let mut h = self.step.unwrap_or(remaining).min(remaining);
            if let Some(shorter) = shortened {
                h = h.min(shorter);
            }
            if let Some(c) = self.scheme.stability_constant() {
                let rate = problem.stiffest_rate(&(current.velocity - problem.fluid_velocity_at(s)));
                let limit = c / rate;
                if h > limit {
                    if let Some(step) = self.step {
                        return Err(SolveError::Unstable { time: s, step, limit });
                    }
                    h = STABILITY_SAFETY * limit;
                }
            }
            let (h, last) = landing(h, remaining);
            let carried = acc;
            let (next, evaluations) = self.step(problem, &current, s, h, &mut acc);
            stats.drag_evaluations += evaluations;
            if !next.position.iter().chain(next.velocity.iter()).all(|c| c.is_finite()) {
                return Err(SolveError::NonFinite { time: s, state: current });
            }
            // When the method chooses its own sub-steps, a step must also be stable at the slip it
            // ends at: from rest the drag stiffens as the particle speeds up (a 1 mm bubble's by
            // 17×), and an RK4 step sized at the start overshoots into a finite but meaningless
            // state. Such a step is taken again, shorter, from the same start.
            if self.step.is_none()
                && let Some(c) = self.scheme.stability_constant()
            {
                let rate = problem.stiffest_rate(&(next.velocity - problem.fluid_velocity_at(s + h)));
                if h * rate > c {
                    acc = carried;
                    stats.rejected += 1;
                    shortened = Some(STABILITY_SAFETY * c / rate);
                    if stats.rejected >= super::adaptive::MAX_STEPS {
                        return Err(SolveError::TooManySteps { time: s, limit: super::adaptive::MAX_STEPS });
                    }
                    continue;
                }
            }
            shortened = None;
            stats.accepted += 1;
            current = next;
            s = if last { interval } else { s + h };
            if stats.accepted >= super::adaptive::MAX_STEPS {
                return Err(SolveError::TooManySteps { time: s, limit: super::adaptive::MAX_STEPS });
            }
        }
        // Kept only once the whole interval succeeded: on an error the method is as it was.
        if self.scheme == Scheme::VelocityVerlet {
            self.carried = Some(acc);
        }
        Ok((current, stats))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::effects::Gravity;
    use crate::physics::{Forces, Particle};
    use crate::solver::test_support::{air, decelerating_speed, observed_orders};

    /// Velocity error of `scheme` at fixed step `h` on the closed-form deceleration.
    fn error(scheme: Scheme, h: f64) -> f64 {
        let problem =
            Problem::new(&Particle { radius: 50e-6, density: 2650.0 }, &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let mut method = FixedStep::new(scheme, Some(h));
        let start = State { position: Vec3::zeros(), velocity: Vec3::new(2.0, 0.0, 0.0) };
        let t_end = 0.064;
        let (end, _) = method.advance(&problem, &start, t_end).unwrap();
        (end.velocity.x - decelerating_speed(&problem, 2.0, t_end)).abs() / 2.0
    }

    #[test]
    fn each_scheme_converges_with_its_claimed_order() {
        // (scheme, claimed order). Velocity Verlet with the drag evaluated at the half-step
        // velocity is first order in the drag, as LAMMPS's nve/sphere + viscous/nonlinear is.
        for (scheme, order) in [
            (Scheme::ExplicitEuler, 1.0),
            (Scheme::ExponentialEuler, 1.0),
            (Scheme::VelocityVerlet, 1.0),
            (Scheme::Rk4, 4.0),
        ] {
            let errors: Vec<f64> = (0..4).map(|k| error(scheme, 4e-3 / 2f64.powi(k))).collect();
            for observed in observed_orders(&errors) {
                assert!((observed - order).abs() < 0.25, "{scheme:?}: observed order {observed} from {errors:?}");
            }
        }
    }

    #[test]
    fn a_fixed_step_beyond_the_stability_limit_is_refused_and_an_automatic_one_sub_steps() {
        // A 1 µm grain: τ ≈ 8 ms, so a 0.1 s step is far past 2τ.
        let particle = Particle { radius: 1e-6, density: 2650.0 };
        let problem = Problem::new(&particle, &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let start = State { position: Vec3::zeros(), velocity: Vec3::new(0.1, 0.0, 0.0) };
        for scheme in [Scheme::ExplicitEuler, Scheme::VelocityVerlet, Scheme::Rk4] {
            let mut fixed = FixedStep::new(scheme, Some(0.1));
            match fixed.advance(&problem, &start, 0.1) {
                Err(SolveError::Unstable { limit, .. }) => {
                    let tau = particle.stokes_time(air().viscosity);
                    assert!(limit < 0.1 && limit > 1.9 * tau, "{scheme:?}: limit {limit}");
                }
                other => panic!("{scheme:?}: {other:?}"),
            }
            let mut auto = FixedStep::new(scheme, None);
            let (end, stats) = auto.advance(&problem, &start, 0.1).unwrap();
            assert!(stats.accepted > 1 && end.velocity.iter().all(|c| c.is_finite()), "{scheme:?}");
            assert!(end.velocity.x.abs() < start.velocity.x, "{scheme:?} did not decay");
        }
    }

    /// A 100 µm sand grain thrown sideways and down into a slanted updraft, with gravity: the
    /// drag changes along the whole run, in all three components.
    fn thrown_grain() -> (Problem, State) {
        let mut fluid = air();
        fluid.velocity = Vec3::new(0.3, -0.2, 0.4);
        let gravity = Forces { gravity: Some(Gravity(Vec3::new(0.0, 0.0, -9.80665))), ..Forces::DRAG_ONLY };
        let problem = Problem::new(&Particle { radius: 50e-6, density: 2650.0 }, &fluid, &gravity, Vec3::zeros());
        (problem, State { position: Vec3::new(0.1, 0.2, 0.3), velocity: Vec3::new(1.0, 0.5, -0.5) })
    }

    /// A power-of-two internal step, so that k·h and the sums of h are exact and a split run
    /// takes exactly the internal steps of an unsplit one.
    const H: f64 = 1.0 / 4096.0;
    const K: u32 = 16;

    #[test]
    fn velocity_verlet_communication_steps_equal_one_continuous_run_bit_for_bit() {
        let (problem, start) = thrown_grain();
        let mut continuous = FixedStep::new(Scheme::VelocityVerlet, Some(H));
        let (whole, whole_stats) = continuous.advance(&problem, &start, 4.0 * f64::from(K) * H).unwrap();
        let mut split = FixedStep::new(Scheme::VelocityVerlet, Some(H));
        let mut state = start;
        let mut evaluations = 0;
        for _ in 0..4 {
            let (next, stats) = split.advance(&problem, &state, f64::from(K) * H).unwrap();
            assert_eq!(stats.accepted, u64::from(K));
            evaluations += stats.drag_evaluations;
            state = next;
        }
        assert_eq!(state, whole, "four steps of k*h differ from one of 4k*h");
        assert_eq!(split.carried, continuous.carried);
        // One evaluation at the initial velocity, then one per internal step: no extra one at
        // the communication points.
        assert_eq!(whole_stats.drag_evaluations, 1 + 4 * u64::from(K));
        assert_eq!(evaluations, whole_stats.drag_evaluations);
    }

    #[test]
    fn the_carried_force_is_the_half_step_one_and_starting_fresh_changes_the_future() {
        let (problem, start) = thrown_grain();
        // A fresh method evaluates the force at the initial velocity (LAMMPS's setup), then
        // kicks, drifts, evaluates at the half-step velocity and kicks again.
        let mut method = FixedStep::new(Scheme::VelocityVerlet, Some(H));
        let (one, stats) = method.advance(&problem, &start, H).unwrap();
        let half = start.velocity + 0.5 * H * problem.acceleration(&start.velocity, 0.0);
        let carried = problem.acceleration(&half, H);
        assert_eq!(stats.drag_evaluations, 2);
        assert_eq!(one, State { position: start.position + H * half, velocity: half + 0.5 * H * carried });
        assert_eq!(method.carried, Some(carried));
        assert_ne!(carried, problem.acceleration(&one.velocity, H), "the carried force is the full-step one");
        // Going on with the carried force differs from re-evaluating it at the communication
        // point (what a fresh method does), so the split-run test above can fail.
        let mut fresh = FixedStep::new(Scheme::VelocityVerlet, Some(H));
        let (carried_end, _) = method.advance(&problem, &one, f64::from(K) * H).unwrap();
        let (fresh_end, fresh_stats) = fresh.advance(&problem, &one, f64::from(K) * H).unwrap();
        assert_ne!(carried_end.velocity, fresh_end.velocity);
        assert_eq!(fresh_stats.drag_evaluations, 1 + u64::from(K));
    }

    #[test]
    fn only_velocity_verlet_carries_a_force_and_the_others_pay_no_evaluation_for_it() {
        let (problem, start) = thrown_grain();
        for (scheme, per_step) in [(Scheme::ExponentialEuler, 1), (Scheme::ExplicitEuler, 1), (Scheme::Rk4, 4)] {
            let mut method = FixedStep::new(scheme, Some(H));
            for _ in 0..2 {
                let (_, stats) = method.advance(&problem, &start, f64::from(K) * H).unwrap();
                assert_eq!(stats.drag_evaluations, per_step * u64::from(K), "{scheme:?}");
                assert_eq!(method.carried, None, "{scheme:?}");
            }
        }
    }

    #[test]
    fn a_restored_carried_force_replays_a_bit_identical_future_and_a_failed_step_keeps_it() {
        use crate::solver::{Integrator, MethodKind};
        let (problem, start) = thrown_grain();
        let interval = f64::from(K) * H;
        let mut original = Integrator::new(MethodKind::VelocityVerlet, 1e-9, Some(H));
        assert_eq!(original.carried_acceleration(), None, "a new integrator starts fresh");
        let (middle, _) = original.advance(&problem, &start, interval).unwrap();
        let saved = original.carried_acceleration();
        assert!(saved.is_some_and(|a| a.iter().all(|c| c.is_finite())), "{saved:?}");
        // What an FMU-state restore does: a fresh integrator of the same kind, given the force.
        let mut restored = Integrator::new(MethodKind::VelocityVerlet, 1e-9, Some(H));
        restored.set_carried_acceleration(saved);
        for _ in 0..3 {
            let (a, _) = original.advance(&problem, &middle, interval).unwrap();
            let (b, _) = restored.advance(&problem, &middle, interval).unwrap();
            assert_eq!(a, b);
            assert_eq!(original.carried_acceleration(), restored.carried_acceleration());
        }
        // A refused step (past the stability limit) leaves the carried force as it was.
        let before = restored.carried_acceleration();
        let tiny = Problem::new(&Particle { radius: 1e-7, density: 2650.0 }, &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let mut refused = Integrator::new(MethodKind::VelocityVerlet, 1e-9, Some(0.1));
        refused.set_carried_acceleration(before);
        assert!(matches!(refused.advance(&tiny, &middle, 0.1), Err(SolveError::Unstable { .. })));
        assert_eq!(refused.carried_acceleration(), before);
        // The other methods carry nothing, whatever they are given.
        for kind in [MethodKind::ExplicitEuler, MethodKind::Rk4, MethodKind::ExponentialEuler, MethodKind::Dopri5] {
            let mut other = Integrator::new(kind, 1e-9, Some(H));
            other.set_carried_acceleration(before);
            assert_eq!(other.carried_acceleration(), None, "{kind:?}");
        }
    }
}
