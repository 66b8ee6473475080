//! The error-controlled exponential Rosenbrock methods (exprb43, exprb54s4) for a cloud of
//! particles in vector lanes, each lane with its own step size, error estimate and controller
//! state.
//!
//! Per particle it computes what [`ExponentialRosenbrock`]'s `advance` computes: the same trial
//! steps, the same error norm ([`crate::solver::Problem::error_norm`]), the same controller and
//! the same landing on the end point, operation by operation, but for the transcendental
//! functions (`powf` and `exp_m1` come from [`super::super::lanes`], within 1 ulp of std's). So a
//! particle's step sizes differ from the scalar method's by rounding, and its end state agrees
//! with the scalar one to rounding of the terms it is summed from. The exception is an attempt
//! whose error is within rounding of the tolerance, which the two may decide differently (seen
//! once in 9·10⁴ steps in the tests; both results then meet the tolerance).
//!
//! [`LANES`] lanes work side by side through a queue of particles: a lane whose particle has
//! reached the end of the interval stores it and takes the next particle that has not started,
//! so a particle that needs many steps holds up only its own lane. Once the queue is empty, the
//! finished lanes idle (their results are never stored) until the last particle finishes.
//!
//! A lane it cannot vouch for gives its particle to the scalar method, from the particle's start
//! state ([`super::exponential_rosenbrock_in`] does that afterwards): a slip whose sum of squares
//! leaves the norm's fast path, a step size below the smallest, or more attempts than
//! [`MAX_STEPS`]; the scalar method then also gives the error, if any.

use super::super::adaptive::MAX_STEPS;
use super::super::lanes::{self, Lanes};
use super::super::phi::SERIES_LIMIT;
use super::super::{NEGLIGIBLE_SLIP, RosenbrockScheme, StepSizeController};
use super::isa::Kernel;
use super::kernel::{Capped, Law, SchillerNaumann, Tile, max, phi_1_to_5, phi_1_to_5_with, tile};
use super::{BatchProblem, BatchState, scalar_problem};
use crate::physics::DragLaw;

/// The lanes of the adaptive kernel: two AVX-512 vectors (four AVX2 ones), so that each stage's
/// loop has independent vectors to overlap. `cargo bench --bench lanes_adaptive` on AVX2, exprb43
/// at 1e-6 and exprb54s4 at 1e-9: 8 lanes 154 and 180 ns per particle-step, 16 lanes 111 and
/// 166 (32 lanes, with a kernel per drag law: 109 and 158); the release build of the crate took
/// 51 s with 8 lanes and 62 s with 16, against 24 s without this kernel. On an AVX-512 machine
/// (2026-12-25), 32 lanes against 16 gave 0.67–0.86× for exprb43 but 0.82–1.11× for exprb54s4,
/// for 40 % more compile time: not taken.
pub(super) const LANES: usize = 16;
/// The smallest batch the lanes take: a smaller one goes to the scalar method whole, since idle
/// lanes cost as much as busy ones (and a second, narrower group would double the kernel's
/// compile time).
pub(super) const FEWEST: usize = LANES / 2;

/// A lane that holds no particle.
const IDLE: usize = usize::MAX;

/// Three components of `W` lanes.
type V3<const W: usize> = [Tile<W>; 3];

/// What the method is: its scheme, tolerance and controller, and the interval.
#[derive(Clone, Copy, Debug)]
pub(super) struct Settings {
    pub(super) scheme: RosenbrockScheme,
    pub(super) tolerance: f64,
    pub(super) controller: StepSizeController,
    pub(super) interval: f64,
}

/// The adaptive pass over a batch, as a [`Kernel`] for the instruction-set dispatch.
pub(super) struct RosenbrockPass<'k, 'a, 's> {
    pub(super) problem: &'k BatchProblem<'a>,
    pub(super) state: &'k mut BatchState<'s>,
    /// Each particle's step to try first (0: none yet); on return, the one to try next time.
    pub(super) next_step: &'k mut [f64],
    pub(super) settings: Settings,
    /// The particles the lanes could not vouch for (in no particular order).
    pub(super) fallback: &'k mut Vec<usize>,
    /// The accepted steps of each particle the lanes finished (the others' are left as they are).
    pub(super) each: &'k mut [u64],
    /// The accepted steps of every particle the lanes finished.
    pub(super) accepted: u64,
}

impl Kernel for RosenbrockPass<'_, '_, '_> {
    #[inline(always)]
    fn run(&mut self) {
        self.accepted = match self.settings.scheme {
            RosenbrockScheme::Exprb43 => queue::<Exprb43, LANES>(self),
            RosenbrockScheme::Exprb54s4 => queue::<Exprb54s4, LANES>(self),
        };
    }
}

/// The particles in the lanes and where each stands.
struct Team<const W: usize> {
    /// The drag law, the same for every particle.
    law: DragLaw,
    /// Each lane's particle, or [`IDLE`].
    parcel: [usize; W],
    position: V3<W>,
    velocity: V3<W>,
    /// Local time reached \[s\].
    s: Tile<W>,
    /// The step to try next \[s\].
    h: Tile<W>,
    attempts: [u64; W],
    accepted: [u64; W],
    /// The fluid's velocity and acceleration at the lane's particle.
    fluid_velocity: V3<W>,
    fluid_acceleration: V3<W>,
    /// The particle's constants ([`BatchProblem`]'s), and the largest component of its forcing.
    stokes_coefficient: Tile<W>,
    reynolds_per_speed: Tile<W>,
    inverse_mass: Tile<W>,
    forcing: V3<W>,
    forcing_max: Tile<W>,
}

impl<const W: usize> Team<W> {
    /// Puts particle `i` into lane `l`, at the start of the interval.
    #[inline(always)]
    fn take(&mut self, l: usize, i: usize, pass: &RosenbrockPass) {
        let (p, interval) = (pass.problem, pass.settings.interval);
        self.parcel[l] = i;
        let (u, a) = p.fluid.of(i);
        for k in 0..3 {
            (self.fluid_velocity[k][l], self.fluid_acceleration[k][l]) = (u[k], a[k]);
            self.position[k][l] = pass.state.position[k][i];
            self.velocity[k][l] = pass.state.velocity[k][i];
            self.forcing[k][l] = p.forcing[k][i];
        }
        self.forcing_max[l] = max(max(p.forcing[0][i].abs(), p.forcing[1][i].abs()), p.forcing[2][i].abs());
        self.stokes_coefficient[l] = p.stokes_coefficient[i];
        self.reynolds_per_speed[l] = p.reynolds_per_speed[i];
        self.inverse_mass[l] = p.inverse_mass[i];
        (self.s[l], self.attempts[l], self.accepted[l]) = (0.0, 0, 0);
        let remembered = pass.next_step[i];
        self.h[l] = if remembered > 0.0 {
            remembered
        } else {
            // The first step of a particle's life, as the scalar driver picks it (once per
            // particle, so not worth lanes).
            let problem = scalar_problem(p, i);
            let state = super::load_state(pass.state, i);
            let rate = problem.stiffest_rate(&(state.velocity - problem.fluid_velocity));
            if rate > 0.0 { interval.min(1.0 / rate) } else { interval }
        };
    }

    /// Empties lane `l`: no drag, no forcing, at rest, so that its arithmetic stays finite.
    #[inline(always)]
    fn idle(&mut self, l: usize, interval: f64) {
        self.parcel[l] = IDLE;
        for k in 0..3 {
            (self.position[k][l], self.velocity[k][l], self.forcing[k][l]) = (0.0, 0.0, 0.0);
            (self.fluid_velocity[k][l], self.fluid_acceleration[k][l]) = (0.0, 0.0);
        }
        (self.stokes_coefficient[l], self.reynolds_per_speed[l], self.inverse_mass[l]) = (0.0, 0.0, 0.0);
        (self.forcing_max[l], self.s[l], self.h[l]) = (0.0, 0.0, interval);
    }
}

/// Runs the queue of particles through `W` lanes with scheme `S`; returns the accepted steps of
/// the particles it finished, having stored their end states and next steps.
#[inline(always)]
fn queue<S: Scheme, const W: usize>(pass: &mut RosenbrockPass) -> u64 {
    let n = pass.problem.inverse_mass.len();
    let Settings { tolerance, controller, interval, .. } = pass.settings;
    let smallest = interval * 1e-14;
    let mut team = Team::<W> {
        law: pass.problem.law,
        parcel: [IDLE; W],
        position: [[0.0; W]; 3],
        velocity: [[0.0; W]; 3],
        fluid_velocity: [[0.0; W]; 3],
        fluid_acceleration: [[0.0; W]; 3],
        s: [0.0; W],
        h: [0.0; W],
        attempts: [0; W],
        accepted: [0; W],
        stokes_coefficient: [0.0; W],
        reynolds_per_speed: [0.0; W],
        inverse_mass: [0.0; W],
        forcing: [[0.0; W]; 3],
        forcing_max: [0.0; W],
    };
    let mut next = 0;
    for l in 0..W {
        if next < n {
            team.take(l, next, pass);
            next += 1;
        } else {
            team.idle(l, interval);
        }
    }
    let mut total = 0;
    while team.parcel.iter().any(|&i| i != IDLE) {
        // The step each lane tries, stretched to land on the end, from its state with the
        // negligible slip dropped (`Problem::without_negligible_slip`, kept in the state).
        let mut step = [0.0; W];
        let mut last = [false; W];
        let mut w0: V3<W> = [[0.0; W]; 3];
        for l in 0..W {
            let remaining = interval - team.s[l];
            last[l] = team.h[l] >= remaining * (1.0 - 1e-9);
            step[l] = if last[l] { remaining } else { team.h[l] };
            let (u, a) = (&team.fluid_velocity, &team.fluid_acceleration);
            let fluid = [0, 1, 2].map(|k| u[k][l] + a[k][l] * team.s[l]);
            let w = [0, 1, 2].map(|k| team.velocity[k][l] - fluid[k]);
            let threshold = max(max(w[0].abs(), w[1].abs()), w[2].abs()) * NEGLIGIBLE_SLIP;
            for k in 0..3 {
                let negligible = w[k] != 0.0 && w[k].abs() < threshold;
                team.velocity[k][l] = if negligible { fluid[k] } else { team.velocity[k][l] };
                w0[k][l] = if negligible { 0.0 } else { w[k] };
            }
        }
        let mut suspect = [false; W];
        let trial = S::trial::<W>(&team, &w0, &step, &mut suspect);
        // The increment in the particle's coordinates, and its error norm
        // (`Problem::error_norm` over the tolerance; ∞ for a non-finite trial).
        let mut dx: V3<W> = [[0.0; W]; 3];
        let mut dv: V3<W> = [[0.0; W]; 3];
        let mut err = [0.0; W];
        for l in 0..W {
            let (s, h) = (team.s[l], step[l]);
            let travel = h * (s + 0.5 * h);
            let mut finite = true;
            let (mut ev, mut ex) = (0.0, 0.0);
            let (mut v_max, mut w_max, mut after_max, mut w_after_max) = (0.0, 0.0, 0.0, 0.0);
            for k in 0..3 {
                let (u, a) = (team.fluid_velocity[k][l], team.fluid_acceleration[k][l]);
                dx[k][l] = trial.dx[k][l] + (u * h + a * travel);
                dv[k][l] = trial.dw[k][l] + a * h;
                finite &= dx[k][l].is_finite()
                    & dv[k][l].is_finite()
                    & trial.error_x[k][l].is_finite()
                    & trial.error_w[k][l].is_finite();
                ev = max(ev, trial.error_w[k][l].abs());
                ex = max(ex, trial.error_x[k][l].abs());
                let v = team.velocity[k][l];
                let w = v - u;
                v_max = max(v_max, v.abs());
                w_max = max(w_max, w.abs());
                after_max = max(after_max, (v + dv[k][l]).abs());
                w_after_max = max(w_after_max, (w + dv[k][l]).abs());
            }
            let beta = trial.rate[l];
            let terminal = if beta > 0.0 { team.forcing_max[l] / beta } else { 0.0 };
            let scale = w_max.max(v_max).max(after_max).max(w_after_max).max(terminal).max(f64::MIN_POSITIVE);
            err[l] = if finite { (ev / scale).max(ex / (scale * h)) / tolerance } else { f64::INFINITY };
        }
        // The controller's proposals (`StepSizeController::next`), its power in lanes.
        let base: Tile<W> = tile(|l| if err[l] > 0.0 && err[l].is_finite() { err[l] } else { 1.0 });
        // (err^(−1/4) is two square roots: exprb43's, for a fraction of a pow.)
        let power = if controller.exponent == 0.25 {
            tile(|l| 1.0 / base[l].sqrt().sqrt())
        } else {
            lanes::pow(Lanes(base), -controller.exponent).0
        };
        let proposal: Tile<W> = tile(|l| {
            let e = err[l];
            let ratio = if e == 0.0 {
                controller.max_growth
            } else if e.is_finite() {
                (controller.safety * power[l]).clamp(controller.min_ratio, controller.max_growth)
            } else {
                controller.min_ratio
            };
            if controller.accepts(e) { step[l] * ratio } else { step[l] * ratio.min(controller.safety) }
        });
        // Each lane's decision (`adaptive::integrate`), one lane at a time.
        for l in 0..W {
            let i = team.parcel[l];
            if i == IDLE {
                continue;
            }
            team.attempts[l] += 1;
            let outcome = if suspect[l] {
                Outcome::Scalar
            } else if controller.accepts(err[l]) {
                team.accepted[l] += 1;
                for k in 0..3 {
                    team.position[k][l] += dx[k][l];
                    team.velocity[k][l] += dv[k][l];
                }
                if last[l] {
                    // A step shortened to land on the point says little about the next one.
                    let h = team.h[l];
                    pass.next_step[i] = if step[l] < h { proposal[l].max(h) } else { proposal[l] };
                    for k in 0..3 {
                        pass.state.position[k][i] = team.position[k][l];
                        pass.state.velocity[k][i] = team.velocity[k][l];
                    }
                    total += team.accepted[l];
                    pass.each[i] = team.accepted[l];
                    Outcome::Finished
                } else {
                    team.s[l] += step[l];
                    Outcome::Going
                }
            } else {
                // Written so that a NaN proposal fails the test too.
                #[allow(clippy::neg_cmp_op_on_partial_ord)]
                let underflow = !(proposal[l] >= smallest);
                if underflow { Outcome::Scalar } else { Outcome::Going }
            };
            let outcome = match outcome {
                Outcome::Going => {
                    team.h[l] = proposal[l];
                    if team.attempts[l] >= MAX_STEPS { Outcome::Scalar } else { Outcome::Going }
                }
                done => done,
            };
            if outcome == Outcome::Going {
                continue;
            }
            if outcome == Outcome::Scalar {
                pass.fallback.push(i);
            }
            if next < n {
                team.take(l, next, pass);
                next += 1;
            } else {
                team.idle(l, interval);
            }
        }
    }
    total
}

/// What a lane's attempt led to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Outcome {
    /// The particle goes on from where it is.
    Going,
    /// It reached the end of the interval, and is stored.
    Finished,
    /// The lanes cannot vouch for it: the scalar method takes it from its start.
    Scalar,
}

/// One exponential Rosenbrock scheme in lanes: its trial step.
trait Scheme {
    /// The trial step of size `h` from slip `w0`, per lane; marks in `suspect` the lanes whose
    /// slip left the norm's fast path at any stage.
    fn trial<const W: usize>(team: &Team<W>, w0: &V3<W>, h: &Tile<W>, suspect: &mut [bool; W]) -> Trial<W>;
}

/// exprb43 (`ExponentialRosenbrock::trial`).
struct Exprb43;
/// exprb54s4 (`ExponentialRosenbrock::trial54`).
struct Exprb54s4;

/// One trial step of every lane: the increments of w and x̃, their estimated errors, and β at w_0.
struct Trial<const W: usize> {
    dw: V3<W>,
    dx: V3<W>,
    error_w: V3<W>,
    error_x: V3<W>,
    rate: Tile<W>,
}

/// `[f(k, l)]` for the three components `k` of every lane `l`.
#[inline(always)]
fn v3<const W: usize>(f: impl Fn(usize, usize) -> f64) -> V3<W> {
    [tile(|l| f(0, l)), tile(|l| f(1, l)), tile(|l| f(2, l))]
}

/// The drag rate β(|w|) of every lane, as `DragModel::evaluate(w).rate(inverse_mass)` gives it,
/// with Re and q(Re); marks in `suspect` the lanes outside the norm's fast path.
#[inline(always)]
fn rate<const W: usize>(team: &Team<W>, w: &V3<W>, suspect: &mut [bool; W]) -> (Tile<W>, Tile<W>, Tile<W>, Tile<W>) {
    let mut speed = [0.0; W];
    let mut reynolds = [0.0; W];
    for l in 0..W {
        let sum = w[0][l] * w[0][l] + w[1][l] * w[1][l] + w[2][l] * w[2][l];
        let largest = max(max(w[0][l].abs(), w[1][l].abs()), w[2][l].abs());
        suspect[l] |= !(((sum > 1e-290) & (sum < 1e290)) | (largest == 0.0));
        speed[l] = sum.sqrt();
        reynolds[l] = team.reynolds_per_speed[l] * speed[l];
    }
    let q = correction(team.law, &reynolds);
    let beta = tile(|l| team.stokes_coefficient[l] * (1.0 + q[l]) * team.inverse_mass[l]);
    (beta, speed, reynolds, q)
}

/// q(Re) of every lane under `law`: the law is a value here, not a type as in exponential Euler's
/// kernel, since a kernel per law would triple the compile time of this large one (one `pow`
/// serves both Schiller–Naumann laws).
#[inline(always)]
fn correction<const W: usize>(law: DragLaw, reynolds: &Tile<W>) -> Tile<W> {
    if law == DragLaw::Stokes {
        return [0.0; W];
    }
    let uncapped = SchillerNaumann::correction(reynolds);
    if law == DragLaw::SchillerNaumannCapped { Capped::cap(reynolds, &uncapped) } else { uncapped }
}

/// α of every lane under `law`, from its Re and q(Re).
#[inline(always)]
fn anisotropy<const W: usize>(law: DragLaw, reynolds: &Tile<W>, q: &Tile<W>) -> Tile<W> {
    match law {
        DragLaw::Stokes => [0.0; W],
        DragLaw::SchillerNaumann => SchillerNaumann::anisotropy(reynolds, q),
        DragLaw::SchillerNaumannCapped => Capped::anisotropy(reynolds, q),
    }
}

/// The slip equation linearised at w_0 in every lane: J = −β·(I + α·ŵŵᵀ) and f(w_0)
/// (`Linearised` of the scalar method).
struct Linearised<const W: usize> {
    beta: Tile<W>,
    alpha: Tile<W>,
    /// J's eigenvalues along the slip, −β·(1 + α), and across it, −β.
    along: Tile<W>,
    across: Tile<W>,
    direction: V3<W>,
    f0: V3<W>,
    w0: V3<W>,
}

impl<const W: usize> Linearised<W> {
    #[inline(always)]
    fn new(team: &Team<W>, w0: &V3<W>, suspect: &mut [bool; W]) -> Self {
        let (beta, speed, reynolds, q) = rate::<W>(team, w0, suspect);
        let alpha = anisotropy(team.law, &reynolds, &q);
        let direction = v3(|k, l| if speed[l] > 0.0 { w0[k][l] / speed[l] } else { 0.0 });
        let f0 = v3(|k, l| team.forcing[k][l] - beta[l] * w0[k][l]);
        let along = tile(|l| -beta[l] * (1.0 + alpha[l]));
        let across = tile(|l| -beta[l]);
        Linearised { beta, alpha, along, across, direction, f0, w0: *w0 }
    }

    /// A function of J given by its values on the two eigenspaces, applied to `v`.
    #[inline(always)]
    fn apply(&self, along: &Tile<W>, across: &Tile<W>, v: &V3<W>) -> V3<W> {
        let d = &self.direction;
        let dot: Tile<W> = tile(|l| d[0][l] * v[0][l] + d[1][l] * v[1][l] + d[2][l] * v[2][l]);
        v3(|k, l| across[l] * v[k][l] + (along[l] - across[l]) * dot[l] * d[k][l])
    }

    /// (c·h)·J's eigenvalues along and across the slip, for `ch` = c·h.
    #[inline(always)]
    fn z(&self, ch: &Tile<W>) -> (Tile<W>, Tile<W>) {
        (tile(|l| self.along[l] * ch[l]), tile(|l| self.across[l] * ch[l]))
    }

    /// φ_1..φ_5 of (c·h)·J on the two eigenspaces (along, across the slip), for `ch` = c·h.
    #[inline(always)]
    fn phis(&self, ch: &Tile<W>) -> ([Tile<W>; 5], [Tile<W>; 5]) {
        let (along, across) = self.z(ch);
        (phi_1_to_5(&along, &small(&along)), phi_1_to_5(&across, &small(&across)))
    }

    /// [`Self::phis`] of the eigenvalues `z` = (along, across) given e^z − 1 of both.
    #[inline(always)]
    fn phis_with(&self, z: &(Tile<W>, Tile<W>), expm1: &(Tile<W>, Tile<W>)) -> ([Tile<W>; 5], [Tile<W>; 5]) {
        (phi_1_to_5_with(&z.0, &small(&z.0), &expm1.0), phi_1_to_5_with(&z.1, &small(&z.1), &expm1.1))
    }

    /// D(U) = f(U) − f(w0) − J·(U − w0), the nonlinear remainder.
    #[inline(always)]
    fn remainder(&self, team: &Team<W>, u: &V3<W>, suspect: &mut [bool; W]) -> V3<W> {
        let (beta_u, ..) = rate::<W>(team, u, suspect);
        let d = &self.direction;
        let e: V3<W> = v3(|k, l| u[k][l] - self.w0[k][l]);
        let dot: Tile<W> = tile(|l| d[0][l] * e[0][l] + d[1][l] * e[1][l] + d[2][l] * e[2][l]);
        v3(|k, l| {
            let slip_rate = team.forcing[k][l] - beta_u[l] * u[k][l];
            let jacobian = -self.beta[l] * (e[k][l] + self.alpha[l] * dot[l] * d[k][l]);
            slip_rate - self.f0[k][l] - jacobian
        })
    }
}

/// Whether |z| < [`SERIES_LIMIT`], per lane: where the φ-functions sum their series.
#[inline(always)]
fn small<const W: usize>(z: &Tile<W>) -> [bool; W] {
    let mut small = [false; W];
    for (small, z) in small.iter_mut().zip(z) {
        *small = z.abs() < SERIES_LIMIT;
    }
    small
}

/// e^z − 1 of both tiles of `z`.
#[inline(always)]
fn expm1<const W: usize>(z: &(Tile<W>, Tile<W>)) -> (Tile<W>, Tile<W>) {
    (lanes::expm1(Lanes(z.0)).0, lanes::expm1(Lanes(z.1)).0)
}

/// e^(2z) − 1 = (e^z − 1)·(e^z − 1 + 2) from e^z − 1, for both tiles: a product of accurate
/// factors (z ≤ 0 here), so it keeps expm1's accuracy, at the cost of a multiplication
/// instead of another expm1.
#[inline(always)]
fn doubled<const W: usize>(expm1: &(Tile<W>, Tile<W>)) -> (Tile<W>, Tile<W>) {
    let twice = |e: &Tile<W>| tile(|l| e[l] * (e[l] + 2.0));
    (twice(&expm1.0), twice(&expm1.1))
}

/// φ1(z) = (e^z − 1)/z from e^z − 1, both tiles, as the scalar `phi1` computes it (φ1(0) = 1).
#[inline(always)]
fn phi1<const W: usize>(z: &(Tile<W>, Tile<W>), expm1: &(Tile<W>, Tile<W>)) -> (Tile<W>, Tile<W>) {
    let one = |z: &Tile<W>, e: &Tile<W>| tile(|l| if z[l] == 0.0 { 1.0 } else { e[l] / z[l] });
    (one(&z.0, &expm1.0), one(&z.1, &expm1.1))
}

/// Half of both tiles of `z` (exact).
#[inline(always)]
fn halved<const W: usize>(z: &(Tile<W>, Tile<W>)) -> (Tile<W>, Tile<W>) {
    (tile(|l| 0.5 * z.0[l]), tile(|l| 0.5 * z.1[l]))
}

/// `c·h` of every lane.
#[inline(always)]
fn times<const W: usize>(c: f64, h: &Tile<W>) -> Tile<W> {
    tile(|l| c * h[l])
}

impl Scheme for Exprb43 {
    #[inline(always)]
    fn trial<const W: usize>(team: &Team<W>, w0: &V3<W>, h: &Tile<W>, suspect: &mut [bool; W]) -> Trial<W> {
        let at = Linearised::new(team, w0, suspect);
        // φ1 at half the step (the scalar `phi1`, expm1 everywhere) and, from the same expm1,
        // every φ at the whole step.
        let z = at.z(h);
        let half = halved(&z);
        let half_expm1 = expm1(&half);
        let (pa, pc) = at.phis_with(&z, &doubled(&half_expm1));
        let f0 = &at.f0;
        let (along, across) = phi1(&half, &half_expm1);
        let half = at.apply(&along, &across, f0);
        let u2 = v3(|k, l| w0[k][l] + 0.5 * h[l] * half[k][l]);
        let d2 = at.remainder(team, &u2, suspect);
        let phi1_f0 = at.apply(&pa[0], &pc[0], f0);
        let phi1_d2 = at.apply(&pa[0], &pc[0], &d2);
        let u3 = v3(|k, l| w0[k][l] + h[l] * (phi1_f0[k][l] + phi1_d2[k][l]));
        let d3 = at.remainder(team, &u3, suspect);
        let n3 = v3(|k, l| 16.0 * d2[k][l] - 2.0 * d3[k][l]);
        let n4 = v3(|k, l| -48.0 * d2[k][l] + 12.0 * d3[k][l]);
        let (p3_n4, p4_n4) = (at.apply(&pa[3], &pc[3], &n4), at.apply(&pa[4], &pc[4], &n4));
        let (p2_n3, p1_f0, p3_n3) =
            (at.apply(&pa[2], &pc[2], &n3), at.apply(&pa[1], &pc[1], f0), at.apply(&pa[3], &pc[3], &n3));
        let error_w = v3(|k, l| h[l] * p3_n4[k][l]);
        let error_x = v3(|k, l| h[l] * h[l] * p4_n4[k][l]);
        Trial {
            dw: v3(|k, l| h[l] * (phi1_f0[k][l] + p2_n3[k][l]) + error_w[k][l]),
            dx: v3(|k, l| h[l] * w0[k][l] + h[l] * h[l] * (p1_f0[k][l] + p3_n3[k][l]) + error_x[k][l]),
            error_w,
            error_x,
            rate: at.beta,
        }
    }
}

impl Scheme for Exprb54s4 {
    #[inline(always)]
    fn trial<const W: usize>(team: &Team<W>, w0: &V3<W>, h: &Tile<W>, suspect: &mut [bool; W]) -> Trial<W> {
        let at = Linearised::new(team, w0, suspect);
        let f0 = &at.f0;
        // The stages at h/4, h/2 and h share one expm1 (each the square of the one before,
        // `doubled`); the stage at 0.9·h has its own. Only φ1 is needed at h/4.
        let z = at.z(h);
        let (half, quarter) = (halved(&z), halved(&halved(&z)));
        let quarter_expm1 = expm1(&quarter);
        let half_expm1 = doubled(&quarter_expm1);
        let (a1, b1) = phi1(&quarter, &quarter_expm1);
        let s1 = at.apply(&a1, &b1, f0);
        let u2 = v3(|k, l| w0[k][l] + 0.25 * h[l] * s1[k][l]);
        let d2 = at.remainder(team, &u2, suspect);
        let (a2, b2) = at.phis_with(&half, &half_expm1);
        let (s2, t2) = (at.apply(&a2[0], &b2[0], f0), at.apply(&a2[2], &b2[2], &d2));
        let u3 = v3(|k, l| w0[k][l] + h[l] * (0.5 * s2[k][l] + 4.0 * t2[k][l]));
        let d3 = at.remainder(team, &u3, suspect);
        let (a3, b3) = at.phis(&times(0.9, h));
        let (s3, t3) = (at.apply(&a3[0], &b3[0], f0), at.apply(&a3[2], &b3[2], &d3));
        let u4 = v3(|k, l| w0[k][l] + h[l] * (0.9 * s3[k][l] + (729.0 / 125.0) * t3[k][l]));
        let d4 = at.remainder(team, &u4, suspect);
        let (pa, pc) = at.phis_with(&z, &doubled(&half_expm1));
        // Fifth-order weights of φ3 and φ4, and (fifth − fourth) for the error.
        let m3 = v3(|k, l| 18.0 * d3[k][l] - (250.0 / 81.0) * d4[k][l]);
        let m4 = v3(|k, l| -60.0 * d3[k][l] + (500.0 / 27.0) * d4[k][l]);
        let e3 = v3(|k, l| -64.0 * d2[k][l] + 26.0 * d3[k][l] - (250.0 / 81.0) * d4[k][l]);
        let e4 = v3(|k, l| 60.0 * d2[k][l] - (195.0 / 8.0) * d3[k][l] + (625.0 / 216.0) * d4[k][l]);
        // (Calls, not a closure: LLVM leaves a closure called ten times out of line, where it
        // runs without the variant's target features: 12 % of the kernel's time.)
        let (p0f, p2m3, p3m4) =
            (at.apply(&pa[0], &pc[0], f0), at.apply(&pa[2], &pc[2], &m3), at.apply(&pa[3], &pc[3], &m4));
        let (p1f, p3m3, p4m4) =
            (at.apply(&pa[1], &pc[1], f0), at.apply(&pa[3], &pc[3], &m3), at.apply(&pa[4], &pc[4], &m4));
        let (p2e3, p3e4) = (at.apply(&pa[2], &pc[2], &e3), at.apply(&pa[3], &pc[3], &e4));
        let (p3e3, p4e4) = (at.apply(&pa[3], &pc[3], &e3), at.apply(&pa[4], &pc[4], &e4));
        Trial {
            dw: v3(|k, l| h[l] * (p0f[k][l] + p2m3[k][l] + p3m4[k][l])),
            dx: v3(|k, l| h[l] * w0[k][l] + h[l] * h[l] * (p1f[k][l] + p3m3[k][l] + p4m4[k][l])),
            error_w: v3(|k, l| h[l] * (p2e3[k][l] + p3e4[k][l])),
            error_x: v3(|k, l| h[l] * h[l] * (p3e3[k][l] + p4e4[k][l])),
            rate: at.beta,
        }
    }
}
