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

pub mod controller;
pub mod exp_rosenbrock;
pub mod phi;
pub mod stats;

use crate::physics::{BodyForces, DragModel, Fluid, Particle, Vec3};

pub use controller::StepSizeController;
pub use exp_rosenbrock::ExponentialRosenbrock;
pub use stats::Stats;

/// Position and velocity of the particle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Position x [m].
    pub position: Vec3,
    /// Velocity v [m/s].
    pub velocity: Vec3,
}

/// Everything that is frozen over one communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Problem {
    /// The drag law of this particle in this fluid.
    pub drag: DragModel,
    /// Constant part of the slip acceleration, a = a_body − u̇ [m/s²].
    pub forcing: Vec3,
    /// Fluid velocity at the start of the step, u_0 [m/s].
    pub fluid_velocity: Vec3,
    /// Rate of change of the fluid velocity over the step, u̇ [m/s²] (zero unless the master
    /// supplies input derivatives).
    pub fluid_acceleration: Vec3,
}

impl Problem {
    /// The problem of `particle` in `fluid` under `body` forces, with the fluid velocity
    /// changing at `fluid_acceleration` over the step.
    pub fn new(particle: &Particle, fluid: &Fluid, body: &BodyForces, fluid_acceleration: Vec3) -> Self {
        Self {
            drag: DragModel::new(particle, fluid),
            forcing: body.acceleration(particle, fluid) - fluid_acceleration,
            fluid_velocity: fluid.velocity,
            fluid_acceleration,
        }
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
}

/// Why a method could not advance the state.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveError {
    /// The state became NaN or infinite at local time `time`.
    NonFinite {
        /// Local time within the step [s].
        time: f64,
        /// The last finite state.
        state: State,
    },
    /// The controller asked for a step below the smallest it may take.
    StepSizeUnderflow {
        /// Local time within the step [s].
        time: f64,
        /// The step size it asked for [s].
        step: f64,
    },
    /// More internal steps than the limit, in one communication step.
    TooManySteps {
        /// Local time reached [s].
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
                "the state became non-finite {time:e} s into the step (last finite position {:?} m, velocity {:?} m/s)",
                state.position.as_slice(),
                state.velocity.as_slice()
            ),
            SolveError::StepSizeUnderflow { time, step } => {
                write!(f, "step size {step:e} s too small {time:e} s into the step")
            }
            SolveError::TooManySteps { time, limit } => {
                write!(f, "more than {limit} internal steps; stopped {time:e} s into the step")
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
