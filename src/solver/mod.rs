//! Integration of the particle's equation of motion over one communication step.
//!
//! Over a communication step the inputs are frozen (or vary linearly, when the master gives
//! input derivatives), so the motion obeys
//!
//! ```text
//! dx/dt = v,   dv/dt = −(k(|w|)/m)·w + a_body,   w = v − u_f(t),   u_f(t) = u_0 + u̇·t.
//! ```
//!
//! Methods work on the slip velocity w, where the stiffness lives:
//! dw/dt = −β(|w|)·w + a with a = a_body − u̇ constant over the step, β = k/m.
//!
//! * [`Problem`] holds what is frozen over the step; [`State`] what is integrated.
//! * [`Method`] is the one interface of an integration method: advance any state by any step.
//! * [`controller::StepSizeController`] and [`stats::Stats`] are separate types, shared by
//!   the adaptive methods.

pub mod adaptive;
pub mod batch;
pub mod controller;
pub mod dopri5;
pub mod exp_rosenbrock;
pub mod fixed_step;
pub mod lanes;
pub mod phi;
pub mod stats;

use crate::decimal::{Decimal, Decimals};
use crate::physics::{DragModel, Fluid, Forces, Linearised, Particle, Vec3};

#[cfg(test)]
pub(crate) mod test_support {
    //! Closed forms the solver tests compare against.
    use super::Problem;
    use crate::physics::{Fluid, Vec3};

    /// Still air at room conditions.
    pub fn air() -> Fluid {
        Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 }
    }

    /// Closed-form slip speed of a particle decelerating in still fluid with drag alone.
    ///
    /// dw/dt = −c·w·(1 + b·w^p) integrates to y(t) = y0·e^(−c·p·t) with y = w^p/(1 + b·w^p).
    pub fn decelerating_speed(problem: &Problem, w0: f64, t: f64) -> f64 {
        let p = crate::physics::drag::SN_EXPONENT;
        let c = problem.drag.stokes_rate();
        let b = crate::physics::drag::SN_COEFFICIENT * problem.drag.reynolds_per_speed.powf(p);
        let y0 = w0.powf(p) / (1.0 + b * w0.powf(p));
        let y = y0 * (-c * p * t).exp();
        (y / (1.0 - b * y)).powf(1.0 / p)
    }

    /// Observed orders of convergence from errors at steps h, h/2, h/4, …
    pub fn observed_orders(errors: &[f64]) -> Vec<f64> {
        errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect()
    }
}

pub use controller::StepSizeController;
pub use dopri5::Dopri5;
pub use exp_rosenbrock::{ExponentialRosenbrock, RosenbrockScheme};
pub use fixed_step::{FixedStep, Scheme};
pub use stats::Stats;

/// Relative size below which a slip component is dropped; see
/// [`Problem::without_negligible_slip`].
pub const NEGLIGIBLE_SLIP: f64 = 1e-100;

/// Position and velocity of the particle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Position x \[m\].
    pub position: Vec3,
    /// Velocity v \[m/s\].
    pub velocity: Vec3,
}

/// Everything that is frozen over one communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Problem {
    /// The drag law of this particle in this fluid.
    pub drag: DragModel,
    /// Constant part of the slip acceleration, a = a_body − u̇ \[m/s²\].
    pub forcing: Vec3,
    /// Fluid velocity at the start of the step, u_0 \[m/s\].
    pub fluid_velocity: Vec3,
    /// Rate of change of the fluid velocity over the step, u̇ \[m/s²\] (zero unless the master
    /// supplies input derivatives).
    pub fluid_acceleration: Vec3,
}

impl Problem {
    /// The problem of `particle` in `fluid` under `forces`, with the fluid velocity changing at
    /// `fluid_acceleration` (a_f) over the step.
    #[inline]
    pub fn new(particle: &Particle, fluid: &Fluid, forces: &Forces, fluid_acceleration: Vec3) -> Self {
        let Linearised { drag, forcing } = forces.linearise(particle, fluid, fluid_acceleration);
        Self { drag, forcing, fluid_velocity: fluid.velocity, fluid_acceleration }
    }

    /// The same problem seen from local time `s` of the step on: a step that starts there (after
    /// a bounce, or from a parcel's injection) sees the fluid velocity it has then.
    #[inline]
    pub fn later(&self, s: f64) -> Self {
        Self { fluid_velocity: self.fluid_velocity_at(s), ..*self }
    }

    /// Fluid velocity at local time `s` after the start of the step.
    #[inline]
    pub fn fluid_velocity_at(&self, s: f64) -> Vec3 {
        self.fluid_velocity + self.fluid_acceleration * s
    }

    /// Distance the fluid moves between local times `s` and `s + h`.
    #[inline]
    pub fn fluid_displacement(&self, s: f64, h: f64) -> Vec3 {
        self.fluid_velocity * h + self.fluid_acceleration * (h * (s + 0.5 * h))
    }

    /// Slip acceleration dw/dt = a − β(|w|)·w.
    #[inline]
    pub fn slip_rate(&self, w: &Vec3) -> Vec3 {
        self.forcing - self.drag.evaluate(w).rate(self.drag.inverse_mass) * w
    }

    /// `state` with every slip component below [`NEGLIGIBLE_SLIP`] of the largest set to zero
    /// (the velocity component then equals the fluid's), at local time `s`.
    ///
    /// Why: a particle settling at its terminal velocity keeps slip components that decay like
    /// e^(−t/τ); their squares and products reach the subnormal range within minutes of
    /// simulated time, and subnormal arithmetic is many times slower on x86 (measured: one
    /// exprb54s4 step 3× slower after 200 s at terminal velocity). A component 1e-100 of the
    /// largest is far below what f64 resolves in the slip vector, so zeroing it changes nothing
    /// a tolerance can see; a slip that is tiny in every component (a subnormal slip) is kept.
    #[inline]
    pub fn without_negligible_slip(&self, state: &State, s: f64) -> State {
        let u = self.fluid_velocity_at(s);
        let w = state.velocity - u;
        let threshold = w.amax() * NEGLIGIBLE_SLIP;
        let mut velocity = state.velocity;
        for i in 0..3 {
            if w[i] != 0.0 && w[i].abs() < threshold {
                velocity[i] = u[i];
            }
        }
        State { position: state.position, velocity }
    }

    /// Particle acceleration dv/dt at velocity `v` and local time `s`.
    #[inline]
    pub fn acceleration(&self, v: &Vec3, s: f64) -> Vec3 {
        self.slip_rate(&(v - self.fluid_velocity_at(s))) + self.fluid_acceleration
    }

    /// The stiffest relaxation rate β·(1 + α) at slip `w` \[1/s\]: the magnitude of the drag
    /// Jacobian's largest eigenvalue, which bounds the step of explicit methods.
    #[inline]
    pub fn stiffest_rate(&self, w: &Vec3) -> f64 {
        let e = self.drag.evaluate(w);
        e.rate(self.drag.inverse_mass) * (1.0 + e.anisotropy())
    }

    /// Size of the error estimate of a step of length `h` from `state`, relative to the
    /// step's own scales (1 = an error as large as the scale).
    ///
    /// Velocity errors are measured against the velocity scale of the step (the largest of the
    /// particle velocity before and after, the slip and the terminal slip a/β), displacement
    /// errors against that scale times h, so that position errors stay relative to the
    /// distance travelled.
    pub fn error_norm(&self, state: &State, inc: &adaptive::Increment, h: f64) -> f64 {
        let w0 = state.velocity - self.fluid_velocity;
        let beta = inc.rate.unwrap_or_else(|| self.drag.evaluate(&w0).rate(self.drag.inverse_mass));
        let terminal = if beta > 0.0 { self.forcing.amax() / beta } else { 0.0 };
        let scale = w0
            .amax()
            .max(state.velocity.amax())
            .max((state.velocity + inc.dv).amax())
            .max((w0 + inc.dv).amax())
            .max(terminal)
            .max(f64::MIN_POSITIVE);
        (inc.error_v.amax() / scale).max(inc.error_x.amax() / (scale * h))
    }
}

/// Why a method could not advance the state.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveError {
    /// The state became NaN or infinite at local time `time`.
    NonFinite {
        /// Local time within the step \[s\].
        time: f64,
        /// The last finite state.
        state: State,
    },
    /// The controller asked for a step below the smallest it may take.
    StepSizeUnderflow {
        /// Local time within the step \[s\].
        time: f64,
        /// The step size it asked for \[s\].
        step: f64,
    },
    /// A fixed internal step longer than the explicit method's stability limit.
    Unstable {
        /// Local time within the step \[s\].
        time: f64,
        /// The fixed step \[s\].
        step: f64,
        /// The stability limit c/(β·(1+α)) at that time \[s\].
        limit: f64,
    },
    /// More internal steps than the limit, in one communication step.
    TooManySteps {
        /// Local time reached \[s\].
        time: f64,
        /// The limit.
        limit: u64,
    },
}

impl std::fmt::Display for SolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolveError::NonFinite { time, state } => write!(
                f,
                "the state became non-finite {} s into the step (last finite position {} m, velocity {} m/s)",
                Decimal(*time),
                Decimals(state.position.as_slice()),
                Decimals(state.velocity.as_slice())
            ),
            SolveError::StepSizeUnderflow { time, step } => {
                write!(f, "step size {} s too small {} s into the step", Decimal(*step), Decimal(*time))
            }
            SolveError::Unstable { time, step, limit } => write!(
                f,
                "solver.step = {} s exceeds the method's stability limit {limit} s (c/(beta*(1+alpha)) at the slip {} s into the step); use solver.step <= {limit} s, or 0 to let the method sub-step",
                Decimal(*step),
                Decimal(*time),
                limit = Decimal(*limit)
            ),
            SolveError::TooManySteps { time, limit } => {
                write!(f, "more than {limit} internal steps; stopped {} s into the step", Decimal(*time))
            }
        }
    }
}

impl std::error::Error for SolveError {}

/// An integration method: advances a particle state over an interval of any length.
///
/// A method may keep memory between calls (an adaptive method remembers its last step size),
/// so that a master calling `fmi2DoStep` repeatedly pays for the transient only once.
pub trait Method {
    /// Advances `state` by `h` seconds under `problem`. Returns the new state and what it cost;
    /// on error `state` is untouched by construction.
    fn advance(&mut self, problem: &Problem, state: &State, h: f64) -> Result<(State, Stats), SolveError>;
}

/// The integration methods a user can choose (`solver.method`), in the order of the
/// `SolverMethod` enumeration (item values 1, 2, …).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodKind {
    /// exprb54s4, error-controlled (the default).
    ExponentialRosenbrock = 1,
    /// Exponential Euler with frozen drag coefficient, fixed step.
    ExponentialEuler,
    /// LAMMPS-like velocity Verlet, fixed step.
    VelocityVerlet,
    /// Explicit Euler, fixed step.
    ExplicitEuler,
    /// Classic RK4, fixed step.
    Rk4,
    /// Dormand–Prince 5(4), error-controlled.
    Dopri5,
    /// exprb43 (4th order, 3 stages), error-controlled.
    ExponentialRosenbrock43,
}

impl MethodKind {
    /// Every method, in enumeration order.
    pub const ALL: [MethodKind; 7] = [
        MethodKind::ExponentialRosenbrock,
        MethodKind::ExponentialEuler,
        MethodKind::VelocityVerlet,
        MethodKind::ExplicitEuler,
        MethodKind::Rk4,
        MethodKind::Dopri5,
        MethodKind::ExponentialRosenbrock43,
    ];

    /// The enumeration item's name.
    pub const fn name(self) -> &'static str {
        match self {
            MethodKind::ExponentialRosenbrock => "exponential_rosenbrock",
            MethodKind::ExponentialEuler => "exponential_euler",
            MethodKind::VelocityVerlet => "velocity_verlet",
            MethodKind::ExplicitEuler => "explicit_euler",
            MethodKind::Rk4 => "rk4",
            MethodKind::Dopri5 => "dopri5",
            MethodKind::ExponentialRosenbrock43 => "exponential_rosenbrock_43",
        }
    }

    /// What the item means.
    pub const fn description(self) -> &'static str {
        match self {
            MethodKind::ExponentialRosenbrock => {
                "Exponential Rosenbrock, error-controlled (solver.tolerance), unconditionally stable (default): exprb54s4 (order 5, stiff order 4) below tolerance 1e-7, exprb43 (order 4) from 1e-7 up"
            }
            MethodKind::ExponentialRosenbrock43 => {
                "Exponential Rosenbrock exprb43: order 4, error-controlled (solver.tolerance), unconditionally stable"
            }
            MethodKind::ExponentialEuler => {
                "Exponential Euler with frozen drag coefficient (OpenFOAM analytical): 1st order, fixed step (solver.step), unconditionally stable"
            }
            MethodKind::VelocityVerlet => {
                "Velocity Verlet with drag at the half-step velocity (LAMMPS nve/sphere + viscous/nonlinear): fixed step, stable for h < 2/(beta*(1+alpha))"
            }
            MethodKind::ExplicitEuler => "Explicit Euler: 1st order, fixed step, stable for h < 2/(beta*(1+alpha))",
            MethodKind::Rk4 => "Classic Runge-Kutta: 4th order, fixed step, stable for h < 2.785/(beta*(1+alpha))",
            MethodKind::Dopri5 => "Dormand-Prince 5(4): error-controlled (solver.tolerance), explicit",
        }
    }

    /// The method with enumeration value `value`.
    pub fn from_value(value: i64) -> Option<MethodKind> {
        MethodKind::ALL.into_iter().find(|m| *m as i64 == value)
    }

    /// Whether the method controls its error (and so uses the tolerance, not the step).
    pub const fn is_adaptive(self) -> bool {
        matches!(self, MethodKind::ExponentialRosenbrock | MethodKind::ExponentialRosenbrock43 | MethodKind::Dopri5)
    }
}

/// From this tolerance up, the default method uses exprb43 rather than exprb54s4.
///
/// Why: an exprb43 step costs three drag evaluations to exprb54s4's four, and at loose
/// tolerances both need about one step per communication step, so the cheaper one wins; at
/// tight tolerances the fifth order needs fewer steps. In the work–precision study the two
/// cross near an achieved error of 1e-8, which exprb43 reaches at a tolerance of about 1e-7
/// (its error estimate is of third order, so the error it achieves is 10–100× smaller).
pub const LOW_ORDER_TOLERANCE: f64 = 1e-7;

/// A configured method with its memory: what an instance integrates with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// exprb54s4 or exprb43.
    ExponentialRosenbrock(ExponentialRosenbrock),
    /// Dormand–Prince 5(4).
    Dopri5(Dopri5),
    /// One of the fixed-step schemes.
    Fixed(FixedStep),
}

impl Integrator {
    /// `kind` with relative `tolerance` (adaptive methods) or internal `step` (fixed-step
    /// methods; `None` = one step per communication step).
    pub fn new(kind: MethodKind, tolerance: f64, step: Option<f64>) -> Self {
        let fixed = |scheme| Integrator::Fixed(FixedStep::new(scheme, step));
        match kind {
            MethodKind::ExponentialRosenbrock => {
                let scheme = if tolerance >= LOW_ORDER_TOLERANCE {
                    RosenbrockScheme::Exprb43
                } else {
                    RosenbrockScheme::Exprb54s4
                };
                Integrator::ExponentialRosenbrock(ExponentialRosenbrock::new(scheme, tolerance))
            }
            MethodKind::ExponentialRosenbrock43 => {
                Integrator::ExponentialRosenbrock(ExponentialRosenbrock::new(RosenbrockScheme::Exprb43, tolerance))
            }
            MethodKind::Dopri5 => Integrator::Dopri5(Dopri5::new(tolerance)),
            MethodKind::ExponentialEuler => fixed(Scheme::ExponentialEuler),
            MethodKind::VelocityVerlet => fixed(Scheme::VelocityVerlet),
            MethodKind::ExplicitEuler => fixed(Scheme::ExplicitEuler),
            MethodKind::Rk4 => fixed(Scheme::Rk4),
        }
    }

    /// The step size an adaptive method will try next.
    pub fn next_step(&self) -> Option<f64> {
        match self {
            Integrator::ExponentialRosenbrock(m) => m.next_step,
            Integrator::Dopri5(m) => m.next_step,
            Integrator::Fixed(_) => None,
        }
    }

    /// Restores the step size an adaptive method will try next.
    pub fn set_next_step(&mut self, h: Option<f64>) {
        match self {
            Integrator::ExponentialRosenbrock(m) => m.next_step = h,
            Integrator::Dopri5(m) => m.next_step = h,
            Integrator::Fixed(_) => {}
        }
    }

    /// The acceleration velocity Verlet carries into its next step ([`FixedStep::carried`]);
    /// `None` for a fresh velocity Verlet and for every other method.
    pub fn carried_acceleration(&self) -> Option<Vec3> {
        match self {
            Integrator::Fixed(m) => m.carried,
            _ => None,
        }
    }

    /// Restores the acceleration velocity Verlet carries into its next step (`None`: start
    /// fresh, from the force at the initial velocity). The other methods carry none and
    /// ignore it.
    pub fn set_carried_acceleration(&mut self, a: Option<Vec3>) {
        if let Integrator::Fixed(m) = self
            && m.scheme == Scheme::VelocityVerlet
        {
            m.carried = a;
        }
    }
}

impl Method for Integrator {
    fn advance(&mut self, problem: &Problem, state: &State, h: f64) -> Result<(State, Stats), SolveError> {
        match self {
            Integrator::ExponentialRosenbrock(m) => m.advance(problem, state, h),
            Integrator::Dopri5(m) => m.advance(problem, state, h),
            Integrator::Fixed(m) => m.advance(problem, state, h),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::test_support::air;
    use super::*;

    #[test]
    fn the_default_picks_its_order_by_tolerance() {
        let scheme = |tol| match Integrator::new(MethodKind::ExponentialRosenbrock, tol, None) {
            Integrator::ExponentialRosenbrock(m) => m.scheme,
            other => panic!("{other:?}"),
        };
        assert_eq!(scheme(1e-9), RosenbrockScheme::Exprb54s4);
        assert_eq!(scheme(LOW_ORDER_TOLERANCE * 0.99), RosenbrockScheme::Exprb54s4);
        assert_eq!(scheme(LOW_ORDER_TOLERANCE), RosenbrockScheme::Exprb43);
        assert_eq!(scheme(1e-3), RosenbrockScheme::Exprb43);
    }

    #[test]
    fn negligible_slip_components_are_dropped_but_a_uniformly_tiny_slip_is_kept() {
        let mut fluid = air();
        fluid.velocity = Vec3::new(1.0, 2.0, 3.0);
        let problem =
            Problem::new(&Particle { radius: 1e-5, density: 2650.0 }, &fluid, &Forces::DRAG_ONLY, Vec3::zeros());
        let state = |w: Vec3| State { position: Vec3::zeros(), velocity: fluid.velocity + w };
        // 1e-120 of the largest component: dropped (the velocity component becomes the fluid's).
        let settled = problem.without_negligible_slip(&state(Vec3::new(0.5, 0.5e-120, -0.25)), 0.0);
        assert_eq!(settled.velocity, Vec3::new(1.5, 2.0, 2.75));
        // 1e-80 of the largest: kept bit for bit.
        let kept = state(Vec3::new(0.5, 0.5e-80, 0.0));
        assert_eq!(problem.without_negligible_slip(&kept, 0.0), kept);
        // Every component tiny, even subnormal: nothing is dropped.
        let tiny = State { position: Vec3::zeros(), velocity: Vec3::new(1e-320, 3e-321, 0.0) };
        let at_rest =
            Problem::new(&Particle { radius: 1e-5, density: 2650.0 }, &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        assert_eq!(at_rest.without_negligible_slip(&tiny, 0.0), tiny);
    }
}
