//! The adaptive lanes (`rosenbrock`) against the scalar exponential Rosenbrock methods, across
//! schemes, tolerances, drag laws, instruction sets, lengths and failures.

use super::tests::{
    Cloud, GRAVITY, Lcg, air, largest_difference_by, random_cloud, same_bits_or_close, sand_in_still_air, variants,
    water,
};
use super::*;
use crate::physics::effects::{Buoyancy, Gravity};
use crate::physics::{Forces, Particle as Sphere};
use crate::solver::RosenbrockScheme;

impl Cloud {
    /// Advances the cloud in place by `method` over `interval` with variant `isa`, each particle
    /// remembering its next step in `next_step`.
    fn advance_adaptive(
        &mut self,
        isa: Isa,
        method: &ExponentialRosenbrock,
        next_step: &mut [f64],
        interval: f64,
    ) -> Result<u64, (usize, SolveError)> {
        let problem = self.clone();
        let [x, y, z] = &mut self.position;
        let [u, v, w] = &mut self.velocity;
        let batch =
            BatchState { position: [x, y, z].map(Vec::as_mut_slice), velocity: [u, v, w].map(Vec::as_mut_slice) };
        let buffers = &mut Buffers::default();
        exponential_rosenbrock_on(isa, &problem.batch_problem(), batch, next_step, method, interval, buffers)
    }
}

/// The methods the lanes run: exprb43 at a loose and exprb54s4 at a tight tolerance, and the
/// default's switch point.
fn methods() -> [ExponentialRosenbrock; 4] {
    [
        ExponentialRosenbrock::new(RosenbrockScheme::Exprb43, 1e-3),
        ExponentialRosenbrock::new(RosenbrockScheme::Exprb43, 1e-6),
        ExponentialRosenbrock::new(RosenbrockScheme::Exprb54s4, 1e-8),
        ExponentialRosenbrock::new(RosenbrockScheme::Exprb54s4, 1e-11),
    ]
}

/// The scalar method's end state of particle `i` from `state`, with its memory in `next`.
fn scalar_end(
    cloud: &Cloud,
    method: &ExponentialRosenbrock,
    next: &mut f64,
    i: usize,
    state: &State,
    interval: f64,
) -> (State, u64) {
    let mut scalar = *method;
    scalar.next_step = (*next > 0.0).then_some(*next);
    let (end, stats) = scalar.advance(&cloud.problem(i), state, interval).expect("the scalar integrates");
    *next = scalar.next_step.unwrap_or(0.0);
    (end, stats.accepted)
}

/// The largest scaled difference (see `largest_difference`) between the lanes and the scalar
/// method over every method of [`methods`], each cloud of `clouds` stepped over 1 to 60
/// intervals of 10 ms; asserts that both take the same number of steps in all, to 1e-4.
fn largest_difference_over_methods(
    rng: &mut Lcg,
    clouds: &mut dyn FnMut(&mut Lcg) -> (String, Cloud),
) -> (f64, String) {
    let interval = 1e-2;
    let (mut summary, mut worst) = (Vec::new(), 0.0f64);
    let (mut steps_batch, mut steps_scalar) = (0u64, 0u64);
    for method in methods() {
        let intervals = 1 + (rng.uniform() * 60.0) as usize;
        let (name, cloud) = clouds(rng);
        let mut next_batch = vec![0.0; cloud.len()];
        let mut next_scalar = vec![0.0; cloud.len()];
        let batch = |b: &mut Cloud| {
            let steps = b.advance_adaptive(detected(), &method, &mut next_batch, interval);
            steps_batch += steps.expect("the lanes integrate");
        };
        let scalar = |i: usize, state: &State| {
            let (end, steps) = scalar_end(&cloud, &method, &mut next_scalar[i], i, state, interval);
            steps_scalar += steps;
            end
        };
        let d = largest_difference_by(&cloud, intervals, batch, scalar);
        summary.push(format!(
            "{name}, {:?} at {:e}, {intervals} intervals: scaled {:.2e} ({}), strict {:.2e} ({})",
            method.scheme, method.tolerance, d.scaled, d.scaled_at, d.strict, d.strict_at
        ));
        worst = worst.max(d.scaled);
    }
    summary.push(format!("internal steps: lanes {steps_batch}, scalar {steps_scalar}"));
    let summary = summary.join("\n");
    // Step sizes that differ by rounding take the same steps, but where an attempt's error is
    // within rounding of the tolerance and the two decide it differently (seen: once in 9·10⁴).
    let apart = steps_batch.abs_diff(steps_scalar) as f64;
    assert!(apart <= 1e-4 * steps_scalar as f64, "{summary}");
    (worst, summary)
}

#[test]
fn every_particle_follows_the_scalar_method_to_1e_13() {
    let mut rng = Lcg(0x5eed_cafe_f00d_0002);
    let a_f = Vec3::new(0.5, -1.0, 0.25);
    // The capped law has a test of its own, below.
    for law in [DragLaw::SchillerNaumann, DragLaw::Stokes] {
        for (fluid, slip) in [(air(), 20.0), (water(), 2.0)] {
            let mut clouds = |rng: &mut Lcg| {
                (format!("{law:?} in ρ = {} kg/m³", fluid.density), random_cloud(rng, law, &fluid, a_f, 40, slip))
            };
            let (worst, summary) = largest_difference_over_methods(&mut rng, &mut clouds);
            println!("{summary}");
            assert!(worst <= 1e-13, "largest scaled difference {worst:e}:\n{summary}");
        }
    }
}

#[test]
fn the_capped_law_follows_the_scalar_method_to_1e_13_on_either_side_of_its_jump() {
    // The capped law's drag jumps at Re = 1000 (Cd from Schiller–Naumann's 0.438 to 0.424), and
    // a trajectory through the jump depends on where the steps fall around it: the scalar
    // method against itself, from a start one ulp away, differs by 5e-10 there (seen while
    // writing this test). So the particles here stay on one side: fine particles below Re = 40
    // and millimetre sand settling in air above Re = 1300, its terminal slip at Re ≈ 1600.
    let mut rng = Lcg(0x5eed_cafe_f00d_0003);
    let law = DragLaw::SchillerNaumannCapped;
    let fluid = air();
    let forces = Forces { drag: law, gravity: Some(Gravity(GRAVITY)), buoyancy: Some(Buoyancy), ..Forces::DRAG_ONLY };
    let mut clouds = |rng: &mut Lcg| {
        let mut cloud = Cloud::new(law, fluid.velocity, Vec3::zeros());
        for j in 0..40 {
            let (sphere, slip) = if j % 2 == 0 {
                let fine = Sphere { radius: rng.log_between(1e-6, 5e-5), density: rng.log_between(500.0, 8000.0) };
                (fine, rng.vector(3.0))
            } else {
                let sand = Sphere { radius: rng.between(1e-3, 2e-3), density: 2650.0 };
                (sand, Vec3::new(rng.between(-1.0, 1.0), rng.between(-1.0, 1.0), -rng.between(11.0, 20.0)))
            };
            let problem = Problem::new(&sphere, &fluid, &forces, Vec3::zeros());
            cloud.push(&problem, &State { position: rng.vector(1.0), velocity: fluid.velocity + slip });
        }
        ("capped, on either side of the jump".to_string(), cloud)
    };
    let (worst, summary) = largest_difference_over_methods(&mut rng, &mut clouds);
    println!("{summary}");
    assert!(worst <= 1e-13, "largest scaled difference {worst:e}:\n{summary}");
}

#[test]
fn every_variant_gives_the_same_bits() {
    let (vector, other): (Vec<Isa>, Vec<Isa>) = variants().into_iter().partition(|&isa| has_vector_variant(isa));
    let mut rng = Lcg(43);
    for law in DragLaw::ALL {
        for method in methods() {
            // Two full groups and a part of one, through the queue.
            let cloud = random_cloud(&mut rng, law, &air(), Vec3::new(0.5, -1.0, 0.25), 21, 20.0);
            let run = |isa: Isa| {
                let (mut c, mut next) = (cloud.clone(), vec![0.0; cloud.len()]);
                for _ in 0..5 {
                    c.advance_adaptive(isa, &method, &mut next, 1e-2).unwrap();
                }
                (c.bits(), next.iter().map(|x| x.to_bits()).collect::<Vec<_>>())
            };
            let Some((&first, rest)) = vector.split_first() else {
                panic!("no variant of the adaptive lanes runs on this machine");
            };
            let reference = run(first);
            for &isa in rest {
                assert!(run(isa) == reference, "{} differs from {} ({law:?}, {method:?})", isa.name(), first.name());
            }
            // A variant without lanes (the x86-64 baseline) runs the scalar method, particle by
            // particle, to the bit.
            for &isa in &other {
                let mut want = cloud.clone();
                let mut want_next = vec![0.0; cloud.len()];
                for _ in 0..5 {
                    for (i, next) in want_next.iter_mut().enumerate() {
                        let (end, _) = scalar_end(&cloud, &method, next, i, &want.state(i), 1e-2);
                        want.set_state(i, &end);
                    }
                }
                let got = run(isa);
                let want = (want.bits(), want_next.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
                assert!(got == want, "{} differs from the scalar method ({law:?}, {method:?})", isa.name());
            }
        }
    }
}

#[test]
fn a_particle_gets_the_same_bits_in_any_lane_of_any_batch_and_a_small_batch_the_scalar_ones() {
    let mut rng = Lcg(8);
    let method = ExponentialRosenbrock::new(RosenbrockScheme::Exprb54s4, 1e-9);
    for n in [1, 7, 15, 16, 17, 31, 32, 33, 100] {
        let cloud = random_cloud(&mut rng, DragLaw::SchillerNaumann, &water(), Vec3::new(0.0, 0.1, -0.2), n, 1.0);
        let mut batch = cloud.clone();
        let mut next = vec![0.0; n];
        batch.advance_adaptive(detected(), &method, &mut next, 1e-2).unwrap();
        for (i, next) in next.iter().enumerate() {
            let (want, want_next) = if n < rosenbrock::FEWEST {
                // Too few for the lanes: the scalar method's bits.
                let mut scalar_next = 0.0;
                let (end, _) = scalar_end(&cloud, &method, &mut scalar_next, i, &cloud.state(i), 1e-2);
                (end, scalar_next)
            } else {
                // In lane 0 of a batch of its own, beside copies of particle 0.
                let mut other =
                    Cloud::new(cloud.law, Vec3::from(cloud.fluid_velocity), Vec3::from(cloud.fluid_acceleration));
                other.push(&cloud.problem(i), &cloud.state(i));
                for _ in 1..rosenbrock::FEWEST {
                    other.push(&cloud.problem(0), &cloud.state(0));
                }
                let mut other_next = vec![0.0; rosenbrock::FEWEST];
                other.advance_adaptive(detected(), &method, &mut other_next, 1e-2).unwrap();
                (other.state(0), other_next[0])
            };
            assert_eq!(want, batch.state(i), "n = {n}, particle {i}");
            assert_eq!(want_next.to_bits(), next.to_bits(), "n = {n}, particle {i}");
        }
    }
    let mut empty = Cloud::new(DragLaw::Stokes, Vec3::zeros(), Vec3::zeros());
    assert_eq!(empty.advance_adaptive(detected(), &method, &mut [], 1.0), Ok(0));
}

#[test]
fn a_slip_outside_the_fast_path_of_the_norm_gets_the_scalar_result_bit_for_bit() {
    for law in DragLaw::ALL {
        let (problem, no_forcing) = sand_in_still_air(law);
        let cases = [
            (problem, Vec3::new(1.0, -2.0, 0.5), false),
            (no_forcing, Vec3::new(1e-300, 0.0, 0.0), true),
            (no_forcing, Vec3::new(3e-150, -4e-150, 1e-151), true),
            (problem, Vec3::new(0.5, 0.5e-120, -0.25), false),
            (no_forcing, Vec3::zeros(), false),
        ];
        for method in methods() {
            // Three times over, so that the batch fills the lanes.
            let cases: Vec<_> = cases.iter().cycle().take(3 * cases.len()).collect();
            assert!(cases.len() >= rosenbrock::FEWEST);
            let mut cloud = Cloud::new(law, Vec3::zeros(), Vec3::zeros());
            for (p, v, _) in &cases {
                cloud.push(p, &State { position: Vec3::new(1.0, 2.0, 3.0), velocity: *v });
            }
            let start = cloud.clone();
            let mut next = vec![0.0; cases.len()];
            cloud.advance_adaptive(detected(), &method, &mut next, 1e-2).unwrap();
            for (i, &&(p, v, handed_over)) in cases.iter().enumerate() {
                let (p, v) = (&p, &v);
                let mut scalar = method;
                let (want, _) = scalar.advance(p, &start.state(i), 1e-2).unwrap();
                same_bits_or_close(
                    &cloud.state(i),
                    &want,
                    handed_over,
                    1e-13,
                    &format!("{law:?}, {method:?}, slip {v:?}"),
                );
                if handed_over {
                    assert_eq!(next[i], scalar.next_step.unwrap_or(0.0), "{law:?}, slip {v:?}");
                }
            }
        }
    }
}

#[test]
fn an_error_names_the_first_failing_particle_and_changes_no_state() {
    let mut rng = Lcg(98);
    for law in DragLaw::ALL {
        let method = ExponentialRosenbrock::new(RosenbrockScheme::Exprb54s4, 1e-9);
        let mut cloud = random_cloud(&mut rng, law, &air(), Vec3::new(0.5, -1.0, 0.25), 21, 5.0);
        cloud.forcing[1][13] = f64::NAN;
        cloud.forcing[0][17] = f64::INFINITY;
        let mut next: Vec<f64> = (0..21).map(|i| if i % 2 == 0 { 1e-4 } else { 0.0 }).collect();
        let (start, start_next) = (cloud.clone(), next.clone());
        let mut scalar = method;
        scalar.next_step = Some(next[13]).filter(|&h| h > 0.0);
        let want = scalar.advance(&cloud.problem(13), &cloud.state(13), 1e-2).unwrap_err();
        assert_eq!(cloud.advance_adaptive(detected(), &method, &mut next, 1e-2), Err((13, want)), "{law:?}");
        assert_eq!(cloud.bits(), start.bits(), "{law:?}: the state changed");
        assert_eq!(next, start_next, "{law:?}: the next steps changed");
    }
}

#[test]
fn intervals_the_lanes_do_not_take_are_the_scalar_methods() {
    let mut rng = Lcg(5);
    let method = ExponentialRosenbrock::new(RosenbrockScheme::Exprb43, 1e-6);
    for interval in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let cloud = random_cloud(&mut rng, DragLaw::SchillerNaumann, &air(), Vec3::zeros(), 20, 1.0);
        let mut batch = cloud.clone();
        let mut next = vec![0.0; 20];
        let got = batch.advance_adaptive(detected(), &method, &mut next, interval);
        let mut scalar = method;
        let want = scalar.advance(&cloud.problem(0), &cloud.state(0), interval);
        match want {
            Ok(_) => assert!(got.is_ok(), "{interval}: {got:?}"),
            Err(e) => assert_eq!(got, Err((0, e)), "{interval}"),
        }
    }
}
