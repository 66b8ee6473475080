//! A gas given per cell along the domain (`[fluid.profile]`): parcels crossing faces against
//! closed forms, one cell against the uniform fluid, the per-cell outputs against their totals,
//! and the per-cell inputs as a master sets them.

mod direct;
use direct::{METHODS, get, get_integer, instance, run, set, vector, vr};
use particle_drag_fmu::model::{Instance, Status};

/// One parcel under Stokes drag alone in a riser from z = 0 to 2 m cut into `cells` cells along
/// z, the gas of each cell `velocities` (z components) \[m/s\], thrown up from `z0` at `v0`.
fn stokes_riser(cells: usize, velocities: &str, z0: f64, v0: f64, method: &str) -> String {
    format!(
        "[model]\nname = \"Crossing\"\n[effects.drag]\nlaw = \"stokes\"\n\
         [cloud]\ncount = 1\nradius = 5e-5\ndensity = 2650.0\n\
         initial_position = [0.0, 0.0, {z0:?}]\ninitial_velocity = [0.0, 0.0, {v0:?}]\n\
         [cloud.domain]\nmin = [-0.05, -0.05, 0.0]\nmax = [0.05, 0.05, 2.0]\n\
         [fluid.profile]\naxis = \"z\"\ncells = {cells}\nvelocity = {velocities}\n\
         [solver]\nmethod = \"{method}\"\ntolerance = 1e-12\nstep = 1e-3\n"
    )
}

/// z and w of a Stokes particle of relaxation time `tau` after `t` in gas moving at `u`, from
/// z0 and v0.
fn stokes(z0: f64, v0: f64, u: f64, tau: f64, t: f64) -> (f64, f64) {
    let decay = (-t / tau).exp();
    (z0 + u * t + (v0 - u) * tau * (1.0 - decay), u + (v0 - u) * decay)
}

#[test]
fn a_parcel_crossing_into_a_faster_gas_follows_the_closed_form_on_both_sides_of_the_face() {
    // Still gas below z = 1 m, 0.5 m/s up above: thrown up at 2 m/s from 0.9 m, the grain slows
    // in the still gas, crosses the face after about 77 ms and is then carried up.
    let (r, rho_p, mu): (f64, f64, f64) = (5e-5, 2650.0, 1.8e-5);
    let tau = 2.0 * rho_p * r * r / (9.0 * mu);
    let (z0, v0, u): (f64, f64, f64) = (0.9, 2.0, 0.5);
    let t1 = -tau * (1.0 - 0.1 / (v0 * tau)).ln();
    let (_, v1) = stokes(z0, v0, 0.0, tau, t1);
    let exact = |t: f64| if t <= t1 { stokes(z0, v0, 0.0, tau, t) } else { stokes(1.0, v1, u, tau, t - t1) };
    // Exponential Euler is exact for Stokes drag in a constant gas: what is left is the crossing.
    for (method, tolerance) in [
        ("exponential_rosenbrock", 1e-9),
        ("dopri5", 1e-9),
        ("exponential_rosenbrock_43", 1e-9),
        ("exponential_euler", 1e-11),
    ] {
        let mut i = instance(&stokes_riser(2, "[[0.0, 0.0, 0.0], [0.0, 0.0, 0.5]]", z0, v0, method));
        for step in 1..=15 {
            run(&mut i, 1, 0.02);
            let t = 0.02 * step as f64;
            let (z, w) = exact(t);
            let got = (get(&mut i, "particle[1].position.z"), get(&mut i, "particle[1].velocity.z"));
            assert!((got.0 - z).abs() <= tolerance * z.abs(), "{method}, t = {t}: z = {} against {z}", got.0);
            assert!((got.1 - w).abs() <= tolerance * v0, "{method}, t = {t}: w = {} against {w}", got.1);
            assert_eq!(get_integer(&mut i, "cloud.count[1]") + get_integer(&mut i, "cloud.count[2]"), 1);
            assert_eq!(get_integer(&mut i, "cloud.count[2]"), i32::from(t > t1), "{method}, t = {t}");
        }
    }
}

#[test]
fn a_parcel_thrown_down_through_three_cells_crosses_each_face_where_its_path_reaches_it() {
    // Down through the gas of three cells (faces at 2/3 and 4/3 m), each moving differently:
    // the closed form leg by leg, each crossing found by bisection on it.
    let (r, rho_p, mu): (f64, f64, f64) = (5e-5, 2650.0, 1.8e-5);
    let tau = 2.0 * rho_p * r * r / (9.0 * mu);
    let gas = [-0.5, -1.5, -2.0];
    let faces = [2.0 / 3.0, 4.0 / 3.0];
    let (mut z, mut w, mut t) = (1.9, -4.0, 0.0);
    let mut legs = vec![];
    for (k, face) in [(2, faces[1]), (1, faces[0])] {
        let reach = |s: f64| stokes(z, w, gas[k], tau, s).0 - face;
        let (mut lo, mut hi) = (0.0, 1.0);
        assert!(reach(hi) < 0.0, "the test's grain must reach the face");
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if reach(mid) > 0.0 { lo = mid } else { hi = mid }
        }
        legs.push((t, z, w, gas[k]));
        (z, w) = (face, stokes(z, w, gas[k], tau, lo).1);
        t += lo;
    }
    legs.push((t, z, w, gas[0]));
    let exact = |s: f64| {
        let &(t0, z0, w0, u) = legs.iter().rev().find(|leg| leg.0 <= s).unwrap();
        stokes(z0, w0, u, tau, s - t0)
    };
    let velocities = format!("[[0.0, 0.0, {:?}], [0.0, 0.0, {:?}], [0.0, 0.0, {:?}]]", gas[0], gas[1], gas[2]);
    let mut i = instance(&stokes_riser(3, &velocities, 1.9, -4.0, "exponential_euler"));
    for step in 1..=40 {
        run(&mut i, 1, 0.02);
        let s = 0.02 * step as f64;
        let (z, w) = exact(s);
        let got = (get(&mut i, "particle[1].position.z"), get(&mut i, "particle[1].velocity.z"));
        assert!((got.0 - z).abs() <= 1e-11, "t = {s}: z = {} against {z}", got.0);
        assert!((got.1 - w).abs() <= 1e-10, "t = {s}: w = {} against {w}", got.1);
    }
    assert!(legs[2].0 < 0.7, "the grain reached the lowest cell within the run");
}

/// A cloud of 60 parcels in a riser with gravity and buoyancy, `fluid` its `[fluid]` table and
/// the `[fluid.profile]` after it (none: a uniform fluid).
fn cloud_riser(fluid: &str) -> String {
    format!(
        "[model]\nname = \"Cells\"\n[fluid]\nviscosity = 1.8e-5\n{fluid}\
         [cloud]\ncount = 60\nparcel_size = 1e3\nseed = 7\n\
         radius = {{ lognormal = {{ median = 40e-6, geometric_std = 1.5 }} }}\ndensity = 2650.0\n\
         initial_position = {{ box = {{ min = [-0.05, -0.05, 0.2], max = [0.05, 0.05, 1.8] }} }}\n\
         initial_velocity = [0.0, 0.0, 0.5]\n\
         [cloud.domain]\nmin = [-0.05, -0.05, 0.0]\nmax = [0.05, 0.05, 2.0]\nfaces = [\"top\", \"bottom\"]\n\
         [effects.gravity]\n[effects.buoyancy]\n"
    )
}

#[test]
fn one_cell_gives_the_uniform_fluid_bit_for_bit() {
    // With the default method and exponential Euler (their lanes take the one cell's fluid as
    // each lane's own, which gives the bits of the fluid all lanes share), and with dopri5 (the
    // one-particle integration in both).
    for method in ["exponential_rosenbrock", "exponential_euler", "dopri5"] {
        against_the_uniform_fluid(&format!("[solver]\nmethod = \"{method}\"\n"), "cells = 1\n");
    }
}

#[test]
fn linear_interpolation_between_equal_cells_gives_the_uniform_fluid_bit_for_bit() {
    // The default method and exponential Euler run in lanes in both, each lane under the fluid
    // its parcel sees when interpolated; dopri5 and velocity Verlet parcel by parcel.
    for method in ["exponential_rosenbrock", "exponential_euler", "dopri5", "velocity_verlet"] {
        against_the_uniform_fluid(
            &format!("[solver]\nmethod = \"{method}\"\n"),
            "cells = 5\ninterpolation = \"linear\"\n",
        );
    }
}

/// The cloud of `cloud_riser` in a uniform fluid and in the same fluid given per cell by the
/// `[fluid.profile]` lines `cells` (along z), with the `[solver]` table `solver`: the same bits.
fn against_the_uniform_fluid(solver: &str, cells: &str) {
    let mut uniform = instance(&cloud_riser(&format!("density = 1.2\nvelocity = [0.0, 0.0, 0.4]\n{solver}")));
    let mut one = instance(&cloud_riser(&format!(
        "density = 1.2\nvelocity = [0.0, 0.0, 0.4]\n[fluid.profile]\naxis = \"z\"\n{cells}{solver}"
    )));
    let k = if cells.starts_with("cells = 1\n") { 1 } else { 5 };
    for step in 0..40 {
        run(&mut uniform, 1, 0.02);
        run(&mut one, 1, 0.02);
        for stem in ["cloud.mean_position", "cloud.mean_velocity", "cloud.force_on_fluid", "particle[17].position"] {
            assert_eq!(
                vector(&mut uniform, stem).map(f64::to_bits),
                vector(&mut one, stem).map(f64::to_bits),
                "{solver}step {step}: {stem}"
            );
        }
        for name in ["cloud.mass", "cloud.force_coefficient", "cloud.escaped_mass", "cloud.max_reynolds"] {
            assert_eq!(get(&mut uniform, name).to_bits(), get(&mut one, name).to_bits(), "{solver}step {step}: {name}");
        }
        let holdup: f64 = (1..=k).map(|j| get(&mut one, &format!("cloud.holdup[{j}]"))).sum();
        let mass = get(&mut one, "cloud.mass");
        // One cell holds it all to the bit; five add up to it to rounding.
        let bound = if k == 1 { 0.0 } else { 1e-14 * mass };
        assert!((holdup - mass).abs() <= bound, "{solver}step {step}: holdup {holdup} of {mass}");
        let count: i32 = (1..=k).map(|j| get_integer(&mut one, &format!("cloud.count[{j}]"))).sum();
        assert_eq!(count, get_integer(&mut uniform, "cloud.count"));
    }
}

/// Σ_k of the vector output `stem[k]` over `cells` cells, and Σ_k of its components' magnitudes
/// (the scale its rounding is measured on).
fn summed_over_cells(i: &mut Instance, stem: &str, cells: usize) -> ([f64; 3], f64) {
    let (mut sum, mut scale) = ([0.0; 3], 0.0);
    for k in 1..=cells {
        let f = vector(i, &format!("{stem}[{k}]"));
        for c in 0..3 {
            sum[c] += f[c];
            scale += f[c].abs();
        }
    }
    (sum, scale)
}

/// The profile of `cloud_riser` in eight cells, the gas faster up the riser.
const EIGHT_CELLS: &str = "[fluid.profile]\naxis = \"z\"\ncells = 8\n\
    velocity = [[0.0, 0.0, 0.1], [0.0, 0.0, 0.15], [0.01, 0.0, 0.2], [0.0, 0.0, 0.3], \
                [0.0, 0.02, 0.35], [0.0, 0.0, 0.4], [0.0, 0.0, 0.5], [0.0, 0.0, 0.6]]\n\
    density = [1.25, 1.24, 1.23, 1.22, 1.21, 1.20, 1.19, 1.18]\n";

#[test]
fn each_cell_sums_the_parcels_it_holds_and_the_cells_add_up_to_the_cloud() {
    let mut i = instance(&cloud_riser(EIGHT_CELLS));
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-12 * scale;
    for step in 0..30 {
        run(&mut i, 1, 0.02);
        // Which cell each parcel still in the domain is in, from its position (those that left,
        // through the top, the bottom or a side the gas drifts them to, keep the position where
        // they left, outside it).
        let mut held = [0; 8];
        for p in 1..=60 {
            let [x, y, z] = vector(&mut i, &format!("particle[{p}].position"));
            if (-0.05..=0.05).contains(&x) && (-0.05..=0.05).contains(&y) && (0.0..=2.0).contains(&z) {
                held[((z / 0.25) as usize).min(7)] += 1;
            }
        }
        assert_eq!(held.iter().sum::<i32>(), get_integer(&mut i, "cloud.count"), "step {step}");
        let cells: Vec<i32> = (1..=8).map(|k| get_integer(&mut i, &format!("cloud.count[{k}]"))).collect();
        assert_eq!(cells, held.to_vec(), "step {step}");
        let mass = get(&mut i, "cloud.mass");
        let holdup: f64 = (1..=8).map(|k| get(&mut i, &format!("cloud.holdup[{k}]"))).sum();
        assert!(close(holdup, mass, mass), "step {step}: {holdup} against {mass}");
        let coefficient = get(&mut i, "cloud.force_coefficient");
        let by_cell: f64 = (1..=8).map(|k| get(&mut i, &format!("cloud.force_coefficient[{k}]"))).sum();
        assert!(close(by_cell, coefficient, coefficient), "step {step}");
        let force = vector(&mut i, "cloud.force_on_fluid");
        let (sum, scale) = summed_over_cells(&mut i, "cloud.force_on_fluid", 8);
        for c in 0..3 {
            assert!(close(sum[c], force[c], scale), "step {step}, {c}: {sum:?} against {force:?}");
        }
    }
    // The gas drags the cloud up in every cell it holds parcels in: the force on the gas points
    // down there.
    for k in 1..=8 {
        if get_integer(&mut i, &format!("cloud.count[{k}]")) > 0 {
            assert!(get(&mut i, &format!("cloud.force_on_fluid[{k}].z")) != 0.0, "cell {k}");
        }
    }
}

#[test]
fn a_master_sets_each_cells_fluid_and_a_bad_value_changes_nothing() {
    let mut i = instance(&cloud_riser(EIGHT_CELLS));
    assert_eq!(get(&mut i, "fluid.density[3]"), 1.23);
    assert_eq!(vector(&mut i, "fluid.velocity[5]"), [0.0, 0.02, 0.35]);
    let (d2, d3) = (vr(&i, "fluid.density[2]"), vr(&i, "fluid.density[3]"));
    let refused = i.set_real(&[d2, d3], &[1.0, 0.0]).expect_err("a density of 0 is refused");
    assert!(refused.message.contains("fluid.density[3] = 0"), "{}", refused.message);
    assert_eq!(get(&mut i, "fluid.density[2]"), 1.24, "nothing changed");
    // A derivative of one cell's velocity moves that cell's gas only over a step.
    let w6 = vr(&i, "fluid.velocity[6].z");
    assert_eq!(i.set_real_input_derivatives(&[w6], &[1], &[2.0]).unwrap(), Status::Ok);
    run(&mut i, 1, 0.05);
    assert!((get(&mut i, "fluid.velocity[6].z") - (0.4 + 2.0 * 0.05)).abs() < 1e-15);
    assert_eq!(get(&mut i, "fluid.velocity[7].z"), 0.5);
}

#[test]
fn an_fmu_state_of_a_profile_scene_replays_the_same_bits() {
    let mut i = instance(&cloud_riser(EIGHT_CELLS));
    run(&mut i, 5, 0.02);
    let w3 = vr(&i, "fluid.velocity[3].z");
    i.set_real_input_derivatives(&[w3], &[1], &[-1.5]).unwrap();
    let state = i.get_fmu_state(None).unwrap();
    let bytes = i.serialize_fmu_state(state).unwrap().to_vec();
    run(&mut i, 10, 0.02);
    let want = (vector(&mut i, "cloud.force_on_fluid[3]"), get(&mut i, "cloud.holdup[4]"));
    let mut again: Instance = direct::instance(&cloud_riser(EIGHT_CELLS));
    let restored = again.deserialize_fmu_state(&bytes, None).unwrap();
    again.set_fmu_state(restored).unwrap();
    run(&mut again, 10, 0.02);
    assert_eq!((vector(&mut again, "cloud.force_on_fluid[3]"), get(&mut again, "cloud.holdup[4]")), want);
}

#[test]
fn a_grain_held_at_a_face_stays_on_it_and_the_gas_carries_its_weight() {
    // The gas below z = 1 m carries the grain up (1.5 m/s, above its terminal velocity of about
    // 0.6 m/s), the still gas above lets it fall: the face holds it. It crosses back and forth
    // ever faster until it has crossed back through the same face HELD_AFTER times in a row;
    // then it stays on the face for the rest of the step, and the gas carries its weight.
    let text = "[model]\nname = \"Held\"\n[cloud]\ncount = 1\nradius = 5e-5\ndensity = 2650.0\n\
         initial_position = [0.0, 0.0, 0.5]\n[cloud.domain]\nmin = [-0.05, -0.05, 0.0]\nmax = [0.05, 0.05, 2.0]\n\
         [fluid.profile]\naxis = \"z\"\ncells = 2\nvelocity = [[0.0, 0.0, 1.5], [0.0, 0.0, 0.0]]\n[effects.gravity]\n";
    let mut i = instance(text);
    let weight = 2650.0 * 4.0 / 3.0 * std::f64::consts::PI * 5e-5_f64.powi(3) * 9.80665;
    // Past its arrival at the face (the first step it is held in also stops it there).
    run(&mut i, 21, 0.05);
    let mut steps = 0;
    for _ in 0..40 {
        run(&mut i, 1, 0.05);
        assert_eq!(get(&mut i, "particle[1].position.z"), 1.0);
        assert_eq!(get(&mut i, "particle[1].velocity.z"), 0.0);
        steps = steps.max(get_integer(&mut i, "solver.steps"));
        // Held, its momentum does not change: the gas carries its weight (the source on the gas
        // is its weight, downwards).
        let source: f64 = (1..=2).map(|k| get(&mut i, &format!("cloud.momentum_source[{k}].z"))).sum();
        assert!((source + weight).abs() <= 1e-12 * weight, "{source} against its weight {weight}");
    }
    println!("held at the face: at most {steps} internal steps per communication step");
}

/// 40 parcels in a tall box cut into four cells along z, each cell's gas moving and accelerating
/// differently (one density, so that each parcel's buoyancy is the same in every cell), with
/// gravity, buoyancy, the pressure gradient and added mass; by `method`, its interpolation
/// `INTERPOLATION` for the caller to replace.
fn exchanging(method: &str) -> String {
    format!(
        "[model]\nname = \"Exchange\"\n[fluid]\ndensity = 1.2\n[fluid.profile]\naxis = \"z\"\ncells = 4\n\
         interpolation = \"INTERPOLATION\"\n\
         velocity = [[0.2, 0.0, 1.5], [0.0, 0.1, 0.6], [0.0, 0.0, 0.1], [-0.1, 0.0, 0.4]]\n\
         [cloud]\ncount = 40\nparcel_size = 250.0\nseed = 11\n\
         radius = {{ uniform = {{ min = 20e-6, max = 90e-6 }} }}\ndensity = 2650.0\n\
         initial_position = {{ box = {{ min = [-0.01, -0.01, 0.3], max = [0.01, 0.01, 1.7] }} }}\n\
         initial_velocity = [0.0, 0.0, -0.3]\n\
         [cloud.domain]\nmin = [-5.0, -5.0, 0.0]\nmax = [5.0, 5.0, 2.0]\n\
         [effects.gravity]\n[effects.buoyancy]\n[effects.pressure_gradient]\n[effects.added_mass]\n\
         [solver]\nmethod = \"{method}\"\nstep = 2e-4\n"
    )
}

#[test]
fn the_momentum_source_is_what_the_parcels_gained_less_their_weight_and_buoyancy_with_every_method() {
    let g = 9.80665 * (1.0 - 1.2 / 2650.0);
    let (n, h) = (250.0, 0.01);
    // Each with the cell's values and interpolated between the cell centres.
    for (method, interpolation) in METHODS.iter().flat_map(|m| [(*m, "cell"), (*m, "linear")]) {
        let mut i = instance(&exchanging(method).replace("INTERPOLATION", interpolation));
        for (k, a) in [(1, 0.4), (2, -0.2), (3, 0.0), (4, 1.1)] {
            set(&mut i, &format!("fluid.acceleration[{k}].z"), a);
        }
        let masses: Vec<f64> = (1..=40)
            .map(|p| {
                let (r, rho) =
                    (get(&mut i, &format!("particle[{p}].radius")), get(&mut i, &format!("particle[{p}].density")));
                n * rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3)
            })
            .collect();
        let momentum = |i: &mut Instance| {
            let mut total = [0.0; 3];
            let mut scale = 0.0;
            for (p, m) in masses.iter().enumerate() {
                let v = vector(i, &format!("particle[{}].velocity", p + 1));
                for c in 0..3 {
                    total[c] += m * v[c];
                    scale += (m * v[c]).abs();
                }
            }
            (total, scale)
        };
        let weight: f64 = masses.iter().sum::<f64>() * g * h;
        let mut worst = 0.0_f64;
        let mut crossed = 0;
        for step in 0..25 {
            let cells_before: Vec<i32> = (1..=4).map(|k| get_integer(&mut i, &format!("cloud.count[{k}]"))).collect();
            let (before, scale_before) = momentum(&mut i);
            run(&mut i, 1, h);
            let (after, scale_after) = momentum(&mut i);
            let cells_after: Vec<i32> = (1..=4).map(|k| get_integer(&mut i, &format!("cloud.count[{k}]"))).collect();
            crossed += i32::from(cells_before != cells_after);
            let mut source = [0.0; 3];
            for k in 1..=4 {
                let s = vector(&mut i, &format!("cloud.momentum_source[{k}]"));
                for c in 0..3 {
                    source[c] += s[c] * h;
                }
            }
            // What the parcels gained, less the impulse of gravity and buoyancy (along -z).
            let gained = [after[0] - before[0], after[1] - before[1], after[2] - before[2] + weight];
            let scale = scale_before + scale_after + weight;
            for c in 0..3 {
                let off = (source[c] + gained[c]).abs() / scale;
                assert!(
                    off <= 1e-12,
                    "{method} ({interpolation}), step {step}, {c}: source {source:?} against {gained:?}"
                );
                worst = worst.max(off);
            }
        }
        assert_eq!(
            get_integer(&mut i, "cloud.escaped_count"),
            0,
            "{method} ({interpolation}): the test's parcels stay in the box"
        );
        assert!(crossed > 5, "{method} ({interpolation}): parcels crossed faces in {crossed} steps");
        println!(
            "{method} ({interpolation}): momentum source against the parcels' momentum within {worst:.1e} (relative)"
        );
    }
}

/// The cloud of [`exchanging`] empty at the start and fed instead: 0.02 kg/s in parcels of 1e-4 kg
/// (two in a step of 10 ms, each at its own time), appearing in a box across the four cells at
/// 0.5 m/s up and 0.1 m/s along x.
fn fed_exchanging(method: &str) -> String {
    exchanging(method).replace("count = 40\nparcel_size = 250.0\n", "count = 100\ninitial = 0\n").replace(
        "[effects.gravity]",
        "[cloud.injection]\nmass_flow = 0.02\nparcel_mass = 1e-4\n\
             position = { box = { min = [-0.01, -0.01, 0.3], max = [0.01, 0.01, 1.7] } }\n\
             velocity = [0.1, 0.0, 0.5]\nradius = { uniform = { min = 20e-6, max = 90e-6 } }\n\
             density = 2650.0\nseed = 4\n[effects.gravity]",
    )
}

#[test]
fn the_momentum_source_of_a_fed_cloud_counts_each_newcomer_from_its_feed_velocity_and_time() {
    // Σ_k source·h = −(ΔP − the momentum fed − the impulse of gravity and buoyancy) at every step:
    // P = cloud.mass × cloud.mean_velocity; the feed brings each parcel's mass m at 0.5 m/s (z) and
    // 0.1 m/s (x); the weight acts on the parcels there before the step for all of it, and on each
    // newcomer from its feed time τ_j = ((j + 1)·m − pending)/ṁ on (the schedule of the feed).
    let g = 9.80665 * (1.0 - 1.2 / 2650.0);
    let (h, m, flow, fed_velocity) = (0.01, 1e-4, 0.02, [0.1, 0.0, 0.5]);
    for (method, interpolation) in METHODS.iter().flat_map(|m| [(*m, "cell"), (*m, "linear")]) {
        let mut i = instance(&fed_exchanging(method).replace("INTERPOLATION", interpolation));
        for (k, a) in [(1, 0.4), (2, -0.2), (3, 0.0), (4, 1.1)] {
            set(&mut i, &format!("fluid.acceleration[{k}].z"), a);
        }
        let momentum = |i: &mut Instance| {
            let (mass, v) = (get(i, "cloud.mass"), vector(i, "cloud.mean_velocity"));
            (v.map(|c| mass * c), mass)
        };
        let mut worst = 0.0_f64;
        for step in 0..25 {
            let ((before, mass_before), pending) = (momentum(&mut i), get(&mut i, "inlet.pending_mass"));
            let injected_before = get(&mut i, "inlet.injected_mass");
            run(&mut i, 1, h);
            let (after, _) = momentum(&mut i);
            let fed = ((get(&mut i, "inlet.injected_mass") - injected_before) / m).round() as usize;
            assert_eq!(fed, 2, "{method} ({interpolation}), step {step}: two parcels fed in each step");
            let weight_time: f64 = (0..fed).map(|j| h - ((j + 1) as f64 * m - pending) / flow).sum();
            let weight = g * (mass_before * h + m * weight_time);
            let mut source = [0.0; 3];
            for k in 1..=4 {
                let s = vector(&mut i, &format!("cloud.momentum_source[{k}]"));
                for c in 0..3 {
                    source[c] += s[c] * h;
                }
            }
            let brought = fed_velocity.map(|v| fed as f64 * m * v);
            let gained = [
                after[0] - before[0] - brought[0],
                after[1] - before[1] - brought[1],
                after[2] - before[2] - brought[2] + weight,
            ];
            // The momenta the balance is summed from.
            let norm = |v: [f64; 3]| v.iter().map(|c| c.abs()).sum::<f64>();
            let scale = norm(before) + norm(after) + norm(brought) + weight;
            for c in 0..3 {
                let off = (source[c] + gained[c]).abs() / scale;
                assert!(
                    off <= 1e-12,
                    "{method} ({interpolation}), step {step}, {c}: source {source:?} against {gained:?}"
                );
                worst = worst.max(off);
            }
        }
        assert_eq!(
            get_integer(&mut i, "cloud.escaped_count"),
            0,
            "{method} ({interpolation}): the parcels stay in the box"
        );
        println!(
            "{method} ({interpolation}): a fed cloud's momentum source against its momentum within {worst:.1e} (relative)"
        );
    }
}

#[test]
fn each_cells_coefficient_linearises_that_cells_force_and_no_other() {
    // The parcels of cloud_riser fall through a gas moving up along z only (the slip is along z),
    // so a change du of one cell's gas velocity along z changes that cell's force on the gas by
    // -force_coefficient[k]*du and leaves the other cells' forces as they were.
    let vertical =
        EIGHT_CELLS.replace("[0.01, 0.0, 0.2]", "[0.0, 0.0, 0.2]").replace("[0.0, 0.02, 0.35]", "[0.0, 0.0, 0.35]");
    let mut i = instance(&cloud_riser(&vertical));
    run(&mut i, 10, 0.02);
    let forces =
        |i: &mut Instance| (1..=8).map(|k| get(i, &format!("cloud.force_on_fluid[{k}].z"))).collect::<Vec<_>>();
    let before = forces(&mut i);
    for k in [2, 5, 7] {
        let name = format!("fluid.velocity[{k}].z");
        let (u, du) = (get(&mut i, &name), 1e-7);
        let coefficient = get(&mut i, &format!("cloud.force_coefficient[{k}]"));
        assert!(coefficient > 0.0, "cell {k} holds parcels");
        set(&mut i, &name, u + du);
        let after = forces(&mut i);
        let slope = (after[k - 1] - before[k - 1]) / du;
        assert!((slope + coefficient).abs() <= 1e-5 * coefficient, "cell {k}: {slope} against -{coefficient}");
        for j in (1..=8).filter(|&j| j != k) {
            assert_eq!(after[j - 1], before[j - 1], "cell {j} felt cell {k}'s gas");
        }
        set(&mut i, &name, u);
    }
}

/// The parcels of the `[cloud]` table `cloud` in the riser of `EIGHT_CELLS`, 2 m wide, with
/// gravity, buoyancy and the pressure gradient (whose `fluid.acceleration[k]` inputs also give
/// each cell's gas its acceleration over the step), by `method`.
fn riser_in_cells(method: &str, cloud: &str) -> String {
    format!(
        "[model]\nname = \"Lanes\"\n[fluid]\nviscosity = 1.8e-5\n{EIGHT_CELLS}[cloud]\n{cloud}\
         [cloud.domain]\nmin = [-1.0, -1.0, 0.0]\nmax = [1.0, 1.0, 2.0]\n\
         [effects.gravity]\n[effects.buoyancy]\n[effects.pressure_gradient]\n\
         [solver]\nmethod = \"{method}\"\nstep = 1e-3\n\
         [outputs]\nparticle = [\"position\", \"velocity\"]\nsolver = [\"steps\"]\n"
    )
}

/// One parcel of radius `radius` at `at`, moving at `v0`, as a cloud's `[cloud]` table.
fn one_parcel(count: usize, radius: f64, at: [f64; 3], v0: [f64; 3]) -> String {
    format!(
        "count = {count}\nparcel_size = 1.0\nradius = {radius:?}\ndensity = 2650.0\n\
         initial_position = {at:?}\ninitial_velocity = {v0:?}\n"
    )
}

/// The scale a parcel's `stem` ("position" or "velocity") `want` is summed on: its largest
/// component, and for a velocity the fastest gas of `EIGHT_CELLS` (a parcel near its terminal
/// velocity has v = u + w, its slip nearly cancelling the gas's velocity).
fn scale(stem: &str, want: [f64; 3]) -> f64 {
    let largest = want.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    if stem == "velocity" { largest.max(0.6) } else { largest }
}

/// `got` against `want`, each component within `bound` of `scale(stem, want)`.
fn close(stem: &str, got: [f64; 3], want: [f64; 3], bound: f64) -> bool {
    got.iter().zip(&want).all(|(g, w)| (g - w).abs() <= bound * scale(stem, want))
}

#[test]
fn in_a_gas_per_cell_the_lanes_move_each_parcel_as_it_moves_alone() {
    // A cloud of one parcel runs the one-particle integration through the cells; a cloud of 3
    // or more parcels runs exponential Euler in lanes, one of 8 or more the adaptive methods'
    // lanes, each lane under its own parcel's cell's fluid. Identical parcels first, thrown up
    // through faces, then a polydisperse cloud against each of its parcels alone, in gases that
    // accelerate.
    let (at, v0) = ([0.0, 0.01, 0.45], [0.02, 0.0, 8.0]);
    for method in ["exponential_rosenbrock", "exponential_rosenbrock_43", "exponential_euler"] {
        let mut alone = instance(&riser_in_cells(method, &one_parcel(1, 40e-6, at, v0)));
        let mut many = instance(&riser_in_cells(method, &one_parcel(20, 40e-6, at, v0)));
        let mut cells_crossed = 0;
        for step in 0..30 {
            let cell = get_integer(&mut many, "cloud.count[2]");
            run(&mut alone, 1, 0.02);
            run(&mut many, 1, 0.02);
            cells_crossed += i32::from(get_integer(&mut many, "cloud.count[2]") != cell);
            for stem in ["position", "velocity"] {
                let want = vector(&mut alone, &format!("particle[1].{stem}"));
                for p in 1..=20 {
                    let got = vector(&mut many, &format!("particle[{p}].{stem}"));
                    assert!(
                        close(stem, got, want, 1e-13),
                        "{method}, step {step}, parcel {p}: {stem} {got:?} vs {want:?}"
                    );
                }
            }
            let steps = get_integer(&mut alone, "solver.steps");
            assert_eq!(get_integer(&mut many, "solver.steps"), 20 * steps, "{method}, step {step}");
            for k in 1..=8 {
                let name = format!("cloud.count[{k}]");
                assert_eq!(get_integer(&mut many, &name), 20 * get_integer(&mut alone, &name), "{method}: {name}");
            }
        }
        assert!(cells_crossed >= 1, "{method}: the parcels crossed out of cell 2");
    }
    polydisperse_lanes_against_each_parcel_alone("cell");
}

#[test]
fn with_linear_interpolation_the_lanes_move_each_parcel_as_it_moves_alone() {
    polydisperse_lanes_against_each_parcel_alone("linear");
}

/// A polydisperse cloud of 60 parcels rising through the cells of `riser_in_cells` (by
/// `interpolation`), whose gases accelerate each their own way, against each of its parcels
/// alone (a cloud of one parcel runs the one-particle integration), after every step: the lanes
/// of exponential Euler and of the default method, each lane under its own parcel's gas.
fn polydisperse_lanes_against_each_parcel_alone(interpolation: &str) {
    let riser_in_cells = |method: &str, cloud: &str| {
        riser_in_cells(method, cloud)
            .replace("cells = 8\n", &format!("cells = 8\ninterpolation = \"{interpolation}\"\n"))
    };
    let cloud = "count = 60\nparcel_size = 1e3\nseed = 7\n\
                 radius = { lognormal = { median = 40e-6, geometric_std = 1.5 } }\ndensity = 2650.0\n\
                 initial_position = { box = { min = [-0.05, -0.05, 0.6], max = [0.05, 0.05, 1.2] } }\n\
                 initial_velocity = [0.0, 0.0, 0.5]\n";
    for method in ["exponential_rosenbrock", "exponential_euler"] {
        let mut many = instance(&riser_in_cells(method, cloud));
        let mut each: Vec<Instance> = (1..=60)
            .map(|p| {
                let radius = get(&mut many, &format!("particle[{p}].radius"));
                let at = vector(&mut many, &format!("particle[{p}].position"));
                instance(&riser_in_cells(method, &one_parcel(1, radius, at, [0.0, 0.0, 0.5])))
            })
            .collect();
        // Each cell's gas accelerating its own way.
        for i in std::iter::once(&mut many).chain(each.iter_mut()) {
            for k in 1..=8 {
                set(i, &format!("fluid.acceleration[{k}].z"), 0.1 * k as f64 - 0.4);
                set(i, &format!("fluid.acceleration[{k}].x"), 0.02);
            }
        }
        let cells =
            |i: &mut Instance| (1..=8).map(|k| get_integer(i, &format!("cloud.count[{k}]"))).collect::<Vec<_>>();
        let (mut crossings, mut worst) = (0, 0.0f64);
        for step in 0..20 {
            let before = cells(&mut many);
            run(&mut many, 1, 0.02);
            crossings += i32::from(cells(&mut many) != before);
            let mut steps = 0;
            for (p, alone) in each.iter_mut().enumerate() {
                run(alone, 1, 0.02);
                steps += get_integer(alone, "solver.steps");
                for stem in ["position", "velocity"] {
                    let (got, want) = (
                        vector(&mut many, &format!("particle[{}].{stem}", p + 1)),
                        vector(alone, &format!("particle[1].{stem}")),
                    );
                    assert!(
                        close(stem, got, want, 1e-13),
                        "{method}, {interpolation}, step {step}, parcel {}: {stem} {got:?} vs {want:?}",
                        p + 1
                    );
                    worst = (0..3).fold(worst, |m, c| m.max((got[c] - want[c]).abs() / scale(stem, want)));
                }
            }
            // An adaptive step decided differently within rounding of the tolerance would change
            // the count by one; none does here.
            assert_eq!(get_integer(&mut many, "solver.steps"), steps, "{method}, {interpolation}, step {step}");
        }
        assert_eq!(
            get_integer(&mut many, "cloud.escaped_count"),
            0,
            "{method}, {interpolation}: the parcels stay in the riser"
        );
        assert!(crossings >= 5, "{method}, {interpolation}: parcels crossed faces in {crossings} steps");
        println!(
            "{method}, {interpolation}: a polydisperse cloud's lanes through the cells against each parcel alone: {worst:.1e}"
        );
    }
}

/// A Stokes grain (r = 50 µm, 2650 kg/m³, drag only) at `z0` at rest in a riser of four cells of
/// 0.5 m whose gas rises at u = 0.1 + 0.4·z at each cell's centre, interpolated linearly, by
/// `method`.
fn gradient_riser(method: &str) -> String {
    "[model]\nname = \"Gradient\"\n[fluid]\ndensity = 1.2\nviscosity = 1.8e-5\n[effects.drag]\nlaw = \"stokes\"\n\
     [cloud]\ncount = 1\nradius = 5e-5\ndensity = 2650.0\n\
     initial_position = [0.0, 0.0, 0.5]\ninitial_velocity = [0.0, 0.0, 0.0]\n\
     [cloud.domain]\nmin = [-0.05, -0.05, 0.0]\nmax = [0.05, 0.05, 2.0]\n\
     [fluid.profile]\naxis = \"z\"\ncells = 4\ninterpolation = \"linear\"\n\
     velocity = [[0.0, 0.0, 0.2], [0.0, 0.0, 0.4], [0.0, 0.0, 0.6], [0.0, 0.0, 0.8]]\n\
     [solver]\nmethod = \"METHOD\"\ntolerance = 1e-12\nstep = 1e-4\n"
        .replace("METHOD", method)
}

#[test]
fn with_linear_interpolation_a_grain_in_a_gas_gradient_converges_to_the_closed_form_at_second_order() {
    // Between the first and the last centre the gas is u(z) = 0.4·(z + 0.25) exactly, so
    // y = z + 0.25 obeys y'' = (0.4·y − y')/τ: y = A·e^(r₁t) + B·e^(r₂t), r² + r/τ − 0.4/τ = 0.
    // Over each communication step the grain sees the gas velocity at its start changing at
    // (v·∇)u from there: the gas it sees is right to O(h²) in the step, its path to O(h³), so the
    // error at a fixed time falls as h².
    let tau = 2.0 * 2650.0 * 5e-5f64.powi(2) / (9.0 * 1.8e-5);
    let disc = (1.0 / (tau * tau) + 1.6 / tau).sqrt();
    let (r1, r2) = ((-1.0 / tau + disc) / 2.0, (-1.0 / tau - disc) / 2.0);
    let (y0, v0) = (0.75, 0.0);
    let a = (v0 - r2 * y0) / (r1 - r2);
    let b = y0 - a;
    let exact =
        |t: f64| (a * (r1 * t).exp() + b * (r2 * t).exp() - 0.25, a * r1 * (r1 * t).exp() + b * r2 * (r2 * t).exp());
    for method in ["exponential_rosenbrock", "dopri5", "exponential_euler"] {
        let mut errors = Vec::new();
        for steps in [10, 20, 40, 80] {
            let mut i = instance(&gradient_riser(method));
            run(&mut i, steps, 1.0 / steps as f64);
            let (z, w) = exact(1.0);
            let got = (get(&mut i, "particle[1].position.z"), get(&mut i, "particle[1].velocity.z"));
            assert!(got.0 < 1.75, "{method}: the grain stays between the end centres");
            errors.push(((got.0 - z).abs() / z).max((got.1 - w).abs() / w));
        }
        let errors_text = errors.iter().map(|e| format!("{e:.2e}")).collect::<Vec<_>>().join(", ");
        println!("{method}: relative error at t = 1 s with 10, 20, 40, 80 steps: {errors_text}");
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!((1.8..2.4).contains(&order), "{method}: order {order:.2} ({errors_text})");
        }
        assert!(errors[3] < 2e-5, "{method}: {errors_text}");
    }
}

#[test]
fn with_linear_interpolation_each_parcels_force_goes_to_the_two_cells_it_sees_by_their_weights() {
    let linear = EIGHT_CELLS.replace("cells = 8\n", "cells = 8\ninterpolation = \"linear\"\n");
    let mut i = instance(&cloud_riser(&linear));
    for step in 0..20 {
        run(&mut i, 1, 0.02);
        let total = vector(&mut i, "cloud.force_on_fluid");
        let (sum, scale) = summed_over_cells(&mut i, "cloud.force_on_fluid", 8);
        let coefficient: f64 = (1..=8).map(|k| get(&mut i, &format!("cloud.force_coefficient[{k}]"))).sum();
        for c in 0..3 {
            assert!((sum[c] - total[c]).abs() <= 1e-12 * scale, "step {step}: {sum:?} against {total:?}");
        }
        let whole = get(&mut i, "cloud.force_coefficient");
        assert!((coefficient - whole).abs() <= 1e-12 * whole, "step {step}: {coefficient} against {whole}");
    }
    // One parcel at z = 0.6 m: between the centres of cells 2 (0.375 m) and 3 (0.625 m), 0.9 of
    // the way to cell 3's.
    let one = "count = 1\nparcel_size = 1.0\nradius = 4e-5\ndensity = 2650.0\n\
               initial_position = [0.0, 0.0, 0.6]\ninitial_velocity = [0.0, 0.0, 0.5]\n";
    let mut i = instance(
        &riser_in_cells("exponential_rosenbrock", one)
            .replace("cells = 8\n", "cells = 8\ninterpolation = \"linear\"\n"),
    );
    let total = vector(&mut i, "cloud.force_on_fluid");
    let (f2, f3) = (vector(&mut i, "cloud.force_on_fluid[2]"), vector(&mut i, "cloud.force_on_fluid[3]"));
    let t = (0.6 - 0.375) / 0.25;
    for c in 0..3 {
        assert!((f3[c] - t * total[c]).abs() <= 1e-14 * total[c].abs(), "{f3:?} against {t} of {total:?}");
        assert!((f2[c] - (1.0 - t) * total[c]).abs() <= 1e-13 * total[c].abs(), "{f2:?} against {total:?}");
    }
    assert_eq!(get_integer(&mut i, "cloud.count[3]"), 1, "the parcel is in cell 3 alone");
    assert_eq!(get(&mut i, "cloud.holdup[2]"), 0.0);
}
