//! A fed cloud: parcels injected while it runs, against references written here.

mod common;
mod direct;

use common::{Case, G0, rel};
use direct::{every_real, get, get_integer, instance, run, set, vector};
use particle_drag_fmu::model::{Instance, Status};
use particle_drag_fmu::scene::Scene;

/// A riser of `height` above the injection point at z = 0.1, gas at `u` upward, fed from a
/// point with `feed` (the rest of `[cloud.injection]`), monodisperse sand of `radius`.
fn fed_riser(u: f64, height: f64, count: usize, radius: f64, feed: &str, extra: &str) -> String {
    format!(
        "[model]\nname = \"Fed\"\n[fluid]\ndensity = 1.2\nviscosity = 1.8e-5\nvelocity = [0.0, 0.0, {u}]\n\
         [solver]\ntolerance = 1e-10\n\
         [cloud]\ncount = {count}\ninitial = 0\nparcel_size = 1.0\n\
         [cloud.domain]\nmin = [-0.1, -0.1, 0.0]\nmax = [0.1, 0.1, {top}]\nfaces = [\"top\", \"bottom\"]\n\
         [cloud.injection]\nposition = [0.0, 0.0, 0.1]\nradius = {radius}\ndensity = 2650.0\n{feed}\n\
         [effects.gravity]\n[effects.buoyancy]\n{extra}",
        top = 0.1 + height
    )
}

/// The time a parcel released at z = 0 with the gas's velocity `u` (upward) takes to rise by
/// `height`: an RK4 integration of m·dv/dt = F(v − u) − m·g_eff, independent of the FMU, the
/// crossing interpolated on the last step with the same RK4 from its start.
fn rise_time(case: &Case, u: f64, height: f64) -> f64 {
    let g_eff = G0 * (1.0 - case.fluid_density / case.particle_density);
    let segment = |z: f64, v: f64, dt: f64| {
        let (x, v) = common::reference_trajectory(
            case,
            [0.0, 0.0, -g_eff],
            [0.0, 0.0, z],
            [0.0, 0.0, v],
            &[([0.0, 0.0, u], dt)],
            1,
        );
        (x[2], v[2])
    };
    let dt = 1e-4;
    let (mut t, mut z, mut v) = (0.0, 0.0, u);
    loop {
        let (z1, v1) = segment(z, v, dt);
        if z1 >= height {
            // Bisection on the step's length, each trial one RK4 step from the step's start.
            let (mut lo, mut hi) = (0.0, dt);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if segment(z, v, mid).0 >= height { hi = mid } else { lo = mid }
            }
            return t + 0.5 * (lo + hi);
        }
        (t, z, v) = (t + dt, z1, v1);
    }
}

#[test]
fn a_steady_feed_into_an_updraft_holds_its_mass_flow_times_the_rise_time_and_lets_out_the_feed() {
    // 1 g/s of 20 µm sand as parcels of 0.731 mg (one every 0.731 ms, never on a
    // communication point) into a 1 m/s updraft, 1 m below the top. Every parcel rises in the
    // same time T (the reference above), so the holdup at t is the parcel mass times the number
    // fed in (t − T, t]: ṁ·T to within one parcel, T = H/(u − v_t) plus the first
    // milliseconds' transient (the grain starts at the gas's speed).
    let (u, height, radius, mass_flow, parcel) = (1.0, 1.0, 20e-6, 1e-3, 7.31e-7);
    let feed = format!("mass_flow = {mass_flow}\nparcel_mass = {parcel}");
    let outputs = "[outputs]\ncloud = [\"count\", \"mass\", \"escaped\", \"outlets\"]\n";
    let edges = [0.5, 1.0, 1.5];
    let text = fed_riser(u, height, 2000, radius, &feed, outputs).replace(
        "faces = [\"top\", \"bottom\"]\n",
        &format!("faces = [\"top\", \"bottom\"]\nresidence_classes = {edges:?}\n"),
    );
    let mut i = instance(&text);
    assert_eq!(get(&mut i, "cloud.holdup"), 0.0, "the cloud starts empty");
    let case = Case::sand_in_air(radius);
    let rise = rise_time(&case, u, height);
    let v_t = case.terminal_speed(G0 * (1.0 - 1.2 / 2650.0));
    let closed_form = height / (u - v_t);
    assert!((rise - closed_form).abs() < 0.01 * closed_form, "the transient is short: {rise} against {closed_form}");
    let spacing = parcel / mass_flow;
    let h = 0.01;
    let mut out_sum = 0.0;
    for k in 1..=300 {
        run(&mut i, 1, h);
        let t = k as f64 * h;
        // Parcel j (from 1) is fed at j·spacing and leaves at j·spacing + rise.
        let fed = (t / spacing).floor();
        let left = ((t - rise) / spacing).floor().max(0.0);
        let holdup = get(&mut i, "cloud.holdup");
        assert!(rel(holdup, (fed - left) * parcel) < 1e-12, "t = {t}: holdup {holdup} kg, {fed} fed, {left} left");
        assert_eq!(f64::from(get_integer(&mut i, "cloud.count")), fed - left);
        if t > 2.0 {
            out_sum += get(&mut i, "outlet.top.mass_flow") * h;
        }
    }
    // Steady state: the holdup is ṁ·T to within a parcel, the outflow the feed.
    let holdup = get(&mut i, "cloud.holdup");
    assert!((holdup - mass_flow * rise).abs() <= parcel, "holdup {holdup} against ṁ·T = {}", mass_flow * rise);
    assert!((out_sum - mass_flow * 1.0).abs() <= 1.000001 * parcel, "outflow over the last second: {out_sum} kg");
    assert_eq!(get(&mut i, "cloud.escaped_mass.bottom"), 0.0);
    assert!(get(&mut i, "inlet.pending_mass") < parcel);
    // The mean residence time of what left is the rise time, and all of it is in the
    // residence-time class that holds the rise time.
    assert!(rel(get(&mut i, "cloud.mean_residence_time"), rise) < 1e-8, "residence against {rise}");
    assert!(rel(get(&mut i, "outlet.top.mean_residence_time"), rise) < 1e-8);
    assert_eq!(get(&mut i, "outlet.bottom.mean_residence_time"), 0.0, "nothing left through the bottom");
    let top = get(&mut i, "cloud.escaped_mass.top");
    let class = edges.iter().filter(|&&e| e <= rise).count();
    for k in 0..=edges.len() {
        let mass = get(&mut i, &format!("outlet.top.residence_mass[{}]", k + 1));
        if k == class {
            assert!(rel(mass, top) < 1e-12, "class {}: {mass} of {top}", k + 1);
        } else {
            assert_eq!(mass, 0.0, "class {}", k + 1);
        }
    }
}

#[test]
fn each_parcel_is_injected_at_its_own_time_whatever_the_communication_step() {
    // The same feed stepped at 0.1 s, 10 ms and 1 ms: each parcel's state at t = 0.6 s (none
    // has left yet) is the same to the integration's tolerance, as it would not be if parcels
    // were lumped at communication points.
    let feed = "mass_flow = 2e-4\nparcel_mass = 1.37e-6";
    let text = fed_riser(1.0, 1.0, 200, 30e-6, feed, "[outputs]\nparticle = [\"position\", \"velocity\"]\n");
    let states = |h: f64, steps: usize| {
        let mut i = instance(&text);
        run(&mut i, steps, h);
        let n = get_integer(&mut i, "cloud.count") as usize;
        (0..n)
            .map(|k| {
                (
                    vector(&mut i, &format!("particle[{}].position", k + 1)),
                    vector(&mut i, &format!("particle[{}].velocity", k + 1)),
                )
            })
            .collect::<Vec<_>>()
    };
    let coarse = states(0.1, 6);
    assert_eq!(coarse.len(), (0.6 * 2e-4 / 1.37e-6) as usize);
    for (h, steps) in [(0.01, 60), (0.001, 600)] {
        let fine = states(h, steps);
        assert_eq!(fine.len(), coarse.len(), "h = {h}");
        for (k, ((x, v), (x0, v0))) in fine.iter().zip(&coarse).enumerate() {
            for c in 0..3 {
                assert!(
                    (x[c] - x0[c]).abs() <= 1e-9 * (1.0 + x0[c].abs()),
                    "h = {h}, parcel {k}: position {x:?} against {x0:?}"
                );
                assert!(
                    (v[c] - v0[c]).abs() <= 1e-9 * (1.0 + v0[c].abs()),
                    "h = {h}, parcel {k}: velocity {v:?} against {v0:?}"
                );
            }
        }
    }
}

/// A small fed box that parcels cross in a few steps: out at the top, deposited on the floor,
/// bouncing off the sides; `rate` is `parcel_mass = …` or `parcels_per_second = …`.
fn fed_box(count: usize, rate: &str) -> String {
    format!(
        "[model]\nname = \"FedBox\"\n[fluid]\nvelocity = [0.0, 0.0, 0.5]\n\
         [solver]\nmethod = \"exponential_euler\"\n\
         [cloud]\ncount = {count}\ninitial = 0\nparcel_size = 1.0\n\
         [cloud.domain]\nmin = [-0.02, -0.02, 0.0]\nmax = [0.02, 0.02, 0.05]\nfaces = [\"top\"]\n\
         walls = {{ bottom = \"deposit\", west = \"reflect\", east = \"reflect\" }}\nrestitution = 0.7\n\
         [cloud.injection]\nmass_flow = 0.0\n{rate}\n\
         position = {{ box = {{ min = [-0.01, -0.01, 0.02], max = [0.01, 0.01, 0.03] }} }}\n\
         velocity = {{ box = {{ min = [-0.5, -0.1, -1.0], max = [0.5, 0.1, 0.5] }} }}\n\
         radius = {{ lognormal = {{ median = 40e-6, geometric_std = 2.0, min = 5e-6, max = 300e-6 }} }}\n\
         density = 2650.0\nseed = 4\n\
         [effects.gravity]\n\
         [outputs]\ncloud = [\"count\", \"mass\", \"escaped\", \"walls\"]\n"
    )
}

/// A small deterministic generator (xorshift64*), so that the schedules are the same every run.
struct Draws(u64);

impl Draws {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn the_mass_balance_closes_at_every_communication_point_over_ten_thousand_random_feed_schedules() {
    // Feeds that start, stop, jump and overflow the 25 slots, steps from 1 ms to 0.2 s, with
    // both ways of sizing a parcel: at every communication point
    //   ∫ṁ dt = injected + pending + refused   and   injected = escaped + deposited + holdup,
    // each to 1e-12 of the throughput, with 0 <= pending < one parcel's mass.
    let parcel = 2e-7;
    let mut instances = [
        instance(&fed_box(25, &format!("parcel_mass = {parcel}"))),
        instance(&fed_box(25, "parcels_per_second = 400.0")),
    ];
    let mut draws = Draws(0x9e37_79b9_7f4a_7c15);
    let (mut refusals, mut deposits, mut escapes) = (0, 0, 0);
    for schedule in 0..10_000 {
        let form = schedule % 2;
        let i = &mut instances[form];
        if schedule >= 2 {
            i.reset().unwrap();
            i.setup_experiment(None, 0.0, None).unwrap();
            i.enter_initialization_mode().unwrap();
            i.exit_initialization_mode().unwrap();
        }
        let mut fed = 0.0;
        for _ in 0..(1 + (draws.uniform() * 6.0) as usize) {
            let h = 1e-3 + draws.uniform() * 0.199;
            let feed = match (draws.uniform() * 5.0) as usize {
                0 => 0.0,
                1 => 1e-3 * draws.uniform(),
                _ => 2e-5 * draws.uniform(),
            };
            set(i, "inlet.mass_flow", feed);
            let t = i.last_successful_time();
            assert_eq!(i.do_step(t, h).unwrap(), Status::Ok);
            fed += feed * h;
            let [injected, pending, refused] =
                ["inlet.injected_mass", "inlet.pending_mass", "inlet.mass_refused"].map(|n| get(i, n));
            let [escaped, deposited, holdup] =
                ["cloud.escaped_mass", "wall.bottom.deposited_mass", "cloud.holdup"].map(|n| get(i, n));
            let scale = fed.max(1e-300);
            assert!(
                (injected + pending + refused - fed).abs() <= 1e-12 * scale,
                "schedule {schedule}: fed {fed}, injected {injected} + pending {pending} + refused {refused}"
            );
            assert!(
                (injected - escaped - deposited - holdup).abs() <= 1e-12 * scale,
                "schedule {schedule}: injected {injected}, escaped {escaped}, deposited {deposited}, holdup {holdup}"
            );
            assert!(pending >= 0.0);
            if form == 0 {
                assert!(pending < parcel, "schedule {schedule}: pending {pending}");
            }
            refusals += usize::from(refused > 0.0);
            deposits += usize::from(deposited > 0.0);
            escapes += usize::from(escaped > 0.0);
        }
    }
    // The schedules reached every path.
    assert!(
        refusals > 100 && deposits > 100 && escapes > 100,
        "{refusals} refusals, {deposits} deposits, {escapes} escapes"
    );
}

#[test]
fn fmu_states_reset_and_thread_counts_give_the_same_bits_while_the_feed_runs() {
    // Enough parcels in flight (> 1024) for the step to run on the instance's threads.
    let feed = "mass_flow = 2e-3\nparcel_mass = 2e-7";
    let text = fed_riser(1.0, 1.0, 4000, 30e-6, feed, "[solver]\nmethod = \"exponential_euler\"\n");
    let text = text.replace("[solver]\ntolerance = 1e-10\n", "");
    let run_with = |threads: i32| {
        let layout = std::sync::Arc::new(
            particle_drag_fmu::model::layout::Layout::build(&Scene::parse("t.toml", &text).unwrap()).unwrap(),
        );
        let guid = particle_drag_fmu::description::Description::of(&layout).guid;
        let mut i = Instance::new(layout, guid, false, Box::new(direct::Quiet));
        let threads_vr = direct::vr(&i, "cloud.threads");
        i.set_integer(&[threads_vr], &[threads]).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let mut trace = Vec::new();
        for k in 0..40 {
            if k == 25 {
                set(&mut i, "inlet.mass_flow", 5e-4);
            }
            run(&mut i, 1, 0.02);
            trace.push(every_real(&mut i));
        }
        (i, trace)
    };
    let (mut i, one) = run_with(1);
    assert!(get_integer(&mut i, "cloud.count") > 1024, "the cloud ran on the pool");
    let (_, two) = run_with(2);
    assert_eq!(one, two, "one thread and two");
    // An FMU state from the middle of the run, restored (also through its bytes in another
    // instance), and reset with a rerun: the same bits.
    i.reset().unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let mut again = Vec::new();
    let mut held = None;
    for k in 0..40 {
        if k == 25 {
            set(&mut i, "inlet.mass_flow", 5e-4);
        }
        if k == 20 {
            let handle = i.get_fmu_state(None).unwrap();
            held = Some((handle, i.serialize_fmu_state(handle).unwrap().to_vec()));
        }
        run(&mut i, 1, 0.02);
        again.push(every_real(&mut i));
    }
    assert_eq!(again, one, "after fmi2Reset");
    let (handle, bytes) = held.unwrap();
    for restored in [false, true] {
        let mut j = if restored { instance(&text) } else { std::mem::replace(&mut i, instance(&text)) };
        let h = if restored { j.deserialize_fmu_state(&bytes, None).unwrap() } else { handle };
        j.set_fmu_state(h).unwrap();
        for (k, want) in one.iter().enumerate().skip(20) {
            if k == 25 {
                set(&mut j, "inlet.mass_flow", 5e-4);
            }
            run(&mut j, 1, 0.02);
            assert_eq!(&every_real(&mut j), want, "restored (through bytes: {restored}) at step {k}");
        }
    }
}

#[test]
fn a_negative_feed_is_refused_and_changes_nothing() {
    let mut i = instance(&fed_box(10, "parcel_mass = 1e-7"));
    set(&mut i, "inlet.mass_flow", 1e-5);
    let vr = direct::vr(&i, "inlet.mass_flow");
    for bad in [-1e-9, f64::NAN, f64::INFINITY] {
        let err = i.set_real(&[vr], &[bad]).unwrap_err();
        assert!(err.message.contains("inlet.mass_flow"), "{}", err.message);
        assert_eq!(get(&mut i, "inlet.mass_flow"), 1e-5, "{bad} changed nothing");
    }
}

#[test]
fn a_full_cloud_refuses_what_does_not_fit_warns_once_per_step_and_goes_on() {
    use std::sync::{Arc, Mutex};
    struct Recorder(Arc<Mutex<Vec<(Status, String)>>>);
    impl particle_drag_fmu::model::LogSink for Recorder {
        fn log(&self, status: Status, _: particle_drag_fmu::model::LogCategory, message: &str) {
            self.0.lock().unwrap().push((status, message.to_string()));
        }
    }
    let text = fed_box(5, "parcel_mass = 1e-7");
    let layout =
        Arc::new(particle_drag_fmu::model::layout::Layout::build(&Scene::parse("t.toml", &text).unwrap()).unwrap());
    let guid = particle_drag_fmu::description::Description::of(&layout).guid;
    let records = Arc::new(Mutex::new(Vec::new()));
    let mut i = Instance::new(layout, guid, true, Box::new(Recorder(Arc::clone(&records))));
    i.set_debug_logging(true, &[]).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    set(&mut i, "inlet.mass_flow", 1e-4); // 1000 parcels per second into 5 slots
    for _ in 0..3 {
        let t = i.last_successful_time();
        assert_eq!(i.do_step(t, 0.01).unwrap(), Status::Ok, "the run goes on");
    }
    let warnings: Vec<String> =
        records.lock().unwrap().iter().filter(|(s, _)| *s == Status::Warning).map(|(_, m)| m.clone()).collect();
    assert_eq!(warnings.len(), 3, "one warning per step: {warnings:?}");
    assert!(warnings[0].contains("refused") && warnings[0].contains("inlet.mass_refused"), "{}", warnings[0]);
    assert!(get(&mut i, "inlet.mass_refused") > 0.0);
    assert_eq!(get_integer(&mut i, "cloud.count"), 5);
}

#[test]
fn bad_injections_are_refused_with_file_line_and_key() {
    let base = fed_box(10, "parcel_mass = 1e-7");
    let refused = |text: &str, key: &str, what: &str| {
        let built = Scene::parse("fed.toml", text).and_then(|s| particle_drag_fmu::model::layout::Layout::build(&s));
        let err = built.map(|_| ()).expect_err(key).to_string();
        assert!(err.starts_with("fed.toml:") && err.contains(key) && err.contains(what), "{key}: {err}");
    };
    let swap = |from: &str, to: &str| {
        assert!(base.contains(from), "{from}");
        base.replacen(from, to, 1)
    };
    refused(
        &swap("position = { box = { min = [-0.01, -0.01, 0.02]", "position = { box = { min = [-0.01, -0.01, -0.02]"),
        "cloud.injection.position",
        "outside cloud.domain",
    );
    refused(
        &swap("position = { box = { min = [-0.01, -0.01, 0.02], max = [0.01, 0.01, 0.03] } }", "face = \"up\""),
        "cloud.injection.face",
        "unknown face",
    );
    refused(&swap("position = { box", "face = \"top\"\nposition = { box"), "cloud.injection.face", "not both");
    refused(
        &swap("parcel_mass = 1e-7", "parcel_mass = 1e-7\nparcels_per_second = 5.0"),
        "cloud.injection.parcels_per_second",
        "not both",
    );
    refused(&swap("parcel_mass = 1e-7", ""), "cloud.injection", "needs parcel_mass");
    refused(&swap("parcel_mass = 1e-7", "parcel_mass = -1e-7"), "cloud.injection.parcel_mass", "> 0");
    refused(&swap("mass_flow = 0.0", "mass_flow = -1.0"), "cloud.injection.mass_flow", ">= 0");
    refused(
        &swap("density = 2650.0\nseed", "density = [2650.0]\nseed"),
        "cloud.injection.density",
        "a number or a distribution",
    );
    refused(
        &swap(
            "velocity = { box = { min = [-0.5, -0.1, -1.0], max = [0.5, 0.1, 0.5] } }",
            "velocity = [[0.0, 0.0, 0.0]]",
        ),
        "cloud.injection.velocity",
        "a vector",
    );
    refused(&swap("initial = 0", "initial = 11"), "cloud.initial", "between 0 and");
    refused(&swap("restitution = 0.7", "restitution = 1.5"), "cloud.domain.restitution", "");
    refused(
        &swap("restitution = 0.7", "restitution = 0.7\nsize_classes = [2e-5, 1e-5]"),
        "cloud.domain.size_classes",
        "increasing order",
    );
    refused(
        &swap("restitution = 0.7", "restitution = 0.7\nresidence_classes = []"),
        "cloud.domain.residence_classes",
        "1 to 64",
    );
    refused(
        &swap("faces = [\"top\"]", "faces = []\nresidence_classes = [1.0]"),
        "cloud.domain.residence_classes",
        "list an outlet",
    );
    // Without an injection, a cloud starts full.
    let unfed = base[..base.find("[cloud.injection]").unwrap()].to_string() + "[effects.gravity]\n";
    refused(&unfed, "cloud.initial", "only a [cloud.injection]");
    // A face needs a domain.
    let no_domain = fed_riser(1.0, 1.0, 10, 3e-5, "parcel_mass = 1e-7", "")
        .replace("position = [0.0, 0.0, 0.1]", "face = \"bottom\"");
    let no_domain = no_domain[..no_domain.find("[cloud.domain]").unwrap()].to_string()
        + &no_domain[no_domain.find("[cloud.injection]").unwrap()..];
    refused(&no_domain, "cloud.injection.face", "needs a [cloud.domain]");
}

/// The standard normal CDF, from erfc by its Chebyshev fit (Numerical Recipes' erfcc, relative
/// error below 1.2e-7: far below the sampling noise it is compared with here).
fn normal_cdf(x: f64) -> f64 {
    let z = x.abs() / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.26551223
        + t * (1.00002368
            + t * (0.37409196
                + t * (0.09678418
                    + t * (-0.18628806
                        + t * (0.27886807
                            + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277))))))));
    let erfc = t * poly.exp();
    if x >= 0.0 { 1.0 - 0.5 * erfc } else { 0.5 * erfc }
}

#[test]
fn in_a_fast_updraft_the_outflow_size_classes_are_the_fed_distribution() {
    // Every grain leaves through the top of a 5 cm box with gas at 5 m/s. Each injected parcel
    // carries the same mass, so the mass in a diameter class is the fraction of the drawn radii
    // in it: the truncated log-normal's CDF written here, to five standard deviations of the
    // sampling. And the classes add up to the top's outflow.
    let (median, spread, lo, hi): (f64, f64, f64, f64) = (30e-6, 1.8, 5e-6, 150e-6);
    let edges = [15e-6, 40e-6, 60e-6, 100e-6, 200e-6];
    let text = format!(
        "[model]\nname = \"Classes\"\n[fluid]\nvelocity = [0.0, 0.0, 5.0]\n[solver]\nmethod = \"exponential_euler\"\n\
         [cloud]\ncount = 400\ninitial = 0\n\
         [cloud.domain]\nmin = [-0.1, -0.1, 0.0]\nmax = [0.1, 0.1, 0.05]\nfaces = [\"top\"]\nsize_classes = {edges:?}\n\
         [cloud.injection]\nmass_flow = 1e-3\nparcels_per_second = 20000.0\nposition = [0.0, 0.0, 0.01]\n\
         radius = {{ lognormal = {{ median = {median:e}, geometric_std = {spread}, min = {lo:e}, max = {hi:e} }} }}\n\
         [effects.gravity]\n[outputs]\ncloud = [\"escaped\", \"outlets\"]\n"
    );
    let mut i = instance(&text);
    let classes = edges.len() + 1;
    let mut out = vec![0.0; classes];
    let h = 2e-3;
    for k in 0..600 {
        if k == 500 {
            set(&mut i, "inlet.mass_flow", 0.0); // 20000 parcels in 1 s, then everything leaves
        }
        run(&mut i, 1, h);
        let flows: Vec<f64> = (1..=classes).map(|c| get(&mut i, &format!("outlet.top.mass_flow[{c}]"))).collect();
        let total = get(&mut i, "outlet.top.mass_flow");
        assert!(
            (flows.iter().sum::<f64>() - total).abs() <= 1e-12 * total.max(1e-300),
            "step {k}: {flows:?} against {total}"
        );
        for (o, f) in out.iter_mut().zip(&flows) {
            *o += f * h;
        }
    }
    let injected = get(&mut i, "inlet.injected_mass");
    assert_eq!(get(&mut i, "cloud.holdup"), 0.0, "everything left");
    assert!(rel(out.iter().sum(), injected) < 1e-12);
    let n = injected / (1e-3 / 20000.0);
    assert!((n - 20000.0).abs() < 1.5, "{n} parcels");
    let cdf = |d: f64| {
        let r = (d / 2.0).clamp(lo, hi);
        let z = |x: f64| (x / median).ln() / spread.ln();
        (normal_cdf(z(r)) - normal_cdf(z(lo))) / (normal_cdf(z(hi)) - normal_cdf(z(lo)))
    };
    for c in 0..classes {
        let below = if c == 0 { 0.0 } else { cdf(edges[c - 1]) };
        let above = if c == edges.len() { 1.0 } else { cdf(edges[c]) };
        let p = above - below;
        let sigma = (p * (1.0 - p) / n).sqrt();
        let got = out[c] / injected;
        assert!(
            (got - p).abs() <= 5.0 * sigma + 1e-12,
            "class {}: {got} of the mass against {p} (sigma {sigma})",
            c + 1
        );
    }
    // Without the edges the classes are not there.
    let plain = instance(&text.replace(&format!("size_classes = {edges:?}\n"), ""));
    assert!(plain.layout().find("outlet.top.mass_flow[1]").is_none());
}
