//! Parcels fed into the cloud during a step, each at its own time.
//!
//! The feed's mass is carried from step to step (`pending`): over a step of `h` at a mass flow
//! ṁ it grows by ṁ·h, and every time it reaches one parcel's mass a parcel is injected, at the
//! time inside the step at which it did: τ_j = (j·m − pending_0)/ṁ. So the injected mass plus
//! what is pending (less than one parcel) plus what was refused is ∫ṁ dt, and no parcel is
//! lumped at a communication point: results converge with the communication step as the
//! method does. Each injected parcel is integrated from its τ to the step's end with a fresh
//! integrator, under the fluid velocity it has at τ; it may meet the walls in the rest of the
//! step like any other.
//!
//! A step first integrates the parcels it will inject into its scratch, on the pool (so that a
//! failing integration changes nothing), then, once the cloud's own parcels have moved and left,
//! puts them in time order into the slots those left and then into the free ones
//! (`Cloud::refill`); what does not fit is refused and counted.

use serde::{Deserialize, Serialize};

use crate::physics::{Particle, Vec3};
use crate::scene::sampling::stream;
use crate::scene::{CloudDomain, Face, InjectionPlace, InjectionScene, InjectionVelocity, VectorSpec};
use crate::solver::{Integrator, SolveError};

use super::walls::{self, Fate};
use super::{Boundary, FluidField, Frozen, Leg, Motion, cells, scalar, vector};

/// The injection as the instance's values set it now.
#[derive(Clone, Copy, Debug)]
pub struct Feed<'a> {
    /// The scene's injection.
    pub scene: &'a InjectionScene,
    /// `inlet.mass_flow` \[kg/s\] (≥ 0).
    pub mass_flow: f64,
    /// The real mass of one injected parcel \[kg\]: `inlet.parcel_mass`, or `inlet.mass_flow`
    /// over `inlet.parcels_per_second`.
    pub parcel_mass: f64,
    /// The radius parameters (one value, or a distribution's two).
    pub radius: [f64; 2],
    /// The density parameters.
    pub density: [f64; 2],
    /// `inlet.position.*`, for one injection point.
    pub position: Option<[f64; 3]>,
    /// `inlet.velocity.*`, for one velocity.
    pub velocity: Option<[f64; 3]>,
    /// `inlet.slip.*`, for a velocity relative to the fluid's.
    pub slip: Option<[f64; 3]>,
}

/// What the feed has brought so far: part of the cloud's state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Fed {
    /// Mass of the real particles injected \[kg\].
    pub injected_mass: f64,
    /// Mass the feed brought while no slot was free \[kg\].
    pub refused_mass: f64,
    /// Mass fed but not injected yet: less than one parcel's \[kg\].
    pub pending: f64,
    /// Parcels fed so far (injected or refused): the index of the next one's draws.
    pub fed: u64,
    /// Parcels refused in the last step.
    pub refused_last: u64,
}

/// A parcel the step injects, integrated to the step's end and through the walls, but not in
/// the cloud yet.
#[derive(Clone, Debug)]
pub(super) struct Newcomer {
    /// Its time in the step \[s\].
    pub time: f64,
    /// Radius and density.
    pub particle: [f64; 2],
    /// Its real particles, relative to the cloud's parcel size.
    pub weight: f64,
    /// Its motion at the step's end, or where it left or stopped.
    pub end: Motion,
    /// What the walls did with it.
    pub fate: Fate,
    /// The internal steps it took.
    pub steps: u64,
    /// In a fluid per cell: the momentum it took from the gas of each cell it went through,
    /// (cell, momentum \[kg·m/s\]) by leg (empty in a uniform fluid).
    pub taken: Vec<(usize, [f64; 3])>,
}

/// The parcels a step of `h` injects: how many, their mass, and when.
#[derive(Clone, Copy, Debug)]
pub(super) struct Schedule {
    /// Parcels fed in the step.
    pub count: u64,
    /// The real mass of each \[kg\].
    pub parcel_mass: f64,
    /// The pending mass at the step's start \[kg\].
    pending: f64,
    /// The feed's mass flow \[kg/s\].
    mass_flow: f64,
    /// The step \[s\].
    h: f64,
}

impl Schedule {
    /// The schedule of `feed` over a step of `h`, from `fed`'s pending mass.
    pub fn of(feed: &Feed, fed: &Fed, h: f64) -> Schedule {
        let total = fed.pending + feed.mass_flow * h;
        let count = if feed.mass_flow > 0.0 && feed.parcel_mass > 0.0 {
            // Far beyond any cloud's capacity already: what cannot be injected is refused.
            (total / feed.parcel_mass).floor().min(1e15) as u64
        } else {
            0
        };
        Schedule { count, parcel_mass: feed.parcel_mass, pending: fed.pending, mass_flow: feed.mass_flow, h }
    }

    /// The time in the step at which parcel `j` (from 0) of the step is fed.
    pub fn time(&self, j: u64) -> f64 {
        (((j + 1) as f64 * self.parcel_mass - self.pending) / self.mass_flow).clamp(0.0, self.h)
    }

    /// The pending mass at the step's end.
    pub fn pending_after(&self) -> f64 {
        (self.pending + self.mass_flow * self.h - self.count as f64 * self.parcel_mass).max(0.0)
    }
}

impl Feed<'_> {
    /// Parcel number `n` of the feed (from 0) as it appears at `time` in a step that began with
    /// `field` (a fluid-relative velocity is taken from the fluid where it appears), in
    /// `domain`; its weight is for a cloud of `parcel_size`.
    pub(super) fn draw(
        &self,
        n: u64,
        time: f64,
        field: &FluidField,
        domain: Option<&CloudDomain>,
        parcel_size: f64,
    ) -> (Motion, [f64; 2], f64) {
        let scene = self.scene;
        let seed = scene.seed;
        let i = n as usize;
        let radius = scalar(&scene.radius, self.radius, seed, stream::INLET_RADIUS, i);
        let density = scalar(&scene.density, self.density, seed, stream::INLET_DENSITY, i);
        // The cloud's own draws of a vector form, on the injection's streams.
        let position = match &scene.place {
            InjectionPlace::Vector(spec) => vector(spec, self.position, seed, stream::INLET_POSITION, i),
            InjectionPlace::Face(face) => {
                let domain = domain.expect("injection on a face has a domain (the scene checks)");
                let over = VectorSpec::Box { min: domain.min, max: domain.max };
                on_face(domain, *face, vector(&over, None, seed, stream::INLET_POSITION, i))
            }
        };
        let velocity = match &scene.velocity {
            InjectionVelocity::Vector(spec) => vector(spec, self.velocity, seed, stream::INLET_VELOCITY, i),
            InjectionVelocity::FluidRelative(_) => {
                let slip = Vec3::from(self.slip.expect("the slip is a parameter"));
                // The gas at the inlet point at `time`: it changes there at ∂u/∂t, the rate a
                // point at rest sees.
                let (fluid, _, at_rest) = field.seen(&position, Some(&[0.0; 3]));
                (fluid.velocity + at_rest * time + slip).into()
            }
        };
        let mass = Particle { radius, density }.mass();
        let motion = Motion { position, velocity, next_step: 0.0, carried: [f64::NAN; 3] };
        (motion, [radius, density], self.parcel_mass / (parcel_size * mass))
    }
}

/// `x` moved onto `face`'s plane.
fn on_face(domain: &CloudDomain, face: Face, mut x: [f64; 3]) -> [f64; 3] {
    x[face.axis()] = domain.wall(face);
    x
}

/// Parcel `number` of `feed`, fed at `time` in the step `frozen` describes: drawn, integrated
/// from `time` to the step's end with a fresh copy of `template` under the fluid velocity of its
/// time, and taken through the walls of `boundary` if it ends outside. A pure function of its
/// arguments, so that a step's newcomers arrive on the pool.
pub(super) fn arrive(
    feed: &Feed,
    number: u64,
    time: f64,
    frozen: &Frozen,
    template: Integrator,
    boundary: Option<Boundary>,
    parcel_size: f64,
) -> Result<Newcomer, SolveError> {
    let domain = boundary.map(|b| b.domain);
    let (start, particle, weight) = feed.draw(number, time, &frozen.field, domain, parcel_size);
    // In a fluid per cell, through the cells, each leg's momentum kept by cell; the walls then
    // take it from its last leg.
    let mut taken = Vec::new();
    let real = feed.parcel_mass;
    let mut ledger = |k: usize, leg: Leg| taken.push((k, frozen.taken(&particle, real, k, leg)));
    if frozen.field.is_linear() {
        return arrive_interpolated((start, particle, weight), feed.parcel_mass, time, frozen, template, boundary);
    }
    let (mut end, steps, problem, (leg_start, leg_begin, cell)) = match frozen.field {
        FluidField::Cells { profile, .. } => {
            let p = cells::advance(start, &particle, frozen, (profile, template), (time, None), &mut ledger)?;
            (p.end, p.steps, p.problem, (p.start, p.begin, Some(p.cell)))
        }
        FluidField::Uniform { .. } => {
            let problem = frozen.problem(&particle).later(time);
            let (end, stats) = start.advanced(&problem, template, frozen.h - time)?;
            (end, stats.accepted, problem, (start, time, None))
        }
    };
    let mut fate = Fate::Inside;
    let mut last_leg = |leg: Leg| {
        if let Some(k) = cell {
            ledger(k, leg);
        }
    };
    match boundary {
        Some(b) if !b.domain.contains(end.position) => {
            let span = (leg_begin, frozen.h);
            (end, fate) = walls::resolve(leg_start, end, problem, template, span, b, &mut last_leg);
        }
        _ => last_leg((&leg_start, &end, frozen.h - leg_begin)),
    }
    Ok(Newcomer { time, particle, weight, end, fate, steps, taken })
}

/// [`arrive`] of the parcel drawn as `(start, particle, weight)`, of `real` kilograms of
/// particles, in a fluid interpolated between the cell centres: under the fluid it sees where it
/// appears (the fluid velocity there at its time `time`, changing along its path as it sees it
/// there over the rest of the step), its momentum shared between the cells it sees there by
/// their weights.
fn arrive_interpolated(
    (start, particle, weight): (Motion, [f64; 2], f64),
    real: f64,
    time: f64,
    frozen: &Frozen,
    template: Integrator,
    boundary: Option<Boundary>,
) -> Result<Newcomer, SolveError> {
    let sphere = Particle { radius: particle[0], density: particle[1] };
    let mut problem = frozen.field.problem(&sphere, &start, frozen.forces);
    // Up to `time` the gas at the inlet point changed at ∂u/∂t (the rate a point at rest sees).
    let (.., at_rest) = frozen.field.seen(&start.position, Some(&[0.0; 3]));
    problem.fluid_velocity += at_rest * time;
    let (mut end, stats) = start.advanced(&problem, template, frozen.h - time)?;
    let (fluid, ..) = frozen.field.seen(&start.position, None);
    let shares = frozen.field.shares(&start.position);
    let mut taken = Vec::new();
    let mut ledger = |leg: Leg| {
        let momentum = frozen.taken_in(&particle, real, &fluid, leg);
        taken.extend(shares.clone().map(|(k, share)| (k, momentum.map(|c| share * c))));
    };
    let mut fate = Fate::Inside;
    match boundary {
        Some(b) if !b.domain.contains(end.position) => {
            (end, fate) = walls::resolve(start, end, problem, template, (time, frozen.h), b, &mut ledger);
        }
        _ => ledger((&start, &end, frozen.h - time)),
    }
    Ok(Newcomer { time, particle, weight, end, fate, steps: stats.accepted, taken })
}
