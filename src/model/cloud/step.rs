//! A cloud's communication step: every active parcel advanced (in chunks, on the instance's
//! threads where [`Cloud::is_parallel`]), then what left the domain counted and moved behind
//! the rest, all in buffers kept from the step before.

use rayon::ThreadPool;
use rayon::prelude::*;

use crate::physics::Particle;
use crate::scene::{CloudDomain, Face};
use crate::solver::batch::{self, BatchProblem, BatchState};
use crate::solver::{FixedStep, Integrator, Method, Scheme, SolveError};

use super::walls::{self, Fate};
use super::{Boundary, CHUNK, Cloud, Failing, Feed, Frozen, Motion, Step, injection};

/// What one chunk's step returns: its internal steps, or its first failing parcel and the error.
type ChunkResult = Result<u64, (usize, SolveError)>;

/// Working memory of [`Cloud::advance`], kept between steps so that a step allocates nothing once
/// the cloud has run one: not part of the cloud's state, so a copy (an FMU state) starts without
/// it and two clouds compare equal whatever it holds.
#[derive(Debug, Default)]
pub(super) struct Scratch {
    /// The new motion, swapped with the old when no parcel escaped.
    next: Vec<Motion>,
    /// Each chunk's result.
    results: Vec<ChunkResult>,
    /// Whether the parcel in each slot left the domain in this step (a cloud without a feed).
    gone: Vec<bool>,
    /// Each chunk's working memory (chunks run in parallel).
    chunk_buffers: Vec<ChunkBuffers>,
    /// The slots in their new order, and the particles (with weight and birth) and ids in it
    /// (the stable partition).
    order: Vec<usize>,
    particles: Vec<([f64; 2], f64, f64)>,
    ids: Vec<u32>,
    /// The parcels the step injects, integrated to its end and through the walls.
    newcomers: Vec<Result<injection::Newcomer, (u64, SolveError)>>,
    /// The slots a fed cloud's parcels left in the step, in order.
    holes: Vec<usize>,
}

/// What a parcel is made of and when it came: what its counts need, in a slot or not.
#[derive(Clone, Copy, Debug)]
struct Grain {
    /// Radius and density.
    particle: [f64; 2],
    /// Real particles relative to the cloud's parcel size.
    weight: f64,
    /// When it entered, after the run's start \[s\].
    born: f64,
}

/// What a step's newcomers are drawn and integrated from.
struct Arrivals<'a> {
    feed: &'a Feed<'a>,
    schedule: &'a injection::Schedule,
    frozen: &'a Frozen<'a>,
    template: Integrator,
    boundary: Option<Boundary<'a>>,
}

/// One chunk's working memory.
#[derive(Debug, Default)]
struct ChunkBuffers {
    /// The lane kernel's.
    lanes: batch::Buffers,
    /// The chunk's parcels (by their place in it) that ended the step outside the domain, and
    /// what the walls did with each.
    fates: Vec<(usize, Fate)>,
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

impl Cloud {
    /// Advances every active parcel by `step.h` under the step's fluid and forces, each with its
    /// own copy of the template and its own memory; then removes what left the domain, and puts
    /// what the feed brings during the step into free slots. The chunks run on `pool` if there
    /// is one (the caller asks for one where [`Cloud::is_parallel`]).
    ///
    /// On an error (the first failing parcel's, by slot, or the first failing newcomer's)
    /// nothing changes.
    pub fn advance(&mut self, step: &Step, pool: Option<&ThreadPool>) -> Result<(), (Failing, SolveError)> {
        let Step { fluid, forces, a_f, template, h, boundary, feed, times } = *step;
        let active = self.active;
        // The new motion goes to a second buffer, kept only when every parcel succeeded. Each
        // chunk reads the old motion and writes the new (one pass over memory each way), and a
        // cloud with no escapes swaps the buffers instead of copying back.
        let mut scratch = std::mem::take(&mut self.scratch);
        if scratch.next.len() != self.motion.len() {
            scratch.next.clone_from(&self.motion);
            // The new order's buffers hold every slot from the start (a fed cloud grows and
            // shrinks): a fed cloud's list of holes, or the others' stable partition.
            let capacity = self.motion.len();
            if feed.is_some() {
                scratch.holes.reserve(capacity);
            } else {
                scratch.gone.reserve(capacity);
                scratch.order.reserve(capacity);
                scratch.particles.reserve(capacity);
                scratch.ids.reserve(capacity);
            }
        }
        let particles = &self.particles[..active];
        let old = &self.motion[..active];
        let vector_step = match template {
            Integrator::Fixed(FixedStep { scheme: Scheme::ExponentialEuler, step, .. }) => Some(step),
            _ => None,
        };
        type Chunk<'c> = (usize, (((&'c mut [Motion], &'c [Motion]), &'c [[f64; 2]]), &'c mut ChunkBuffers));
        let frozen = Frozen { fluid, forces, a_f, h };
        // Each chunk integrates its parcels, then takes those that ended outside the domain through
        // the walls (each its own integration), keeping their fates for the counts below.
        let chunk_step = |(k, (((new, old), particles), buffers)): Chunk| {
            let offset = k * CHUNK;
            let steps = match vector_step {
                Some(step) => lanes_chunk(old, new, particles, &frozen, step, &mut buffers.lanes),
                None => scalar_chunk(old, new, particles, &frozen, template),
            }
            .map_err(|(j, e)| (offset + j, e))?;
            buffers.fates.clear();
            if let Some(boundary) = boundary {
                for (j, m) in new.iter_mut().enumerate() {
                    if !boundary.domain.contains(m.position) {
                        let problem = frozen.problem(&particles[j]);
                        let (end, fate) = walls::resolve(old[j], *m, problem, template, (0.0, h), boundary);
                        *m = end;
                        buffers.fates.push((j, fate));
                    }
                }
            }
            Ok(steps)
        };
        let chunks = active.div_ceil(CHUNK);
        if scratch.chunk_buffers.len() < chunks {
            // (Each chunk's fates hold up to its CHUNK parcels from the start.)
            scratch
                .chunk_buffers
                .resize_with(chunks, || ChunkBuffers { lanes: Default::default(), fates: Vec::with_capacity(CHUNK) });
        }
        let new = &mut scratch.next[..active];
        let buffers = &mut scratch.chunk_buffers[..chunks];
        let results = &mut scratch.results;
        match pool {
            Some(pool) => pool.install(|| {
                new.par_chunks_mut(CHUNK)
                    .zip(old.par_chunks(CHUNK))
                    .zip(particles.par_chunks(CHUNK))
                    .zip(buffers.par_iter_mut())
                    .enumerate()
                    .map(chunk_step)
                    .collect_into_vec(results)
            }),
            _ => {
                results.clear();
                let chunks = new.chunks_mut(CHUNK).zip(old.chunks(CHUNK)).zip(particles.chunks(CHUNK));
                results.extend(chunks.zip(buffers.iter_mut()).enumerate().map(chunk_step));
            }
        }
        let failed = scratch.results.iter().find_map(|r| r.as_ref().err().cloned());
        if let Some((s, e)) = failed {
            self.scratch = scratch;
            return Err((Failing::Parcel(self.id[s] as usize), e));
        }
        let mut steps: u64 = scratch.results.iter().map(|r| *r.as_ref().expect("no chunk failed")).sum();
        // The newcomers, integrated before anything is kept: at most as many as there can be free
        // slots once the parcels outside have left.
        let schedule = feed.map(|f| (f, injection::Schedule::of(&f, &self.fed, h)));
        if let Some((feed, schedule)) = &schedule {
            let left: usize = scratch.chunk_buffers[..chunks]
                .iter()
                .map(|chunk| chunk.fates.iter().filter(|(_, fate)| *fate != Fate::Inside).count())
                .sum();
            let free = (self.motion.len() - active + left) as u64;
            let arrivals = Arrivals { feed, schedule, frozen: &frozen, template, boundary };
            match self.arrive(&arrivals, free, pool, &mut scratch.newcomers) {
                Ok(accepted) => steps += accepted,
                Err(e) => {
                    self.scratch = scratch;
                    return Err(e);
                }
            }
        }
        // Nothing fails from here on.
        self.steps = steps;
        self.escaped.last_through = [0.0; 6];
        self.outflow_classes.fill(0.0);
        self.escaped.last_step = h;
        if let Some(boundary) = boundary {
            // What the walls did, counted in slot order.
            for (k, chunk) in scratch.chunk_buffers[..chunks].iter().enumerate() {
                for &(j, fate) in &chunk.fates {
                    let s = k * CHUNK + j;
                    self.settle(self.grain(s), fate, boundary.domain, times);
                }
            }
        }
        match schedule {
            Some((_, schedule)) => self.refill(&mut scratch, chunks, &schedule, boundary.map(|b| b.domain), times),
            None => self.keep(&mut scratch, chunks),
        }
        self.scratch = scratch;
        Ok(())
    }

    /// The step's newcomers (at most `free`), drawn and integrated into `newcomers` (on `pool`
    /// if there is one); their internal steps, or the first failing one's error.
    fn arrive(
        &self,
        a: &Arrivals,
        free: u64,
        pool: Option<&ThreadPool>,
        newcomers: &mut Vec<Result<injection::Newcomer, (u64, SolveError)>>,
    ) -> Result<u64, (Failing, SolveError)> {
        let (fed, parcel_size) = (self.fed.fed, self.parcel_size);
        let one = |j: usize| {
            let number = fed + j as u64;
            let time = a.schedule.time(j as u64);
            injection::arrive(a.feed, number, time, a.frozen, a.template, a.boundary, parcel_size)
                .map_err(|e| (number, e))
        };
        let count = a.schedule.count.min(free) as usize;
        newcomers.clear();
        match pool {
            Some(pool) if count > 1 => pool.install(|| (0..count).into_par_iter().map(one).collect_into_vec(newcomers)),
            _ => newcomers.extend((0..count).map(one)),
        }
        if let Some(Err((number, e))) = newcomers.iter().find(|n| n.is_err()) {
            return Err((Failing::Injected(*number), e.clone()));
        }
        Ok(newcomers.iter().map(|n| n.as_ref().map_or(0, |n| n.steps)).sum())
    }

    /// Keeps the step's new motion: the parcels still in the cloud keep their order (a stable
    /// partition), those that just left follow, then the slots that were free before.
    fn keep(&mut self, scratch: &mut Scratch, chunks: usize) {
        let active = self.active;
        let gone = &mut scratch.gone;
        gone.clear();
        gone.resize(active, false);
        for (k, chunk) in scratch.chunk_buffers[..chunks].iter().enumerate() {
            for &(j, fate) in &chunk.fates {
                gone[k * CHUNK + j] = fate != Fate::Inside;
            }
        }
        let (gone, next) = (&scratch.gone, &scratch.next);
        if !gone.iter().any(|g| *g) {
            if active == self.motion.len() {
                std::mem::swap(&mut self.motion, &mut scratch.next);
            } else {
                // The free slots' motion, behind the active ones, stays where it is.
                self.motion[..active].copy_from_slice(&next[..active]);
            }
            return;
        }
        let (order, particles, ids) = (&mut scratch.order, &mut scratch.particles, &mut scratch.ids);
        order.clear();
        order.extend((0..active).filter(|&s| !gone[s]).chain((0..active).filter(|&s| gone[s])));
        particles.clear();
        particles.extend(order.iter().map(|&s| (self.particles[s], self.weight[s], self.born[s])));
        ids.clear();
        ids.extend(order.iter().map(|&s| self.id[s]));
        for (k, &s) in order.iter().enumerate() {
            self.motion[k] = next[s];
            (self.particles[k], self.weight[k], self.born[k]) = particles[k];
            self.id[k] = ids[k];
            self.slot[ids[k] as usize] = k as u32;
        }
        self.active = gone.iter().filter(|g| !**g).count();
    }

    /// A fed cloud's new order, in O(parcels that left or came) instead of a partition: the
    /// new motion is swapped in (the free slots hold the same in both buffers), each slot a
    /// parcel left is taken by the next newcomer in the order they were fed, or else by the last
    /// parcel still in the cloud; newcomers left over go behind; what does not fit is refused. A
    /// newcomer the walls took in its first step is counted and takes no slot.
    fn refill(
        &mut self,
        scratch: &mut Scratch,
        chunks: usize,
        schedule: &injection::Schedule,
        domain: Option<&CloudDomain>,
        (t, start): (f64, f64),
    ) {
        std::mem::swap(&mut self.motion, &mut scratch.next);
        let capacity = self.motion.len();
        let holes = &mut scratch.holes;
        holes.clear();
        for (k, chunk) in scratch.chunk_buffers[..chunks].iter().enumerate() {
            holes.extend(chunk.fates.iter().filter(|(_, fate)| *fate != Fate::Inside).map(|&(j, _)| k * CHUNK + j));
        }
        // Those the walls took first (they need no slot), then the others into slots.
        let newcomers = scratch.newcomers.iter().map(|n| n.as_ref().expect("no newcomer failed"));
        let mut injected = 0;
        for n in newcomers.clone().filter(|n| n.fate != Fate::Inside) {
            let grain = Grain { particle: n.particle, weight: n.weight, born: t + n.time - start };
            self.fed.injected_mass += self.mass_of(&grain);
            self.settle(grain, n.fate, domain.expect("only walls take a newcomer"), (t, start));
            injected += 1;
        }
        let mut arrivals = newcomers.filter(|n| n.fate == Fate::Inside);
        let place = |cloud: &mut Cloud, s: usize, n: &injection::Newcomer| {
            (cloud.particles[s], cloud.weight[s], cloud.born[s]) = (n.particle, n.weight, t + n.time - start);
            cloud.motion[s] = n.end;
            cloud.fed.injected_mass += cloud.real_mass(s);
        };
        let (mut front, mut back, mut end) = (0, holes.len(), self.active);
        while front < back {
            let hole = holes[front];
            if let Some(n) = arrivals.next() {
                place(self, hole, n);
                injected += 1;
                front += 1;
            } else if holes[back - 1] == end - 1 {
                // The last slot is a hole: it joins the free slots as it is.
                scratch.next[end - 1] = self.motion[end - 1];
                (back, end) = (back - 1, end - 1);
            } else {
                self.swap_slots(hole, end - 1);
                scratch.next[end - 1] = self.motion[end - 1];
                (front, end) = (front + 1, end - 1);
            }
        }
        for n in arrivals {
            if end == capacity {
                break;
            }
            place(self, end, n);
            injected += 1;
            end += 1;
        }
        self.active = end;
        let refused = schedule.count - injected;
        self.fed.refused_mass += refused as f64 * schedule.parcel_mass;
        self.fed.refused_last = refused;
        self.fed.fed += schedule.count;
        self.fed.pending = schedule.pending_after();
    }

    /// Exchanges the parcels in slots `a` and `b`.
    fn swap_slots(&mut self, a: usize, b: usize) {
        self.motion.swap(a, b);
        self.particles.swap(a, b);
        self.weight.swap(a, b);
        self.born.swap(a, b);
        self.id.swap(a, b);
        self.slot[self.id[a] as usize] = a as u32;
        self.slot[self.id[b] as usize] = b as u32;
    }

    /// What the parcel in slot `s` is made of and when it came.
    fn grain(&self, s: usize) -> Grain {
        Grain { particle: self.particles[s], weight: self.weight[s], born: self.born[s] }
    }

    /// The mass of the real particles `grain` stands for \[kg\].
    fn mass_of(&self, grain: &Grain) -> f64 {
        let [radius, density] = grain.particle;
        self.parcel_size * grain.weight * Particle { radius, density }.mass()
    }

    /// Counts what the walls did with `grain` (`fate`, in the step that began at `times.0` of a
    /// run that began at `times.1`): an escape or a deposit; nothing for a parcel still inside.
    fn settle(&mut self, grain: Grain, fate: Fate, domain: &CloudDomain, times: (f64, f64)) {
        match fate {
            Fate::Inside => {}
            Fate::Left { face, time } => self.record_escape(&grain, face, t_of(times, time) - grain.born, domain),
            Fate::Deposited(face) => self.escaped.deposited[face.index()] += self.mass_of(&grain),
        }
    }

    /// The mass of the real particles the parcel in slot `s` stands for \[kg\].
    fn real_mass(&self, s: usize) -> f64 {
        self.mass_of(&self.grain(s))
    }

    /// Counts `grain`, which left `domain` through `face` after `residence` seconds in it.
    fn record_escape(&mut self, grain: &Grain, face: Face, residence: f64, domain: &CloudDomain) {
        let mass = self.mass_of(grain);
        let classes = domain.class_count();
        if classes > 0 {
            self.outflow_classes[face.index() * classes + domain.size_class(grain.particle[0])] += mass;
        }
        let classes = domain.residence_class_count();
        if classes > 0 {
            self.residence_classes[face.index() * classes + domain.residence_class(residence)] += mass;
        }
        let e = &mut self.escaped;
        e.count += 1;
        e.mass += mass;
        e.through[face.index()] += mass;
        e.last_through[face.index()] += mass;
        e.mass_time += mass * residence;
        e.mass_time_through[face.index()] += mass * residence;
    }
}

/// The time since the run's start of a crossing `time` after the start of the step that began
/// at `t` (`times` = (t, start of the run)).
fn t_of((t, start): (f64, f64), time: f64) -> f64 {
    t + time - start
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
