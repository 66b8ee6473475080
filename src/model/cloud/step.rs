//! A cloud's communication step: every active parcel advanced (in chunks, on the instance's
//! threads where [`Cloud::is_parallel`]), then what left the domain counted and moved behind
//! the rest, all in buffers kept from the step before.

use rayon::ThreadPool;
use rayon::prelude::*;

use crate::physics::{Fluid, Forces, Particle, Vec3};
use crate::scene::{CloudDomain, Face, WallLaw};
use crate::solver::batch::{self, BatchProblem, BatchState};
use crate::solver::{FixedStep, Integrator, Method, Problem, Scheme, SolveError};

use super::{Boundary, CHUNK, Cloud, Failing, Motion, Step, crossing, injection};

/// At most this many bounces of one parcel in one step; then it rests on the wall.
const MAX_BOUNCES: usize = 8;
/// A bounce this close (as a fraction of the step) to the step's end ends the step on the wall.
const RESTING: f64 = 1e-12;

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
    /// Whether the parcel in each slot left the domain in this step.
    gone: Vec<bool>,
    /// The lane kernel's working memory, one per chunk (chunks run in parallel).
    lanes: Vec<batch::Buffers>,
    /// The slots in their new order, and the particles (with weight and birth) and ids in it
    /// (the stable partition).
    order: Vec<usize>,
    particles: Vec<([f64; 2], f64, f64)>,
    ids: Vec<u32>,
    /// The parcels the step injects, integrated to its end.
    newcomers: Vec<injection::Newcomer>,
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
            // A fed cloud grows and shrinks: the partition's buffers hold every slot from the start.
            let capacity = self.motion.len();
            scratch.gone.reserve(capacity);
            scratch.order.reserve(capacity);
            scratch.particles.reserve(capacity);
            scratch.ids.reserve(capacity);
        }
        let particles = &self.particles[..active];
        let old = &self.motion[..active];
        let vector_step = match template {
            Integrator::Fixed(FixedStep { scheme: Scheme::ExponentialEuler, step, .. }) => Some(step),
            _ => None,
        };
        type Chunk<'c> = (usize, (((&'c mut [Motion], &'c [Motion]), &'c [[f64; 2]]), &'c mut batch::Buffers));
        let frozen = Frozen { fluid, forces, a_f, h };
        let chunk_step = |(k, (((new, old), particles), buffers)): Chunk| {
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
            Some(pool) => pool.install(|| {
                new.par_chunks_mut(CHUNK)
                    .zip(old.par_chunks(CHUNK))
                    .zip(particles.par_chunks(CHUNK))
                    .zip(lanes.par_iter_mut())
                    .enumerate()
                    .map(chunk_step)
                    .collect_into_vec(results)
            }),
            _ => {
                results.clear();
                let chunks = new.chunks_mut(CHUNK).zip(old.chunks(CHUNK)).zip(particles.chunks(CHUNK));
                results.extend(chunks.zip(lanes.iter_mut()).enumerate().map(chunk_step));
            }
        }
        let failed = scratch.results.iter().find_map(|r| r.as_ref().err().cloned());
        if let Some((s, e)) = failed {
            self.scratch = scratch;
            return Err((Failing::Parcel(self.id[s] as usize), e));
        }
        let mut steps: u64 = scratch.results.iter().map(|r| *r.as_ref().expect("no chunk failed")).sum();
        let gone = &mut scratch.gone;
        gone.clear();
        if let Some(boundary) = boundary {
            gone.extend(scratch.next[..active].iter().map(|m| !boundary.domain.contains(m.position)));
        }
        // The newcomers, integrated before anything is kept: at most as many as there can be free
        // slots once the parcels outside have left.
        let schedule = feed.map(|f| (f, injection::Schedule::of(&f, &self.fed, h)));
        scratch.newcomers.clear();
        if let Some((feed, schedule)) = &schedule {
            let free = (self.motion.len() - active + gone.iter().filter(|g| **g).count()) as u64;
            for j in 0..schedule.count.min(free) {
                let time = schedule.time(j);
                let number = self.fed.fed + j;
                let domain = boundary.map(|b| b.domain);
                let (start, particle, weight) = feed.draw(number, time, fluid, a_f, domain, self.parcel_size);
                let integrated = injection::integrate(&start, &frozen.problem(&particle), template, time, h);
                match integrated {
                    Ok((end, accepted)) => {
                        steps += accepted;
                        scratch.newcomers.push(injection::Newcomer { time, particle, weight, start, end });
                    }
                    Err(e) => {
                        self.scratch = scratch;
                        return Err((Failing::Injected(number), e));
                    }
                }
            }
        }
        // Nothing fails from here on.
        self.steps = steps;
        self.escaped.last_through = [0.0; 6];
        self.outflow_classes.fill(0.0);
        self.escaped.last_step = h;
        if let Some(boundary) = boundary {
            let next = &mut scratch.next;
            for s in 0..active {
                if !gone[s] {
                    continue;
                }
                let problem = frozen.problem(&self.particles[s]);
                let start = self.motion[s];
                gone[s] = !self.meet_walls(s, start, &mut next[s], problem, template, (0.0, h), boundary, times);
            }
        }
        self.keep(&mut scratch);
        if let Some((_, schedule)) = schedule {
            self.welcome(&schedule, &scratch.newcomers, &frozen, template, boundary, times);
        }
        self.scratch = scratch;
        Ok(())
    }

    /// Keeps the step's new motion: the parcels still in the cloud keep their order (a stable
    /// partition), those that just left follow, then the slots that were free before.
    fn keep(&mut self, scratch: &mut Scratch) {
        let active = self.active;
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

    /// Puts the step's newcomers into the free slots in the order they were fed, each meeting
    /// the walls on the rest of its step; counts what did not fit as refused.
    fn welcome(
        &mut self,
        schedule: &injection::Schedule,
        newcomers: &[injection::Newcomer],
        frozen: &Frozen,
        template: Integrator,
        boundary: Option<Boundary>,
        (t, start): (f64, f64),
    ) {
        let capacity = self.motion.len();
        let mut refused = schedule.count;
        for n in newcomers {
            if self.active == capacity {
                break;
            }
            refused -= 1;
            let s = self.active;
            self.particles[s] = n.particle;
            self.weight[s] = n.weight;
            self.born[s] = t + n.time - start;
            self.motion[s] = n.start;
            self.fed.injected_mass += self.real_mass(s);
            let mut end = n.end;
            let inside = match boundary {
                Some(b) if !b.domain.contains(end.position) => {
                    let problem = frozen.problem(&n.particle).later(n.time);
                    self.meet_walls(s, n.start, &mut end, problem, template, (n.time, frozen.h), b, (t, start))
                }
                _ => true,
            };
            self.motion[s] = end;
            if inside {
                self.active += 1;
            }
        }
        self.fed.refused_mass += refused as f64 * schedule.parcel_mass;
        self.fed.refused_last = refused;
        self.fed.fed += schedule.count;
        self.fed.pending = schedule.pending_after();
    }

    /// What the walls do with the parcel in slot `s`, which was at `start` at time `begin` of
    /// the step (`span` = (begin, h)) and ended it at `end`, outside the domain: located where it
    /// reaches a face, it leaves (through an outlet or a `pass` face), stops on a `deposit` wall,
    /// or bounces off a `reflect` wall and goes on to the step's end, bouncing again where it
    /// must. `problem` is the parcel's, seen from `begin`. `end` becomes its motion at the step's
    /// end, or where it left; returns whether it is still in the cloud.
    #[allow(clippy::too_many_arguments)]
    fn meet_walls(
        &mut self,
        s: usize,
        mut start: Motion,
        end: &mut Motion,
        mut problem: Problem,
        template: Integrator,
        (mut begin, h): (f64, f64),
        boundary: Boundary,
        times: (f64, f64),
    ) -> bool {
        let domain = boundary.domain;
        for bounce in 0.. {
            let rest = h - begin;
            let (time, face, mut at) = match crossing::locate(&start, end, &problem, template, rest, domain) {
                Some(c) => (c.time, c.face, c.motion),
                None => {
                    let (time, face) = straight_crossing(&start, end, domain, rest);
                    (time, face, *end)
                }
            };
            let (c, wall) = (face.axis(), domain.wall(face));
            match domain.walls[face.index()] {
                WallLaw::Pass => {
                    // It stays where and as it left.
                    *end = at;
                    self.record_escape(s, face, t_of(times, begin + time) - self.born[s], domain);
                    return false;
                }
                WallLaw::Deposit => {
                    at.position[c] = wall;
                    at.velocity = [0.0; 3];
                    *end = at;
                    self.escaped.deposited[face.index()] += self.real_mass(s);
                    return false;
                }
                WallLaw::Reflect => {
                    at.position[c] = wall;
                    for (k, v) in at.velocity.iter_mut().enumerate() {
                        *v *= if k == c { -boundary.restitution } else { 1.0 - boundary.friction };
                    }
                    // Velocity Verlet's carried acceleration belongs to the velocity before the bounce.
                    at.carried = [f64::NAN; 3];
                    begin += time;
                    // From the bounce on, the parcel sees the fluid velocity of that time.
                    problem = problem.later(time);
                    let rest = h - begin;
                    if bounce >= MAX_BOUNCES || rest <= RESTING * h {
                        // Bouncing ever lower against the wall (each bounce a shorter flight): it
                        // rests on it for the rest of the step, without its normal velocity.
                        at.velocity[c] = 0.0;
                        *end = at;
                        return true;
                    }
                    let mut integrator = at.integrator(template);
                    let Ok((state, _)) = integrator.advance(&problem, &at.state(), rest) else {
                        at.velocity[c] = 0.0;
                        *end = at;
                        return true;
                    };
                    let mut after = at;
                    after.remember(&state, &integrator);
                    *end = after;
                    if domain.contains(after.position) {
                        return true;
                    }
                    start = at;
                }
            }
        }
        unreachable!("every bounce returns or goes on")
    }

    /// The mass of the real particles the parcel in slot `s` stands for \[kg\].
    fn real_mass(&self, s: usize) -> f64 {
        self.parcel_size * self.weight[s] * self.particle(s).mass()
    }

    /// Counts the parcel in slot `s`, which left `domain` through `face` after `residence`
    /// seconds in it.
    fn record_escape(&mut self, s: usize, face: Face, residence: f64, domain: &CloudDomain) {
        let mass = self.real_mass(s);
        let classes = domain.class_count();
        if classes > 0 {
            self.outflow_classes[face.index() * classes + domain.size_class(self.particles[s][0])] += mass;
        }
        let e = &mut self.escaped;
        e.count += 1;
        e.mass += mass;
        e.through[face.index()] += mass;
        e.last_through[face.index()] += mass;
        e.mass_time += mass * residence;
    }
}

/// The time since the run's start of a crossing `time` after the start of the step that began
/// at `t` (`times` = (t, start of the run)).
fn t_of((t, start): (f64, f64), time: f64) -> f64 {
    t + time - start
}

/// Where the straight path from `start` to `end` (outside `domain`) first crosses a face, and
/// after which part of the step of `h`: the fallback where a trial integration fails.
fn straight_crossing(start: &Motion, end: &Motion, domain: &CloudDomain, h: f64) -> (f64, Face) {
    let mut first: Option<(f64, Face)> = None;
    for (c, (&b, &e)) in start.position.iter().zip(&end.position).enumerate() {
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
    (fraction.clamp(0.0, 1.0) * h, face)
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
