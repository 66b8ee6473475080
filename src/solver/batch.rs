//! Exponential Euler for a cloud of particles: many particles of one fluid, vectorised across
//! particles, with the instruction set chosen at run time.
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
//! Lanes the vector path does not reproduce faithfully are recomputed with the scalar method from
//! their start state: a slip whose sum of squares is outside the norm's fast path (1e-290, 1e290)
//! and not zero, and any non-finite result. The scalar method then also gives the error, if any.

use super::adaptive::MAX_STEPS;
use super::lanes::{self, Lanes};
use super::{FixedStep, Method, NEGLIGIBLE_SLIP, Problem, Scheme, SolveError, State};
use crate::physics::drag::{CAP_REYNOLDS, CAPPED_CD, SN_COEFFICIENT, SN_EXPONENT};
use crate::physics::{DragLaw, DragModel, Vec3};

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
    /// [`Problem::fluid_velocity`], the same for every particle \[m/s\].
    pub fluid_velocity: [f64; 3],
    /// [`Problem::fluid_acceleration`], the same for every particle \[m/s²\].
    pub fluid_acceleration: [f64; 3],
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
    exponential_euler_on(detected(), problem, state, interval, step)
}

/// The instruction set the kernel dispatches to on this machine: `"avx512"`, `"avx2"` or
/// `"x86-64 baseline"`, or the architecture's name elsewhere.
pub fn instruction_set() -> &'static str {
    detected().name()
}

/// The compiled variants of the kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Isa {
    /// Whatever the crate is compiled for (SSE2 on baseline x86-64).
    Baseline,
    /// AVX2 (and FMA, which the kernel never uses, but which every AVX2 machine has).
    #[cfg(target_arch = "x86_64")]
    Avx2,
    /// AVX-512 F, DQ and VL.
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

impl Isa {
    fn name(self) -> &'static str {
        match self {
            #[cfg(target_arch = "x86_64")]
            Isa::Baseline => "x86-64 baseline",
            #[cfg(not(target_arch = "x86_64"))]
            Isa::Baseline => std::env::consts::ARCH,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => "avx2",
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => "avx512",
        }
    }

    /// Whether this machine can run the variant.
    fn available(self) -> bool {
        match self {
            Isa::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => {
                is_x86_feature_detected!("avx512f")
                    && is_x86_feature_detected!("avx512dq")
                    && is_x86_feature_detected!("avx512vl")
            }
        }
    }
}

/// The best variant this machine runs, detected once.
fn detected() -> Isa {
    static DETECTED: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
    *DETECTED.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        for isa in [Isa::Avx512, Isa::Avx2] {
            if isa.available() {
                return isa;
            }
        }
        Isa::Baseline
    })
}

/// [`exponential_euler`] with the variant `isa`, which this machine must support.
fn exponential_euler_on(
    isa: Isa,
    problem: &BatchProblem,
    mut state: BatchState,
    interval: f64,
    step: Option<f64>,
) -> Result<u64, (usize, SolveError)> {
    let n = problem.stokes_coefficient.len();
    let lengths = [
        problem.reynolds_per_speed.len(),
        problem.inverse_mass.len(),
        problem.forcing[0].len(),
        problem.forcing[1].len(),
        problem.forcing[2].len(),
        state.position[0].len(),
        state.position[1].len(),
        state.position[2].len(),
        state.velocity[0].len(),
        state.velocity[1].len(),
        state.velocity[2].len(),
    ];
    assert!(lengths.iter().all(|&l| l == n), "batch slices of different lengths: {n} and {lengths:?}");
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
    // pass loads each group. One allocation per call: a thread-local buffer measured no faster,
    // and its destructor would add TLS-destructor machinery to an FMU built for glibc 2.17.
    let mut backup = Vec::with_capacity(6 * n);
    let mut fallback = Vec::new();
    let pass = Pass { problem, interval, step };
    match problem.law {
        DragLaw::SchillerNaumann => run::<SchillerNaumann>(isa, &pass, &mut state, &mut backup, &mut fallback),
        DragLaw::Stokes => run::<Stokes>(isa, &pass, &mut state, &mut backup, &mut fallback),
        DragLaw::SchillerNaumannCapped => run::<Capped>(isa, &pass, &mut state, &mut backup, &mut fallback),
    }
    let mut result = Ok(steps);
    for &i in &fallback {
        match scalar_advance(problem, &state, i, interval, step) {
            Ok(end) => store_particle(&mut state, i, &end),
            Err(error) => {
                restore(&mut state, &backup);
                result = Err((i, error));
                break;
            }
        }
    }
    result
}

/// Runs the vector pass of law `L` with the variant `isa`.
fn run<L: Law>(isa: Isa, pass: &Pass, state: &mut BatchState, backup: &mut Vec<f64>, fallback: &mut Vec<usize>) {
    assert!(isa.available(), "{} is not available on this machine", isa.name());
    match isa {
        Isa::Baseline => vector_pass_baseline::<L>(pass, state, backup, fallback),
        // SAFETY: the machine has the variant's target features (checked above).
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { vector_pass_avx2::<L>(pass, state, backup, fallback) },
        // SAFETY: as above.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { vector_pass_avx512::<L>(pass, state, backup, fallback) },
    }
}

/// The variant for whatever the crate is compiled for.
fn vector_pass_baseline<L: Law>(pass: &Pass, state: &mut BatchState, backup: &mut Vec<f64>, fallback: &mut Vec<usize>) {
    vector_pass::<L>(pass, state, backup, fallback);
}

/// # Safety
///
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn vector_pass_avx2<L: Law>(
    pass: &Pass,
    state: &mut BatchState,
    backup: &mut Vec<f64>,
    fallback: &mut Vec<usize>,
) {
    vector_pass::<L>(pass, state, backup, fallback);
}

/// # Safety
///
/// The CPU must support AVX-512 F, DQ and VL.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl")]
unsafe fn vector_pass_avx512<L: Law>(
    pass: &Pass,
    state: &mut BatchState,
    backup: &mut Vec<f64>,
    fallback: &mut Vec<usize>,
) {
    vector_pass::<L>(pass, state, backup, fallback);
}

/// What every group of the vector pass shares.
struct Pass<'p, 'a> {
    problem: &'p BatchProblem<'a>,
    interval: f64,
    step: Option<f64>,
}

/// The particles the kernel advances together, as the lanes of its vector loops: four AVX-512
/// vectors, so that each stage's loop has independent vectors to overlap (measured: 16 lanes
/// 20 % slower, 64 no faster).
const WIDTH: usize = 32;
/// The group of a short tail (at most this many particles left): one AVX-512 vector, so that a
/// batch of one particle does not pay for 32 lanes.
const TAIL: usize = 8;

/// One value per lane of a group of `W` particles.
type Tile<const W: usize> = [f64; W];

/// Advances every group of [`WIDTH`] particles (the last group [`TAIL`] wide when that is
/// enough, and padded) over the whole interval, writes the start states to `backup` (group by
/// group, component by component) and the new states in place, except for the lanes it cannot
/// vouch for: those keep their start state and their indices go to `fallback`, in increasing
/// order.
#[inline(always)]
fn vector_pass<L: Law>(pass: &Pass, state: &mut BatchState, backup: &mut Vec<f64>, fallback: &mut Vec<usize>) {
    let n = pass.problem.stokes_coefficient.len();
    let mut base = 0;
    while base < n {
        let len = WIDTH.min(n - base);
        if len <= TAIL {
            group::<L, TAIL>(pass, state, base, len, backup, fallback);
        } else {
            group::<L, WIDTH>(pass, state, base, len, backup, fallback);
        }
        base += len;
    }
}

/// [`vector_pass`] for particles `base..base + len` in a group of `W` lanes.
#[inline(always)]
fn group<L: Law, const W: usize>(
    pass: &Pass,
    state: &mut BatchState,
    base: usize,
    len: usize,
    backup: &mut Vec<f64>,
    fallback: &mut Vec<usize>,
) {
    let p = pass.problem;
    // Padding lanes: no drag, no forcing, at rest; their results are never stored.
    let group = Group::<W> {
        stokes_coefficient: load(p.stokes_coefficient, base, len),
        reynolds_per_speed: load(p.reynolds_per_speed, base, len),
        inverse_mass: load(p.inverse_mass, base, len),
        forcing: p.forcing.map(|f| load(f, base, len)),
    };
    let start_position: [Tile<W>; 3] = std::array::from_fn(|k| load(state.position[k], base, len));
    let start_velocity: [Tile<W>; 3] = std::array::from_fn(|k| load(state.velocity[k], base, len));
    for component in start_position.iter().chain(&start_velocity) {
        if len == W {
            backup.extend_from_slice(component);
        } else {
            backup.extend_from_slice(&component[..len]);
        }
    }
    let (mut position, mut velocity) = (start_position, start_velocity);
    let mut suspect = [false; W];
    for (s, h) in Steps::new(pass.interval, pass.step) {
        step_lanes::<L, W>(&group, &FluidStep::new(p, s, h), h, &mut position, &mut velocity, &mut suspect);
    }
    // A non-finite value stays non-finite in the position (x + h·w with h > 0), so checking the
    // end state catches every step's.
    for (l, suspect) in suspect.iter_mut().enumerate() {
        *suspect |= !position.iter().chain(&velocity).all(|c| c[l].is_finite());
    }
    let keep = |start: &Tile<W>, end: &Tile<W>| -> Tile<W> {
        std::array::from_fn(|l| if suspect[l] { start[l] } else { end[l] })
    };
    for k in 0..3 {
        store(&keep(&start_position[k], &position[k]), state.position[k], base, len);
        store(&keep(&start_velocity[k], &velocity[k]), state.velocity[k], base, len);
    }
    if suspect.contains(&true) {
        fallback.extend((0..len).filter(|&l| suspect[l]).map(|l| base + l));
    }
}

/// Lanes `base..base + len` of `slice`, padded with zeros.
#[inline(always)]
fn load<const W: usize>(slice: &[f64], base: usize, len: usize) -> Tile<W> {
    // A full group takes a copy of constant size: vector loads, not a memcpy call.
    if len == W {
        return slice[base..base + W].try_into().expect("a full group");
    }
    let mut lanes = [0.0; W];
    lanes[..len].copy_from_slice(&slice[base..base + len]);
    lanes
}

/// Writes lanes `..len` of `lanes` to `slice[base..base + len]`.
#[inline(always)]
fn store<const W: usize>(lanes: &Tile<W>, slice: &mut [f64], base: usize, len: usize) {
    if len == W {
        slice[base..base + W].copy_from_slice(lanes);
    } else {
        slice[base..base + len].copy_from_slice(&lanes[..len]);
    }
}

/// The constants of a group of particles.
struct Group<const W: usize> {
    stokes_coefficient: Tile<W>,
    reynolds_per_speed: Tile<W>,
    inverse_mass: Tile<W>,
    forcing: [Tile<W>; 3],
}

/// The fluid's part of one internal step from local time `s`, computed as [`Problem`] computes
/// it (the same for every particle).
struct FluidStep {
    /// h².
    h2: f64,
    /// u(s).
    velocity: [f64; 3],
    /// u(s + h).
    velocity_after: [f64; 3],
    /// [`Problem::fluid_displacement`]`(s, h)`.
    displacement: [f64; 3],
}

impl FluidStep {
    #[inline(always)]
    fn new(p: &BatchProblem, s: f64, h: f64) -> Self {
        let (u, a) = (p.fluid_velocity, p.fluid_acceleration);
        let after = s + h;
        let travel = h * (s + 0.5 * h);
        FluidStep {
            h2: h * h,
            velocity: [u[0] + a[0] * s, u[1] + a[1] * s, u[2] + a[2] * s],
            velocity_after: [u[0] + a[0] * after, u[1] + a[1] * after, u[2] + a[2] * after],
            displacement: [u[0] * h + a[0] * travel, u[1] * h + a[1] * travel, u[2] * h + a[2] * travel],
        }
    }
}

/// One exponential-Euler step of `h` for a group: [`Problem::without_negligible_slip`], then
/// `FixedStep::step`, with their operations in their order. Marks in `suspect` the lanes whose
/// slip leaves the norm's fast path.
///
/// Each stage is a loop over the lanes without control flow, which LLVM vectorises whole. The
/// stages are separate loops, with their results in small arrays, so that each vector
/// iteration is short and several are in flight at once: one long body per lane would be a
/// dependency chain of a few hundred cycles per vector, and the core would wait on it. The
/// φ-functions' two branches are stages of their own, each skipped when no lane of the group
/// needs it.
#[inline(always)]
fn step_lanes<L: Law, const W: usize>(
    group: &Group<W>,
    fluid: &FluidStep,
    h: f64,
    position: &mut [Tile<W>; 3],
    velocity: &mut [Tile<W>; 3],
    suspect: &mut [bool; W],
) {
    let mut slip = [[0.0; W]; 3];
    let mut reynolds = [0.0; W];
    for l in 0..W {
        let w: [f64; 3] = std::array::from_fn(|k| velocity[k][l] - fluid.velocity[k]);
        let largest = max(max(w[0].abs(), w[1].abs()), w[2].abs());
        let threshold = largest * NEGLIGIBLE_SLIP;
        // A dropped component's velocity becomes the fluid's, so its slip becomes u − u = +0.
        let w0 = w.map(|c| if c != 0.0 && c.abs() < threshold { 0.0 } else { c });
        let sum = w0[0] * w0[0] + w0[1] * w0[1] + w0[2] * w0[2];
        let fast = (sum > 1e-290) & (sum < 1e290);
        suspect[l] |= !(fast | (largest == 0.0));
        reynolds[l] = group.reynolds_per_speed[l] * sum.sqrt();
        for k in 0..3 {
            slip[k][l] = w0[k];
        }
    }
    let correction = L::correction(&reynolds);
    let mut beta = [0.0; W];
    let mut z = [0.0; W];
    let mut small = [false; W];
    for l in 0..W {
        let coefficient = group.stokes_coefficient[l] * (1.0 + correction[l]);
        beta[l] = coefficient * group.inverse_mass[l];
        z[l] = -beta[l] * h;
        small[l] = z[l].abs() < SERIES_LIMIT;
    }
    let (phi1, phi2) = phi_1_2(&z, &small);
    for l in 0..W {
        let (h_phi1, h2_phi2) = (h * phi1[l], fluid.h2 * phi2[l]);
        for k in 0..3 {
            let w0 = slip[k][l];
            let f0 = group.forcing[k][l] - beta[l] * w0;
            position[k][l] = position[k][l] + h * w0 + h2_phi2 * f0 + fluid.displacement[k];
            velocity[k][l] = w0 + h_phi1 * f0 + fluid.velocity_after[k];
        }
    }
}

/// The larger of `a` and `b`, `a` on ties and when either is NaN (a select, where `f64::max`
/// would add NaN handling; the slip of a NaN lane is suspect anyway).
#[inline(always)]
fn max(a: f64, b: f64) -> f64 {
    if b > a { b } else { a }
}

/// Below this |z| the φ-functions come from the series, as in [`super::phi`].
const SERIES_LIMIT: f64 = 1.0;
/// The series of [`super::phi::phi_1_to_5`]: 1/(j+5)! for j = 0..17, built the same way.
const PHI5_SERIES: [f64; 17] = {
    let mut c = [0.0; 17];
    let mut value = 1.0 / 120.0;
    let mut j = 0;
    while j < 17 {
        c[j] = value;
        value /= (j + 6) as f64;
        j += 1;
    }
    c
};

/// [φ₁(z), φ₂(z)] of each lane exactly as [`super::phi::phi_1_to_5`] computes them (the same
/// terms of the series for each |z|, the same recurrence), but for `expm1`; `small` is
/// |z| < [`SERIES_LIMIT`].
#[inline(always)]
fn phi_1_2<const W: usize>(z: &Tile<W>, small: &[bool; W]) -> (Tile<W>, Tile<W>) {
    let (mut phi1, mut phi2) = ([0.0; W], [0.0; W]);
    // Each branch is skipped for the whole group when no lane needs it.
    if small.contains(&true) {
        // The scalar code sums 17 terms for |z| ≥ 0.25, 11 for |z| ≥ 0.0625 and 8 below, all
        // by Horner from the highest. Here the Horner sum of the first 6 terms is set to +0
        // where |z| < 0.25 and the sum of the first 9 where |z| < 0.0625: the next term then
        // starts the sum as the scalar code starts it (+0·z + c = c), so every lane gets the
        // scalar sum to the bit. The lanes are the inner loop, side by side, since each
        // Horner chain is serial; leading terms no lane needs are skipped for the group.
        let mut p5 = [0.0; W];
        let magnitude: Tile<W> = std::array::from_fn(|l| z[l].abs());
        let restart_below = |p5: &mut Tile<W>, limit: f64| {
            for l in 0..W {
                p5[l] = if magnitude[l] >= limit { p5[l] } else { 0.0 };
            }
        };
        if magnitude.iter().any(|&a| a >= 0.25) {
            horner::<11, 17, W>(&mut p5, z);
            restart_below(&mut p5, 0.25);
        }
        if magnitude.iter().any(|&a| a >= 0.0625) {
            horner::<8, 11, W>(&mut p5, z);
            restart_below(&mut p5, 0.0625);
        }
        horner::<0, 8, W>(&mut p5, z);
        for l in 0..W {
            let p4 = 1.0 / 24.0 + z[l] * p5[l];
            let p3 = 1.0 / 6.0 + z[l] * p4;
            phi2[l] = 0.5 + z[l] * p3;
            phi1[l] = 1.0 + z[l] * phi2[l];
        }
    }
    if small.contains(&false) {
        for l in 0..W {
            let q1 = lanes::expm1(Lanes([z[l]])).0[0] / z[l];
            let q2 = (q1 - 1.0) / z[l];
            phi1[l] = if small[l] { phi1[l] } else { q1 };
            phi2[l] = if small[l] { phi2[l] } else { q2 };
        }
    }
    (phi1, phi2)
}

/// `p = p·z + c` for the coefficients `PHI5_SERIES[FROM..TO]`, highest first, in every lane.
///
/// Constant bounds, so that the coefficient loop unrolls and `p` stays in registers.
#[inline(always)]
fn horner<const FROM: usize, const TO: usize, const W: usize>(p: &mut Tile<W>, z: &Tile<W>) {
    let mut j = TO;
    while j > FROM {
        j -= 1;
        for l in 0..W {
            p[l] = p[l] * z[l] + PHI5_SERIES[j];
        }
    }
}

/// A drag law's correction q(Re), branch-free: one type per [`DragLaw`], so that each law's
/// kernel is compiled on its own and no lane branches on the law.
trait Law {
    /// q(Re) of every lane of `reynolds`.
    fn correction<const W: usize>(reynolds: &Tile<W>) -> Tile<W>;
}

/// [`DragLaw::SchillerNaumann`].
struct SchillerNaumann;
/// [`DragLaw::Stokes`].
struct Stokes;
/// [`DragLaw::SchillerNaumannCapped`].
struct Capped;

impl Law for SchillerNaumann {
    #[inline(always)]
    fn correction<const W: usize>(reynolds: &Tile<W>) -> Tile<W> {
        // pow in its two halves, each a loop of its own (see `lanes::log2_pieces`).
        let (mut t1, mut t2) = ([0.0; W], [0.0; W]);
        for l in 0..W {
            let (a, b) = lanes::log2_pieces(Lanes([reynolds[l]]));
            (t1[l], t2[l]) = (a.0[0], b.0[0]);
        }
        let mut q = [0.0; W];
        for l in 0..W {
            let p = lanes::pow_finish(Lanes([reynolds[l]]), SN_EXPONENT, Lanes([t1[l]]), Lanes([t2[l]]));
            q[l] = SN_COEFFICIENT * p.0[0];
        }
        q
    }
}

impl Law for Stokes {
    #[inline(always)]
    fn correction<const W: usize>(_: &Tile<W>) -> Tile<W> {
        [0.0; W]
    }
}

impl Law for Capped {
    #[inline(always)]
    fn correction<const W: usize>(reynolds: &Tile<W>) -> Tile<W> {
        let uncapped = SchillerNaumann::correction(reynolds);
        std::array::from_fn(|l| {
            let re = reynolds[l];
            if re > CAP_REYNOLDS { CAPPED_CD / 24.0 * re - 1.0 } else { uncapped[l] }
        })
    }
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
        let h = self.step.unwrap_or(remaining).min(remaining);
        let last = h >= remaining * (1.0 - 1e-9);
        let h = if last { remaining } else { h };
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
    Problem {
        drag: DragModel {
            law: p.law,
            stokes_coefficient: p.stokes_coefficient[i],
            reynolds_per_speed: p.reynolds_per_speed[i],
            inverse_mass: p.inverse_mass[i],
        },
        forcing: Vec3::new(p.forcing[0][i], p.forcing[1][i], p.forcing[2][i]),
        fluid_velocity: Vec3::from(p.fluid_velocity),
        fluid_acceleration: Vec3::from(p.fluid_acceleration),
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
mod tests {
    use super::*;
    use crate::physics::{Fluid, Forces, Particle as Sphere};
    use crate::solver::phi::phi_1_to_5;

    /// A small deterministic generator (PCG-style LCG, top bits), so the tests need no crate
    /// and draw the same particles on every run.
    struct Lcg(u64);

    impl Lcg {
        fn uniform(&mut self) -> f64 {
            self.0 = self.0.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn between(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.uniform()
        }
        fn log_between(&mut self, lo: f64, hi: f64) -> f64 {
            (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
        }
        fn vector(&mut self, scale: f64) -> Vec3 {
            Vec3::new(self.between(-scale, scale), self.between(-scale, scale), self.between(-scale, scale))
        }
    }

    /// A cloud in structure-of-arrays form, with its scalar problems.
    #[derive(Clone)]
    struct Cloud {
        law: DragLaw,
        stokes_coefficient: Vec<f64>,
        reynolds_per_speed: Vec<f64>,
        inverse_mass: Vec<f64>,
        forcing: [Vec<f64>; 3],
        fluid_velocity: [f64; 3],
        fluid_acceleration: [f64; 3],
        position: [Vec<f64>; 3],
        velocity: [Vec<f64>; 3],
    }

    impl Cloud {
        fn new(law: DragLaw, fluid_velocity: Vec3, fluid_acceleration: Vec3) -> Self {
            Cloud {
                law,
                stokes_coefficient: vec![],
                reynolds_per_speed: vec![],
                inverse_mass: vec![],
                forcing: Default::default(),
                fluid_velocity: fluid_velocity.into(),
                fluid_acceleration: fluid_acceleration.into(),
                position: Default::default(),
                velocity: Default::default(),
            }
        }

        fn push(&mut self, problem: &Problem, state: &State) {
            assert_eq!(problem.fluid_velocity, Vec3::from(self.fluid_velocity));
            self.stokes_coefficient.push(problem.drag.stokes_coefficient);
            self.reynolds_per_speed.push(problem.drag.reynolds_per_speed);
            self.inverse_mass.push(problem.drag.inverse_mass);
            for k in 0..3 {
                self.forcing[k].push(problem.forcing[k]);
                self.position[k].push(state.position[k]);
                self.velocity[k].push(state.velocity[k]);
            }
        }

        fn len(&self) -> usize {
            self.inverse_mass.len()
        }

        fn problem(&self, i: usize) -> Problem {
            scalar_problem(&self.batch_problem(), i)
        }

        fn state(&self, i: usize) -> State {
            State {
                position: Vec3::new(self.position[0][i], self.position[1][i], self.position[2][i]),
                velocity: Vec3::new(self.velocity[0][i], self.velocity[1][i], self.velocity[2][i]),
            }
        }

        fn batch_problem(&self) -> BatchProblem<'_> {
            BatchProblem {
                law: self.law,
                stokes_coefficient: &self.stokes_coefficient,
                reynolds_per_speed: &self.reynolds_per_speed,
                inverse_mass: &self.inverse_mass,
                forcing: [&self.forcing[0], &self.forcing[1], &self.forcing[2]],
                fluid_velocity: self.fluid_velocity,
                fluid_acceleration: self.fluid_acceleration,
            }
        }

        /// Advances the cloud in place with variant `isa`.
        fn advance(&mut self, isa: Isa, interval: f64, step: Option<f64>) -> Result<u64, (usize, SolveError)> {
            let problem = self.clone();
            let [x, y, z] = &mut self.position;
            let [u, v, w] = &mut self.velocity;
            let batch =
                BatchState { position: [x, y, z].map(Vec::as_mut_slice), velocity: [u, v, w].map(Vec::as_mut_slice) };
            exponential_euler_on(isa, &problem.batch_problem(), batch, interval, step)
        }

        /// Every value of the state, to compare bit for bit.
        fn bits(&self) -> Vec<u64> {
            self.position.iter().chain(&self.velocity).flatten().map(|x| x.to_bits()).collect()
        }
    }

    const GRAVITY: Vec3 = Vec3::new(0.0, 0.0, -9.80665);

    fn air() -> Fluid {
        Fluid { velocity: Vec3::new(0.3, -0.2, 0.4), density: 1.2, viscosity: 1.8e-5 }
    }

    fn water() -> Fluid {
        Fluid { velocity: Vec3::new(0.05, 0.02, -0.03), density: 998.0, viscosity: 1e-3 }
    }

    /// `n` random particles in `fluid` (radius log-uniform 0.1 µm to 2 mm, density log-uniform
    /// 1 to 8000 kg/m³, so sand, droplets and bubbles), under drag, gravity and buoyancy in a
    /// fluid that accelerates at `a_f`, with random positions and slips up to `slip` m/s.
    fn random_cloud(rng: &mut Lcg, law: DragLaw, fluid: &Fluid, a_f: Vec3, n: usize, slip: f64) -> Cloud {
        let forces = Forces { drag: law, gravity: Some(GRAVITY), buoyancy: true, ..Forces::DRAG_ONLY };
        let mut cloud = Cloud::new(law, fluid.velocity, a_f);
        for _ in 0..n {
            let sphere = Sphere { radius: rng.log_between(1e-7, 2e-3), density: rng.log_between(1.0, 8000.0) };
            let problem = Problem::new(&sphere, fluid, &forces, a_f);
            let state = State { position: rng.vector(1.0), velocity: fluid.velocity + rng.vector(slip) };
            cloud.push(&problem, &state);
        }
        cloud
    }

    /// |a − b| relative to the larger of the two: 0 only when both are equal (so a component the
    /// scalar method leaves at exactly 0 must be exactly 0 here too).
    fn relative(a: f64, b: f64) -> f64 {
        if a == b { 0.0 } else { (a - b).abs() / a.abs().max(b.abs()) }
    }

    /// The variants this machine runs.
    fn variants() -> Vec<Isa> {
        let mut all = vec![Isa::Baseline];
        #[cfg(target_arch = "x86_64")]
        all.extend([Isa::Avx2, Isa::Avx512]);
        all.into_iter().filter(|isa| isa.available()).collect()
    }

    /// The largest difference between the batch kernel and the scalar method.
    #[derive(Default)]
    struct Difference {
        /// |a − b|/max(|a|, |b|) per component.
        strict: f64,
        /// |a − b| relative to the scale of the sum that gives the component (see
        /// [`largest_difference`]).
        scaled: f64,
        /// Where each was seen.
        strict_at: String,
        scaled_at: String,
    }

    /// Runs `cloud` over `intervals` communication steps with the batch kernel and, particle by
    /// particle, with the scalar method, and compares every component after every interval.
    ///
    /// Two measures. `strict` divides by the component itself. `scaled` divides by the terms the
    /// component is a sum of, since both methods round those, not the sum: a velocity is
    /// w0 + h·φ1·(a − β·w0) + u, which cancels to the terminal slip once β·h ≫ 1 and then carries
    /// an error of ε·|w0| (ε·20 m/s on a 1 cm/s terminal slip is 1e-14 of the result); a position
    /// is its start plus the displacements, and a particle that comes back near the origin
    /// keeps the rounding of the way there. So a velocity's scale is the largest of the two
    /// results, the slip at the start of the interval and the fluid velocity (∞-norms), and a
    /// position's is the largest magnitude the scalar method's component had so far.
    fn largest_difference(cloud: &Cloud, intervals: usize, interval: f64, step: Option<f64>) -> Difference {
        let mut batch = cloud.clone();
        let mut scalar: Vec<State> = (0..cloud.len()).map(|i| cloud.state(i)).collect();
        let mut reach: Vec<Vec3> = scalar.iter().map(|s| s.position.abs()).collect();
        let fluid = Vec3::from(cloud.fluid_velocity);
        let mut worst = Difference::default();
        for k in 0..intervals {
            let steps = batch.advance(detected(), interval, step).expect("the batch integrates");
            for (i, state) in scalar.iter_mut().enumerate() {
                let mut method = FixedStep::new(Scheme::ExponentialEuler, step);
                let (end, stats) = method.advance(&cloud.problem(i), state, interval).expect("the scalar integrates");
                assert_eq!(stats.accepted, steps);
                let slip = (state.velocity - fluid).amax().max(fluid.amax());
                *state = end;
                reach[i] = reach[i].sup(&end.position.abs());
                let got = batch.state(i);
                let reach = reach[i];
                let positions = (0..3).map(|c| ("position", c, end.position[c], got.position[c], reach[c]));
                let velocities = (0..3).map(|c| ("velocity", c, end.velocity[c], got.velocity[c], slip));
                for (name, c, a, b, scale) in positions.chain(velocities) {
                    let what = || format!("{name}[{c}] of particle {i} after interval {k}: {a:e} vs {b:e}");
                    let strict = relative(a, b);
                    if strict > worst.strict || strict.is_nan() {
                        (worst.strict, worst.strict_at) = (strict, what());
                    }
                    let scaled = if a == b { 0.0 } else { (a - b).abs() / a.abs().max(b.abs()).max(scale) };
                    if scaled > worst.scaled || scaled.is_nan() {
                        (worst.scaled, worst.scaled_at) = (scaled, what());
                    }
                }
            }
        }
        worst
    }

    #[test]
    fn every_particle_follows_the_scalar_method_to_1e_14() {
        let mut rng = Lcg(0x5eed_cafe_f00d_0001);
        let a_f = Vec3::new(0.5, -1.0, 0.25);
        let mut summary = Vec::new();
        let (mut scaled, mut strict) = (0.0f64, 0.0f64);
        for law in DragLaw::ALL {
            let (mut law_scaled, mut law_strict) = (0.0f64, 0.0f64);
            for (fluid, slip) in [(air(), 20.0), (water(), 2.0)] {
                // One step per interval, and a fixed step that leaves a remainder (7 steps of
                // 1.3 ms and one of 0.9 ms in 10 ms).
                for step in [None, Some(1.3e-3)] {
                    let intervals = 1 + (rng.uniform() * 200.0) as usize;
                    let cloud = random_cloud(&mut rng, law, &fluid, a_f, 40, slip);
                    let d = largest_difference(&cloud, intervals, 1e-2, step);
                    summary.push(format!(
                        "{law:?} in ρ = {} kg/m³, step {step:?}, {intervals} intervals: scaled {:.2e} ({}), strict {:.2e} ({})",
                        fluid.density, d.scaled, d.scaled_at, d.strict, d.strict_at
                    ));
                    law_scaled = law_scaled.max(d.scaled);
                    law_strict = law_strict.max(d.strict);
                }
            }
            summary.push(format!("{law:?}: largest scaled {law_scaled:.2e}, strict {law_strict:.2e}"));
            scaled = scaled.max(law_scaled);
            strict = strict.max(law_strict);
        }
        let summary = summary.join("\n");
        assert!(scaled <= 1e-14, "largest scaled difference {scaled:e} (strict {strict:e}):\n{summary}");
        println!("{summary}");
    }

    #[test]
    fn every_variant_gives_the_same_bits() {
        let available = variants();
        println!("variants on this machine: {:?}", available.iter().map(|v| v.name()).collect::<Vec<_>>());
        let mut rng = Lcg(42);
        for law in DragLaw::ALL {
            for step in [None, Some(1.3e-3)] {
                // Two full groups of 32 and a tail of 5 in a group of 8.
                let cloud = random_cloud(&mut rng, law, &air(), Vec3::new(0.5, -1.0, 0.25), 69, 20.0);
                let mut reference = cloud.clone();
                for _ in 0..5 {
                    reference.advance(Isa::Baseline, 1e-2, step).unwrap();
                }
                for &isa in &available[1..] {
                    let mut other = cloud.clone();
                    for _ in 0..5 {
                        other.advance(isa, 1e-2, step).unwrap();
                    }
                    assert_eq!(
                        other.bits(),
                        reference.bits(),
                        "{} differs from the baseline ({law:?}, {step:?})",
                        isa.name()
                    );
                }
            }
        }
    }

    #[test]
    fn a_slip_outside_the_fast_path_of_the_norm_gets_the_scalar_result_bit_for_bit() {
        // A still fluid, so that a slip of 1e-300 is representable as the velocity itself.
        let fluid = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
        let sphere = Sphere { radius: 50e-6, density: 2650.0 };
        let gravity = Forces { gravity: Some(GRAVITY), buoyancy: true, ..Forces::DRAG_ONLY };
        for law in DragLaw::ALL {
            let problem = Problem::new(&sphere, &fluid, &Forces { drag: law, ..gravity }, Vec3::zeros());
            let no_forcing = Problem { forcing: Vec3::zeros(), ..problem };
            let huge = if law == DragLaw::Stokes { 1e200 } else { 1e150 };
            let cases = [
                // (problem, velocity, whether the vector path must hand the lane over)
                (problem, Vec3::new(1.0, -2.0, 0.5), false),
                (no_forcing, Vec3::new(1e-300, 0.0, 0.0), true),
                (no_forcing, Vec3::new(3e-150, -4e-150, 1e-151), true),
                (problem, Vec3::new(huge, 0.0, -huge), true),
                (problem, Vec3::new(0.0, huge, 0.0), true),
                // Under the fast path's floor, 1e-145 in one component: 1e-290 squared sum.
                (no_forcing, Vec3::new(0.9e-145, 0.0, 0.0), true),
                // One component dropped as negligible: the vector path handles it.
                (problem, Vec3::new(0.5, 0.5e-120, -0.25), false),
                (no_forcing, Vec3::zeros(), false),
                (problem, Vec3::new(-3.0, 0.0, 1.0), false),
            ];
            for step in [None, Some(1.3e-3)] {
                let mut cloud = Cloud::new(law, Vec3::zeros(), Vec3::zeros());
                for (p, v, _) in &cases {
                    cloud.push(p, &State { position: Vec3::new(1.0, 2.0, 3.0), velocity: *v });
                }
                let start = cloud.clone();
                cloud.advance(detected(), 1e-2, step).unwrap();
                for (i, (p, v, handed_over)) in cases.iter().enumerate() {
                    let mut method = FixedStep::new(Scheme::ExponentialEuler, step);
                    let (want, _) = method.advance(p, &start.state(i), 1e-2).unwrap();
                    let got = cloud.state(i);
                    if *handed_over {
                        let bits = |s: &State| (s.position.map(f64::to_bits), s.velocity.map(f64::to_bits));
                        assert_eq!(bits(&got), bits(&want), "{law:?}, {step:?}, slip {v:?}: {got:?} vs {want:?}");
                    } else {
                        for (a, b) in
                            got.velocity.iter().chain(&got.position).zip(want.velocity.iter().chain(&want.position))
                        {
                            assert!(relative(*a, *b) <= 1e-14, "{law:?}, {step:?}, slip {v:?}: {got:?} vs {want:?}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn any_length_works_and_a_particle_gets_the_same_bits_in_any_lane() {
        let mut rng = Lcg(7);
        for n in [1, 7, 8, 9, 257] {
            let cloud = random_cloud(&mut rng, DragLaw::SchillerNaumann, &water(), Vec3::new(0.0, 0.1, -0.2), n, 1.0);
            let mut batch = cloud.clone();
            assert_eq!(batch.advance(detected(), 1e-2, Some(3e-3)), Ok(4));
            for i in 0..n {
                let mut method = FixedStep::new(Scheme::ExponentialEuler, Some(3e-3));
                let (want, _) = method.advance(&cloud.problem(i), &cloud.state(i), 1e-2).unwrap();
                let got = batch.state(i);
                for (a, b) in got.position.iter().chain(&got.velocity).zip(want.position.iter().chain(&want.velocity)) {
                    assert!(relative(*a, *b) <= 1e-14, "n = {n}, particle {i}: {got:?} vs {want:?}");
                }
                // Alone in a batch of one, in lane 0, the particle gets the same bits.
                let mut alone =
                    Cloud::new(cloud.law, Vec3::from(cloud.fluid_velocity), Vec3::from(cloud.fluid_acceleration));
                alone.push(&cloud.problem(i), &cloud.state(i));
                alone.advance(detected(), 1e-2, Some(3e-3)).unwrap();
                assert_eq!(alone.state(0), got, "n = {n}, particle {i}");
            }
        }
        // No particles: nothing to do, but the steps are still counted.
        let mut empty = Cloud::new(DragLaw::Stokes, Vec3::zeros(), Vec3::zeros());
        assert_eq!(empty.advance(detected(), 1.0, Some(0.3)), Ok(4));
    }

    #[test]
    fn an_error_names_the_first_failing_particle_and_changes_no_state() {
        let mut rng = Lcg(99);
        for law in DragLaw::ALL {
            let mut cloud = random_cloud(&mut rng, law, &air(), Vec3::new(0.5, -1.0, 0.25), 21, 5.0);
            cloud.forcing[1][13] = f64::NAN;
            cloud.forcing[0][17] = f64::INFINITY;
            let start = cloud.clone();
            let mut method = FixedStep::new(Scheme::ExponentialEuler, Some(1.3e-3));
            let want = method.advance(&cloud.problem(13), &cloud.state(13), 1e-2).unwrap_err();
            assert!(matches!(want, SolveError::NonFinite { .. }), "{want:?}");
            assert_eq!(cloud.advance(detected(), 1e-2, Some(1.3e-3)), Err((13, want)), "{law:?}");
            assert_eq!(cloud.bits(), start.bits(), "{law:?}: the state changed");
        }
    }

    #[test]
    fn the_steps_are_those_of_the_scalar_method() {
        let problem =
            Problem::new(&Sphere { radius: 1e-5, density: 2650.0 }, &air(), &Forces::DRAG_ONLY, Vec3::zeros());
        let start = State { position: Vec3::zeros(), velocity: Vec3::new(1.0, 0.0, 0.0) };
        let cases = [
            (1e-2, None),
            (1e-2, Some(1.3e-3)),
            (1e-2, Some(1e-3)),
            (0.3, Some(0.1)),
            (1.0, Some(1.0 / 3.0)),
            // Within the landing band of the last step, and just outside it.
            (1.0, Some(0.5 * (1.0 - 1e-10))),
            (1.0, Some(0.5 * (1.0 - 3e-10))),
            (1.0, Some(0.5 * (1.0 - 3e-9))),
            (1.0, Some(0.5 * (1.0 - 1e-8))),
            (1.0, Some(2.0)),
            (7e-3, Some(1e-4)),
            (0.0, Some(1e-3)),
            (-1.0, None),
            (f64::NAN, Some(1e-3)),
            (1e-2, Some(f64::NAN)),
        ];
        for (interval, step) in cases {
            let mut method = FixedStep::new(Scheme::ExponentialEuler, step);
            let (_, stats) = method.advance(&problem, &start, interval).unwrap();
            assert_eq!(count_steps(interval, step), Ok(stats.accepted), "{interval}, {step:?}");
        }
        // A zero step never gets anywhere: the sequence alone is refused, before any work.
        let mut empty = Cloud::new(DragLaw::Stokes, Vec3::zeros(), Vec3::zeros());
        assert_eq!(
            empty.advance(detected(), 1.0, Some(0.0)),
            Err((0, SolveError::TooManySteps { time: 0.0, limit: MAX_STEPS }))
        );
    }

    #[test]
    fn the_series_branch_is_that_of_the_scalar_phi_functions_bit_for_bit() {
        // Dense in (−1, 1), across the switches between 8, 11 and 17 terms; and the expm1 branch
        // within an ulp or two (lanes::expm1 against std's exp_m1).
        let mut zs: Vec<f64> = (0..=40_000).map(|i| -1.0 + i as f64 / 20_000.0).collect();
        for b in [0.0625, 0.25, 1.0] {
            zs.extend([b, -b, f64::next_up(b), f64::next_down(b), -f64::next_up(b), -f64::next_down(b)]);
        }
        zs.extend([-1e-300, 0.0, -0.0, 5e-324]);
        let phi = |zs: &[f64]| {
            let mut z = [zs[0]; WIDTH];
            z[..zs.len()].copy_from_slice(zs);
            phi_1_2(&z, &z.map(|z| z.abs() < SERIES_LIMIT))
        };
        for chunk in zs.chunks(WIDTH) {
            let (p1, p2) = phi(chunk);
            for (i, &zi) in chunk.iter().enumerate() {
                let want = phi_1_to_5(zi);
                if zi.abs() < SERIES_LIMIT {
                    assert_eq!(
                        (p1[i].to_bits(), p2[i].to_bits()),
                        (want[0].to_bits(), want[1].to_bits()),
                        "z = {zi:e}"
                    );
                } else {
                    assert!(relative(p1[i], want[0]) <= 4e-16 && relative(p2[i], want[1]) <= 1e-15, "z = {zi:e}");
                }
            }
        }
        for zi in [-1.5, -3.0, -30.0, -1e3, -1e6, -1e12] {
            let (p1, p2) = phi(&[zi]);
            let want = phi_1_to_5(zi);
            assert!(relative(p1[0], want[0]) <= 4e-16 && relative(p2[0], want[1]) <= 1e-15, "z = {zi:e}");
        }
    }
}
