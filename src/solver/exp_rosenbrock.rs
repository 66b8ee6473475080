//! The exponential Rosenbrock methods: exprb54s4 (the default) and exprb43, error-controlled.
//!
//! Both are built on the exact Jacobian J of the slip equation at the start of each step. With
//! g(w) = f(w) − J·w and D_i = g(U_i) − g(w_0), exprb43 (Hochbruck, Ostermann & Schweitzer,
//! SIAM J. Numer. Anal. 47 (2009) 786–803; order 4, embedded order 3) is
//!
//! ```text
//! U_2 = w_0 + (h/2)·φ1(hJ/2)·f(w_0)
//! U_3 = w_0 + h·φ1(hJ)·f(w_0) + h·φ1(hJ)·D_2
//! w_1 = w_0 + h·φ1(hJ)·f(w_0) + h·φ3(hJ)·(16·D_2 − 2·D_3) + h·φ4(hJ)·(−48·D_2 + 12·D_3)
//! ```
//!
//! whose embedded third-order solution drops the φ4 term, which is therefore the error
//! estimate. exprb54s4 (Luan & Ostermann, J. Comput. Appl. Math. 255 (2014) 417–431) has a
//! fourth stage, classical order 5 and stiff order 4, with an embedded fourth-order solution;
//! see `ExponentialRosenbrock::trial54`. Why these methods:
//!
//! * Exponential: the linear part is solved exactly, so they are stable for any h/τ (the
//!   communication step may be 10⁹ relaxation times) and exact in the Stokes regime.
//! * The Jacobian is cheap and exact here. For −k(|w|)·w/m it is J = −β·(I + α·ŵŵᵀ): two
//!   eigenvalues, −β(1+α) along the slip and −β across it. Every φ-function of hJ is then two
//!   scalar φ-functions and a projection, with no matrix exponential.
//! * High order with local extrapolation, so tight tolerances (1e-9 and below) cost few
//!   steps; the step doubling of Rosenbrock–Euler with Richardson extrapolation costs three
//!   steps per attempt and overestimates the error by orders of magnitude.
//!
//! Position: the state is augmented with x̃' = w (x̃ = x minus the distance the fluid moves).
//! The Jacobian of the augmented system is [[0, I], [0, J]], whose φ-functions have the
//! upper-right block h·φ_{k+1}(hJ), so the position update is closed-form as well.

use crate::physics::Vec3;

use super::adaptive::{self, Increment};
use super::phi::{phi_1_to_5, phi1};
use super::{Method, Problem, SolveError, State, Stats, StepSizeController};

/// Which exponential Rosenbrock scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RosenbrockScheme {
    /// exprb43: 3 stages, order 4, embedded order 3.
    Exprb43,
    /// exprb54s4: 4 stages, classical order 5 (stiff order 4), embedded order 4.
    Exprb54s4,
}

/// An error-controlled exponential Rosenbrock method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExponentialRosenbrock {
    /// The scheme.
    pub scheme: RosenbrockScheme,
    /// Relative tolerance of the local error (per step, in velocity and in displacement).
    pub tolerance: f64,
    /// The step-size controller.
    pub controller: StepSizeController,
    /// The step size to try next; `None` before the first step.
    pub next_step: Option<f64>,
}

/// The linearisation of the slip equation at w_0: J = −β·(I + α·ŵŵᵀ).
#[derive(Clone, Copy, Debug)]
struct Linearisation {
    beta: f64,
    alpha: f64,
    /// Unit slip direction ŵ, or zero when w_0 = 0 (then α = 0 and J = −β·I).
    direction: Vec3,
}

impl Linearisation {
    #[inline]
    fn jacobian_times(&self, v: &Vec3) -> Vec3 {
        -self.beta * (v + self.alpha * self.direction.dot(v) * self.direction)
    }

    /// Applies a function of J given by its values on the two eigenspaces.
    #[inline]
    fn apply(&self, along: f64, across: f64, v: &Vec3) -> Vec3 {
        across * v + (along - across) * self.direction.dot(v) * self.direction
    }
}

/// One trial step: the increments of w and x̃, and the estimated errors of both.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Trial {
    pub dw: Vec3,
    pub dx: Vec3,
    pub error_w: Vec3,
    pub error_x: Vec3,
    /// β at w_0.
    pub rate: f64,
}

impl ExponentialRosenbrock {
    /// A fresh method with relative tolerance `tolerance`.
    pub fn new(scheme: RosenbrockScheme, tolerance: f64) -> Self {
        let embedded = match scheme {
            RosenbrockScheme::Exprb43 => 3,
            RosenbrockScheme::Exprb54s4 => 4,
        };
        Self { scheme, tolerance, controller: StepSizeController::for_embedded_order(embedded), next_step: None }
    }

    /// One exprb43 step of size `h` from slip velocity `w0` (three drag evaluations).
    #[inline]
    pub(crate) fn trial(problem: &Problem, w0: &Vec3, h: f64) -> Trial {
        let at = Linearised::new(problem, w0);
        let (pa, pc) = at.phis(h);
        let f0 = at.f0;
        let u2 = w0 + 0.5 * h * at.lin.apply(phi1(0.5 * at.z_along(h)), phi1(0.5 * at.z_across(h)), &f0);
        let d2 = at.remainder(problem, &u2);
        let phi1_f0 = at.lin.apply(pa[0], pc[0], &f0);
        let u3 = w0 + h * (phi1_f0 + at.lin.apply(pa[0], pc[0], &d2));
        let d3 = at.remainder(problem, &u3);

        let n3 = 16.0 * d2 - 2.0 * d3;
        let n4 = -48.0 * d2 + 12.0 * d3;
        let error_w = h * at.lin.apply(pa[3], pc[3], &n4);
        let error_x = h * h * at.lin.apply(pa[4], pc[4], &n4);
        Trial {
            dw: h * (phi1_f0 + at.lin.apply(pa[2], pc[2], &n3)) + error_w,
            dx: h * w0 + h * h * (at.lin.apply(pa[1], pc[1], &f0) + at.lin.apply(pa[3], pc[3], &n3)) + error_x,
            error_w,
            error_x,
            rate: at.lin.beta,
        }
    }

    /// One exprb54s4 step (Luan & Ostermann 2014; four drag evaluations): classical order 5,
    /// stiff order 4, with the embedded fourth-order solution as the error estimate.
    ///
    /// Stages at c = 1/4, 1/2, 9/10; the stage weights 4 = 2·c3³/c2² and 729/125 = 2·c4³/c3²
    /// make each stage's ψ3 condition vanish.
    #[inline]
    pub(crate) fn trial54(problem: &Problem, w0: &Vec3, h: f64) -> Trial {
        let at = Linearised::new(problem, w0);
        let f0 = at.f0;
        let lin = &at.lin;
        let stage = |c: f64| at.phis(c * h);
        let (a1, b1) = stage(0.25);
        let u2 = w0 + 0.25 * h * lin.apply(a1[0], b1[0], &f0);
        let d2 = at.remainder(problem, &u2);
        let (a2, b2) = stage(0.5);
        let u3 = w0 + h * (0.5 * lin.apply(a2[0], b2[0], &f0) + 4.0 * lin.apply(a2[2], b2[2], &d2));
        let d3 = at.remainder(problem, &u3);
        let (a3, b3) = stage(0.9);
        let u4 = w0 + h * (0.9 * lin.apply(a3[0], b3[0], &f0) + (729.0 / 125.0) * lin.apply(a3[2], b3[2], &d3));
        let d4 = at.remainder(problem, &u4);
        let (pa, pc) = at.phis(h);

        // Fifth-order weights of φ3 and φ4, and (fifth − fourth) for the error.
        let m3 = 18.0 * d3 - (250.0 / 81.0) * d4;
        let m4 = -60.0 * d3 + (500.0 / 27.0) * d4;
        let e3 = -64.0 * d2 + 26.0 * d3 - (250.0 / 81.0) * d4;
        let e4 = 60.0 * d2 - (195.0 / 8.0) * d3 + (625.0 / 216.0) * d4;
        let ap = |k: usize, v: &Vec3| lin.apply(pa[k], pc[k], v);
        Trial {
            dw: h * (ap(0, &f0) + ap(2, &m3) + ap(3, &m4)),
            dx: h * w0 + h * h * (ap(1, &f0) + ap(3, &m3) + ap(4, &m4)),
            error_w: h * (ap(2, &e3) + ap(3, &e4)),
            error_x: h * h * (ap(3, &e3) + ap(4, &e4)),
            rate: lin.beta,
        }
    }
}

/// The slip equation linearised at w_0: what every exponential Rosenbrock stage uses.
struct Linearised {
    lin: Linearisation,
    /// f(w_0).
    f0: Vec3,
    w0: Vec3,
}

impl Linearised {
    #[inline(always)]
    fn new(problem: &Problem, w0: &Vec3) -> Self {
        let drag = &problem.drag;
        let e0 = drag.evaluate(w0);
        let beta = e0.rate(drag.inverse_mass);
        let lin = Linearisation {
            beta,
            alpha: e0.anisotropy(),
            direction: if e0.speed > 0.0 { w0 / e0.speed } else { Vec3::zeros() },
        };
        Linearised { lin, f0: problem.forcing - beta * w0, w0: *w0 }
    }

    fn z_along(&self, h: f64) -> f64 {
        -self.lin.beta * (1.0 + self.lin.alpha) * h
    }

    fn z_across(&self, h: f64) -> f64 {
        -self.lin.beta * h
    }

    /// φ_1..φ_5 of hJ on the two eigenspaces (along, across the slip).
    #[inline]
    fn phis(&self, h: f64) -> ([f64; 5], [f64; 5]) {
        (phi_1_to_5(self.z_along(h)), phi_1_to_5(self.z_across(h)))
    }

    /// D(U) = g(U) − g(w0) = f(U) − f(w0) − J·(U − w0), the nonlinear remainder.
    #[inline]
    fn remainder(&self, problem: &Problem, u: &Vec3) -> Vec3 {
        problem.slip_rate(u) - self.f0 - self.lin.jacobian_times(&(u - self.w0))
    }
}

impl Method for ExponentialRosenbrock {
    fn advance(&mut self, problem: &Problem, state: &State, interval: f64) -> Result<(State, Stats), SolveError> {
        adaptive::integrate(
            problem,
            state,
            interval,
            self.tolerance,
            &self.controller,
            &mut self.next_step,
            |current, s, h| {
                let w0 = current.velocity - problem.fluid_velocity_at(s);
                let (t, evaluations) = match self.scheme {
                    RosenbrockScheme::Exprb43 => (Self::trial(problem, &w0, h), 3),
                    RosenbrockScheme::Exprb54s4 => (Self::trial54(problem, &w0, h), 4),
                };
                Increment {
                    dx: t.dx + problem.fluid_displacement(s, h),
                    dv: t.dw + problem.fluid_acceleration * h,
                    error_x: t.error_x,
                    error_v: t.error_w,
                    evaluations,
                    rate: Some(t.rate),
                }
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::effects::{Buoyancy, Gravity};
    use crate::physics::{Forces, Particle};
    use crate::solver::test_support::{air, decelerating_speed};

    fn sand(radius: f64) -> Particle {
        Particle { radius, density: 2650.0 }
    }

    #[test]
    fn fixed_steps_converge_with_order_four() {
        let problem = Problem::new(&sand(50e-6), &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let w0 = 2.0;
        let t_end = 0.05;
        let exact = decelerating_speed(&problem, w0, t_end);
        let error = |n: usize| {
            let h = t_end / n as f64;
            let mut w = Vec3::new(w0, 0.0, 0.0);
            for _ in 0..n {
                w += ExponentialRosenbrock::trial(&problem, &w, h).dw;
            }
            (w.x - exact).abs() / exact
        };
        let errors: Vec<f64> = [2, 4, 8, 16].iter().map(|&n| error(n)).collect();
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!(order > 3.7, "observed order {order} from errors {errors:?}");
        }
    }

    #[test]
    fn exprb54s4_fixed_steps_converge_with_order_five() {
        let problem = Problem::new(&sand(50e-6), &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let (w0, t_end) = (2.0, 0.2);
        let exact = decelerating_speed(&problem, w0, t_end);
        let errors: Vec<f64> = [2, 4, 8, 16]
            .iter()
            .map(|&n| {
                let h = t_end / n as f64;
                let mut w = Vec3::new(w0, 0.0, 0.0);
                for _ in 0..n {
                    w += ExponentialRosenbrock::trial54(&problem, &w, h).dw;
                }
                (w.x - exact).abs() / exact
            })
            .collect();
        for observed in crate::solver::test_support::observed_orders(&errors) {
            assert!(observed > 4.6, "observed order {observed} from {errors:?}");
        }
    }

    #[test]
    fn adaptive_steps_meet_the_tolerance_on_the_closed_form() {
        let problem = Problem::new(&sand(50e-6), &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        for &tol in &[1e-6, 1e-9, 1e-11] {
            let mut method = ExponentialRosenbrock::new(RosenbrockScheme::Exprb43, tol);
            let mut state = State { position: Vec3::zeros(), velocity: Vec3::new(0.0, 3.0, 0.0) };
            let mut t = 0.0;
            for _ in 0..20 {
                state = method.advance(&problem, &state, 0.01).unwrap().0;
                t += 0.01;
                let exact = decelerating_speed(&problem, 3.0, t);
                let rel = (state.velocity.y - exact).abs() / 3.0;
                assert!(rel < 10.0 * tol, "tol {tol}: error {rel:e} at t = {t}");
            }
        }
    }

    #[test]
    fn stays_stable_when_the_step_is_a_billion_relaxation_times() {
        let particle = sand(0.1e-6);
        let fluid = air();
        let g = Vec3::new(0.0, 0.0, -9.80665);
        let body = Forces { gravity: Some(Gravity(g)), buoyancy: Some(Buoyancy), ..Forces::DRAG_ONLY };
        let problem = Problem::new(&particle, &fluid, &body, Vec3::zeros());
        let tau = particle.stokes_time(fluid.viscosity);
        let h = 1e9 * tau;
        let mut method = ExponentialRosenbrock::new(RosenbrockScheme::Exprb43, 1e-9);
        let mut state = State { position: Vec3::zeros(), velocity: Vec3::new(1.0, 0.0, 0.0) };
        for _ in 0..5 {
            state = method.advance(&problem, &state, h).unwrap().0;
            assert!(state.velocity.iter().all(|c| c.is_finite()));
        }
        // Terminal velocity by bisection on k(v)·v = m·g·(1 − ρf/ρp), independent of the solver.
        let weight = particle.mass() * 9.80665 * (1.0 - fluid.density / particle.density);
        let law = problem.drag;
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if law.evaluate(&Vec3::new(0.0, 0.0, mid)).coefficient * mid < weight { lo = mid } else { hi = mid }
        }
        let terminal = 0.5 * (lo + hi);
        assert!((-state.velocity.z / terminal - 1.0).abs() < 1e-9, "{} vs {terminal}", state.velocity.z);
        assert!(state.velocity.x.abs() < 1e-9 * terminal);
    }

    #[test]
    fn rest_in_still_fluid_stays_exactly_at_rest() {
        let problem = Problem::new(&sand(50e-6), &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let mut method = ExponentialRosenbrock::new(RosenbrockScheme::Exprb43, 1e-9);
        let start = State { position: Vec3::new(1.0, 2.0, 3.0), velocity: Vec3::zeros() };
        let mut state = start;
        for _ in 0..1000 {
            state = method.advance(&problem, &state, 10.0).unwrap().0;
        }
        assert_eq!(state, start);
    }
}
