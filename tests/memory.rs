//! Instantiate/free churn: a master that restarts instances 10^5 times must not grow.
//! (A test binary of its own, so that no other test's allocations disturb the measurement.)

mod support;

use std::ptr::null_mut;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use support::{Fmu, OK};

#[test]
fn instantiate_and_free_many_times_keeps_memory_flat() {
    fn resident_pages() -> usize {
        let statm = std::fs::read_to_string("/proc/self/statm").expect("Linux /proc");
        statm.split_whitespace().nth(1).unwrap().parse().unwrap()
    }
    let cycle = || {
        let fmu = Fmu::new("churn");
        fmu.initialise();
        let mut st: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut st) }, OK);
        assert_eq!(fmu.step(0.0, 0.01), OK);
    };
    for _ in 0..10_000 {
        cycle();
    }
    let before = resident_pages();
    for _ in 0..100_000 {
        cycle();
    }
    let after = resident_pages();
    // 100 000 leaked instances would be tens of MB (an instance is ~1 kB): allow 2 MB of noise.
    assert!(after <= before + 512, "resident set grew from {before} to {after} pages");
}
