//! A cloud in a fluid given per cell along one axis (`[fluid.profile]`): what fluid a parcel
//! sees, and its step through the cells.
//!
//! A parcel sees the fluid of the cell it is in. Where it crosses a face between two cells the
//! fluid it sees jumps, so its step is integrated cell by cell: the crossing is located on the
//! parcel's own integration (`crossing.rs`, the same location the walls use), the parcel is put
//! on the face with its motion there, and it goes on in the next cell, with its integrator's
//! step size but not velocity Verlet's carried acceleration (which belongs to the old cell's
//! fluid). An error-controlled method therefore never takes a step across the jump, and the
//! parcel's path has the method's own accuracy on both sides of it.
//!
//! A parcel can be held at a face: the gas below carries it up, the gas above lets it fall. It
//! then crosses back and forth ever faster (the ODE's right-hand side is discontinuous there, and
//! its solution slides along the face, as Filippov's). Once it has crossed back through the same
//! face [`HELD_AFTER`] times in a row within a step, it stays on the face for the rest of the step,
//! its velocity across the face 0, moved along it by the gas of the cell it is in.

use crate::physics::{Fluid, Forces, Linearised, Particle, Vec3};
use crate::scene::{CloudDomain, Interpolation, Profile, WallLaw};
use crate::solver::{Integrator, Problem, SolveError};

use super::{Frozen, Leg, Motion, crossing};

/// At most this many crossings of cell faces per parcel and step: a fast parcel in fine cells
/// crosses hundreds in a step; beyond this many it finishes the step in the cell it is in.
pub const MAX_CROSSINGS: usize = 4096;

/// A parcel that crosses back through the face it crossed last this many times in a row, in one
/// step, is held at that face (see the module's comment).
pub const HELD_AFTER: usize = 2;

/// The fluid a cloud's parcels see over a step.
#[derive(Clone, Copy, Debug)]
pub enum FluidField<'a> {
    /// One fluid everywhere, its velocity changing at `a_f` \[m/s²\].
    Uniform {
        /// The fluid at the step's start.
        fluid: &'a Fluid,
        /// Its acceleration over the step.
        a_f: Vec3,
    },
    /// One fluid per cell of `profile`, each with its own acceleration.
    Cells {
        /// The cells.
        profile: &'a Profile,
        /// Each cell's fluid at the step's start.
        fluids: &'a [Fluid],
        /// Each cell's fluid acceleration over the step \[m/s²\].
        a_f: &'a [Vec3],
    },
}

impl<'a> FluidField<'a> {
    /// The cell (from 0) that holds `position` (0 in a uniform fluid).
    pub fn cell(&self, position: &[f64; 3]) -> usize {
        match self {
            FluidField::Uniform { .. } => 0,
            FluidField::Cells { profile, .. } => profile.cell_of(position[profile.axis]),
        }
    }

    /// The fluid of cell `k` and its acceleration.
    pub fn in_cell(&self, k: usize) -> (&'a Fluid, Vec3) {
        match *self {
            FluidField::Uniform { fluid, a_f } => (fluid, a_f),
            FluidField::Cells { fluids, a_f, .. } => (&fluids[k], a_f[k]),
        }
    }

    /// The cells a parcel at `position` sees and their weights ([`Profile::shares`]): cell 0
    /// alone in a uniform fluid. A second share of weight 0 stands for none.
    pub fn shares(&self, position: &[f64; 3]) -> impl Iterator<Item = (usize, f64)> + Clone {
        kept(self.share_pair(position))
    }

    /// [`FluidField::shares`] before the share of weight 0 is dropped.
    fn share_pair(&self, position: &[f64; 3]) -> [(usize, f64); 2] {
        match self {
            FluidField::Uniform { .. } => [(0, 1.0), (0, 0.0)],
            FluidField::Cells { profile, .. } => profile.shares(position[profile.axis]),
        }
    }

    /// What the outputs take of the fluid at `position`: [`FluidField::cell`],
    /// [`FluidField::at`] and [`FluidField::shares`] there, with one cell lookup for all three
    /// where a parcel sees its cell's fluid (each a few comparisons and a conversion, and the
    /// outputs look at every parcel each doStep).
    pub fn around(&self, position: &[f64; 3]) -> (usize, (Fluid, Vec3), impl Iterator<Item = (usize, f64)> + Clone) {
        let (k, fluid, shares) = match *self {
            FluidField::Cells { profile, fluids, a_f } if profile.interpolation == Interpolation::Cell => {
                let k = profile.cell_of(position[profile.axis]);
                // (What `at` and `shares` give there.)
                (k, (fluids[k], a_f[k]), [(k, 1.0), (k, 0.0)])
            }
            _ => (self.cell(position), self.at(position), self.share_pair(position)),
        };
        (k, fluid, kept(shares))
    }

    /// Whether a parcel sees the cells' values interpolated (`interpolation = "linear"`) rather
    /// than its own cell's.
    pub fn is_linear(&self) -> bool {
        matches!(self, FluidField::Cells { profile, .. } if profile.interpolation == Interpolation::Linear)
    }

    /// The fluid at `position` and its own acceleration Du/Dt, what the pressure gradient and
    /// added mass take (with `"linear"`, ∂u/∂t + (u·∇)u).
    pub fn at(&self, position: &[f64; 3]) -> (Fluid, Vec3) {
        let (fluid, own, _) = self.seen(position, None);
        (fluid, own)
    }

    /// The fluid a parcel at `position` moving at `velocity` sees: the fluid, its own acceleration
    /// (as [`FluidField::at`]), and how fast the fluid velocity the parcel sees changes along its
    /// path, ∂u/∂t + (v·∇)u (`velocity` `None`: the fluid's own). In a uniform fluid and with
    /// `"cell"` both are the input acceleration; with `"linear"` the fluid's values are
    /// interpolated between the two nearest cell centres ([`Profile::shares`]) and so is ∂u/∂t,
    /// and ∇u is the slope between those centres (0 beyond the end centres).
    pub fn seen(&self, position: &[f64; 3], velocity: Option<&[f64; 3]>) -> (Fluid, Vec3, Vec3) {
        let FluidField::Cells { profile, fluids, a_f } = *self else {
            let (fluid, a) = self.in_cell(0);
            return (*fluid, a, a);
        };
        if profile.interpolation == Interpolation::Cell {
            let (fluid, a) = self.in_cell(self.cell(position));
            return (*fluid, a, a);
        }
        let [(lo, _), (hi, t)] = profile.shares(position[profile.axis]);
        let (below, above) = (&fluids[lo], &fluids[hi]);
        // lo + t·(hi − lo): exactly a cell's value where the two are equal or t is 0.
        let lerp = |a: f64, b: f64| a + t * (b - a);
        let fluid = Fluid {
            velocity: below.velocity + t * (above.velocity - below.velocity),
            density: lerp(below.density, above.density),
            viscosity: lerp(below.viscosity, above.viscosity),
        };
        let a = a_f[lo] + t * (a_f[hi] - a_f[lo]);
        if lo == hi {
            return (fluid, a, a);
        }
        let slope = (above.velocity - below.velocity) * profile.width.1;
        let axis = profile.axis;
        let own = a + slope * fluid.velocity[axis];
        let along = velocity.map_or(own, |v| a + slope * v[axis]);
        (fluid, own, along)
    }

    /// The one-particle problem of a parcel of `particle` at `m`, under `forces`, in the fluid it
    /// sees there ([`FluidField::seen`]): the forces take the fluid's own acceleration, the
    /// integration the fluid velocity's change along the parcel's path.
    pub fn problem(&self, particle: &Particle, m: &Motion, forces: &Forces) -> Problem {
        let (fluid, own, along) = self.seen(&m.position, Some(&m.velocity));
        let Linearised { drag, forcing } = forces.linearise_along(particle, &fluid, own, along);
        Problem { drag, forcing, fluid_velocity: fluid.velocity, fluid_acceleration: along }
    }
}

/// The shares of `shares` but a second one of weight 0, which stands for none: a parcel of one
/// cell adds to that cell alone.
fn kept(shares: [(usize, f64); 2]) -> impl Iterator<Item = (usize, f64)> + Clone {
    shares.into_iter().enumerate().filter(|&(i, (_, w))| i == 0 || w != 0.0).map(|(_, s)| s)
}

/// A parcel's step through the cells: its last leg (from `start` at `begin` under `problem`)
/// and where it ended.
#[derive(Clone, Copy, Debug)]
pub(super) struct Passage {
    /// Where the last leg began (on a face, after a crossing).
    pub start: Motion,
    /// When it began, after the step's start \[s\].
    pub begin: f64,
    /// The last leg's problem, seen from `begin` on.
    pub problem: Problem,
    /// The motion at the step's end.
    pub end: Motion,
    /// The cell of the last leg (from 0).
    pub cell: usize,
    /// Internal steps accepted over all legs.
    pub steps: u64,
}

/// The slab of cell `k` along the profile's axis, as a box the crossing search can test
/// (unbounded across the axis: the domain's own walls are the walls' business).
fn slab(profile: &Profile, k: usize) -> CloudDomain {
    let (lo, hi) = profile.bounds(k);
    let mut min = [f64::NEG_INFINITY; 3];
    let mut max = [f64::INFINITY; 3];
    min[profile.axis] = lo;
    max[profile.axis] = hi;
    CloudDomain {
        min,
        max,
        faces: Vec::new(),
        walls: [WallLaw::Pass; 6],
        reflection: None,
        size_classes: Vec::new(),
        residence_classes: Vec::new(),
    }
}

/// Advances the parcel of radius and density `particle` from `start`, at local time `begin` of
/// the step `frozen` describes (its field per cell), to the step's end, by `template`'s method
/// with the parcel's memory, switching the fluid where it crosses a cell face. Every leg but the
/// last goes to `ledger` with its cell; the caller keeps the last as it is, or hands it to the
/// walls. `first`: where the first leg's integration (from `start` to the step's end in the
/// start's cell) ends and its accepted steps, when the caller has it already (the vector lanes
/// do), so that it is not integrated twice.
pub(super) fn advance(
    start: Motion,
    particle: &[f64; 2],
    frozen: &Frozen,
    (profile, template): (&Profile, Integrator),
    (begin, mut first): (f64, Option<(Motion, u64)>),
    ledger: &mut impl FnMut(usize, Leg),
) -> Result<Passage, SolveError> {
    let (axis, h) = (profile.axis, frozen.h);
    let mut k = profile.cell_of(start.position[axis]);
    let (mut from, mut t, mut steps) = (start, begin, 0);
    let (mut crossings, mut reversals, mut last_face) = (0, 0, None);
    loop {
        // From the step's start, the problem as the uniform path builds it (no `later(0)`, which
        // would turn a fluid velocity of -0 into +0), so that one cell gives its bits.
        let problem = if t > 0.0 { frozen.problem_in(particle, k).later(t) } else { frozen.problem_in(particle, k) };
        let rest = h - t;
        let (end, accepted) = match first.take() {
            Some(done) => done,
            None => from.advanced(&problem, template, rest).map(|(end, stats)| (end, stats.accepted))?,
        };
        steps += accepted;
        let (lo, hi) = profile.bounds(k);
        let x = end.position[axis];
        let passage = Passage { start: from, begin: t, problem, end, cell: k, steps };
        if rest <= 0.0 || (lo <= x && x < hi) || crossings == MAX_CROSSINGS {
            return Ok(passage);
        }
        let cell = slab(profile, k);
        // A trial integration that fails: the parcel ends the step in this cell's fluid.
        let Some(c) = crossing::locate(&from, &end, &problem, template, rest, &cell) else { return Ok(passage) };
        ledger(k, (&from, &c.motion, c.time));
        let mut at = c.motion;
        at.position[axis] = cell.wall(c.face);
        at.carried = [f64::NAN; 3];
        // The step size the leg's integration to the step's end had come to, not the last trial's
        // of the search (the bracket's width): the next leg starts at a step of its own scale.
        at.next_step = end.next_step;
        // Faces are numbered by the cell above them.
        let face = if c.face.is_high() { k + 1 } else { k };
        reversals = if last_face == Some(face) { reversals + 1 } else { 0 };
        last_face = Some(face);
        (from, t, crossings) = (at, t + c.time, crossings + 1);
        k = if c.face.is_high() { k + 1 } else { k - 1 };
        if reversals >= HELD_AFTER {
            return held(from, particle, frozen, (k, template), t, &mut steps);
        }
    }
}

/// The rest of the step of a parcel held at the face it is on (`at`, at local time `t`, in cell
/// `k`): it stays on the face, its velocity across it 0, and moves along the face as the gas of
/// cell `k` moves it (integrated there; the motion across the face that integration gives is
/// dropped). The passage's last leg is this one, so the momentum the gas gives it (its weight
/// less buoyancy, across the face) goes to cell `k`.
fn held(
    at: Motion,
    particle: &[f64; 2],
    frozen: &Frozen,
    (k, template): (usize, Integrator),
    t: f64,
    steps: &mut u64,
) -> Result<Passage, SolveError> {
    let FluidField::Cells { profile, .. } = frozen.field else { unreachable!("a parcel is held at a cell face") };
    let axis = profile.axis;
    let problem = frozen.problem_in(particle, k).later(t);
    let (mut end, stats) = at.advanced(&problem, template, frozen.h - t)?;
    *steps += stats.accepted;
    end.position[axis] = at.position[axis];
    end.velocity[axis] = 0.0;
    end.carried = [f64::NAN; 3];
    Ok(Passage { start: at, begin: t, problem, end, cell: k, steps: *steps })
}
