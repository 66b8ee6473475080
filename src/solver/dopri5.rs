//! Dormand–Prince 5(4) with error control: the classic explicit reference method.
//!
//! Written here rather than taken from the `ode_solvers` crate (0.6): its `Dopri5` takes the
//! system by value, integrates a whole interval per call and pushes every output point into
//! vectors it allocates, so each fmi2DoStep would rebuild it (`from_param`, 16 arguments) and
//! allocate; and its error norm is a scalar rtol/atol mix on the raw state, not the
//! velocity- and displacement-scaled norm all adaptive methods here share, so the two adaptive
//! families would not be compared on equal terms in the work–precision study. The tableau is the
//! standard one (Dormand & Prince 1980; Hairer, Nørsett & Wanner, Table II.5.2). The first
//! stage of a step reuses the last stage of the accepted step before it (FSAL).

use super::adaptive::{self, Increment};
use super::{Method, Problem, SolveError, State, Stats, StepSizeController};
use crate::physics::Vec3;

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// Fifth-order weights (the last row of A: the method is FSAL).
const B: [f64; 7] = [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0];
/// Fifth- minus fourth-order weights: the error estimate.
const E: [f64; 7] =
    [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

/// The error-controlled Dormand–Prince 5(4) method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5 {
    /// Relative tolerance.
    pub tolerance: f64,
    /// The step-size controller (embedded order 4).
    pub controller: StepSizeController,
    /// The step size to try next.
    pub next_step: Option<f64>,
}

impl Dopri5 {
    /// A fresh method with relative tolerance `tolerance`.
    pub fn new(tolerance: f64) -> Self {
        Self { tolerance, controller: StepSizeController::for_embedded_order(4), next_step: None }
    }
}

impl Dopri5 {
    /// One step of size `h` from `y` at local time `s`. `k1` is dv/dt at `y` when already
    /// known (FSAL). Returns the increment and dv/dt at the new point.
    fn trial(problem: &Problem, y: &State, s: f64, h: f64, k1: Option<Vec3>) -> (Increment, Vec3) {
        let mut kv = [Vec3::zeros(); 7]; // dv/dt at the stages
        let mut kx = [Vec3::zeros(); 7]; // dx/dt = v at the stages
        kv[0] = k1.unwrap_or_else(|| problem.acceleration(&y.velocity, s));
        kx[0] = y.velocity;
        for i in 1..7 {
            let mut v = y.velocity;
            for j in 0..i {
                v += h * A[i][j] * kv[j];
            }
            kx[i] = v;
            kv[i] = problem.acceleration(&v, s + C[i] * h);
        }
        let sum = |k: &[Vec3; 7], w: &[f64; 7]| k.iter().zip(w).fold(Vec3::zeros(), |acc, (k, w)| acc + *w * k);
        let increment = Increment {
            dx: h * sum(&kx, &B),
            dv: h * sum(&kv, &B),
            error_x: h * sum(&kx, &E),
            error_v: h * sum(&kv, &E),
            evaluations: 6 + k1.is_none() as u64,
            rate: None,
        };
        (increment, kv[6])
    }
}

impl Method for Dopri5 {
    fn advance(&mut self, problem: &Problem, state: &State, interval: f64) -> Result<(State, Stats), SolveError> {
        // (local time, velocity, acceleration) of the last stage of the last trial.
        let mut fsal: Option<(f64, Vec3, Vec3)> = None;
        adaptive::integrate(
            problem,
            state,
            interval,
            self.tolerance,
            &self.controller,
            &mut self.next_step,
            |y, s, h| {
                let k1 = fsal.filter(|(t, v, _)| *t == s && *v == y.velocity).map(|(_, _, a)| a);
                let (increment, k7) = Self::trial(problem, y, s, h, k1);
                fsal = Some((s + h, y.velocity + increment.dv, k7));
                increment
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Forces, Particle};
    use crate::solver::test_support::{air, decelerating_speed, observed_orders};

    #[test]
    fn fixed_steps_converge_with_order_five() {
        // A 20 µm grain (τ ≈ 13 ms) over 0.1 s: steps from τ/2 down to τ/16, in the asymptotic range.
        let problem =
            Problem::new(&Particle { radius: 20e-6, density: 2650.0 }, &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let t_end = 0.1;
        let exact = decelerating_speed(&problem, 2.0, t_end);
        let errors: Vec<f64> = [16, 32, 64, 128]
            .iter()
            .map(|&n| {
                let h = t_end / n as f64;
                let mut y = State { position: Vec3::zeros(), velocity: Vec3::new(2.0, 0.0, 0.0) };
                for i in 0..n {
                    let (inc, _) = Dopri5::trial(&problem, &y, i as f64 * h, h, None);
                    y = State { position: y.position + inc.dx, velocity: y.velocity + inc.dv };
                }
                (y.velocity.x - exact).abs() / 2.0
            })
            .collect();
        // The observed orders fall towards 5 from above (6.6, 5.8, 5.4 here): at least fifth order.
        for observed in observed_orders(&errors) {
            assert!(observed > 4.7, "observed order {observed} from {errors:?}");
        }
    }
}
