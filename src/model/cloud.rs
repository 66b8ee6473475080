//! A cloud of parcels: how it is drawn from its scene, advanced over a communication step and
//! summed into the cloud outputs.
//!
//! Every parcel is integrated on its own, with its own step size, by the same method and the same
//! [`Problem`] a one-particle scene builds (so a cloud of identical parcels gives the one-particle
//! result bit for bit), except exponential Euler at a fixed step, which runs across parcels in
//! vector lanes ([`crate::solver::batch`]). Parcels are independent over a step, so the step runs
//! on the instance's own threads ([`super::workers`]) from [`PARALLEL_FROM`] parcels on, and the sums behind the outputs are
//! taken over fixed chunks in a fixed order: no output bit depends on the number of threads.
//!
//! A parcel that leaves the scene's domain is moved behind the active ones (a stable partition:
//! the active ones keep their order) and costs nothing more; what left is counted by face.

use rayon::ThreadPool;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::physics::{Fluid, Forces, Particle, Vec3};
use crate::scene::sampling::{stream, unit_draw};
use crate::scene::{CloudDomain, CloudScene, Face, ScalarSpec, VectorSpec};
use crate::solver::batch::{self, BatchProblem, BatchState};
use crate::solver::{FixedStep, Integrator, Method, Problem, Scheme, SolveError, State};

/// From this many active parcels on, a step and the sums run on all cores.
///
/// Why this size: it gives every one of two threads at least two chunks of [`CHUNK`] parcels; a
/// smaller cloud's whole step (about 30 µs for 10³ parcels with exponential Euler) is of the order of
/// what handing work to another thread costs. Not tuned further: `cargo bench --bench cloud_cost`
/// shows 10³ parcels on one thread and 10⁴ on two.
pub const PARALLEL_FROM: usize = 1024;

/// Parcels per parallel task and per partial sum. Fixed, so that the sums are the same for
/// every thread count.
const CHUNK: usize = 256;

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
    /// The parcel (from 0) in each slot.
    pub id: Vec<u32>,
    /// The slot of each parcel.
    pub slot: Vec<u32>,
    /// Slots `0..active` are in the cloud, the others have escaped.
    pub active: usize,
    /// What left the domain.
    pub escaped: Escaped,
    /// Internal steps of the last communication step, summed over the parcels.
    pub steps: u64,
    /// Where a step computes the new motion (kept between steps so that none allocates).
    #[serde(skip)]
    scratch: Scratch,
}

/// What one chunk's step returns: its internal steps, or its first failing parcel and the error.
type ChunkResult = Result<u64, (usize, SolveError)>;

/// Working memory of [`Cloud::advance`], kept between steps so that a step allocates nothing once
/// the cloud has run one: not part of the cloud's state, so a copy (an FMU state) starts without
/// it and two clouds compare equal whatever it holds.
#[derive(Debug, Default)]
struct Scratch {
    /// The new motion, swapped with the old when no parcel escaped.
    next: Vec<Motion>,
    /// Each chunk's result.
    results: Vec<ChunkResult>,
    /// Whether the parcel in each slot left the domain in this step.
    gone: Vec<bool>,
    /// The lane kernel's working memory, one per chunk (chunks run in parallel).
    lanes: Vec<batch::Buffers>,
    /// The slots in their new order, and the particles and ids in it (the stable partition).
    order: Vec<usize>,
    particles: Vec<[f64; 2]>,
    ids: Vec<u32>,
}

impl Clone for Scratch {
    fn clone(&self) -> Self {
        Scratch::default()
    }
}

impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool {
        true
    }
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
            id: (0..n as u32).collect(),
            slot: (0..n as u32).collect(),
            active: n,
            escaped: Escaped::default(),
            steps: 0,
            scratch: Scratch::default(),
        })
    }

    /// What makes this cloud unusable for a scene of `count` parcels (a corrupted FMU state), if
    /// anything.
    pub fn inconsistency(&self, count: usize) -> Option<String> {
        let n = count;
        if self.particles.len() != n || self.motion.len() != n || self.id.len() != n || self.slot.len() != n {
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
                && rho > 0.0)
        }) {
            return Some(format!("slot {s} is not finite"));
        }
        let e = &self.escaped;
        let sums = [e.mass, e.mass_time].into_iter().chain(e.through);
        if !(self.parcel_size.is_finite() && self.parcel_size > 0.0)
            || sums.into_iter().any(|x| !(x.is_finite() && x >= 0.0))
        {
            return Some("non-finite or negative parcel size or escaped mass".into());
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

    /// The motion of parcel `i` (from 0).
    pub fn motion_of(&self, i: usize) -> &Motion {
        &self.motion[self.slot[i] as usize]
    }

    /// Whether parcel `i` is still in the cloud.
    pub fn is_active(&self, i: usize) -> bool {
        (self.slot[i] as usize) < self.active
    }

    /// Advances every active parcel by `h` under `fluid` (whose velocity changes at `a_f`) and
    /// `forces`, each with its own copy of `template` and its own memory; then removes what left
    /// `domain`, the step having begun at `t` of a run that began at `start`. From
    /// [`PARALLEL_FROM`] active parcels on the chunks run on `pool`, if there is one.
    ///
    /// On an error (the first failing parcel's, by slot) nothing changes.
    #[allow(clippy::too_many_arguments)]
    pub fn advance(
        &mut self,
        fluid: &Fluid,
        forces: &Forces,
        a_f: Vec3,
        template: Integrator,
        h: f64,
        domain: Option<&CloudDomain>,
        times: (f64, f64),
        pool: Option<&ThreadPool>,
    ) -> Result<(), (usize, SolveError)> {
        let active = self.active;
        // The new motion goes to a second buffer, kept only when every parcel succeeded. Each
        // chunk reads the old motion and writes the new (one pass over memory each way), and a
        // cloud with no escapes swaps the buffers instead of copying back.
        let mut scratch = std::mem::take(&mut self.scratch);
        if scratch.next.len() != self.motion.len() {
            scratch.next.clone_from(&self.motion);
        }
        let particles = &self.particles[..active];
        let old = &self.motion[..active];
        let vector_step = match template {
            Integrator::Fixed(FixedStep { scheme: Scheme::ExponentialEuler, step, .. }) => Some(step),
            _ => None,
        };
        type Chunk<'c> = (usize, (((&'c mut [Motion], &'c [Motion]), &'c [[f64; 2]]), &'c mut batch::Buffers));
        let frozen = Frozen { fluid, forces, a_f, h };
        let step = |(k, (((new, old), particles), buffers)): Chunk| {
            let offset = k * CHUNK;
            match vector_step {
                Some(step) => lanes_chunk(old, new, particles, &frozen, step, buffers),
                None => scalar_chunk(old, new, particles, &frozen, template),
            }
            .map_err(|(j, e)| (offset + j, e))
        };
        let chunks = active.div_ceil(CHUNK);
        if scratch.lanes.len() < chunks {
            scratch.lanes.resize_with(chunks, Default::default);
        }
        let new = &mut scratch.next[..active];
        let lanes = &mut scratch.lanes[..chunks];
        let results = &mut scratch.results;
        match pool {
            Some(pool) if active >= PARALLEL_FROM => pool.install(|| {
                new.par_chunks_mut(CHUNK)
                    .zip(old.par_chunks(CHUNK))
                    .zip(particles.par_chunks(CHUNK))
                    .zip(lanes.par_iter_mut())
                    .enumerate()
                    .map(step)
                    .collect_into_vec(results)
            }),
            _ => {
                results.clear();
                let chunks = new.chunks_mut(CHUNK).zip(old.chunks(CHUNK)).zip(particles.chunks(CHUNK));
                results.extend(chunks.zip(lanes.iter_mut()).enumerate().map(step));
            }
        }
        let failed = scratch.results.iter().find_map(|r| r.as_ref().err().cloned());
        if let Some((s, e)) = failed {
            self.scratch = scratch;
            return Err((self.id[s] as usize, e));
        }
        self.steps = scratch.results.iter().map(|r| *r.as_ref().expect("no chunk failed")).sum();
        let next = &scratch.next;
        let gone = &mut scratch.gone;
        gone.clear();
        if let Some(domain) = domain {
            gone.extend(next[..active].iter().map(|m| !domain.contains(m.position)));
        }
        if !gone.iter().any(|g| *g) {
            if active == self.motion.len() {
                std::mem::swap(&mut self.motion, &mut scratch.next);
            } else {
                // The escaped parcels' motion, behind the active ones, stays where it is.
                self.motion[..active].copy_from_slice(&next[..active]);
            }
            self.scratch = scratch;
            return Ok(());
        }
        let domain = domain.expect("only a domain removes parcels");
        for s in (0..active).filter(|&s| gone[s]) {
            self.record_escape(s, &next[s], domain, h, times);
        }
        // The stable partition: the parcels still in the cloud keep their order, those that just
        // left follow, then those that left before.
        let (order, particles, ids) = (&mut scratch.order, &mut scratch.particles, &mut scratch.ids);
        order.clear();
        order.extend((0..active).filter(|&s| !gone[s]).chain((0..active).filter(|&s| gone[s])));
        particles.clear();
        particles.extend(order.iter().map(|&s| self.particles[s]));
        ids.clear();
        ids.extend(order.iter().map(|&s| self.id[s]));
        for (k, &s) in order.iter().enumerate() {
            self.motion[k] = next[s];
            self.particles[k] = particles[k];
            self.id[k] = ids[k];
            self.slot[ids[k] as usize] = k as u32;
        }
        self.active = gone.iter().filter(|g| !**g).count();
        self.scratch = scratch;
        Ok(())
    }

    /// Counts the parcel in slot `s`, which ended the step of `h` at `end` outside `domain`:
    /// the face it crossed first on the straight path from where it began, and when.
    fn record_escape(&mut self, s: usize, end: &Motion, domain: &CloudDomain, h: f64, (t, start): (f64, f64)) {
        let begin = self.motion[s].position;
        let mut first: Option<(f64, Face)> = None;
        for (c, (&b, &e)) in begin.iter().zip(&end.position).enumerate() {
            let crossing = if e < domain.min[c] {
                Some(((domain.min[c] - b) / (e - b), Face::of(c, false)))
            } else if e > domain.max[c] {
                Some(((domain.max[c] - b) / (e - b), Face::of(c, true)))
            } else {
                None
            };
            if let Some((fraction, face)) = crossing
                && first.is_none_or(|(f, _)| fraction < f)
            {
                first = Some((fraction, face));
            }
        }
        let (fraction, face) = first.expect("a parcel outside the box is beyond one of its faces");
        let mass = self.parcel_size * self.particle(s).mass();
        let left_at = t + fraction.clamp(0.0, 1.0) * h;
        let e = &mut self.escaped;
        e.count += 1;
        e.mass += mass;
        e.through[Face::ALL.iter().position(|f| *f == face).expect("one of the faces")] += mass;
        e.mass_time += mass * (left_at - start);
    }
}

/// What every parcel's step shares: the fluid (accelerating at `a_f`), the forces and the step.
struct Frozen<'a> {
    fluid: &'a Fluid,
    forces: &'a Forces,
    a_f: Vec3,
    h: f64,
}

impl Frozen<'_> {
    /// The one-particle problem of the parcel with radius and density `p`.
    fn problem(&self, p: &[f64; 2]) -> Problem {
        Problem::new(&Particle { radius: p[0], density: p[1] }, self.fluid, self.forces, self.a_f)
    }
}

/// Advances the parcels of one chunk, each by its own copy of `template`; returns their internal
/// steps, or the first failing parcel (in the chunk) and its error.
fn scalar_chunk(
    old: &[Motion],
    new: &mut [Motion],
    particles: &[[f64; 2]],
    frozen: &Frozen,
    template: Integrator,
) -> Result<u64, (usize, SolveError)> {
    let mut steps = 0;
    for (j, ((m, before), p)) in new.iter_mut().zip(old).zip(particles).enumerate() {
        let problem = frozen.problem(p);
        let mut integrator = before.integrator(template);
        let (state, stats) = integrator.advance(&problem, &before.state(), frozen.h).map_err(|e| (j, e))?;
        *m = *before;
        m.remember(&state, &integrator);
        steps += stats.accepted;
    }
    Ok(steps)
}

/// Exponential Euler at internal step `step` over one chunk, across the parcels in vector lanes
/// ([`batch::exponential_euler`]): the same steps as [`scalar_chunk`], to 1e-14 of the terms
/// each result is summed from.
fn lanes_chunk(
    old: &[Motion],
    new: &mut [Motion],
    particles: &[[f64; 2]],
    frozen: &Frozen,
    step: Option<f64>,
    buffers: &mut batch::Buffers,
) -> Result<u64, (usize, SolveError)> {
    let n = old.len();
    let mut coefficients = [[0.0; CHUNK]; 6];
    let mut position = [[0.0; CHUNK]; 3];
    let mut velocity = [[0.0; CHUNK]; 3];
    for (j, (m, p)) in old.iter().zip(particles).enumerate() {
        let problem = frozen.problem(p);
        coefficients[0][j] = problem.drag.stokes_coefficient;
        coefficients[1][j] = problem.drag.reynolds_per_speed;
        coefficients[2][j] = problem.drag.inverse_mass;
        for c in 0..3 {
            coefficients[3 + c][j] = problem.forcing[c];
            position[c][j] = m.position[c];
            velocity[c][j] = m.velocity[c];
        }
    }
    let [stokes, reynolds, inverse_mass, fx, fy, fz] = &coefficients;
    let problem = BatchProblem {
        law: frozen.forces.drag,
        stokes_coefficient: &stokes[..n],
        reynolds_per_speed: &reynolds[..n],
        inverse_mass: &inverse_mass[..n],
        forcing: [&fx[..n], &fy[..n], &fz[..n]],
        fluid_velocity: frozen.fluid.velocity.into(),
        fluid_acceleration: frozen.a_f.into(),
    };
    let [px, py, pz] = &mut position;
    let [vx, vy, vz] = &mut velocity;
    let state = BatchState {
        position: [&mut px[..n], &mut py[..n], &mut pz[..n]],
        velocity: [&mut vx[..n], &mut vy[..n], &mut vz[..n]],
    };
    let steps = batch::exponential_euler_in(&problem, state, frozen.h, step, buffers)?;
    for (j, (m, before)) in new.iter_mut().zip(old).enumerate() {
        *m = Motion {
            position: [position[0][j], position[1][j], position[2][j]],
            velocity: [velocity[0][j], velocity[1][j], velocity[2][j]],
            ..*before
        };
    }
    Ok(steps * n as u64)
}

/// The cloud outputs that depend on the motion and the inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Aggregates {
    /// Mass of the real particles \[kg\].
    pub mass: f64,
    /// Mass-weighted mean position \[m\] (0 for an empty cloud).
    pub mean_position: [f64; 3],
    /// Mass-weighted mean velocity \[m/s\] (0 for an empty cloud).
    pub mean_velocity: [f64; 3],
    /// Mass-weighted mean acceleration \[m/s²\] (0 for an empty cloud).
    pub mean_acceleration: [f64; 3],
    /// The largest parcel Reynolds number.
    pub max_reynolds: f64,
    /// The force on the fluid \[N\].
    pub force_on_fluid: [f64; 3],
    /// Σ parcel_size·k·(1 + α) \[kg/s\].
    pub force_coefficient: f64,
}

/// What one parcel puts on the fluid, and its drag, at its current motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coupling {
    /// The drag force on one particle \[N\].
    pub drag: Vec3,
    /// Its Reynolds number.
    pub reynolds: f64,
    /// The coupled forces on one particle (drag, pressure gradient, added mass) \[N\].
    pub coupled: Vec3,
    /// k·(1 + α) \[kg/s\]: d(−drag)/d(u_f) along the slip.
    pub coefficient: f64,
    /// dv/dt \[m/s²\].
    pub acceleration: Vec3,
}

impl Coupling {
    /// Of `particle` at velocity `v` in `fluid` (accelerating at `a_f`) under `forces`.
    pub fn of(particle: &Particle, v: Vec3, fluid: &Fluid, forces: &Forces, a_f: Vec3) -> Coupling {
        let problem = Problem::new(particle, fluid, forces, a_f);
        let w = v - fluid.velocity;
        let e = problem.drag.evaluate(&w);
        let drag = -e.coefficient * w;
        let acceleration = problem.acceleration(&v, 0.0);
        let volume_density = fluid.density * particle.volume();
        let mut coupled = drag;
        if forces.pressure_gradient {
            coupled += volume_density * a_f;
        }
        if let Some(c) = forces.added_mass {
            coupled += c * volume_density * (a_f - acceleration);
        }
        Coupling {
            drag,
            reynolds: e.reynolds,
            coupled,
            coefficient: e.coefficient * (1.0 + e.anisotropy()),
            acceleration,
        }
    }
}

/// Partial sums over one chunk of parcels.
#[derive(Clone, Copy, Default)]
struct Sums {
    mass: f64,
    moment: Vec3,
    momentum: Vec3,
    rate: Vec3,
    max_reynolds: f64,
    coupled: Vec3,
    coefficient: f64,
}

impl Cloud {
    /// The cloud outputs now, in `fluid` (accelerating at `a_f`) under `forces`; from
    /// [`PARALLEL_FROM`] active parcels on, summed on `pool` if there is one.
    pub fn aggregates(&self, fluid: &Fluid, forces: &Forces, a_f: Vec3, pool: Option<&ThreadPool>) -> Aggregates {
        let active = self.active;
        let sums = |(motion, particles): (&[Motion], &[[f64; 2]])| {
            let mut s = Sums::default();
            for (m, p) in motion.iter().zip(particles) {
                let particle = Particle { radius: p[0], density: p[1] };
                let v = Vec3::from(m.velocity);
                let c = Coupling::of(&particle, v, fluid, forces, a_f);
                let mass = particle.mass();
                s.mass += mass;
                s.moment += mass * Vec3::from(m.position);
                s.momentum += mass * v;
                s.rate += mass * c.acceleration;
                s.max_reynolds = s.max_reynolds.max(c.reynolds);
                s.coupled += c.coupled;
                s.coefficient += c.coefficient;
            }
            s
        };
        let (motion, particles) = (&self.motion[..active], &self.particles[..active]);
        let partial: Vec<Sums> = match pool {
            Some(pool) if active >= PARALLEL_FROM => {
                pool.install(|| motion.par_chunks(CHUNK).zip(particles.par_chunks(CHUNK)).map(sums).collect())
            }
            _ => motion.chunks(CHUNK).zip(particles.chunks(CHUNK)).map(sums).collect(),
        };
        // Combined in chunk order, whatever thread computed each chunk.
        let mut total = Sums::default();
        for s in partial {
            total.mass += s.mass;
            total.moment += s.moment;
            total.momentum += s.momentum;
            total.rate += s.rate;
            total.max_reynolds = total.max_reynolds.max(s.max_reynolds);
            total.coupled += s.coupled;
            total.coefficient += s.coefficient;
        }
        let mean = |sum: Vec3| if total.mass > 0.0 { (sum / total.mass).into() } else { [0.0; 3] };
        let n = self.parcel_size;
        Aggregates {
            mass: n * total.mass,
            mean_position: mean(total.moment),
            mean_velocity: mean(total.momentum),
            mean_acceleration: mean(total.rate),
            max_reynolds: total.max_reynolds,
            force_on_fluid: (-n * total.coupled).into(),
            force_coefficient: n * total.coefficient,
        }
    }
}
