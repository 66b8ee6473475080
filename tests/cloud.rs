//! Clouds: many parcels in one instance, against the one-particle model and independent sums.

use std::f64::consts::PI;
use std::sync::Arc;

use particle_drag_fmu::description::Description;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::model::{Body, Instance};
use particle_drag_fmu::scene::Scene;

mod direct;
use direct::{METHODS, Quiet, every_real, get, get_integer, instance, run, set, vector, vr};

const PHYSICS: &str = "[fluid]\nvelocity = [0.1, 0.0, 0.4]\n[effects.gravity]\n[effects.buoyancy]\n\
                       [effects.pressure_gradient]\n[effects.added_mass]\n";

fn one_particle(method: &str) -> String {
    format!(
        "[model]\nname = \"One\"\n{PHYSICS}[particle]\nradius = 4e-5\ndensity = 2500.0\n\
         initial_position = [0.0, 0.0, 1.0]\ninitial_velocity = [0.3, 0.1, 0.0]\n\
         [solver]\nmethod = \"{method}\"\nstep = 1e-3\n"
    )
}

fn identical_cloud(method: &str, count: usize) -> String {
    format!(
        "[model]\nname = \"Many\"\n{PHYSICS}[cloud]\ncount = {count}\nparcel_size = 3.0\nradius = 4e-5\n\
         density = 2500.0\ninitial_position = [0.0, 0.0, 1.0]\ninitial_velocity = [0.3, 0.1, 0.0]\n\
         [solver]\nmethod = \"{method}\"\nstep = 1e-3\n[outputs]\nparticle = [\"position\", \"velocity\", \"drag_force\"]\nsolver = [\"steps\"]\n"
    )
}

#[test]
fn a_cloud_of_identical_parcels_moves_as_the_one_particle_does() {
    // 1 and 2 parcels take the few-parcel path (no chunks, no lanes), 5 the chunks and exponential
    // Euler's lanes, 20 the adaptive lanes too (which take 8 parcels or more).
    for (method, count) in METHODS.iter().flat_map(|m| [(*m, 1), (*m, 2), (*m, 5), (*m, 20)]) {
        let mut one = instance(&one_particle(method));
        let mut many = instance(&identical_cloud(method, count));
        for i in [&mut one, &mut many] {
            // An accelerating fluid exercises the pressure-gradient and added-mass forces too.
            set(i, "fluid.acceleration.z", 0.5);
        }
        for step in 0..30 {
            run(&mut one, 1, 0.01);
            run(&mut many, 1, 0.01);
            let want = [vector(&mut one, "particle.position"), vector(&mut one, "particle.velocity")];
            for p in 1..=count {
                let got = [
                    vector(&mut many, &format!("particle[{p}].position")),
                    vector(&mut many, &format!("particle[{p}].velocity")),
                ];
                // Exponential Euler runs in vector lanes in a cloud of 3 parcels or more, the
                // exponential Rosenbrock methods in one of 8 or more: their math functions differ
                // from libm's by an ulp or so (and so, for the adaptive ones, each step size by
                // rounding); every other method, and every method below those sizes, runs the
                // one-particle kernel.
                let bound = match method {
                    "exponential_euler" if count >= 3 => Some(1e-14),
                    "exponential_rosenbrock" | "exponential_rosenbrock_43" if count >= 8 => Some(1e-13),
                    _ => None,
                };
                if let Some(bound) = bound {
                    for (g, w) in got.iter().flatten().zip(want.iter().flatten()) {
                        assert!((g - w).abs() <= bound * w.abs().max(1e-300), "{method}, step {step}: {g} vs {w}");
                    }
                } else {
                    assert_eq!(got, want, "{method}, {count} parcels, step {step}, parcel {p}");
                }
            }
            let drag = vector(&mut one, "particle.drag_force");
            let got = vector(&mut many, &format!("particle[{count}].drag_force"));
            // In the adaptive lanes, a drag component is measured against the drag's largest:
            // the force is −k·(v − u), and a component whose slip cancels (vₓ ≈ uₓ) keeps the
            // rounding of v and u.
            let largest = if count >= 8 && method.starts_with("exponential_rosenbrock") {
                drag.iter().fold(0.0f64, |m, d| m.max(d.abs()))
            } else {
                0.0
            };
            for (g, w) in got.iter().zip(&drag) {
                let scale = w.abs().max(largest).max(1e-300);
                assert!((g - w).abs() <= 1e-14 * scale, "{method}: drag {got:?} vs {drag:?}");
            }
        }
        let steps = get_integer(&mut one, "solver.steps");
        assert_eq!(get_integer(&mut many, "solver.steps"), count as i32 * steps, "{method}, {count} parcels");
    }
}

/// k(|w|) of Schiller–Naumann drag, written out from the LAMMPS documentation.
fn drag_coefficient(radius: f64, slip: f64, rho_f: f64, mu: f64) -> (f64, f64) {
    let re = rho_f * slip * 2.0 * radius / mu;
    let q = 0.15 * re.powf(0.687);
    let k = 6.0 * PI * mu * radius * (1.0 + q);
    // α = d ln k / d ln |w|.
    (k, 0.687 * q / (1.0 + q))
}

fn polydisperse(count: usize, seed: u64, extra: &str) -> String {
    format!(
        "[model]\nname = \"Poly\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = {count}\nparcel_size = 50.0\n\
         seed = {seed}\nradius = {{ lognormal = {{ median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 }} }}\n\
         density = {{ uniform = {{ min = 2000.0, max = 3000.0 }} }}\n\
         initial_position = {{ box = {{ min = [0.0, 0.0, 0.0], max = [1.0, 1.0, 1.0] }} }}\n\
         initial_velocity = [0.0, 0.0, -0.2]\n[effects.gravity]\n[effects.buoyancy]\n{extra}"
    )
}

#[test]
fn the_force_on_the_fluid_is_minus_the_sum_of_the_parcels_drag_and_its_coefficient_its_derivative() {
    let mut i = instance(&polydisperse(
        40,
        7,
        "[outputs]\nparticle = [\"velocity\"]\ncloud = [\"force_on_fluid\", \"force_coefficient\", \"mass\"]\n",
    ));
    run(&mut i, 5, 0.002);
    let (rho_f, mu) = (1.2, 1.8e-5);
    let u = 0.3;
    let mut force = [0.0; 3];
    let mut coefficient = 0.0;
    let mut mass = 0.0;
    for p in 1..=40 {
        let r = get(&mut i, &format!("particle[{p}].radius"));
        let rho_p = get(&mut i, &format!("particle[{p}].density"));
        let v = vector(&mut i, &format!("particle[{p}].velocity"));
        let w = [v[0], v[1], v[2] - u];
        let slip = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let (k, alpha) = drag_coefficient(r, slip, rho_f, mu);
        for c in 0..3 {
            // The gas feels +k·w per particle: the reaction to the drag −k·w.
            force[c] += 50.0 * k * w[c];
        }
        coefficient += 50.0 * k * (1.0 + alpha);
        mass += 50.0 * rho_p * 4.0 / 3.0 * PI * r.powi(3);
    }
    let got = vector(&mut i, "cloud.force_on_fluid");
    for c in 0..3 {
        assert!((got[c] - force[c]).abs() <= 1e-12 * force[2].abs(), "component {c}: {got:?} vs {force:?}");
    }
    let got = get(&mut i, "cloud.force_coefficient");
    assert!((got / coefficient - 1.0).abs() < 1e-12, "{got} vs {coefficient}");
    assert!((get(&mut i, "cloud.mass") / mass - 1.0).abs() < 1e-13);
    // Every slip is vertical (the parcels move along z only), so d(force_on_fluid.z)/d(u_z) is
    // minus the coefficient: a central difference of the FMU's own output, Richardson-extrapolated.
    let at = |i: &mut Instance, du: f64| {
        set(i, "fluid.velocity.z", u + du);
        get(i, "cloud.force_on_fluid.z")
    };
    let central = |i: &mut Instance, d: f64| (at(i, d) - at(i, -d)) / (2.0 * d);
    let d = 1e-4;
    let fd = (4.0 * central(&mut i, d / 2.0) - central(&mut i, d)) / 3.0;
    assert!((-fd / coefficient - 1.0).abs() < 1e-8, "finite difference {fd} vs -{coefficient}");
}

#[test]
fn no_output_bit_depends_on_the_number_of_threads() {
    let text = polydisperse(3000, 11, "[solver]\nmethod = \"dopri5\"\n");
    let outputs = |threads: i32| {
        let layout = Arc::new(Layout::build(&Scene::parse("test.toml", &text).unwrap()).unwrap());
        let guid = Description::of(&layout).guid;
        let mut i = Instance::new(layout, guid, false, Box::new(Quiet));
        let threads_vr = vr(&i, "cloud.threads");
        i.set_integer(&[threads_vr], &[threads]).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        run(&mut i, 10, 0.01);
        // The instance's own pool has the threads asked for (none for one: the calling thread).
        assert_eq!(i.worker_threads(), if threads == 1 { 0 } else { threads as usize });
        every_real(&mut i)
    };
    let one = outputs(1);
    assert_eq!(one, outputs(2));
    assert_eq!(one, outputs(3));
}

#[test]
fn the_same_seed_draws_the_same_cloud_and_another_seed_another() {
    let radii = |seed: u64| {
        let mut i = instance(&polydisperse(50, seed, ""));
        (1..=50).map(|p| get(&mut i, &format!("particle[{p}].radius"))).collect::<Vec<f64>>()
    };
    let a = radii(3);
    assert_eq!(a, radii(3));
    assert_ne!(a, radii(4));
    assert!(a.iter().all(|r| (1e-5..=1e-4).contains(r)), "{a:?}");
}

#[test]
fn fmu_states_and_reset_bring_the_whole_cloud_back_to_the_bit() {
    let mut i = instance(&polydisperse(300, 5, "[outputs]\nparticle = [\"position\"]\n"));
    run(&mut i, 3, 0.01);
    let handle = i.get_fmu_state(None).unwrap();
    let bytes = i.serialize_fmu_state(handle).unwrap().to_vec();
    run(&mut i, 7, 0.01);
    let end = vector(&mut i, "particle[123].position");
    i.set_fmu_state(handle).unwrap();
    run(&mut i, 7, 0.01);
    assert_eq!(vector(&mut i, "particle[123].position"), end);
    // Through the bytes, in another instance.
    let mut other = instance(&polydisperse(300, 5, "[outputs]\nparticle = [\"position\"]\n"));
    let restored = other.deserialize_fmu_state(&bytes, None).unwrap();
    other.set_fmu_state(restored).unwrap();
    run(&mut other, 7, 0.01);
    assert_eq!(vector(&mut other, "particle[123].position"), end);
    // Reset draws the cloud again.
    let start = {
        let mut fresh = instance(&polydisperse(300, 5, "[outputs]\nparticle = [\"position\"]\n"));
        vector(&mut fresh, "particle[123].position")
    };
    i.reset().unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    assert_eq!(vector(&mut i, "particle[123].position"), start);
}

/// The terminal slip speed of a sphere in air under gravity and buoyancy, by bisection on the
/// force balance k(w)·w = (m − ρf·V)·g written out from the LAMMPS documentation.
fn terminal_speed(radius: f64, rho_p: f64) -> f64 {
    let (rho_f, mu, g) = (1.2, 1.8e-5, 9.80665);
    let weight = (rho_p - rho_f) * 4.0 / 3.0 * PI * radius.powi(3) * g;
    let (mut lo, mut hi) = (0.0_f64, 1e3_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if drag_coefficient(radius, mid, rho_f, mu).0 * mid < weight {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn parcels_from_a_tenth_of_a_micrometre_to_two_millimetres_reach_their_terminal_velocities() {
    let radii: Vec<f64> = (0..12).map(|k| 1e-7 * (2e-3_f64 / 1e-7).powf(k as f64 / 11.0)).collect();
    let list = radii.iter().map(|r| format!("{r:e}")).collect::<Vec<_>>().join(", ");
    let text = format!(
        "[model]\nname = \"Span\"\n[cloud]\ncount = 12\nradius = [{list}]\ndensity = 2650.0\n\
         initial_velocity = [0.0, 0.0, 0.0]\n[effects.gravity]\n[effects.buoyancy]\n[solver]\ntolerance = 1e-12\n\
         [outputs]\nparticle = [\"velocity\"]\n"
    );
    let mut i = instance(&text);
    // 2 mm sand in air: τ ≈ 1.6 s; 40 s is 25 of its relaxation times.
    for _ in 0..40 {
        run(&mut i, 10, 0.1);
        for p in 1..=12 {
            assert!(vector(&mut i, &format!("particle[{p}].velocity")).iter().all(|c| c.is_finite()));
        }
    }
    for (p, r) in radii.iter().enumerate() {
        let v = vector(&mut i, &format!("particle[{}].velocity", p + 1));
        let want = terminal_speed(*r, 2650.0);
        assert!((-v[2] / want - 1.0).abs() < 1e-9, "r = {r:e}: {} vs {want}", -v[2]);
        assert_eq!([v[0], v[1]], [0.0, 0.0]);
    }
}

#[test]
fn in_a_riser_the_fines_leave_through_the_top_and_the_coarse_through_the_bottom() {
    let text = "[model]\nname = \"Cut\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = 200\nparcel_size = 10.0\n\
                seed = 9\nradius = { lognormal = { median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 } }\n\
                density = 2650.0\ninitial_position = { box = { min = [0.0, 0.0, 0.4], max = [0.0, 0.0, 0.6] } }\n\
                [cloud.domain]\nmin = [-0.1, -0.1, 0.0]\nmax = [0.1, 0.1, 1.0]\nfaces = [\"top\", \"bottom\"]\n\
                [effects.gravity]\n[effects.buoyancy]\n[outputs]\nparticle = [\"position\"]\n";
    let mut i = instance(text);
    run(&mut i, 300, 0.1);
    let mut top = 0.0;
    let mut bottom = 0.0;
    let mut escaped = 0;
    for p in 1..=200 {
        let r = get(&mut i, &format!("particle[{p}].radius"));
        let m = 10.0 * 2650.0 * 4.0 / 3.0 * PI * r.powi(3);
        let z = get(&mut i, &format!("particle[{p}].position.z"));
        let rises = terminal_speed(r, 2650.0) < 0.3;
        // A parcel whose rise or fall speed |u − v_t| is too small to cover the 0.6 m from its
        // start to the far face in 30 s (less a second for its transient) may still be inside.
        let clear = (0.3 - terminal_speed(r, 2650.0)).abs() * 29.0 > 0.6;
        if z > 1.0 {
            assert!(rises, "parcel {p} (r = {r:e}) left through the top");
            top += m;
            escaped += 1;
        } else if z < 0.0 {
            assert!(!rises, "parcel {p} (r = {r:e}) left through the bottom");
            bottom += m;
            escaped += 1;
        } else {
            assert!(!clear, "parcel {p} (r = {r:e}) is still in the riser at z = {z}");
        }
    }
    assert_eq!(get_integer(&mut i, "cloud.escaped_count"), escaped);
    assert_eq!(get_integer(&mut i, "cloud.count"), 200 - escaped);
    assert!((get(&mut i, "cloud.escaped_mass.top") / top - 1.0).abs() < 1e-12);
    assert!((get(&mut i, "cloud.escaped_mass.bottom") / bottom - 1.0).abs() < 1e-12);
    assert!(top > 0.0 && bottom > 0.0, "the cut lies inside the distribution: {top} up, {bottom} down");
    assert!(get(&mut i, "cloud.mean_residence_time") > 0.0);
}

#[test]
fn output_derivatives_of_a_cloud_match_its_motion() {
    let mut i = instance(&polydisperse(30, 2, "[outputs]\nparticle = [\"velocity\"]\n"));
    run(&mut i, 2, 0.001);
    let names = ["particle[7].velocity.z", "cloud.mean_position.z", "cloud.mean_velocity.z", "cloud.mass"];
    let vrs: Vec<u32> = names.iter().map(|n| vr(&i, n)).collect();
    let mut rates = [0.0; 4];
    i.get_real_output_derivatives(&vrs, &[1; 4], &mut rates).unwrap();
    assert_eq!(rates[1], get(&mut i, "cloud.mean_velocity.z"), "d(mean position)/dt is the mean velocity");
    assert_eq!(rates[3], 0.0, "no parcel leaves: the mass is constant");
    // The accelerations against a central difference in time, through FMU states.
    let h = 1e-6;
    let at = |i: &mut Instance, t: f64| {
        let handle = i.get_fmu_state(None).unwrap();
        run(i, 1, t);
        let v = [get(i, names[0]), get(i, names[2])];
        i.set_fmu_state(handle).unwrap();
        v
    };
    let (ahead, further) = (at(&mut i, h), at(&mut i, 2.0 * h));
    let now = [get(&mut i, names[0]), get(&mut i, names[2])];
    for (k, rate) in [rates[0], rates[2]].into_iter().enumerate() {
        // Second-order one-sided difference: (−3 f0 + 4 f1 − f2)/(2h).
        let fd = (-3.0 * now[k] + 4.0 * ahead[k] - further[k]) / (2.0 * h);
        assert!((fd - rate).abs() <= 1e-5 * rate.abs(), "{}: {rate} vs {fd}", [names[0], names[2]][k]);
    }
    let vr = vr(&i, "cloud.force_on_fluid.z");
    let err = i.get_real_output_derivatives(&[vr], &[1], &mut [0.0]).unwrap_err();
    assert!(err.message.contains("no time derivative"), "{}", err.message);
}

#[test]
fn the_cloud_is_drawn_once_when_initialization_needs_it_from_the_values_set_by_then() {
    let text = polydisperse(2000, 7, "");
    let layout = Arc::new(Layout::build(&Scene::parse("test.toml", &text).unwrap()).unwrap());
    let guid = Description::guid_of(&layout);
    let mut i = Instance::new(Arc::clone(&layout), guid.clone(), false, Box::new(Quiet));
    // Instantiation draws nothing (its cost does not grow with the cloud)...
    assert!(matches!(i.body(), Body::Unloaded));
    // ...and a state taken before initialization restores one that draws from its own values.
    set(&mut i, "cloud.radius.median", 4e-5);
    let early = i.get_fmu_state(None).unwrap();
    let early_bytes = i.serialize_fmu_state(early).unwrap().to_vec();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    assert!(matches!(i.body(), Body::Unloaded), "entering initialization draws nothing either");
    // The first read draws it, from the median set before.
    let first = get(&mut i, "particle[1].radius");
    assert!(matches!(i.body(), Body::Cloud(_)));
    let mut expected = Instance::new(Arc::clone(&layout), guid.clone(), false, Box::new(Quiet));
    set(&mut expected, "cloud.radius.median", 4e-5);
    expected.setup_experiment(None, 0.0, None).unwrap();
    expected.enter_initialization_mode().unwrap();
    expected.exit_initialization_mode().unwrap();
    assert_eq!(first.to_bits(), get(&mut expected, "particle[1].radius").to_bits());
    i.exit_initialization_mode().unwrap();
    run(&mut i, 3, 0.01);
    run(&mut expected, 3, 0.01);
    assert_eq!(vector(&mut i, "cloud.mean_position"), vector(&mut expected, "cloud.mean_position"));
    // The early state, restored in a fresh instance through its bytes, draws the same cloud.
    let mut other = Instance::new(Arc::clone(&layout), guid, false, Box::new(Quiet));
    let restored = other.deserialize_fmu_state(&early_bytes, None).unwrap();
    other.set_fmu_state(restored).unwrap();
    assert!(matches!(other.body(), Body::Unloaded));
    other.setup_experiment(None, 0.0, None).unwrap();
    other.enter_initialization_mode().unwrap();
    other.exit_initialization_mode().unwrap();
    run(&mut other, 3, 0.01);
    assert_eq!(vector(&mut other, "cloud.mean_position"), vector(&mut i, "cloud.mean_position"));
    // fmi2Reset lets the cloud go again.
    i.reset().unwrap();
    assert!(matches!(i.body(), Body::Unloaded));
}

#[test]
fn a_cloud_below_the_parallel_size_starts_no_thread() {
    let text = polydisperse(500, 3, "");
    let layout = Arc::new(Layout::build(&Scene::parse("test.toml", &text).unwrap()).unwrap());
    let guid = Description::guid_of(&layout);
    let mut i = Instance::new(layout, guid, false, Box::new(Quiet));
    let threads = vr(&i, "cloud.threads");
    i.set_integer(&[threads], &[2]).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    run(&mut i, 3, 0.01);
    assert!(get(&mut i, "cloud.mass") > 0.0);
    // 500 parcels step and sum on the calling thread: a pool would only cost its start.
    assert_eq!(i.worker_threads(), 0);
}

#[test]
fn the_outlets_mass_flows_add_up_to_what_left_and_the_cloud_keeps_the_rest() {
    // A riser as above, with steps of several sizes: every step's outflow through a face is the
    // mass that left through it in that step, so Σ flow·h is the cumulative escaped mass, and the
    // mass balance closes at every communication point.
    let text = "[model]\nname = \"Outlets\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = 200\n\
                parcel_size = 10.0\nseed = 9\n\
                radius = { lognormal = { median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 } }\n\
                density = 2650.0\ninitial_position = { box = { min = [0.0, 0.0, 0.4], max = [0.0, 0.0, 0.6] } }\n\
                [cloud.domain]\nmin = [-0.1, -0.1, 0.0]\nmax = [0.1, 0.1, 1.0]\nfaces = [\"top\", \"bottom\"]\n\
                [effects.gravity]\n[effects.buoyancy]\n\
                [outputs]\nparticle = [\"position\"]\ncloud = [\"mass\", \"escaped\", \"outlets\"]\n";
    let mut i = instance(text);
    let names: Vec<String> = i.layout().variables.iter().map(|v| v.name.clone()).collect();
    assert!(!names.iter().any(|n| n.starts_with("outlet.west")), "only the listed faces are outlets");
    let initial = get(&mut i, "cloud.mass");
    assert!(initial > 0.0);
    let faces = ["top", "bottom"];
    let flow = |i: &mut Instance, face: &str| get(i, &format!("outlet.{face}.mass_flow"));
    for face in faces {
        assert_eq!(flow(&mut i, face), 0.0, "no flow before the first step");
    }
    let mut sums = [0.0; 2];
    let mut held = None;
    let steps = [0.1, 0.05, 0.2, 0.01, 0.13];
    for k in 0..250 {
        let h = steps[k % steps.len()];
        let before: Vec<f64> = faces.iter().map(|f| get(&mut i, &format!("cloud.escaped_mass.{f}"))).collect();
        run(&mut i, 1, h);
        for (j, face) in faces.iter().enumerate() {
            let rate = flow(&mut i, face);
            assert!(rate >= 0.0);
            let left = get(&mut i, &format!("cloud.escaped_mass.{face}")) - before[j];
            assert!(
                (rate * h - left).abs() <= 1e-12 * initial,
                "{face} at step {k}: {rate} kg/s x {h} s, {left} kg left"
            );
            sums[j] += rate * h;
        }
        let (mass, escaped) = (get(&mut i, "cloud.mass"), get(&mut i, "cloud.escaped_mass"));
        assert!((mass + escaped - initial).abs() <= 1e-12 * initial, "step {k}: {mass} + {escaped} against {initial}");
        if k == 100 {
            held = Some((i.snapshot(), faces.map(|f| flow(&mut i, f))));
        }
    }
    for (j, face) in faces.iter().enumerate() {
        let escaped = get(&mut i, &format!("cloud.escaped_mass.{face}"));
        assert!(escaped > 0.0, "some mass left through the {face}");
        assert!((sums[j] - escaped).abs() <= 1e-12 * initial, "{face}: Σ flow·h {} against {escaped}", sums[j]);
    }
    // An FMU state holds the last step's flows.
    let (snapshot, flows) = held.unwrap();
    i.restore(&snapshot).unwrap();
    assert_eq!(faces.map(|f| flow(&mut i, f)), flows);
}

#[test]
fn escape_times_and_masses_do_not_depend_on_the_communication_step() {
    // Parcels released at rest in a riser, the crossings located on each parcel's integration:
    // the mean residence time and each face's mass with communication steps from 0.1 s to 1 ms.
    // (Located on the straight path between communication points, the mean residence time moved
    // by 4e-4 relative between these steps.)
    let text = "[model]\nname = \"Located\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = 40\n\
                seed = 5\nradius = { lognormal = { median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 } }\n\
                density = 2650.0\ninitial_position = { box = { min = [0.0, 0.0, 0.45], max = [0.0, 0.0, 0.55] } }\n\
                [cloud.domain]\nmin = [-0.1, -0.1, 0.0]\nmax = [0.1, 0.1, 1.0]\nfaces = [\"top\", \"bottom\"]\n\
                [effects.gravity]\n[effects.buoyancy]\n[solver]\ntolerance = 1e-12\n\
                [outputs]\ncloud = [\"escaped\"]\n";
    let end = 8.0;
    let outcome = |h: f64| {
        let mut i = instance(text);
        run(&mut i, (end / h).round() as usize, h);
        let names = ["cloud.mean_residence_time", "cloud.escaped_mass.top", "cloud.escaped_mass.bottom"];
        (names.map(|n| get(&mut i, n)), get_integer(&mut i, "cloud.escaped_count"))
    };
    let (reference, count) = outcome(1e-3);
    assert!(count >= 10 && reference[1] > 0.0 && reference[2] > 0.0, "parcels leave both ways: {reference:?}");
    for h in [0.1, 0.02] {
        let (got, n) = outcome(h);
        assert_eq!(n, count, "h = {h}");
        for (k, (g, r)) in got.iter().zip(&reference).enumerate() {
            assert!((g / r - 1.0).abs() < 1e-9, "h = {h}, output {k}: {g} against {r} at h = 1 ms");
        }
    }
}

#[test]
fn parcels_that_reach_a_deposit_wall_stop_on_it_and_the_mass_balance_closes() {
    // The riser with a floor that deposits: the coarse settle onto it, the fines leave through
    // the top outlet, and initial mass = cloud + escaped + deposited at every communication point.
    let text = "[model]\nname = \"Floor\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = 200\nparcel_size = 10.0\n\
                seed = 9\nradius = { lognormal = { median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 } }\n\
                density = 2650.0\ninitial_position = { box = { min = [0.0, 0.0, 0.4], max = [0.0, 0.0, 0.6] } }\n\
                [cloud.domain]\nmin = [-0.1, -0.1, 0.0]\nmax = [0.1, 0.1, 1.0]\nfaces = [\"top\"]\n\
                walls = { bottom = \"deposit\" }\n[effects.gravity]\n[effects.buoyancy]\n\
                [outputs]\nparticle = [\"position\", \"velocity\"]\ncloud = [\"mass\", \"escaped\", \"walls\"]\n";
    let mut i = instance(text);
    let initial = get(&mut i, "cloud.mass");
    for k in 0..300 {
        run(&mut i, 1, 0.1);
        let (mass, escaped, deposited) =
            (get(&mut i, "cloud.mass"), get(&mut i, "cloud.escaped_mass"), get(&mut i, "wall.bottom.deposited_mass"));
        assert!((mass + escaped + deposited - initial).abs() <= 1e-12 * initial, "step {k}");
    }
    let (mut on_floor, mut out_top) = (0.0, 0.0);
    for p in 1..=200 {
        let r = get(&mut i, &format!("particle[{p}].radius"));
        let m = 10.0 * 2650.0 * 4.0 / 3.0 * PI * r.powi(3);
        let z = get(&mut i, &format!("particle[{p}].position.z"));
        let falls = terminal_speed(r, 2650.0) > 0.3;
        if z <= 0.0 {
            assert!(falls, "parcel {p} (r = {r:e}) deposited though it rises");
            assert_eq!(z, 0.0, "parcel {p} stops on the floor");
            assert_eq!(vector(&mut i, &format!("particle[{p}].velocity")), [0.0; 3], "parcel {p} stops");
            on_floor += m;
        } else if z > 1.0 {
            assert!(!falls, "parcel {p} (r = {r:e}) left through the top though it falls");
            out_top += m;
        }
    }
    assert!(on_floor > 0.0 && out_top > 0.0, "{on_floor} kg on the floor, {out_top} kg out");
    assert!((get(&mut i, "wall.bottom.deposited_mass") / on_floor - 1.0).abs() < 1e-12);
    assert!((get(&mut i, "cloud.escaped_mass") / out_top - 1.0).abs() < 1e-12, "only the top lets parcels out");
    assert!((get(&mut i, "cloud.escaped_mass.top") / out_top - 1.0).abs() < 1e-12);
    // An FMU state holds the deposit, also restored after a reset.
    let held = i.snapshot();
    let deposited = get(&mut i, "wall.bottom.deposited_mass");
    i.reset().unwrap();
    i.restore(&held).unwrap();
    assert_eq!(get(&mut i, "wall.bottom.deposited_mass"), deposited);
}

/// The scene of one parcel thrown at a reflecting east wall (restitution 0.5, friction 0.25) in
/// still air, Stokes drag alone, and how many parcels.
fn thrown_at_a_wall(extra: &str) -> String {
    format!(
        "[model]\nname = \"Bounce\"\n[cloud]\ncount = 1\nradius = 1e-4\ndensity = 2650.0\n\
         initial_velocity = [5.0, 1.0, 0.0]\n[cloud.domain]\nmin = [-1.0, -1.0, -1.0]\nmax = [1.0, 1.0, 1.0]\n\
         walls = {{ east = \"reflect\" }}\nrestitution = 0.5\nfriction = 0.25\n[effects.drag]\nlaw = \"stokes\"\n\
         [solver]\ntolerance = 1e-12\n{extra}"
    )
}

#[test]
fn a_parcel_bounces_off_a_reflecting_wall_as_its_closed_form_says_whatever_the_communication_step() {
    // Stokes drag in still air: each velocity component decays as e^(−t/τ), τ = m/(6π·μ·r), so
    // the parcel reaches x = 1 at t_c = −τ·ln(1 − 1/(v0·τ)), leaves it with −e times its normal
    // velocity and 1 − f times its tangential one, and relaxes from there.
    let (r, rho, mu): (f64, f64, f64) = (1e-4, 2650.0, 1.8e-5);
    let tau = rho * 4.0 / 3.0 * PI * r.powi(3) / (6.0 * PI * mu * r);
    let (e, f, vx0, vy0) = (0.5, 0.25, 5.0, 1.0);
    let t_c = -tau * (1.0 - 1.0 / (vx0 * tau)).ln();
    let decay = |t: f64| (-t / tau).exp();
    let end = 1.0;
    let x = 1.0 - e * vx0 * decay(t_c) * tau * (1.0 - decay(end - t_c));
    let y = vy0 * tau * (1.0 - decay(t_c)) + (1.0 - f) * vy0 * decay(t_c) * tau * (1.0 - decay(end - t_c));
    let vx = -e * vx0 * decay(t_c) * decay(end - t_c);
    for h in [0.1, 0.01, 0.001] {
        let mut i = instance(&thrown_at_a_wall(""));
        run(&mut i, (end / h).round() as usize, h);
        let p = vector(&mut i, "particle[1].position");
        let v = vector(&mut i, "particle[1].velocity");
        assert_eq!(get_integer(&mut i, "cloud.count"), 1, "a reflected parcel stays");
        assert_eq!(get_integer(&mut i, "cloud.escaped_count"), 0);
        for (got, want, what) in [(p[0], x, "x"), (p[1], y, "y"), (v[0], vx, "vx")] {
            assert!((got / want - 1.0).abs() < 1e-9, "h = {h}: {what} = {got} against {want}");
        }
    }
}

#[test]
fn a_parcel_that_comes_to_rest_on_a_reflecting_floor_stays_on_it() {
    // Dropped onto a floor that returns half its speed: it bounces ever lower, then rests on the
    // floor without going through it or stopping the run.
    let text = "[model]\nname = \"Rest\"\n[cloud]\ncount = 1\nradius = 2e-4\ndensity = 2650.0\n\
                initial_position = [0.0, 0.0, 0.05]\n[cloud.domain]\nmin = [-1.0, -1.0, 0.0]\nmax = [1.0, 1.0, 1.0]\n\
                walls = { bottom = \"reflect\" }\nrestitution = 0.5\n[effects.gravity]\n";
    let mut i = instance(text);
    let mut lowest = f64::INFINITY;
    for _ in 0..100 {
        run(&mut i, 1, 0.05);
        let z = get(&mut i, "particle[1].position.z");
        assert!(z >= 0.0, "through the floor: z = {z}");
        lowest = lowest.min(z);
    }
    assert_eq!(get_integer(&mut i, "cloud.count"), 1);
    assert!(get(&mut i, "particle[1].position.z") < 1e-6, "it rests on the floor");
    assert!(get(&mut i, "particle[1].velocity.z").abs() < 1e-3);
    assert_eq!(lowest, 0.0);
}
