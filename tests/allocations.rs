//! A cloud's doStep allocates nothing once the cloud has run: every buffer it needs is kept from
//! the step before. A counting global allocator (this test binary's own) says so; alone in its
//! binary, so that no other test allocates while it counts.

use std::alloc::{GlobalAlloc, Layout as AllocLayout, System};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use particle_drag_fmu::description::Description;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::model::{Instance, LogCategory, LogSink, Status};
use particle_drag_fmu::scene::Scene;

/// The system allocator, counting every allocation and reallocation.
struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: AllocLayout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: AllocLayout) {
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: AllocLayout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

struct Quiet;
impl LogSink for Quiet {
    fn log(&self, _: Status, _: LogCategory, _: &str) {}
}

/// A cloud of `count` parcels in a box they leave through every face while it runs, by `method`.
fn scene(count: usize, method: &str) -> String {
    format!(
        "[model]\nname = \"Allocations\"\n[fluid]\nvelocity = [0.2, -0.1, 0.3]\n[cloud]\ncount = {count}\nseed = 5\n\
         radius = {{ lognormal = {{ median = 3e-5, geometric_std = 1.6 }} }}\n\
         initial_position = {{ box = {{ min = [0.01, 0.01, 0.01], max = [0.99, 0.99, 0.99] }} }}\n\
         initial_velocity = {{ box = {{ min = [-3.0, -3.0, -3.0], max = [3.0, 3.0, 3.0] }} }}\n\
         [cloud.domain]\nmin = [0.0, 0.0, 0.0]\nmax = [1.0, 1.0, 1.0]\nfaces = [\"top\", \"bottom\"]\n\
         [effects.gravity]\n[solver]\n{method}"
    )
}

/// Allocations in each of `steps` doSteps after `warm` doSteps, and the parcels that left during
/// the counted ones.
fn allocations_per_step(text: &str, threads: i32, warm: usize, steps: usize) -> (Vec<u64>, u64) {
    let layout = Arc::new(Layout::build(&Scene::parse("allocations.toml", text).unwrap()).unwrap());
    let guid = Description::guid_of(&layout);
    let mut i = Instance::new(Arc::clone(&layout), guid, false, Box::new(Quiet));
    let threads_vr = layout.find("cloud.threads").unwrap();
    i.set_integer(&[threads_vr], &[threads]).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let h = 0.002;
    let escaped_vr = layout.find("cloud.escaped_count").unwrap();
    let escaped = |i: &mut Instance| {
        let mut n = [0];
        i.get_integer(&[escaped_vr], &mut n).unwrap();
        n[0] as u64
    };
    for _ in 0..warm {
        let t = i.last_successful_time();
        assert_eq!(i.do_step(t, h).unwrap(), Status::Ok);
    }
    let before = escaped(&mut i);
    let mut counts = Vec::with_capacity(steps);
    for _ in 0..steps {
        let t = i.last_successful_time();
        let start = ALLOCATIONS.load(Ordering::Relaxed);
        let status = i.do_step(t, h).unwrap();
        counts.push(ALLOCATIONS.load(Ordering::Relaxed) - start);
        assert_eq!(status, Status::Ok);
    }
    let left = escaped(&mut i) - before;
    (counts, left)
}

// One test function: the counter is global, so two tests running at once would count each other.
#[test]
fn a_cloud_do_step_allocates_nothing_in_steady_state() {
    on_the_calling_thread();
    on_its_own_threads();
}

fn on_the_calling_thread() {
    // One thread (the calling one), below and above the parallel size; parcels leave while the
    // allocations are counted, so the escape path is counted too.
    for (count, method) in [
        (300, "method = \"exponential_euler\"\nstep = 0.0005\n"),
        (300, "method = \"dopri5\"\n"),
        (300, "method = \"velocity_verlet\"\nstep = 0.0005\n"),
        (2000, "method = \"exponential_euler\"\nstep = 0.0005\n"),
        (2000, "method = \"exponential_rosenbrock\"\n"),
    ] {
        let (counts, left) = allocations_per_step(&scene(count, method), 1, 3, 40);
        assert!(left > 0, "{count} parcels, {method}: no parcel left while counting, so the escapes went untested");
        assert!(counts.iter().all(|&c| c == 0), "{count} parcels, {method}: allocations per doStep {counts:?}");
    }
}

fn on_its_own_threads() {
    // Our step allocates nothing on a pool either (the chunks' results and buffers are kept);
    // what remains is rayon's: handing the step to the pool pushes onto a crossbeam queue that
    // allocates a block of 63 job slots when one fills (measured: 4 single allocations in 300
    // doSteps). A per-doStep allocation of ours would show in every step.
    let steps = 200;
    let (counts, left) =
        allocations_per_step(&scene(4000, "method = \"exponential_euler\"\nstep = 0.0005\n"), 2, 3, steps);
    assert!(left > 0, "no parcel left while counting, so the escapes went untested");
    let total: u64 = counts.iter().sum();
    assert!(counts.iter().all(|&c| c <= 1) && total <= steps as u64 / 32, "allocations per doStep {counts:?}");
}
