//! The kernel against the scalar method, across instruction sets, lengths and failures.

use super::kernel::phi_1_2;
use super::*;
use crate::physics::effects::{Buoyancy, Gravity};
use crate::physics::{Fluid, Forces, Particle as Sphere};
use crate::solver::phi::{SERIES_LIMIT, phi_1_to_5};

/// A small deterministic generator (PCG-style LCG, top bits), so the tests need no crate
/// and draw the same particles on every run.
pub(super) struct Lcg(pub(super) u64);

impl Lcg {
    pub(super) fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    pub(super) fn between(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    pub(super) fn log_between(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
    }
    pub(super) fn vector(&mut self, scale: f64) -> Vec3 {
        Vec3::new(self.between(-scale, scale), self.between(-scale, scale), self.between(-scale, scale))
    }
}

/// A cloud in structure-of-arrays form, with its scalar problems.
#[derive(Clone)]
pub(super) struct Cloud {
    pub(super) law: DragLaw,
    pub(super) stokes_coefficient: Vec<f64>,
    pub(super) reynolds_per_speed: Vec<f64>,
    pub(super) inverse_mass: Vec<f64>,
    pub(super) forcing: [Vec<f64>; 3],
    pub(super) fluid_velocity: [f64; 3],
    pub(super) fluid_acceleration: [f64; 3],
    /// Each particle's own fluid velocity and acceleration (x, y, z of each), in place of the
    /// shared ones: [`BatchFluid::PerParticle`].
    pub(super) own_fluid: Option<[Vec<f64>; 6]>,
    pub(super) position: [Vec<f64>; 3],
    pub(super) velocity: [Vec<f64>; 3],
}

impl Cloud {
    pub(super) fn new(law: DragLaw, fluid_velocity: Vec3, fluid_acceleration: Vec3) -> Self {
        Cloud {
            law,
            stokes_coefficient: vec![],
            reynolds_per_speed: vec![],
            inverse_mass: vec![],
            forcing: Default::default(),
            fluid_velocity: fluid_velocity.into(),
            fluid_acceleration: fluid_acceleration.into(),
            own_fluid: None,
            position: Default::default(),
            velocity: Default::default(),
        }
    }

    pub(super) fn push(&mut self, problem: &Problem, state: &State) {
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

    /// The cloud with a fluid of its own for each particle: the shared velocity and acceleration
    /// plus random ones up to `scale` m/s and `scale` m/s² per component (`scale` 0: the shared
    /// ones, given per particle).
    pub(super) fn with_own_fluids(mut self, rng: &mut Lcg, scale: f64) -> Self {
        let mut own: [Vec<f64>; 6] = Default::default();
        for _ in 0..self.len() {
            let (du, da) = (rng.vector(scale), rng.vector(scale));
            for k in 0..3 {
                own[k].push(self.fluid_velocity[k] + du[k]);
                own[3 + k].push(self.fluid_acceleration[k] + da[k]);
            }
        }
        self.own_fluid = Some(own);
        self
    }

    pub(super) fn len(&self) -> usize {
        self.inverse_mass.len()
    }

    pub(super) fn problem(&self, i: usize) -> Problem {
        scalar_problem(&self.batch_problem(), i)
    }

    pub(super) fn state(&self, i: usize) -> State {
        State {
            position: Vec3::new(self.position[0][i], self.position[1][i], self.position[2][i]),
            velocity: Vec3::new(self.velocity[0][i], self.velocity[1][i], self.velocity[2][i]),
        }
    }

    /// Sets particle `i`'s state.
    pub(super) fn set_state(&mut self, i: usize, state: &State) {
        for k in 0..3 {
            self.position[k][i] = state.position[k];
            self.velocity[k][i] = state.velocity[k];
        }
    }

    pub(super) fn batch_problem(&self) -> BatchProblem<'_> {
        BatchProblem {
            law: self.law,
            stokes_coefficient: &self.stokes_coefficient,
            reynolds_per_speed: &self.reynolds_per_speed,
            inverse_mass: &self.inverse_mass,
            forcing: [&self.forcing[0], &self.forcing[1], &self.forcing[2]],
            fluid: match &self.own_fluid {
                None => BatchFluid::Uniform { velocity: self.fluid_velocity, acceleration: self.fluid_acceleration },
                Some([ux, uy, uz, ax, ay, az]) => {
                    BatchFluid::PerParticle { velocity: [ux, uy, uz], acceleration: [ax, ay, az] }
                }
            },
        }
    }

    /// Advances the cloud in place with variant `isa`.
    fn advance(&mut self, isa: Isa, interval: f64, step: Option<f64>) -> Result<u64, (usize, SolveError)> {
        let problem = self.clone();
        let [x, y, z] = &mut self.position;
        let [u, v, w] = &mut self.velocity;
        let batch =
            BatchState { position: [x, y, z].map(Vec::as_mut_slice), velocity: [u, v, w].map(Vec::as_mut_slice) };
        exponential_euler_on(isa, &problem.batch_problem(), batch, interval, step, &mut Buffers::default())
    }

    /// Every value of the state, to compare bit for bit.
    pub(super) fn bits(&self) -> Vec<u64> {
        self.position.iter().chain(&self.velocity).flatten().map(|x| x.to_bits()).collect()
    }
}

pub(super) const GRAVITY: Vec3 = Vec3::new(0.0, 0.0, -9.80665);

pub(super) fn air() -> Fluid {
    Fluid { velocity: Vec3::new(0.3, -0.2, 0.4), density: 1.2, viscosity: 1.8e-5 }
}

pub(super) fn water() -> Fluid {
    Fluid { velocity: Vec3::new(0.05, 0.02, -0.03), density: 998.0, viscosity: 1e-3 }
}

/// `n` random particles in `fluid` (radius log-uniform 0.1 µm to 2 mm, density log-uniform
/// 1 to 8000 kg/m³, so sand, droplets and bubbles), under drag, gravity and buoyancy in a
/// fluid that accelerates at `a_f`, with random positions and slips up to `slip` m/s.
pub(super) fn random_cloud(rng: &mut Lcg, law: DragLaw, fluid: &Fluid, a_f: Vec3, n: usize, slip: f64) -> Cloud {
    let forces = Forces { drag: law, gravity: Some(Gravity(GRAVITY)), buoyancy: Some(Buoyancy), ..Forces::DRAG_ONLY };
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
pub(super) fn relative(a: f64, b: f64) -> f64 {
    if a == b { 0.0 } else { (a - b).abs() / a.abs().max(b.abs()) }
}

/// The variants this machine runs.
///
/// A variant this machine lacks is skipped, and said so on the test's output (`cargo test --
/// --nocapture` shows it), so that a run on an older machine does not pass for one that checked
/// every variant.
pub(super) fn variants() -> Vec<Isa> {
    let mut all = vec![Isa::Baseline];
    #[cfg(target_arch = "x86_64")]
    all.extend([Isa::Avx2, Isa::Avx512]);
    let (available, missing): (Vec<Isa>, Vec<Isa>) = all.into_iter().partition(|isa| isa.available());
    for isa in missing {
        println!("skipped: this machine has no {} (that variant of the kernel is not checked here)", isa.name());
    }
    available
}

/// The largest difference between the batch kernel and the scalar method.
#[derive(Default)]
pub(super) struct Difference {
    /// |a − b|/max(|a|, |b|) per component.
    pub(super) strict: f64,
    /// |a − b| relative to the scale of the sum that gives the component (see
    /// [`largest_difference`]).
    pub(super) scaled: f64,
    /// Where each was seen.
    pub(super) strict_at: String,
    pub(super) scaled_at: String,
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
    let steps = std::cell::Cell::new(0);
    let batch = |batch: &mut Cloud| steps.set(batch.advance(detected(), interval, step).expect("the batch integrates"));
    let scalar = |i: usize, state: &State| {
        let mut method = FixedStep::new(Scheme::ExponentialEuler, step);
        let (end, stats) = method.advance(&cloud.problem(i), state, interval).expect("the scalar integrates");
        assert_eq!(stats.accepted, steps.get());
        end
    };
    largest_difference_by(cloud, intervals, batch, scalar)
}

/// [`largest_difference`] of the batch advanced by `batch` and each particle `i` by
/// `scalar(i, state)`, once per interval.
pub(super) fn largest_difference_by(
    cloud: &Cloud,
    intervals: usize,
    mut batch_advance: impl FnMut(&mut Cloud),
    mut scalar_advance: impl FnMut(usize, &State) -> State,
) -> Difference {
    let mut batch = cloud.clone();
    let mut scalar: Vec<State> = (0..cloud.len()).map(|i| cloud.state(i)).collect();
    let mut reach: Vec<Vec3> = scalar.iter().map(|s| s.position.abs()).collect();
    let mut worst = Difference::default();
    for k in 0..intervals {
        batch_advance(&mut batch);
        for (i, state) in scalar.iter_mut().enumerate() {
            let end = scalar_advance(i, state);
            let fluid = cloud.problem(i).fluid_velocity;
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
fn with_a_fluid_per_particle_every_particle_follows_the_scalar_method_in_its_own_fluid_to_1e_14() {
    // Each particle's fluid differs from the others' by up to 5 m/s and 5 m/s² per component (a
    // profile's cells, or the gas each parcel sees between their centres).
    let mut rng = Lcg(0x5eed_cafe_f00d_0002);
    let a_f = Vec3::new(0.5, -1.0, 0.25);
    let mut worst = (0.0f64, String::new());
    for law in DragLaw::ALL {
        for (fluid, slip) in [(air(), 20.0), (water(), 2.0)] {
            for step in [None, Some(1.3e-3)] {
                let cloud = random_cloud(&mut rng, law, &fluid, a_f, 40, slip).with_own_fluids(&mut rng, 5.0);
                let d = largest_difference(&cloud, 50, 1e-2, step);
                if d.scaled > worst.0 {
                    worst = (d.scaled, format!("{law:?}, ρ = {}, step {step:?}: {}", fluid.density, d.scaled_at));
                }
            }
        }
    }
    println!("largest scaled difference {:.2e} ({})", worst.0, worst.1);
    assert!(worst.0 <= 1e-14, "largest scaled difference {:e}: {}", worst.0, worst.1);
}

#[test]
fn a_fluid_given_per_particle_gives_the_bits_of_the_same_fluid_shared_on_every_variant() {
    let mut rng = Lcg(43);
    for law in DragLaw::ALL {
        for step in [None, Some(1.3e-3)] {
            // Two full groups of 32 and a tail of 5 in a group of 8.
            let shared = random_cloud(&mut rng, law, &air(), Vec3::new(0.5, -1.0, 0.25), 69, 20.0);
            let own = shared.clone().with_own_fluids(&mut rng, 0.0);
            for isa in variants() {
                let (mut a, mut b) = (shared.clone(), own.clone());
                for _ in 0..5 {
                    a.advance(isa, 1e-2, step).unwrap();
                    b.advance(isa, 1e-2, step).unwrap();
                }
                assert_eq!(a.bits(), b.bits(), "{} ({law:?}, {step:?})", isa.name());
            }
        }
    }
}

#[test]
fn every_variant_gives_the_same_bits() {
    let available = variants();
    println!("variants on this machine: {:?}", available.iter().map(|v| v.name()).collect::<Vec<_>>());
    let mut rng = Lcg(42);
    for law in DragLaw::ALL {
        for step in [None, Some(1.3e-3)] {
            // Two full groups of 32 and a tail of 5 in a group of 8, in a shared fluid and each
            // particle in its own.
            let shared = random_cloud(&mut rng, law, &air(), Vec3::new(0.5, -1.0, 0.25), 69, 20.0);
            let own = shared.clone().with_own_fluids(&mut rng, 5.0);
            for cloud in [shared, own] {
                let fluid = if cloud.own_fluid.is_some() { "own fluids" } else { "shared fluid" };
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
                        "{} differs from the baseline ({law:?}, {step:?}, {fluid})",
                        isa.name()
                    );
                }
            }
        }
    }
}

/// The problem of a 50 µm sand grain under drag of `law`, gravity and buoyancy in still air (so
/// that a slip of 1e-300 is representable as the velocity itself), and the same without forcing:
/// the fast-path tests' particles.
pub(super) fn sand_in_still_air(law: DragLaw) -> (Problem, Problem) {
    let fluid = Fluid { velocity: Vec3::zeros(), density: 1.2, viscosity: 1.8e-5 };
    let sphere = Sphere { radius: 50e-6, density: 2650.0 };
    let forces = Forces { drag: law, gravity: Some(Gravity(GRAVITY)), buoyancy: Some(Buoyancy), ..Forces::DRAG_ONLY };
    let problem = Problem::new(&sphere, &fluid, &forces, Vec3::zeros());
    (problem, Problem { forcing: Vec3::zeros(), ..problem })
}

#[test]
fn a_slip_outside_the_fast_path_of_the_norm_gets_the_scalar_result_bit_for_bit() {
    for law in DragLaw::ALL {
        let (problem, no_forcing) = sand_in_still_air(law);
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
                let what = format!("{law:?}, {step:?}, slip {v:?}");
                same_bits_or_close(&cloud.state(i), &want, *handed_over, 1e-14, &what);
            }
        }
    }
}

/// A particle's end state `got` from the lanes against the scalar method's `want`: the same
/// bits where the lanes handed the particle over to the scalar method, else each component
/// within `bound` (relative).
pub(super) fn same_bits_or_close(got: &State, want: &State, handed_over: bool, bound: f64, what: &str) {
    if handed_over {
        let bits = |s: &State| (s.position.map(f64::to_bits), s.velocity.map(f64::to_bits));
        assert_eq!(bits(got), bits(want), "{what}: {got:?} vs {want:?}");
    } else {
        for (a, b) in got.velocity.iter().chain(&got.position).zip(want.velocity.iter().chain(&want.position)) {
            assert!(relative(*a, *b) <= bound, "{what}: {got:?} vs {want:?}");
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
    let problem = Problem::new(&Sphere { radius: 1e-5, density: 2650.0 }, &air(), &Forces::DRAG_ONLY, Vec3::zeros());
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
                assert_eq!((p1[i].to_bits(), p2[i].to_bits()), (want[0].to_bits(), want[1].to_bits()), "z = {zi:e}");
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
