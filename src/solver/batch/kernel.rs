//! The vector kernel: exponential Euler for groups of particles as the lanes of branch-free
//! loops, generic over the drag law and compiled once per instruction set ([`super::isa`]).

use super::super::NEGLIGIBLE_SLIP;
use super::super::lanes::{self, Lanes};
use super::super::phi::{PHI5_SERIES, SERIES_LIMIT};
use super::isa::Kernel;
use super::{BatchFluid, BatchProblem, BatchState, Steps};
use crate::physics::drag::{CAP_REYNOLDS, CAPPED_CD, SN_COEFFICIENT, SN_EXPONENT};

/// What every group of the vector pass shares.
pub(super) struct Pass<'p, 'a> {
    pub(super) problem: &'p BatchProblem<'a>,
    pub(super) interval: f64,
    pub(super) step: Option<f64>,
}

/// The particles the kernel advances together, as the lanes of its vector loops: four AVX-512
/// vectors, so that each stage's loop has independent vectors to overlap (measured: 16 lanes
/// 20 % slower, 64 no faster).
pub(super) const WIDTH: usize = 32;
/// The group of a short tail (at most this many particles left): one AVX-512 vector, so that a
/// batch of one particle does not pay for 32 lanes.
const TAIL: usize = 8;

/// One value per lane of a group of `W` particles.
pub(super) type Tile<const W: usize> = [f64; W];

/// [`vector_pass`] of law `L` as a [`Kernel`], for the instruction-set dispatch.
pub(super) struct EulerPass<'k, 'p, 'a, 's, L> {
    pass: &'k Pass<'p, 'a>,
    state: &'k mut BatchState<'s>,
    backup: &'k mut Vec<f64>,
    fallback: &'k mut Vec<usize>,
    law: std::marker::PhantomData<L>,
}

impl<'k, 'p, 'a, 's, L: Law> EulerPass<'k, 'p, 'a, 's, L> {
    /// The pass of `pass` over `state`, with the start states to `backup` and the lanes it cannot
    /// vouch for to `fallback`.
    pub(super) fn new(
        pass: &'k Pass<'p, 'a>,
        state: &'k mut BatchState<'s>,
        backup: &'k mut Vec<f64>,
        fallback: &'k mut Vec<usize>,
    ) -> Self {
        EulerPass { pass, state, backup, fallback, law: std::marker::PhantomData }
    }
}

impl<L: Law> Kernel for EulerPass<'_, '_, '_, '_, L> {
    #[inline(always)]
    fn run(&mut self) {
        vector_pass::<L>(self.pass, self.state, self.backup, self.fallback);
    }
}

/// Advances every group of [`WIDTH`] particles (the last group [`TAIL`] wide when that is
/// enough, and padded) over the whole interval, writes the start states to `backup` (group by
/// group, component by component) and the new states in place, except for the lanes it cannot
/// vouch for: those keep their start state and their indices go to `fallback`, in increasing
/// order.
#[inline(always)]
pub(super) fn vector_pass<L: Law>(
    pass: &Pass,
    state: &mut BatchState,
    backup: &mut Vec<f64>,
    fallback: &mut Vec<usize>,
) {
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
    let steps = Steps::new(pass.interval, pass.step);
    match p.fluid {
        BatchFluid::Uniform { velocity: u, acceleration: a } => {
            for (s, h) in steps {
                step_lanes::<L, W>(&group, &FluidStep::new(u, a, s, h), h, &mut position, &mut velocity, &mut suspect);
            }
        }
        BatchFluid::PerParticle { velocity: u, acceleration: a } => {
            let u: [Tile<W>; 3] = [load(u[0], base, len), load(u[1], base, len), load(u[2], base, len)];
            let a: [Tile<W>; 3] = [load(a[0], base, len), load(a[1], base, len), load(a[2], base, len)];
            for (s, h) in steps {
                let fluid = LaneFluidStep::new(&u, &a, s, h);
                step_lanes::<L, W>(&group, &fluid, h, &mut position, &mut velocity, &mut suspect);
            }
        }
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

/// `[f(0), …, f(W − 1)]`, as a plain loop: `std::array::from_fn` is not always inlined, and a call
/// out of a variant's code runs without its target features.
#[inline(always)]
pub(super) fn tile<const W: usize>(f: impl Fn(usize) -> f64) -> Tile<W> {
    let mut out = [0.0; W];
    for (l, x) in out.iter_mut().enumerate() {
        *x = f(l);
    }
    out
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

/// The fluid's part of one internal step from local time `s`, for each lane, computed as
/// [`Problem`] computes it: one kind for a fluid all lanes share, one for a fluid per lane.
trait FluidLanes {
    /// Component `k` of u(s) in lane `l`.
    fn velocity(&self, k: usize, l: usize) -> f64;
    /// Component `k` of u(s + h) in lane `l`.
    fn velocity_after(&self, k: usize, l: usize) -> f64;
    /// Component `k` of [`Problem::fluid_displacement`]`(s, h)` in lane `l`.
    fn displacement(&self, k: usize, l: usize) -> f64;
}

/// [`FluidLanes`] of a fluid every lane shares ([`BatchFluid::Uniform`]): scalars, which the
/// vector loops broadcast.
struct FluidStep {
    velocity: [f64; 3],
    velocity_after: [f64; 3],
    displacement: [f64; 3],
}

impl FluidStep {
    #[inline(always)]
    fn new(u: [f64; 3], a: [f64; 3], s: f64, h: f64) -> Self {
        let after = s + h;
        let travel = h * (s + 0.5 * h);
        FluidStep {
            velocity: [u[0] + a[0] * s, u[1] + a[1] * s, u[2] + a[2] * s],
            velocity_after: [u[0] + a[0] * after, u[1] + a[1] * after, u[2] + a[2] * after],
            displacement: [u[0] * h + a[0] * travel, u[1] * h + a[1] * travel, u[2] * h + a[2] * travel],
        }
    }
}

impl FluidLanes for FluidStep {
    #[inline(always)]
    fn velocity(&self, k: usize, _: usize) -> f64 {
        self.velocity[k]
    }

    #[inline(always)]
    fn velocity_after(&self, k: usize, _: usize) -> f64 {
        self.velocity_after[k]
    }

    #[inline(always)]
    fn displacement(&self, k: usize, _: usize) -> f64 {
        self.displacement[k]
    }
}

/// [`FluidLanes`] of a fluid per lane ([`BatchFluid::PerParticle`]): [`FluidStep`]'s operations,
/// lane by lane.
struct LaneFluidStep<const W: usize> {
    velocity: [Tile<W>; 3],
    velocity_after: [Tile<W>; 3],
    displacement: [Tile<W>; 3],
}

impl<const W: usize> LaneFluidStep<W> {
    #[inline(always)]
    fn new(u: &[Tile<W>; 3], a: &[Tile<W>; 3], s: f64, h: f64) -> Self {
        let after = s + h;
        let travel = h * (s + 0.5 * h);
        // Plain loops, not closures: a call LLVM keeps out of line runs without the variant's
        // target features.
        let mut step =
            LaneFluidStep { velocity: [[0.0; W]; 3], velocity_after: [[0.0; W]; 3], displacement: [[0.0; W]; 3] };
        for k in 0..3 {
            for l in 0..W {
                let (u, a) = (u[k][l], a[k][l]);
                step.velocity[k][l] = u + a * s;
                step.velocity_after[k][l] = u + a * after;
                step.displacement[k][l] = u * h + a * travel;
            }
        }
        step
    }
}

impl<const W: usize> FluidLanes for LaneFluidStep<W> {
    #[inline(always)]
    fn velocity(&self, k: usize, l: usize) -> f64 {
        self.velocity[k][l]
    }

    #[inline(always)]
    fn velocity_after(&self, k: usize, l: usize) -> f64 {
        self.velocity_after[k][l]
    }

    #[inline(always)]
    fn displacement(&self, k: usize, l: usize) -> f64 {
        self.displacement[k][l]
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
    fluid: &impl FluidLanes,
    h: f64,
    position: &mut [Tile<W>; 3],
    velocity: &mut [Tile<W>; 3],
    suspect: &mut [bool; W],
) {
    let mut slip = [[0.0; W]; 3];
    let mut reynolds = [0.0; W];
    for l in 0..W {
        let w: [f64; 3] = std::array::from_fn(|k| velocity[k][l] - fluid.velocity(k, l));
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
    let h2 = h * h;
    for l in 0..W {
        let (h_phi1, h2_phi2) = (h * phi1[l], h2 * phi2[l]);
        for k in 0..3 {
            let w0 = slip[k][l];
            let f0 = group.forcing[k][l] - beta[l] * w0;
            position[k][l] = position[k][l] + h * w0 + h2_phi2 * f0 + fluid.displacement(k, l);
            velocity[k][l] = w0 + h_phi1 * f0 + fluid.velocity_after(k, l);
        }
    }
}

/// The larger of `a` and `b`, `a` on ties and when either is NaN (a select, where `f64::max`
/// would add NaN handling; the slip of a NaN lane is suspect anyway).
#[inline(always)]
pub(super) fn max(a: f64, b: f64) -> f64 {
    if b > a { b } else { a }
}

/// [φ₁(z), φ₂(z)] of each lane exactly as [`super::phi::phi_1_to_5`] computes them (the same
/// terms of the series for each |z|, the same recurrence), but for `expm1`; `small` is
/// |z| < [`SERIES_LIMIT`].
#[inline(always)]
pub(super) fn phi_1_2<const W: usize>(z: &Tile<W>, small: &[bool; W]) -> (Tile<W>, Tile<W>) {
    // (LLVM drops the higher φ's work, which nothing here reads.)
    let [phi1, phi2, ..] = phi_1_to_5(z, small);
    (phi1, phi2)
}

/// [φ₁(z), …, φ₅(z)] of each lane as [`super::phi::phi_1_to_5`] computes them, but for
/// `expm1`; `small` is |z| < [`SERIES_LIMIT`].
#[inline(always)]
pub(super) fn phi_1_to_5<const W: usize>(z: &Tile<W>, small: &[bool; W]) -> [Tile<W>; 5] {
    let expm1 = if small.contains(&false) { tile(|l| lanes::expm1(Lanes([z[l]])).0[0]) } else { [0.0; W] };
    phi_1_to_5_with(z, small, &expm1)
}

/// [`phi_1_to_5`] given e^z − 1 of every lane that is not `small` (`expm1`; the others' values
/// are not read), for a caller that has it from elsewhere.
#[inline(always)]
pub(super) fn phi_1_to_5_with<const W: usize>(z: &Tile<W>, small: &[bool; W], expm1: &Tile<W>) -> [Tile<W>; 5] {
    let mut phi = [[0.0; W]; 5];
    // Each branch is skipped for the whole group when no lane needs it.
    if small.contains(&true) {
        // The scalar code sums 17 terms for |z| ≥ 0.25, 11 for |z| ≥ 0.0625 and 8 below, all
        // by Horner from the highest. Here the Horner sum of the first 6 terms is set to +0
        // where |z| < 0.25 and the sum of the first 9 where |z| < 0.0625: the next term then
        // starts the sum as the scalar code starts it (+0·z + c = c), so every lane gets the
        // scalar sum to the bit. The lanes are the inner loop, side by side, since each
        // Horner chain is serial; leading terms no lane needs are skipped for the group.
        let mut p5 = [0.0; W];
        let magnitude: Tile<W> = tile(|l| z[l].abs());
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
            let p2 = 0.5 + z[l] * p3;
            phi[0][l] = 1.0 + z[l] * p2;
            phi[1][l] = p2;
            phi[2][l] = p3;
            phi[3][l] = p4;
            phi[4][l] = p5[l];
        }
    }
    if small.contains(&false) {
        for l in 0..W {
            let q1 = expm1[l] / z[l];
            let q2 = (q1 - 1.0) / z[l];
            let q3 = (q2 - 0.5) / z[l];
            let q4 = (q3 - 1.0 / 6.0) / z[l];
            let q5 = (q4 - 1.0 / 24.0) / z[l];
            for (phi, q) in phi.iter_mut().zip([q1, q2, q3, q4, q5]) {
                phi[l] = if small[l] { phi[l] } else { q };
            }
        }
    }
    phi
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
pub(super) trait Law {
    /// q(Re) of every lane of `reynolds`.
    fn correction<const W: usize>(reynolds: &Tile<W>) -> Tile<W>;

    /// The anisotropy α = d ln k / d ln |w| of every lane, from its Re and q(Re), as
    /// [`crate::physics::DragLaw::anisotropy`] gives it.
    fn anisotropy<const W: usize>(reynolds: &Tile<W>, correction: &Tile<W>) -> Tile<W>;
}

/// [`DragLaw::SchillerNaumann`].
pub(super) struct SchillerNaumann;
/// [`DragLaw::Stokes`].
pub(super) struct Stokes;
/// [`DragLaw::SchillerNaumannCapped`].
pub(super) struct Capped;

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

    #[inline(always)]
    fn anisotropy<const W: usize>(_: &Tile<W>, q: &Tile<W>) -> Tile<W> {
        tile(|l| SN_EXPONENT * q[l] / (1.0 + q[l]))
    }
}

impl Law for Stokes {
    #[inline(always)]
    fn correction<const W: usize>(_: &Tile<W>) -> Tile<W> {
        [0.0; W]
    }

    #[inline(always)]
    fn anisotropy<const W: usize>(_: &Tile<W>, _: &Tile<W>) -> Tile<W> {
        [0.0; W]
    }
}

impl Capped {
    /// q(Re) of the capped law from Schiller–Naumann's `uncapped` q(Re), per lane.
    #[inline(always)]
    pub(super) fn cap<const W: usize>(reynolds: &Tile<W>, uncapped: &Tile<W>) -> Tile<W> {
        tile(|l| {
            let re = reynolds[l];
            if re > CAP_REYNOLDS { CAPPED_CD / 24.0 * re - 1.0 } else { uncapped[l] }
        })
    }
}

impl Law for Capped {
    #[inline(always)]
    fn correction<const W: usize>(reynolds: &Tile<W>) -> Tile<W> {
        Capped::cap(reynolds, &SchillerNaumann::correction(reynolds))
    }

    #[inline(always)]
    fn anisotropy<const W: usize>(reynolds: &Tile<W>, q: &Tile<W>) -> Tile<W> {
        // k ∝ Re above the cap: the force grows with |w|².
        let below = SchillerNaumann::anisotropy(reynolds, q);
        tile(|l| if reynolds[l] > CAP_REYNOLDS { 1.0 } else { below[l] })
    }
}
