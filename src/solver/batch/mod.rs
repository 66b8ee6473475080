//! Exponential Euler for a cloud of particles, vectorised across particles, in one fluid or each
//! particle in its own, with the instruction set chosen at run time.
//!
//! Per particle it computes what [`FixedStep`] computes for [`Scheme::ExponentialEuler`], step by
//! step and operation by operation (the slip dropping of [`Problem::without_negligible_slip`],
//! the fast path of [`crate::physics::safe_norm`], the drag law, the φ-functions of
//! [`super::phi`] with the same series lengths), for groups of 32 particles at a time (8 for a
//! short tail), as the lanes of vectorised loops. The only operations that differ are the
//! transcendental ones: `powf` and `exp_m1` come from [`super::lanes`] (within 1 ulp of std's),
//! so a particle's trajectory agrees with the scalar one to rounding, not to the bit (with the
//! Stokes law, whose series branch has no transcendental function, it usually agrees to the bit).
//!
//! One generic body is compiled three times: for AVX-512, for AVX2 and for baseline x86-64. The
//! packaged FMU is built for baseline x86-64 and must load on any x86-64 machine, so the choice is
//! made once at run time ([`instruction_set`]). Since the lane code uses only correctly rounded
//! IEEE operations and bit operations (no fused multiply-add: LLVM never contracts without
//! fast-math), every variant gives the same bits.
//!
//! The adaptive lanes (`rosenbrock`, [`exponential_rosenbrock_in`]) are compiled twice on x86-64,
//! for AVX-512 and AVX2, which give the same bits; a CPU without AVX2 (older than about 2013) runs
//! the scalar method for them, which agrees with the lanes to rounding. Elsewhere (aarch64) they
//! are compiled once, for the baseline.
//!
//! Lanes the vector path does not reproduce faithfully are recomputed with the scalar method from
//! their start state: a slip whose sum of squares is outside the norm's fast path (1e-290, 1e290)
//! and not zero, and any non-finite result. The scalar method then also gives the error, if any.

mod isa;
mod kernel;
mod rosenbrock;

use super::adaptive::MAX_STEPS;
use super::{ExponentialRosenbrock, FixedStep, Method, Problem, Scheme, SolveError, State};
use crate::physics::{DragLaw, DragModel, Vec3};
use isa::{Isa, detected, has_vector_variant, run, run_vector_only};
use kernel::{Capped, EulerPass, Pass, SchillerNaumann, Stokes, WIDTH};

/// The per-particle constants of one communication step, structure of arrays; every slice has the
/// batch length.
#[derive(Clone, Copy, Debug)]
pub struct BatchProblem<'a> {
    /// The drag law, the same for every particle.
    pub law: DragLaw,
    /// [`DragModel::stokes_coefficient`] of each particle \[kg/s\].
    pub stokes_coefficient: &'a [f64],
    /// [`DragModel::reynolds_per_speed`] of each particle \[s/m\].
    pub reynolds_per_speed: &'a [f64],
    /// [`DragModel::inverse_mass`] of each particle \[1/kg\].
    pub inverse_mass: &'a [f64],
    /// [`Problem::forcing`] of each particle, per component \[m/s²\].
    pub forcing: [&'a [f64]; 3],
    /// The fluid's velocity and acceleration.
    pub fluid: BatchFluid<'a>,
}

/// The fluid's velocity ([`Problem::fluid_velocity`], \[m/s\]) and acceleration
/// ([`Problem::fluid_acceleration`], \[m/s²\]) for the particles of a batch.
#[derive(Clone, Copy, Debug)]
pub enum BatchFluid<'a> {
    /// The same for every particle.
    Uniform {
        /// The fluid's velocity \[m/s\].
        velocity: [f64; 3],
        /// Its acceleration \[m/s²\].
        acceleration: [f64; 3],
    },
    /// Each particle's own, per component, in slices of the batch length: a fluid that varies in
    /// space (given per cell, or interpolated between cells), each particle in the fluid it sees.
    PerParticle {
        /// The fluid's velocity at each particle \[m/s\].
        velocity: [&'a [f64]; 3],
        /// Its acceleration at each particle \[m/s²\].
        acceleration: [&'a [f64]; 3],
    },
}

impl BatchFluid<'_> {
    /// The velocity and acceleration particle `i` sees.
    #[inline(always)]
    pub fn of(&self, i: usize) -> ([f64; 3], [f64; 3]) {
        match self {
            BatchFluid::Uniform { velocity, acceleration } => (*velocity, *acceleration),
            BatchFluid::PerParticle { velocity, acceleration } => (velocity.map(|c| c[i]), acceleration.map(|c| c[i])),
        }
    }
}

/// The particles' motion, advanced in place.
#[derive(Debug)]
pub struct BatchState<'a> {
    /// Positions, per component \[m\].
    pub position: [&'a mut [f64]; 3],
    /// Velocities, per component \[m/s\].
    pub velocity: [&'a mut [f64]; 3],
}

/// Advances every particle over `interval` with exponential Euler, internal step `step` (`None`:
/// one step per interval), taking exactly the steps [`FixedStep::advance`] takes for
/// [`Scheme::ExponentialEuler`] (the same h values, the same landing on the end point).
///
/// Returns the internal steps each particle took (the same for all: the sequence depends only on
/// `interval` and `step`). On an error, returns the lowest index of a particle whose scalar
/// integration fails, with that error, and leaves every particle's state as it was. A step
/// sequence longer than [`MAX_STEPS`] fails for every particle; then the error is the first
/// particle's, or [`SolveError::TooManySteps`] with index 0 for an empty batch.
///
/// # Panics
///
/// If the slices of `problem` and `state` do not all have the same length.
pub fn exponential_euler(
    problem: &BatchProblem,
    state: BatchState,
    interval: f64,
    step: Option<f64>,
) -> Result<u64, (usize, SolveError)> {
    exponential_euler_in(problem, state, interval, step, &mut Buffers::default())
}

/// [`exponential_euler`] with its working memory in `buffers`, kept by a caller that steps
/// again (a cloud, every doStep) so that a step allocates nothing once the buffers have grown.
pub fn exponential_euler_in(
    problem: &BatchProblem,
    state: BatchState,
    interval: f64,
    step: Option<f64>,
    buffers: &mut Buffers,
) -> Result<u64, (usize, SolveError)> {
    exponential_euler_on(detected(), problem, state, interval, step, buffers)
}

/// The working memory of [`exponential_euler_in`] and [`exponential_rosenbrock_in`]: the start
/// states, for the rare failing fallback, the particles that need it, and each particle's
/// accepted steps.
#[derive(Clone, Debug, Default)]
pub struct Buffers {
    backup: Vec<f64>,
    fallback: Vec<usize>,
    accepted: Vec<u64>,
}

impl Buffers {
    /// Buffers that hold a batch of up to `n` particles without growing: a fed cloud's chunk
    /// grows from step to step, and a step must not allocate.
    pub fn for_batches_of(n: usize) -> Self {
        // Seven per particle: a start state and, for the adaptive kernel, its next step.
        Buffers { backup: Vec::with_capacity(7 * n), fallback: Vec::with_capacity(n), accepted: Vec::with_capacity(n) }
    }

    /// The internal steps each particle of the last successful [`exponential_rosenbrock_in`]
    /// accepted (their sum is what it returned); empty after any other call.
    pub fn accepted(&self) -> &[u64] {
        &self.accepted
    }
}

/// The instruction set the kernel dispatches to on this machine: `"avx512"`, `"avx2"` or
/// `"x86-64 baseline"`, or the architecture's name elsewhere.
pub fn instruction_set() -> &'static str {
    detected().name()
}

/// [`exponential_euler`] with the variant `isa`, which this machine must support.
fn exponential_euler_on(
    isa: Isa,
    problem: &BatchProblem,
    mut state: BatchState,
    interval: f64,
    step: Option<f64>,
    buffers: &mut Buffers,
) -> Result<u64, (usize, SolveError)> {
    let n = batch_length(problem, &state, &[]);
    let steps = match count_steps(interval, step) {
        Ok(0) => return Ok(0),
        Ok(steps) => steps,
        // Every particle fails; the scalar method says how the first one does (it may become
        // non-finite before the limit).
        Err(time) if n == 0 => return Err((0, SolveError::TooManySteps { time, limit: MAX_STEPS })),
        Err(_) => {
            let error = scalar_advance(problem, &state, 0, interval, step).expect_err("the same steps, too many");
            return Err((0, error));
        }
    };
    // The start state of every particle, for the rare failing fallback, copied as the vector
    // pass loads each group, into the caller's buffers (not thread-local ones: their destructor
    // would add TLS-destructor machinery to an FMU built for glibc 2.17).
    let Buffers { backup, fallback, accepted } = buffers;
    backup.clear();
    backup.reserve(6 * n);
    fallback.clear();
    accepted.clear();
    let pass = Pass { problem, interval, step };
    match problem.law {
        DragLaw::SchillerNaumann => {
            run(isa, &mut EulerPass::<SchillerNaumann>::new(&pass, &mut state, backup, fallback))
        }
        DragLaw::Stokes => run(isa, &mut EulerPass::<Stokes>::new(&pass, &mut state, backup, fallback)),
        DragLaw::SchillerNaumannCapped => run(isa, &mut EulerPass::<Capped>::new(&pass, &mut state, backup, fallback)),
    }
    let mut result = Ok(steps);
    for &i in fallback.iter() {
        match scalar_advance(problem, &state, i, interval, step) {
            Ok(end) => store_particle(&mut state, i, &end),
            Err(error) => {
                restore(&mut state, backup);
                result = Err((i, error));
                break;
            }
        }
    }
    result
}

/// The length of the batch, after checking that every slice of `problem` and `state` and
/// every one of `more` has it.
fn batch_length(problem: &BatchProblem, state: &BatchState, more: &[usize]) -> usize {
    let n = problem.stokes_coefficient.len();
    // Without a Vec: a step of a cloud allocates nothing (tests/allocations.rs).
    let lengths = || {
        let fluid = match problem.fluid {
            BatchFluid::Uniform { .. } => None,
            BatchFluid::PerParticle { velocity, acceleration } => Some(velocity.into_iter().chain(acceleration)),
        };
        let constants = [problem.reynolds_per_speed, problem.inverse_mass]
            .into_iter()
            .chain(problem.forcing)
            .chain(fluid.into_iter().flatten());
        let states = state.position.iter().chain(&state.velocity).map(|s| s.len());
        constants.map(<[f64]>::len).chain(states).chain(more.iter().copied())
    };
    assert!(
        lengths().all(|l| l == n),
        "batch slices of different lengths: {n} and {:?}",
        lengths().collect::<Vec<_>>()
    );
    n
}

/// Advances every particle over `interval` with the error-controlled exponential Rosenbrock
/// method of `method` (its scheme, tolerance and controller), vectorised across particles with
/// each particle's own step size: what [`ExponentialRosenbrock`]'s `advance` gives each one, to
/// rounding (see `rosenbrock`'s module documentation). `next_step` holds each particle's step
/// to try first (0: none yet, the scalar driver's first guess), and on return the one to try
/// next time, as `method.next_step` would; `method.next_step` itself is not used. A batch of
/// fewer than half a group of lanes (8 particles) runs the scalar method, to the bit, and so
/// does every batch on an x86-64 CPU without AVX2 (the lanes have no variant for it).
///
/// Returns the accepted internal steps of all particles together. On an error, returns the
/// lowest index of a particle whose scalar integration fails, with that error, and leaves every
/// particle's state and next step as they were.
///
/// # Panics
///
/// If the slices of `problem` and `state` and `next_step` do not all have the same length.
pub fn exponential_rosenbrock_in(
    problem: &BatchProblem,
    state: BatchState,
    next_step: &mut [f64],
    method: &ExponentialRosenbrock,
    interval: f64,
    buffers: &mut Buffers,
) -> Result<u64, (usize, SolveError)> {
    exponential_rosenbrock_on(detected(), problem, state, next_step, method, interval, buffers)
}

/// [`exponential_rosenbrock_in`] with the variant `isa`, which this machine must support.
fn exponential_rosenbrock_on(
    isa: Isa,
    problem: &BatchProblem,
    mut state: BatchState,
    next_step: &mut [f64],
    method: &ExponentialRosenbrock,
    interval: f64,
    buffers: &mut Buffers,
) -> Result<u64, (usize, SolveError)> {
    let n = batch_length(problem, &state, &[next_step.len()]);
    let Buffers { backup, fallback, accepted: each } = buffers;
    each.clear();
    each.resize(n, 0);
    // Every start state and next step, component by component, to put back on an error.
    backup.clear();
    for slice in state.position.iter().chain(&state.velocity) {
        backup.extend_from_slice(slice);
    }
    backup.extend_from_slice(next_step);
    fallback.clear();
    let mut accepted = 0;
    if interval > 0.0 && interval.is_finite() && n >= rosenbrock::FEWEST && has_vector_variant(isa) {
        let settings = rosenbrock::Settings {
            scheme: method.scheme,
            tolerance: method.tolerance,
            controller: method.controller,
            interval,
        };
        let mut pass = rosenbrock::RosenbrockPass {
            problem,
            state: &mut state,
            next_step,
            settings,
            fallback,
            each: &mut each[..],
            accepted: 0,
        };
        run_vector_only(isa, &mut pass);
        accepted = pass.accepted;
    } else {
        // Nothing for the lanes: too few particles to fill them (the scalar method's bits), or an
        // interval whose outcome the scalar method says.
        fallback.extend(0..n);
    }
    fallback.sort_unstable();
    for &i in fallback.iter() {
        let mut scalar = *method;
        scalar.next_step = (next_step[i] > 0.0).then_some(next_step[i]);
        match scalar.advance(&scalar_problem(problem, i), &load_state(&state, i), interval) {
            Ok((end, stats)) => {
                store_particle(&mut state, i, &end);
                next_step[i] = scalar.next_step.unwrap_or(0.0);
                each[i] = stats.accepted;
                accepted += stats.accepted;
            }
            Err(error) => {
                let slices = state.position.iter_mut().chain(state.velocity.iter_mut()).map(|s| &mut **s);
                for (slice, start) in slices.chain([next_step]).zip(backup.chunks(n)) {
                    slice.copy_from_slice(start);
                }
                each.clear();
                return Err((i, error));
            }
        }
    }
    Ok(accepted)
}

/// The internal steps (s, h) of one interval, as [`FixedStep::advance`] takes them without
/// stability limit: the fixed step or the remainder, whichever is shorter, and the remainder
/// whenever the step reaches to within 1e-9 of it.
#[derive(Clone, Copy, Debug)]
struct Steps {
    interval: f64,
    step: Option<f64>,
    s: f64,
    taken: u64,
}

impl Steps {
    fn new(interval: f64, step: Option<f64>) -> Self {
        Steps { interval, step, s: 0.0, taken: 0 }
    }
}

impl Iterator for Steps {
    type Item = (f64, f64);

    #[inline(always)]
    fn next(&mut self) -> Option<(f64, f64)> {
        // FixedStep::advance loops while s < interval: a NaN interval takes no step.
        if self.s.partial_cmp(&self.interval) != Some(std::cmp::Ordering::Less) {
            return None;
        }
        let s = self.s;
        let remaining = self.interval - s;
        let (h, last) = super::fixed_step::landing(self.step.unwrap_or(remaining).min(remaining), remaining);
        self.s = if last { self.interval } else { s + h };
        self.taken += 1;
        Some((s, h))
    }
}

/// The number of internal steps of an interval, or the local time at which
/// [`FixedStep::advance`] gives up with [`SolveError::TooManySteps`].
fn count_steps(interval: f64, step: Option<f64>) -> Result<u64, f64> {
    let mut steps = Steps::new(interval, step);
    while steps.next().is_some() {
        if steps.taken >= MAX_STEPS {
            return Err(steps.s);
        }
    }
    Ok(steps.taken)
}

/// Particle `i` as a scalar [`Problem`].
fn scalar_problem(p: &BatchProblem, i: usize) -> Problem {
    let (velocity, acceleration) = p.fluid.of(i);
    Problem {
        drag: DragModel {
            law: p.law,
            stokes_coefficient: p.stokes_coefficient[i],
            reynolds_per_speed: p.reynolds_per_speed[i],
            inverse_mass: p.inverse_mass[i],
        },
        forcing: Vec3::new(p.forcing[0][i], p.forcing[1][i], p.forcing[2][i]),
        fluid_velocity: Vec3::from(velocity),
        fluid_acceleration: Vec3::from(acceleration),
    }
}

/// Particle `i` of `state`.
fn load_state(state: &BatchState, i: usize) -> State {
    State {
        position: Vec3::new(state.position[0][i], state.position[1][i], state.position[2][i]),
        velocity: Vec3::new(state.velocity[0][i], state.velocity[1][i], state.velocity[2][i]),
    }
}

/// Particle `i` advanced by the scalar method, from its state in `state`.
fn scalar_advance(
    p: &BatchProblem,
    state: &BatchState,
    i: usize,
    interval: f64,
    step: Option<f64>,
) -> Result<State, SolveError> {
    let mut method = FixedStep::new(Scheme::ExponentialEuler, step);
    method.advance(&scalar_problem(p, i), &load_state(state, i), interval).map(|(end, _)| end)
}

/// Writes `s` as particle `i`.
fn store_particle(state: &mut BatchState, i: usize, s: &State) {
    for k in 0..3 {
        state.position[k][i] = s.position[k];
        state.velocity[k][i] = s.velocity[k];
    }
}

/// Puts back the start states that [`vector_pass`] wrote to `backup`.
fn restore(state: &mut BatchState, backup: &[f64]) {
    let n = state.position[0].len();
    let mut at = 0;
    for base in (0..n).step_by(WIDTH) {
        // The groups of `vector_pass`: WIDTH particles but for the last, component by component.
        let len = WIDTH.min(n - base);
        for slice in state.position.iter_mut().chain(state.velocity.iter_mut()) {
            slice[base..base + len].copy_from_slice(&backup[at..at + len]);
            at += len;
        }
    }
}

#[cfg(test)]
mod rosenbrock_tests;
#[cfg(test)]
mod tests;
