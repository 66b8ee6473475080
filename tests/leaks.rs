//! fmi2Instantiate and fmi2FreeInstance 100 000 times through the C ABI in-process: everything
//! an instance allocated is given back. The counting allocator is this test binary's global
//! allocator (one per binary), hence a file of its own.

mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ptr::null;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use support::{Master, ok};

/// The system allocator, counting the bytes each thread holds (allocated minus freed), so that
/// a leak shows up exactly, whatever the other test threads do.
struct Counting;

thread_local! {
    static HELD: Cell<isize> = const { Cell::new(0) };
}

fn count(delta: isize) {
    let _ = HELD.try_with(|h| h.set(h.get() + delta));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            count(layout.size() as isize);
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            count(layout.size() as isize);
        }
        p
    }
    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        unsafe { System.dealloc(p, layout) };
        count(-(layout.size() as isize));
    }
    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let q = unsafe { System.realloc(p, layout, new_size) };
        if !q.is_null() {
            count(new_size as isize - layout.size() as isize);
        }
        q
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn held_by_this_thread() -> isize {
    HELD.with(Cell::get)
}

#[test]
fn instantiate_and_free_100000_times() {
    let m = Master::new();
    let name = c"loop";
    let once = || {
        let c =
            m.raw_instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, m.guid.as_ptr(), null(), &*m.callbacks, false);
        assert!(!c.is_null());
        c
    };
    // Warm up the allocator, then measure.
    for _ in 0..1000 {
        unsafe { fmi2FreeInstance(once()) };
    }
    let before = held_by_this_thread();
    // One at a time...
    for k in 0..50_000 {
        let c = once();
        if k % 5000 == 0 {
            unsafe {
                ok(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "setup");
                ok(fmi2EnterInitializationMode(c), "enter");
                ok(fmi2ExitInitializationMode(c), "exit");
                ok(fmi2DoStep(c, 0.0, 0.01, 1), "step");
                // An FMU state the master never frees belongs to the instance and goes with it.
                let mut state: fmi2FMUstate = std::ptr::null_mut();
                ok(fmi2GetFMUstate(c, &mut state), "get state");
            }
        }
        unsafe { fmi2FreeInstance(c) };
    }
    // ...and 100 alive at once, freed in reverse order.
    for _ in 0..500 {
        let live: Vec<_> = (0..100).map(|_| once()).collect();
        for c in live.into_iter().rev() {
            unsafe { fmi2FreeInstance(c) };
        }
    }
    // Everything fmi2Instantiate allocated, fmi2FreeInstance gave back (an instance holds a
    // few hundred bytes, so even one leaked instance shows).
    let kept = held_by_this_thread() - before;
    assert!(kept.abs() < 256, "{kept} bytes still held after 100 000 instantiate/free pairs");
    assert!(m.records().iter().all(|r| r.status == fmi2Status_fmi2OK), "{:?}", m.records().first());
}
