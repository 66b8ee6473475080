//! The cloud outputs: what every parcel puts on the fluid, and the sums over the cloud, taken
//! over fixed chunks in a fixed order so that no bit depends on the number of threads.

use rayon::ThreadPool;
use rayon::prelude::*;

use crate::physics::{Fluid, Forces, Particle, Vec3};
use crate::solver::Problem;

use super::{CHUNK, Cloud, FluidField, Motion};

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
    /// Σ parcel_size·weight·k·(1 + α) \[kg/s\].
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
        // dv/dt as `problem.acceleration(&v, 0.0)` gives it, with the drag evaluated once (one
        // `powf` a parcel, not two) where its slip v − u(0) is `w` to the bit: it differs only
        // in the sign of a zero (u + a·0 turns a fluid velocity of −0 into +0).
        let at_start = v - problem.fluid_velocity_at(0.0);
        let acceleration = if at_start.iter().zip(w.iter()).all(|(a, b)| a.to_bits() == b.to_bits()) {
            problem.forcing - e.rate(problem.drag.inverse_mass) * w + problem.fluid_acceleration
        } else {
            problem.acceleration(&v, 0.0)
        };
        Coupling {
            drag,
            reynolds: e.reynolds,
            coupled: forces.coupled(particle, fluid, a_f, drag, acceleration),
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
    /// The cloud outputs now, in `field` (each parcel in the fluid where it is) under `forces`;
    /// summed on `pool` if there is one (the caller asks for one where [`Cloud::is_parallel`]).
    pub fn aggregates(&self, field: &FluidField, forces: &Forces, pool: Option<&ThreadPool>) -> Aggregates {
        self.sums(field, 0, forces, pool).0
    }

    /// The cloud outputs now, as [`Cloud::aggregates`], and those of each of `cells` cells of
    /// `field` (none for 0), each parcel counted in the cell it is in: one pass over the parcels.
    pub fn sums(
        &self,
        field: &FluidField,
        cells: usize,
        forces: &Forces,
        pool: Option<&ThreadPool>,
    ) -> (Aggregates, CellSums) {
        let active = self.active;
        let n = self.parcel_size;
        // Each parcel's terms times its weight: 1 for the parcels drawn at the start, so that
        // their sums keep their bits (x·1 = x).
        type Chunk<'c> = ((&'c [Motion], &'c [[f64; 2]]), &'c [f64]);
        let sums = |((motion, particles), weights): Chunk| {
            let (mut s, mut by_cell) = (Sums::default(), CellSums::zeros(cells));
            for ((m, p), &w) in motion.iter().zip(particles).zip(weights) {
                let particle = Particle { radius: p[0], density: p[1] };
                let v = Vec3::from(m.velocity);
                let (k, (fluid, a_f), shares) = field.around(&m.position);
                let c = Coupling::of(&particle, v, &fluid, forces, a_f);
                let mass = w * particle.mass();
                s.mass += mass;
                s.moment += mass * Vec3::from(m.position);
                s.momentum += mass * v;
                s.rate += mass * c.acceleration;
                s.max_reynolds = s.max_reynolds.max(c.reynolds);
                s.coupled += w * c.coupled;
                s.coefficient += w * c.coefficient;
                if cells > 0 {
                    // A parcel is in one cell; its force on the gas goes to the cells it sees,
                    // by the weights it sees them with.
                    by_cell.count[k] += 1.0;
                    by_cell.holdup[k] += n * mass;
                    for (j, share) in shares {
                        by_cell.force_coefficient[j] += share * (n * w * c.coefficient);
                        for (f, coupled) in by_cell.force_on_fluid[j].iter_mut().zip(c.coupled.iter()) {
                            *f -= share * (n * w * coupled);
                        }
                    }
                }
            }
            (s, by_cell)
        };
        let (motion, particles, weights) = (&self.motion[..active], &self.particles[..active], &self.weight[..active]);
        let partial: Vec<(Sums, CellSums)> = match pool {
            Some(pool) => pool.install(|| {
                motion
                    .par_chunks(CHUNK)
                    .zip(particles.par_chunks(CHUNK))
                    .zip(weights.par_chunks(CHUNK))
                    .map(sums)
                    .collect()
            }),
            _ => motion.chunks(CHUNK).zip(particles.chunks(CHUNK)).zip(weights.chunks(CHUNK)).map(sums).collect(),
        };
        // Combined in chunk order, whatever thread computed each chunk.
        let (mut total, mut by_cell) = (Sums::default(), CellSums::zeros(cells));
        for (s, cell_sums) in partial {
            by_cell.add(&cell_sums);
            total.mass += s.mass;
            total.moment += s.moment;
            total.momentum += s.momentum;
            total.rate += s.rate;
            total.max_reynolds = total.max_reynolds.max(s.max_reynolds);
            total.coupled += s.coupled;
            total.coefficient += s.coefficient;
        }
        let mean = |sum: Vec3| if total.mass > 0.0 { (sum / total.mass).into() } else { [0.0; 3] };
        let aggregates = Aggregates {
            mass: n * total.mass,
            mean_position: mean(total.moment),
            mean_velocity: mean(total.momentum),
            mean_acceleration: mean(total.rate),
            max_reynolds: total.max_reynolds,
            force_on_fluid: (-n * total.coupled).into(),
            force_coefficient: n * total.coefficient,
        };
        (aggregates, by_cell)
    }
}

/// The cloud outputs per cell of a fluid profile, each indexed by the cell (from 0).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CellSums {
    /// Parcels in each cell.
    pub count: Vec<f64>,
    /// Mass of the real particles in each cell \[kg\].
    pub holdup: Vec<f64>,
    /// The force of each cell's parcels on its fluid \[N\].
    pub force_on_fluid: Vec<[f64; 3]>,
    /// Σ parcel_size·weight·k·(1 + α) over each cell's parcels \[kg/s\].
    pub force_coefficient: Vec<f64>,
}

impl CellSums {
    fn zeros(cells: usize) -> CellSums {
        CellSums {
            count: vec![0.0; cells],
            holdup: vec![0.0; cells],
            force_on_fluid: vec![[0.0; 3]; cells],
            force_coefficient: vec![0.0; cells],
        }
    }

    fn add(&mut self, other: &CellSums) {
        for k in 0..self.count.len() {
            self.count[k] += other.count[k];
            self.holdup[k] += other.holdup[k];
            self.force_coefficient[k] += other.force_coefficient[k];
            for c in 0..3 {
                self.force_on_fluid[k][c] += other.force_on_fluid[k][c];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::DragLaw;
    use crate::physics::effects::{AddedMass, Buoyancy, Gravity, PressureGradient};

    #[test]
    fn a_parcels_acceleration_is_its_problems_to_the_bit_with_the_drag_evaluated_once() {
        // Every law, with and without the effects that take the fluid's acceleration, in a fluid
        // that accelerates; fluid velocities with a component of −0 (where u + a·0 is +0) and
        // of +0, parcels at rest and moving.
        let sphere = Particle { radius: 40e-6, density: 2650.0 };
        let gravity = Some(Gravity(Vec3::new(0.0, 0.0, -9.80665)));
        for law in DragLaw::ALL {
            let plain = Forces { drag: law, gravity, buoyancy: Some(Buoyancy), ..Forces::DRAG_ONLY };
            let with_fluid =
                Forces { pressure_gradient: Some(PressureGradient), added_mass: Some(AddedMass(0.5)), ..plain };
            for forces in [plain, with_fluid] {
                for u in [Vec3::new(-0.0, 0.3, 0.0), Vec3::new(0.2, -0.0, -1.5)] {
                    let fluid = Fluid { velocity: u, density: 1.2, viscosity: 1.8e-5 };
                    for a_f in [Vec3::zeros(), Vec3::new(0.5, -2.0, 3.0)] {
                        for v in [Vec3::new(-0.0, 0.0, 0.0), Vec3::new(0.0, -0.0, 0.1), Vec3::new(1.0, 0.3, -2.0)] {
                            let got = Coupling::of(&sphere, v, &fluid, &forces, a_f).acceleration;
                            let want = Problem::new(&sphere, &fluid, &forces, a_f).acceleration(&v, 0.0);
                            let bits = |x: Vec3| x.map(f64::to_bits);
                            assert_eq!(
                                bits(got),
                                bits(want),
                                "{law:?}, {forces:?}, u = {u:?}, a_f = {a_f:?}, v = {v:?}"
                            );
                        }
                    }
                }
            }
        }
    }
}
