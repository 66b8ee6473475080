//! A cloud's communication step: every active parcel advanced (in chunks, on the instance's
//! threads where [`Cloud::is_parallel`]), then what left the domain counted and moved behind
//! the rest, all in buffers kept from the step before.

use rayon::ThreadPool;
use rayon::prelude::*;

use crate::physics::Particle;
use crate::scene::{CloudDomain, Face, Profile};
use crate::solver::batch::{self, BatchFluid, BatchProblem, BatchState};
use crate::solver::{ExponentialRosenbrock, FixedStep, Integrator, Problem, Scheme, SolveError};

use super::walls::{self, Fate};
use super::{
    Boundary, CHUNK, Cloud, Failing, Feed, FluidField, Frozen, LANES_FROM, Leg, Motion, Step, cells, injection,
};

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
    /// In a fluid per cell: the momentum the chunk's parcels took from each cell's gas.
    taken: Vec<[f64; 3]>,
    /// In a fluid per cell, in lanes: the cell of each of the chunk's parcels at the step's start.
    cells: Vec<usize>,
    /// In an interpolated fluid: each parcel's problem over the step.
    problems: Vec<Problem>,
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
        let Step { field, forces, template, h, boundary, feed, times } = *step;
        let active = self.active;
        if active < LANES_FROM && boundary.is_none() && feed.is_none() && matches!(field, FluidField::Uniform { .. }) {
            return self.advance_few(&Frozen { field, forces, h }, template);
        }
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
        let (weights, parcel_size) = (&self.weight[..active], self.parcel_size);
        let old = &self.motion[..active];
        let vector_step = match template {
            _ if active < LANES_FROM => None,
            Integrator::Fixed(FixedStep { scheme: Scheme::ExponentialEuler, step, .. }) => {
                Some(LaneMethod::Euler(step))
            }
            Integrator::ExponentialRosenbrock(method) => Some(LaneMethod::Rosenbrock(method)),
            _ => None,
        };
        type Chunk<'c> = (usize, (((&'c mut [Motion], &'c [Motion]), &'c [[f64; 2]]), &'c mut ChunkBuffers));
        let frozen = Frozen { field, forces, h };
        // Each chunk integrates its parcels, then takes those that ended outside the domain through
        // the walls (each its own integration), keeping their fates for the counts below.
        let chunk_step = |(k, (((new, old), particles), buffers)): Chunk| {
            let offset = k * CHUNK;
            buffers.fates.clear();
            if let FluidField::Cells { profile, .. } = field {
                let weights = &weights[offset..offset + old.len()];
                let chunk = CellChunk { particles, weights, parcel_size };
                let method = (profile, template);
                return match vector_step {
                    _ if field.is_linear() => {
                        linear_chunk((old, new), &chunk, &frozen, method, vector_step, boundary, buffers)
                    }
                    Some(lanes) => cells_lanes_chunk((old, new), &chunk, &frozen, method, lanes, boundary, buffers),
                    None => cells_chunk((old, new), &chunk, &frozen, method, boundary, buffers),
                }
                .map_err(|(j, e)| (offset + j, e));
            }
            let steps = match vector_step {
                Some(method) => {
                    lanes_chunk((old, new), particles, (&frozen, LaneProblems::Uniform), method, &mut buffers.lanes)
                }
                None => scalar_chunk(old, new, particles, &frozen, template),
            }
            .map_err(|(j, e)| (offset + j, e))?;
            if let Some(boundary) = boundary {
                for (j, m) in new.iter_mut().enumerate() {
                    if !boundary.domain.contains(m.position) {
                        let problem = frozen.problem(&particles[j]);
                        let (end, fate) =
                            walls::resolve(old[j], *m, problem, template, (0.0, h), boundary, &mut |_| {});
                        *m = end;
                        buffers.fates.push((j, fate));
                    }
                }
            }
            Ok(steps)
        };
        let chunks = active.div_ceil(CHUNK);
        if scratch.chunk_buffers.len() < chunks {
            // (Each chunk's fates and lane buffers hold up to its CHUNK parcels from the start.)
            scratch.chunk_buffers.resize_with(chunks, || ChunkBuffers {
                fates: Vec::with_capacity(CHUNK),
                problems: if field.is_linear() { Vec::with_capacity(CHUNK) } else { Vec::new() },
                lanes: batch::Buffers::for_batches_of(CHUNK),
                ..Default::default()
            });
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
        if let FluidField::Cells { profile, .. } = field {
            // Added in chunk order, whatever thread stepped each chunk; the newcomers' below.
            self.taken.clear();
            self.taken.resize(profile.cells, [0.0; 3]);
            for chunk in &scratch.chunk_buffers[..chunks] {
                for (total, part) in self.taken.iter_mut().zip(&chunk.taken) {
                    add(total, *part);
                }
            }
        }
        self.reset_outflow(h);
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

    /// [`Cloud::advance`] of a cloud of fewer than [`LANES_FROM`] parcels in a uniform fluid, with
    /// no walls and no feed: the same integration as a chunk's ([`scalar_chunk`]), without the
    /// chunks' machinery, whose fixed cost per doStep a cloud of one parcel would otherwise pay
    /// (issue M: one parcel within 1.2× of the one-particle scene).
    fn advance_few(&mut self, frozen: &Frozen, template: Integrator) -> Result<(), (Failing, SolveError)> {
        let active = self.active;
        let Some(&first) = self.motion.first() else {
            self.steps = 0;
            self.reset_outflow(frozen.h);
            return Ok(());
        };
        let mut new = [first; LANES_FROM];
        let new = &mut new[..active];
        let steps = scalar_chunk(&self.motion[..active], new, &self.particles[..active], frozen, template)
            .map_err(|(j, e)| (Failing::Parcel(self.id[j] as usize), e))?;
        self.motion[..active].copy_from_slice(new);
        self.steps = steps;
        self.reset_outflow(frozen.h);
        Ok(())
    }

    /// A step's outflow counters, before anything has left in it.
    fn reset_outflow(&mut self, h: f64) {
        self.escaped.last_through = [0.0; 6];
        self.outflow_classes.fill(0.0);
        self.escaped.last_step = h;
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
            self.count_taken(n);
            injected += 1;
        }
        let mut arrivals = newcomers.filter(|n| n.fate == Fate::Inside);
        let place = |cloud: &mut Cloud, s: usize, n: &injection::Newcomer| {
            (cloud.particles[s], cloud.weight[s], cloud.born[s]) = (n.particle, n.weight, t + n.time - start);
            cloud.motion[s] = n.end;
            cloud.fed.injected_mass += cloud.real_mass(s);
            cloud.count_taken(n);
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

    /// Adds what the injected newcomer `n` took from each cell's gas (a refused one takes
    /// nothing: it never was in the cloud).
    fn count_taken(&mut self, n: &injection::Newcomer) {
        for &(k, momentum) in &n.taken {
            add(&mut self.taken[k], momentum);
        }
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
        let (after, stats) = before.advanced(&problem, template, frozen.h).map_err(|e| (j, e))?;
        *m = after;
        steps += stats.accepted;
    }
    Ok(steps)
}

/// What the parcels of one chunk are, and what their step in a fluid per cell writes.
struct CellChunk<'c> {
    /// Each parcel's radius and density.
    particles: &'c [[f64; 2]],
    /// Each parcel's real particles per `parcel_size`.
    weights: &'c [f64],
    /// Real particles per parcel.
    parcel_size: f64,
}

impl CellChunk<'_> {
    /// The mass of the real particles parcel `j` of the chunk stands for \[kg\].
    fn real_mass(&self, j: usize) -> f64 {
        let p = &self.particles[j];
        self.parcel_size * self.weights[j] * Particle { radius: p[0], density: p[1] }.mass()
    }
}

/// The motion parcel `j` of a chunk ends the step with, from its `passage` through the cells: taken
/// through the walls from its last leg if it ended outside the domain (its fate pushed to
/// `fates`), and its last leg's momentum entered in `ledger` with the leg's cell either way.
fn finish(
    j: usize,
    passage: &cells::Passage,
    (template, h): (Integrator, f64),
    boundary: Option<Boundary>,
    ledger: &mut impl FnMut(usize, Leg),
    fates: &mut Vec<(usize, Fate)>,
) -> Motion {
    let cell = passage.cell;
    match boundary {
        Some(boundary) if !boundary.domain.contains(passage.end.position) => {
            let span = (passage.begin, h);
            let (end, fate) =
                walls::resolve(passage.start, passage.end, passage.problem, template, span, boundary, &mut |leg| {
                    ledger(cell, leg)
                });
            fates.push((j, fate));
            end
        }
        _ => {
            ledger(cell, (&passage.start, &passage.end, h - passage.begin));
            passage.end
        }
    }
}

/// Advances the parcels of one chunk through the cells of `profile` (`cells.rs`), each by its own
/// copy of `template`, and takes those that end outside the domain through the walls from their
/// last leg, pushing their fates; adds the momentum each leg took from its cell's gas to
/// `buffers.taken`. Returns their internal steps, or the first failing parcel (in the chunk) and
/// its error.
fn cells_chunk(
    (old, new): (&[Motion], &mut [Motion]),
    chunk: &CellChunk,
    frozen: &Frozen,
    (profile, template): (&Profile, Integrator),
    boundary: Option<Boundary>,
    buffers: &mut ChunkBuffers,
) -> Result<u64, (usize, SolveError)> {
    let (taken, fates) = (&mut buffers.taken, &mut buffers.fates);
    taken.clear();
    taken.resize(profile.cells, [0.0; 3]);
    let mut steps = 0;
    for (j, (m, before)) in new.iter_mut().zip(old).enumerate() {
        let (p, real) = (&chunk.particles[j], chunk.real_mass(j));
        let mut ledger = |k: usize, leg: Leg| add(&mut taken[k], frozen.taken(p, real, k, leg));
        let passage =
            cells::advance(*before, p, frozen, (profile, template), (0.0, None), &mut ledger).map_err(|e| (j, e))?;
        steps += passage.steps;
        *m = finish(j, &passage, (template, frozen.h), boundary, &mut ledger, fates);
    }
    Ok(steps)
}

/// `method` over one chunk in a fluid per cell, in vector lanes, each parcel in a lane with its
/// own cell's fluid (exponential Euler's lanes all take the same steps, the adaptive methods'
/// each its own). A parcel that ends the step in another cell than it began in goes on through
/// the cells (`cells.rs`) from the lanes' end of its first leg, so that its crossing is located as
/// [`cells_chunk`] locates it. The rest as there.
fn cells_lanes_chunk(
    (old, new): (&[Motion], &mut [Motion]),
    chunk: &CellChunk,
    frozen: &Frozen,
    (profile, template): (&Profile, Integrator),
    method: LaneMethod,
    boundary: Option<Boundary>,
    buffers: &mut ChunkBuffers,
) -> Result<u64, (usize, SolveError)> {
    let ChunkBuffers { lanes, fates, taken, cells, .. } = buffers;
    taken.clear();
    taken.resize(profile.cells, [0.0; 3]);
    cells.clear();
    cells.extend(old.iter().map(|m| profile.cell_of(m.position[profile.axis])));
    let mut steps = lanes_chunk((old, new), chunk.particles, (frozen, LaneProblems::Cells(cells)), method, lanes)?;
    // The steps the lanes took with parcel j: all the same in exponential Euler's.
    let each = steps / old.len().max(1) as u64;
    let lane_steps = |j: usize| match method {
        LaneMethod::Euler(_) => each,
        LaneMethod::Rosenbrock(_) => lanes.accepted()[j],
    };
    for (j, before) in old.iter().enumerate() {
        let (m, k) = (new[j], cells[j]);
        let (p, real) = (&chunk.particles[j], chunk.real_mass(j));
        let mut ledger = |k: usize, leg: Leg| add(&mut taken[k], frozen.taken(p, real, k, leg));
        let crossed = profile.cell_of(m.position[profile.axis]) != k;
        let outside = boundary.is_some_and(|b| !b.domain.contains(m.position));
        if !(crossed || outside) {
            // The usual case: the parcel stayed in its cell, its one leg the lanes'.
            ledger(k, (before, &m, frozen.h));
            continue;
        }
        let passage = if crossed {
            // The lanes' step is the first leg's integration (to rounding): from there on the
            // one-particle path locates the crossing and integrates the rest.
            let first = Some((m, lane_steps(j)));
            let passage = cells::advance(old[j], p, frozen, (profile, template), (0.0, first), &mut ledger)
                .map_err(|e| (j, e))?;
            steps = steps - lane_steps(j) + passage.steps;
            passage
        } else {
            let problem = frozen.problem_in(p, k);
            cells::Passage { start: old[j], begin: 0.0, problem, end: m, cell: k, steps: lane_steps(j) }
        };
        new[j] = finish(j, &passage, (template, frozen.h), boundary, &mut ledger, fates);
    }
    Ok(steps)
}

/// `template` over one chunk in a fluid interpolated between the cell centres (`"linear"`):
/// each parcel under the fluid it sees at the step's start, the change of the fluid velocity along
/// its path frozen over the step ([`FluidField::problem`]); in vector lanes, each lane with its
/// own parcel's fluid, where `method` says so, else parcel by parcel. The fluid seen varies
/// continuously, so no crossing is located. The momentum each leg takes goes to the cells the
/// parcel saw at the step's start, by the weights it saw them with. Those that end outside the
/// domain go through the walls, as in [`cells_chunk`].
fn linear_chunk(
    (old, new): (&[Motion], &mut [Motion]),
    chunk: &CellChunk,
    frozen: &Frozen,
    (profile, template): (&Profile, Integrator),
    method: Option<LaneMethod>,
    boundary: Option<Boundary>,
    buffers: &mut ChunkBuffers,
) -> Result<u64, (usize, SolveError)> {
    let ChunkBuffers { lanes, fates, taken, problems, .. } = buffers;
    taken.clear();
    taken.resize(profile.cells, [0.0; 3]);
    let sphere = |p: &[f64; 2]| Particle { radius: p[0], density: p[1] };
    problems.clear();
    problems.extend(old.iter().zip(chunk.particles).map(|(m, p)| frozen.field.problem(&sphere(p), m, frozen.forces)));
    let steps = match method {
        Some(method) => {
            lanes_chunk((old, new), chunk.particles, (frozen, LaneProblems::Given(problems)), method, lanes)?
        }
        None => {
            let mut steps = 0;
            for (j, (m, before)) in new.iter_mut().zip(old).enumerate() {
                let (after, stats) = before.advanced(&problems[j], template, frozen.h).map_err(|e| (j, e))?;
                *m = after;
                steps += stats.accepted;
            }
            steps
        }
    };
    for (j, before) in old.iter().enumerate() {
        let (p, real) = (&chunk.particles[j], chunk.real_mass(j));
        let (fluid, ..) = frozen.field.seen(&before.position, None);
        let shares = frozen.field.shares(&before.position);
        let mut ledger = |leg: Leg| {
            let momentum = frozen.taken_in(p, real, &fluid, leg);
            for (k, share) in shares.clone() {
                add(&mut taken[k], momentum.map(|c| share * c));
            }
        };
        match boundary {
            Some(boundary) if !boundary.domain.contains(new[j].position) => {
                let (end, fate) =
                    walls::resolve(*before, new[j], problems[j], template, (0.0, frozen.h), boundary, &mut ledger);
                new[j] = end;
                fates.push((j, fate));
            }
            _ => ledger((before, &new[j], frozen.h)),
        }
    }
    Ok(steps)
}

/// `b` added to `a`, component by component.
pub(super) fn add(a: &mut [f64; 3], b: [f64; 3]) {
    for (x, y) in a.iter_mut().zip(b) {
        *x += y;
    }
}

/// A method the vector lanes run.
#[derive(Clone, Copy, Debug)]
enum LaneMethod {
    /// Exponential Euler at this internal step ([`batch::exponential_euler`]).
    Euler(Option<f64>),
    /// An error-controlled exponential Rosenbrock method, each parcel with its own steps
    /// ([`batch::exponential_rosenbrock_in`]).
    Rosenbrock(ExponentialRosenbrock),
}

/// Which problem each lane of [`lanes_chunk`] has.
#[derive(Clone, Copy)]
enum LaneProblems<'c> {
    /// A uniform fluid: parcel i in lane i, all under the one fluid.
    Uniform,
    /// A fluid per cell: the cell of each parcel, whose fluid its lane takes.
    Cells(&'c [usize]),
    /// Each parcel's own (parcel i in lane i).
    Given(&'c [Problem]),
}

/// `method` over one chunk across the parcels in vector lanes, each lane's problem from
/// `problems`: the same steps as [`scalar_chunk`], to 1e-13 of the terms each result is summed
/// from (exponential Euler: 1e-14).
fn lanes_chunk(
    (old, new): (&[Motion], &mut [Motion]),
    particles: &[[f64; 2]],
    (frozen, problems): (&Frozen, LaneProblems),
    method: LaneMethod,
    buffers: &mut batch::Buffers,
) -> Result<u64, (usize, SolveError)> {
    let n = old.len();
    let mut coefficients = [[0.0; CHUNK]; 6];
    let mut position = [[0.0; CHUNK]; 3];
    let mut velocity = [[0.0; CHUNK]; 3];
    let mut next_step = [0.0; CHUNK];
    // A fluid that varies: each lane its own parcel's fluid. (Only then: a uniform fluid's chunk
    // does not clear these 12 KiB every step.)
    let mut fluids = if let LaneProblems::Uniform = problems { None } else { Some([[0.0; CHUNK]; 6]) };
    for i in 0..n {
        let (m, p) = (&old[i], &particles[i]);
        let problem = match problems {
            LaneProblems::Given(given) => given[i],
            LaneProblems::Cells(cells) => frozen.problem_in(p, cells[i]),
            LaneProblems::Uniform => frozen.problem_in(p, 0),
        };
        coefficients[0][i] = problem.drag.stokes_coefficient;
        coefficients[1][i] = problem.drag.reynolds_per_speed;
        coefficients[2][i] = problem.drag.inverse_mass;
        for c in 0..3 {
            coefficients[3 + c][i] = problem.forcing[c];
            if let Some(fluids) = &mut fluids {
                (fluids[c][i], fluids[3 + c][i]) = (problem.fluid_velocity[c], problem.fluid_acceleration[c]);
            }
            position[c][i] = m.position[c];
            velocity[c][i] = m.velocity[c];
        }
        next_step[i] = m.next_step;
    }
    let [stokes, reynolds, inverse_mass, fx, fy, fz] = &coefficients;
    let [px, py, pz] = &mut position;
    let [vx, vy, vz] = &mut velocity;
    let fluid = if let Some([ux, uy, uz, ax, ay, az]) = &fluids {
        BatchFluid::PerParticle {
            velocity: [&ux[..n], &uy[..n], &uz[..n]],
            acceleration: [&ax[..n], &ay[..n], &az[..n]],
        }
    } else {
        let (fluid, a_f) = frozen.field.in_cell(0);
        BatchFluid::Uniform { velocity: fluid.velocity.into(), acceleration: a_f.into() }
    };
    let problem = BatchProblem {
        law: frozen.forces.drag,
        stokes_coefficient: &stokes[..n],
        reynolds_per_speed: &reynolds[..n],
        inverse_mass: &inverse_mass[..n],
        forcing: [&fx[..n], &fy[..n], &fz[..n]],
        fluid,
    };
    let state = BatchState {
        position: [&mut px[..n], &mut py[..n], &mut pz[..n]],
        velocity: [&mut vx[..n], &mut vy[..n], &mut vz[..n]],
    };
    let steps = match method {
        LaneMethod::Euler(step) => {
            batch::exponential_euler_in(&problem, state, frozen.h, step, buffers).map(|each| each * n as u64)
        }
        LaneMethod::Rosenbrock(method) => {
            batch::exponential_rosenbrock_in(&problem, state, &mut next_step[..n], &method, frozen.h, buffers)
        }
    }?;
    for i in 0..n {
        new[i] = Motion {
            position: [position[0][i], position[1][i], position[2][i]],
            velocity: [velocity[0][i], velocity[1][i], velocity[2][i]],
            next_step: next_step[i],
            ..old[i]
        };
    }
    Ok(steps)
}
