//! A cloud of parcels: how it is drawn from its scene, advanced over a communication step and
//! summed into the cloud outputs.
//!
//! Every parcel is integrated on its own, with its own step size, by the same method and the same
//! [`Problem`] a one-particle scene builds (so a cloud of identical parcels gives the one-particle
//! result bit for bit), except exponential Euler at a fixed step, which runs across parcels in
//! vector lanes ([`crate::solver::batch`]). Parcels are independent over a step, so the step runs
//! on the instance's own threads ([`super::workers`]) from [`PARALLEL_FROM`] parcels on, and the
//! sums behind the outputs are taken over fixed chunks in a fixed order: no output bit depends on
//! the number of threads. The drawing and the parcels are here, the step in `step.rs`, the
//! outputs' sums in `sums.rs`.
//!
//! A parcel that leaves the scene's domain is moved behind the active ones (a stable partition:
//! the active ones keep their order) and costs nothing more; what left is counted by face. The
//! slots behind the active ones are free: a scene with an injection fills them again
//! (`injection.rs`), and there the slot a parcel leaves goes straight to a newcomer, or else to
//! the last parcel in the cloud, so that a fed step costs what came and went, not a partition.

mod cells;
mod crossing;
mod injection;
mod step;
mod sums;
mod walls;

use serde::{Deserialize, Serialize};

use crate::physics::{Fluid, Forces, Particle, Vec3};
use crate::scene::sampling::{stream, unit_draw};
use crate::scene::{CloudDomain, CloudScene, Face, ScalarSpec, VectorSpec};
use crate::solver::{Integrator, Method, Problem, SolveError, State, Stats};
use step::Scratch;

pub use cells::{FluidField, MAX_CROSSINGS};
pub use injection::{Fed, Feed};
pub use sums::{Aggregates, CellSums, Coupling};

/// From this many active parcels on, a step and the sums run on the instance's threads.
///
/// Why this size: it gives every one of two threads at least two chunks of [`CHUNK`] parcels; a
/// smaller cloud's whole step (about 30 µs for 10³ parcels with exponential Euler) is of the order of
/// what handing work to another thread costs. Not tuned further: `cargo bench --bench cloud_cost`
/// shows 10³ parcels on one thread and 10⁴ on two.
pub const PARALLEL_FROM: usize = 1024;

/// Parcels per parallel task and per partial sum. Fixed, so that the sums are the same for
/// every thread count.
const CHUNK: usize = 256;

/// Below this many active parcels, exponential Euler runs the one-particle kernel parcel by parcel
/// instead of the vector lanes.
///
/// Why: the lanes run a whole group (up to 8 parcels with AVX-512) whatever it holds, and cost
/// about what 2 one-particle steps cost (`cargo bench --bench cloud_cost`: 318 ns per group step
/// against 150 ns per parcel step for the scalar loop), so one or two parcels are faster alone.
/// It depends on the active count only, never on the chunks or the threads, so that the results
/// stay the same for every thread count; a cloud of one parcel then gives the one-particle
/// scene's bits (`cargo bench --bench one_parcel` times the two side by side).
const LANES_FROM: usize = 3;

/// The domain a step keeps the parcels in, with the reflecting walls' parameters as they are now.
#[derive(Clone, Copy, Debug)]
pub struct Boundary<'a> {
    /// The box and its faces' laws.
    pub domain: &'a CloudDomain,
    /// `wall.restitution` (1 where no wall reflects).
    pub restitution: f64,
    /// `wall.friction` (0 where no wall reflects).
    pub friction: f64,
}

/// What a communication step of the cloud is taken under.
#[derive(Clone, Copy, Debug)]
pub struct Step<'a> {
    /// The fluid at the step's start, and its acceleration over the step.
    pub field: FluidField<'a>,
    /// The forces acting.
    pub forces: &'a Forces,
    /// The method, with no parcel's memory.
    pub template: Integrator,
    /// The step \[s\].
    pub h: f64,
    /// The domain, if the scene has one.
    pub boundary: Option<Boundary<'a>>,
    /// The feed, if the scene has an injection.
    pub feed: Option<Feed<'a>>,
    /// (The step's start, the run's start) \[s\].
    pub times: (f64, f64),
}

/// What every parcel's step shares: the fluid (one, or one per cell), the forces and the step.
pub(super) struct Frozen<'a> {
    /// The fluid at the step's start and its acceleration over the step.
    pub(super) field: FluidField<'a>,
    /// The forces acting.
    pub(super) forces: &'a Forces,
    /// The step.
    pub(super) h: f64,
}

impl Frozen<'_> {
    /// The one-particle problem of the parcel with radius and density `p` (in a uniform fluid).
    pub(super) fn problem(&self, p: &[f64; 2]) -> Problem {
        self.problem_in(p, 0)
    }

    /// The problem of the parcel with radius and density `p` in the fluid of cell `k`.
    pub(super) fn problem_in(&self, p: &[f64; 2], k: usize) -> Problem {
        let (fluid, a_f) = self.field.in_cell(k);
        Problem::new(&Particle { radius: p[0], density: p[1] }, fluid, self.forces, a_f)
    }

    /// The momentum a leg of `real` kilograms of particles of radius and density `p` took from
    /// the gas of cell `k`, going from `from` to `to` in `duration` \[kg·m/s\]: its change of
    /// momentum less the impulse of its weight and buoyancy, the forces the gas does not feel.
    pub(super) fn taken(&self, p: &[f64; 2], real: f64, k: usize, leg: Leg) -> [f64; 3] {
        self.taken_in(p, real, self.field.in_cell(k).0, leg)
    }

    /// [`Frozen::taken`] from the gas `fluid` (an interpolated one).
    pub(super) fn taken_in(&self, p: &[f64; 2], real: f64, fluid: &Fluid, (from, to, duration): Leg) -> [f64; 3] {
        let particle = Particle { radius: p[0], density: p[1] };
        let g = self.forces.body_force(&particle, fluid) / particle.mass();
        std::array::from_fn(|c| real * ((to.velocity[c] - from.velocity[c]) - g[c] * duration))
    }
}

/// One leg of a parcel's integration: from, to, and how long it took \[s\].
pub(super) type Leg<'m> = (&'m Motion, &'m Motion, f64);

/// The parcel whose integration failed a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failing {
    /// Parcel `i` (from 0) of the cloud.
    Parcel(usize),
    /// Parcel `n` (from 0) of the feed, injected in the step.
    Injected(u64),
}

/// What a parcel's motion is between steps.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Motion {
    /// Position \[m\].
    pub position: [f64; 3],
    /// Velocity \[m/s\].
    pub velocity: [f64; 3],
    /// The step an adaptive method tries next (0: none yet).
    pub next_step: f64,
    /// The acceleration velocity Verlet carries (NaN in x: none).
    pub carried: [f64; 3],
}

/// Equal to the bit: an FMU state restores the same bits, and "no carried acceleration" is NaN.
impl PartialEq for Motion {
    fn eq(&self, other: &Self) -> bool {
        let bits = |m: &Motion| {
            let mut all = [0u64; 10];
            for (slot, x) in
                all.iter_mut().zip(m.position.iter().chain(&m.velocity).chain([&m.next_step]).chain(&m.carried))
            {
                *slot = x.to_bits();
            }
            all
        };
        bits(self) == bits(other)
    }
}

impl Motion {
    fn state(&self) -> State {
        State { position: Vec3::from(self.position), velocity: Vec3::from(self.velocity) }
    }

    /// `integrator` with this parcel's memory.
    fn integrator(&self, template: Integrator) -> Integrator {
        let mut integrator = template;
        integrator.set_next_step((self.next_step > 0.0).then_some(self.next_step));
        integrator.set_carried_acceleration((!self.carried[0].is_nan()).then(|| Vec3::from(self.carried)));
        integrator
    }

    fn remember(&mut self, state: &State, integrator: &Integrator) {
        self.position = state.position.into();
        self.velocity = state.velocity.into();
        self.next_step = integrator.next_step().unwrap_or(0.0);
        self.carried = integrator.carried_acceleration().map_or([f64::NAN; 3], Into::into);
    }

    /// This motion `span` later under `problem`, by `template`'s method with the parcel's memory
    /// (which the result remembers), and what that integration cost; a `span` ≤ 0 (a leg that
    /// begins at the step's end) leaves the motion as it is, at no cost.
    // Always inlined: as a call, returning the motion by value cost a cloud of one parcel about
    // 20 ns per doStep of the default method (`cargo bench --bench one_parcel`, before and after).
    #[inline(always)]
    fn advanced(&self, problem: &Problem, template: Integrator, span: f64) -> Result<(Motion, Stats), SolveError> {
        if span <= 0.0 {
            return Ok((*self, Stats::default()));
        }
        let mut integrator = self.integrator(template);
        let (state, stats) = integrator.advance(problem, &self.state(), span)?;
        let mut after = *self;
        after.remember(&state, &integrator);
        Ok((after, stats))
    }
}

/// What left the domain.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Escaped {
    /// Parcels.
    pub count: u64,
    /// Mass of the real particles \[kg\].
    pub mass: f64,
    /// Mass by face, in [`Face::ALL`] order \[kg\].
    pub through: [f64; 6],
    /// Σ mass × residence time \[kg·s\].
    pub mass_time: f64,
    /// Mass by face that left during the last step, in [`Face::ALL`] order \[kg\].
    pub last_through: [f64; 6],
    /// The length of the last step \[s\] (0 before the first).
    pub last_step: f64,
    /// Mass deposited on each wall, in [`Face::ALL`] order \[kg\] (counted here, not in `mass`).
    pub deposited: [f64; 6],
    /// Σ mass × residence time by face, in [`Face::ALL`] order \[kg·s\].
    pub mass_time_through: [f64; 6],
}

impl Escaped {
    /// The mass-weighted mean residence time of what left through `face` \[s\] (0 before any).
    pub fn mean_residence_time(&self, face: Face) -> f64 {
        let mass = self.through[face.index()];
        if mass > 0.0 { self.mass_time_through[face.index()] / mass } else { 0.0 }
    }

    /// The mass flow out through `face` over the last step \[kg/s\] (0 before the first).
    pub fn mass_flow(&self, face: Face) -> f64 {
        if self.last_step > 0.0 { self.last_through[face.index()] / self.last_step } else { 0.0 }
    }
}

/// The parcels of one instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cloud {
    /// Real particles per parcel.
    pub parcel_size: f64,
    /// Each slot's radius and density (the slot's parcel's).
    pub particles: Vec<[f64; 2]>,
    /// Each slot's motion.
    pub motion: Vec<Motion>,
    /// Each slot's real particles relative to `parcel_size` (1 for the parcels drawn at the
    /// start; an injected parcel's real mass is its parcel mass).
    pub weight: Vec<f64>,
    /// When each slot's parcel entered, after the run's start \[s\] (0 for those drawn at the
    /// start).
    pub born: Vec<f64>,
    /// The parcel (from 0) in each slot.
    pub id: Vec<u32>,
    /// The slot of each parcel.
    pub slot: Vec<u32>,
    /// Slots `0..active` are in the cloud, the others are free (escaped, deposited, or not
    /// injected yet).
    pub active: usize,
    /// What left the domain.
    pub escaped: Escaped,
    /// What the feed brought.
    pub fed: Fed,
    /// The mass that left during the last step by face and size class, `face·classes + class`
    /// in [`Face::ALL`] order \[kg\] (empty without size classes).
    pub outflow_classes: Vec<f64>,
    /// The mass that left by face and residence-time class, `face·classes + class` in
    /// [`Face::ALL`] order \[kg\] (empty without residence-time classes).
    pub residence_classes: Vec<f64>,
    /// Internal steps of the last communication step, summed over the parcels.
    pub steps: u64,
    /// In a fluid per cell: the momentum the parcels took from each cell's gas during the last
    /// step \[kg·m/s\] (empty before the first step, and in a uniform fluid).
    pub taken: Vec<[f64; 3]>,
    /// Where a step computes the new motion (kept between steps so that none allocates).
    #[serde(skip)]
    scratch: Scratch,
}

/// The cloud's parameters as the instance holds them now.
pub struct Draw<'a> {
    /// The scene's cloud.
    pub scene: &'a CloudScene,
    /// `cloud.parcel_size`.
    pub parcel_size: f64,
    /// The radius parameters: one value, or (median, spread) / (min, max).
    pub radius: [f64; 2],
    /// The density parameters, as `radius`.
    pub density: [f64; 2],
    /// `cloud.initial_position.*`, when the scene gives one position.
    pub initial_position: Option<[f64; 3]>,
    /// `cloud.initial_velocity.*`, when the scene gives one velocity.
    pub initial_velocity: Option<[f64; 3]>,
}

/// Parcel `i`'s value of `spec` with the distribution `parameters`, drawn from `(seed, stream)`.
fn scalar(spec: &ScalarSpec, parameters: [f64; 2], seed: u64, stream: u64, i: usize) -> f64 {
    match spec {
        ScalarSpec::Value(_) => parameters[0],
        ScalarSpec::List(values, _) => values[i],
        drawn => drawn
            .distribution(parameters)
            .expect("the drawn forms have a distribution")
            .quantile(unit_draw(seed, stream, i as u64)),
    }
}

fn vector(spec: &VectorSpec, parameter: Option<[f64; 3]>, seed: u64, streams: [u64; 3], i: usize) -> [f64; 3] {
    match spec {
        VectorSpec::Value(_) => parameter.expect("a one-vector start is a parameter"),
        VectorSpec::List(values) => values[i],
        VectorSpec::Box { min, max } => {
            std::array::from_fn(|c| min[c] + unit_draw(seed, streams[c], i as u64) * (max[c] - min[c]))
        }
    }
}

/// A parcel's state is not finite or not positive where it must be, after drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawError {
    /// The parcel (from 0).
    pub parcel: usize,
    /// What is wrong.
    pub message: String,
}

impl Cloud {
    /// The cloud `draw` describes, at its start.
    pub fn draw(draw: &Draw) -> Result<Cloud, DrawError> {
        let scene = draw.scene;
        let n = scene.count;
        let mut particles = Vec::with_capacity(n);
        let mut motion = Vec::with_capacity(n);
        for i in 0..n {
            let radius = scalar(&scene.radius, draw.radius, scene.seed, stream::RADIUS, i);
            let density = scalar(&scene.density, draw.density, scene.seed, stream::DENSITY, i);
            for (what, value) in [("radius", radius), ("density", density)] {
                if !(value.is_finite() && value > 0.0) {
                    return Err(DrawError {
                        parcel: i,
                        message: format!("{what} = {value} must be a finite number > 0"),
                    });
                }
            }
            particles.push([radius, density]);
            let position = vector(
                &scene.initial_position,
                draw.initial_position,
                scene.seed,
                [stream::POSITION_X, stream::POSITION_Y, stream::POSITION_Z],
                i,
            );
            if let Some(domain) = &scene.domain
                && !domain.contains(position)
            {
                return Err(DrawError { parcel: i, message: "starts outside cloud.domain".into() });
            }
            let velocity = vector(
                &scene.initial_velocity,
                draw.initial_velocity,
                scene.seed,
                [stream::VELOCITY_X, stream::VELOCITY_Y, stream::VELOCITY_Z],
                i,
            );
            motion.push(Motion { position, velocity, next_step: 0.0, carried: [f64::NAN; 3] });
        }
        Ok(Cloud {
            parcel_size: draw.parcel_size,
            particles,
            motion,
            weight: vec![1.0; n],
            born: vec![0.0; n],
            id: (0..n as u32).collect(),
            slot: (0..n as u32).collect(),
            active: scene.initial,
            escaped: Escaped::default(),
            fed: Fed::default(),
            outflow_classes: vec![0.0; 6 * scene.domain.as_ref().map_or(0, CloudDomain::class_count)],
            residence_classes: vec![0.0; 6 * scene.domain.as_ref().map_or(0, CloudDomain::residence_class_count)],
            steps: 0,
            taken: Vec::new(),
            scratch: Scratch::default(),
        })
    }

    /// The momentum source of cell `k` of a fluid per cell: the momentum the cell's gas received
    /// from the parcels over the last step, divided by the step \[N\] (0 before the first step).
    pub fn momentum_source(&self, k: usize) -> [f64; 3] {
        match self.taken.get(k) {
            Some(taken) if self.escaped.last_step > 0.0 => taken.map(|p| -p / self.escaped.last_step),
            _ => [0.0; 3],
        }
    }

    /// What makes this cloud unusable for a scene of `count` parcels (a corrupted FMU state), if
    /// anything.
    pub fn inconsistency(&self, count: usize) -> Option<String> {
        let n = count;
        if [self.particles.len(), self.motion.len(), self.weight.len(), self.born.len(), self.id.len(), self.slot.len()]
            .iter()
            .any(|&len| len != n)
        {
            return Some(format!("{} parcels for a scene of {n}", self.particles.len()));
        }
        if self.active > n {
            return Some(format!("{} active parcels of {n}", self.active));
        }
        let mut seen = vec![false; n];
        for (s, &id) in self.id.iter().enumerate() {
            let id = id as usize;
            if id >= n || seen[id] || self.slot[id] as usize != s {
                return Some(format!("slot {s} holds parcel {id}: not a permutation"));
            }
            seen[id] = true;
        }
        let finite = |x: &[f64]| x.iter().all(|c| c.is_finite());
        if let Some(s) = (0..n).find(|&s| {
            let m = &self.motion[s];
            let [r, rho] = self.particles[s];
            !(finite(&m.position)
                && finite(&m.velocity)
                && m.next_step.is_finite()
                && m.next_step >= 0.0
                && (m.carried[0].is_nan() || finite(&m.carried))
                && r.is_finite()
                && r > 0.0
                && rho.is_finite()
                && rho > 0.0
                && self.weight[s].is_finite()
                && self.weight[s] > 0.0
                && self.born[s].is_finite()
                && self.born[s] >= 0.0)
        }) {
            return Some(format!("slot {s} is not finite"));
        }
        let e = &self.escaped;
        let f = &self.fed;
        let sums = [e.mass, e.mass_time, f.injected_mass, f.refused_mass, f.pending]
            .into_iter()
            .chain(e.through)
            .chain(e.mass_time_through)
            .chain(self.outflow_classes.iter().copied())
            .chain(self.residence_classes.iter().copied());
        if !(self.parcel_size.is_finite() && self.parcel_size > 0.0)
            || sums.into_iter().any(|x| !(x.is_finite() && x >= 0.0))
        {
            return Some("non-finite or negative parcel size, escaped or fed mass".into());
        }
        None
    }

    /// The particle in slot `s`.
    pub fn particle(&self, s: usize) -> Particle {
        let [radius, density] = self.particles[s];
        Particle { radius, density }
    }

    /// The particle of parcel `i` (from 0).
    pub fn particle_of(&self, i: usize) -> Particle {
        self.particle(self.slot[i] as usize)
    }

    /// Whether the cloud's step and sums run on the instance's threads: from [`PARALLEL_FROM`]
    /// active parcels on. The one place that decides it; a smaller cloud never starts a pool.
    pub fn is_parallel(&self) -> bool {
        self.active >= PARALLEL_FROM
    }

    /// The mass flow out through `face` over the last step in size class `class` (from 0)
    /// \[kg/s\] (0 before the first).
    pub fn class_flow(&self, face: Face, class: usize) -> f64 {
        let classes = self.outflow_classes.len() / 6;
        let e = &self.escaped;
        if e.last_step > 0.0 { self.outflow_classes[face.index() * classes + class] / e.last_step } else { 0.0 }
    }

    /// The mass that left through `face` in residence-time class `class` (from 0) \[kg\].
    pub fn residence_mass(&self, face: Face, class: usize) -> f64 {
        self.residence_classes[face.index() * (self.residence_classes.len() / 6) + class]
    }

    /// The motion of parcel `i` (from 0).
    pub fn motion_of(&self, i: usize) -> &Motion {
        &self.motion[self.slot[i] as usize]
    }

    /// Whether parcel `i` is still in the cloud.
    pub fn is_active(&self, i: usize) -> bool {
        (self.slot[i] as usize) < self.active
    }
}
