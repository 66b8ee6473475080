//! The driver shared by the error-controlled methods: trial steps, acceptance, landing exactly
//! on the communication point, and the step size carried to the next call.

use super::{Problem, SolveError, State, Stats, StepSizeController};
use crate::physics::Vec3;

/// Largest number of internal step attempts in one communication step.
pub const MAX_STEPS: u64 = 10_000_000;

/// What one trial step proposes, in the particle's own coordinates.
#[derive(Clone, Copy, Debug)]
pub struct Increment {
    /// Change of position over the step \[m\].
    pub dx: Vec3,
    /// Change of velocity over the step \[m/s\].
    pub dv: Vec3,
    /// Estimated error of `dx` \[m\].
    pub error_x: Vec3,
    /// Estimated error of `dv` \[m/s\].
    pub error_v: Vec3,
    /// Drag-law evaluations the trial cost.
    pub evaluations: u64,
    /// The relaxation rate β at the start of the step, when the trial computed it anyway.
    pub rate: Option<f64>,
}

impl Increment {
    fn is_finite(&self) -> bool {
        [self.dx, self.dv, self.error_x, self.error_v].iter().all(|v| v.iter().all(|c| c.is_finite()))
    }
}

/// Integrates over `interval` with trial steps from `trial(state, s, h)`, where `s` is the
/// local time of `state`. `next_step` is the step size to try first, and on return the one to
/// try next time.
pub fn integrate(
    problem: &Problem,
    state: &State,
    interval: f64,
    tolerance: f64,
    controller: &StepSizeController,
    next_step: &mut Option<f64>,
    mut trial: impl FnMut(&State, f64, f64) -> Increment,
) -> Result<(State, Stats), SolveError> {
    let mut stats = Stats::default();
    let mut s = 0.0;
    let mut current = *state;
    let mut h = next_step.unwrap_or_else(|| {
        let rate = problem.stiffest_rate(&(state.velocity - problem.fluid_velocity));
        if rate > 0.0 { interval.min(1.0 / rate) } else { interval }
    });
    let smallest = interval * 1e-14;
    loop {
        let remaining = interval - s;
        // Stretch a step that would leave a sliver, so the last step ends on the point.
        let last = h >= remaining * (1.0 - 1e-9);
        let step = if last { remaining } else { h };
        current = problem.without_negligible_slip(&current, s);
        let inc = trial(&current, s, step);
        stats.drag_evaluations += inc.evaluations;
        let err = if inc.is_finite() { problem.error_norm(&current, &inc, step) / tolerance } else { f64::INFINITY };
        let proposal = controller.next(step, err);
        if controller.accepts(err) {
            stats.accepted += 1;
            current = State { position: current.position + inc.dx, velocity: current.velocity + inc.dv };
            s = if last { interval } else { s + step };
            if last {
                // A step shortened to land on the point says little about the next one.
                *next_step = Some(if step < h { proposal.max(h) } else { proposal });
                return Ok((current, stats));
            }
        } else {
            stats.rejected += 1;
            // Written so that a NaN proposal fails the test too.
            #[allow(clippy::neg_cmp_op_on_partial_ord)]
            if !(proposal >= smallest) {
                return Err(SolveError::StepSizeUnderflow { time: s, step: proposal });
            }
        }
        h = proposal;
        if stats.attempts() >= MAX_STEPS {
            return Err(SolveError::TooManySteps { time: s, limit: MAX_STEPS });
        }
    }
}
