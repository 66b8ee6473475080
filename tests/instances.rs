//! Many instances of the packaged FMU in one process: alive at once, stepped alternately or on
//! threads of their own, each gives exactly what it gives alone.

mod common;
#[path = "support/packaged.rs"]
mod packaged;

use std::sync::Barrier;

use common::*;
use packaged::*;

/// Eight different runs: sizes, densities, fluids, gravity and initial velocities all differ.
fn eight_runs() -> Vec<Run> {
    (0..8)
        .map(|i| {
            let f = i as f64;
            let case =
                if i % 2 == 0 { Case::sand_in_air(20e-6 * (f + 1.0)) } else { Case::glass_in_water(50e-6 * (f + 1.0)) };
            let mut run = Run::of(&case)
                .initial_velocity([0.1 * f, -0.2 * f + 0.3, 1.0 - 0.1 * f])
                .initial_position([f, 0.0, -f]);
            if i % 3 != 0 {
                run = run.gravity([0.1 * f, 0.0, -G0]);
            }
            if i % 4 == 1 {
                run = run.param("buoyancy.enabled", Bool(true));
            }
            run
        })
        .collect()
}

#[test]
fn two_instances_do_not_share_state() {
    let fmu = Fmu::load();
    let runs = eight_runs();
    let (ra, rb) = (&runs[0], &runs[5]);
    let n = 200;
    let alone_a = fmu.simulate_fresh(ra, &fixed_steps(H, n));
    let alone_b = fmu.simulate_fresh(rb, &fixed_steps(H, n));
    assert_ne!(bits(&alone_a), bits(&alone_b));

    // Both alive at once, stepped alternately, with B created and initialized in the middle of
    // A's initialization.
    let mut a = fmu.instance("A");
    a.setup_experiment(None, 0.0, None).unwrap();
    fmu.set(&mut a, &ra.params).unwrap();
    let mut b = fmu.instance("B");
    a.enter_initialization_mode().unwrap();
    fmu.init(&mut b, rb).unwrap();
    fmu.set(&mut a, &ra.inputs).unwrap();
    a.exit_initialization_mode().unwrap();
    let (mut sa, mut sb) = (vec![fmu.sample(&mut a, 0.0)], vec![fmu.sample(&mut b, 0.0)]);
    let mut t = 0.0;
    for _ in 0..n {
        a.do_step(t, H, true).unwrap();
        b.do_step(t, H, true).unwrap();
        t += H;
        sa.push(fmu.sample(&mut a, t));
        sb.push(fmu.sample(&mut b, t));
    }
    assert_eq!(bits(&sa), bits(&alone_a), "instance A was disturbed by instance B");
    assert_eq!(bits(&sb), bits(&alone_b), "instance B was disturbed by instance A");

    // An error in one does not touch the other; freeing one leaves the other running.
    assert_error(b.do_step(0.0, -1.0, true), "bad step on B");
    drop(b);
    a.reset().unwrap();
    let again = fmu.simulate(&mut a, ra, &fixed_steps(H, n));
    assert_eq!(bits(&again), bits(&alone_a));
}

#[test]
fn eight_instances_on_eight_threads_match_each_alone() {
    let fmu = Fmu::load();
    let runs = eight_runs();
    let steps = variable_steps(2.0, 0.001, 0.02, 99);
    let alone: Vec<_> = runs.iter().map(|r| fmu.simulate_fresh(r, &steps)).collect();
    for i in 0..alone.len() {
        for j in 0..i {
            assert_ne!(bits(&alone[i]), bits(&alone[j]), "runs {i} and {j} are not different");
        }
    }
    for round in 0..3 {
        let barrier = Barrier::new(runs.len());
        let together: Vec<Vec<Sample>> = std::thread::scope(|s| {
            let handles: Vec<_> = runs
                .iter()
                .enumerate()
                .map(|(i, run)| {
                    let (fmu, barrier, steps) = (&fmu, &barrier, &steps);
                    s.spawn(move || {
                        let mut inst = fmu.instance(&format!("thread-{i}"));
                        fmu.init(&mut inst, run).unwrap();
                        barrier.wait();
                        let mut t = 0.0;
                        let mut out = vec![fmu.sample(&mut inst, t)];
                        for &h in steps {
                            inst.do_step(t, h, true).unwrap();
                            t += h;
                            out.push(fmu.sample(&mut inst, t));
                        }
                        out
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().expect("a stepping thread panicked")).collect()
        });
        for (i, (t, a)) in together.iter().zip(&alone).enumerate() {
            assert_eq!(bits(t), bits(a), "round {round}: thread {i} differs from the same run alone");
        }
    }
}
