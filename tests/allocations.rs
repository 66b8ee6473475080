//! A cloud's doStep allocates nothing once the cloud has run: every buffer it needs is kept from
//! the step before. A counting global allocator (this test binary's own) says so; alone in its
//! binary, so that no other test allocates while it counts.

use std::alloc::{GlobalAlloc, Layout as AllocLayout, System};
use std::cell::Cell;
use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use particle_drag_fmu::description::Description;
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::model::{Instance, LogCategory, LogSink, Status};
use particle_drag_fmu::scene::Scene;

/// The system allocator, telling apart every allocation and reallocation made while
/// [`CLASSIFY`] is set.
struct Counting;

/// While set, each allocation's backtrace says whose it is: rayon's job queue's (crossbeam's
/// `Injector`, which allocates a block of 63 job slots when one fills) count in `QUEUE`, the
/// FMU's own (any other with this crate in its backtrace) in `OURS`, with the first kept for the
/// failure message; the rest (the test harness's thread, which allocates to print that a test
/// runs long) in neither.
static CLASSIFY: AtomicBool = AtomicBool::new(false);
static QUEUE: AtomicU64 = AtomicU64::new(0);
static OURS: AtomicU64 = AtomicU64::new(0);
static FIRST_OURS: Mutex<String> = Mutex::new(String::new());

thread_local! {
    /// Inside the classification: its own allocations are not counted.
    static CLASSIFYING: Cell<bool> = const { Cell::new(false) };
}

fn counted() {
    if CLASSIFYING.with(Cell::get) {
        return;
    }
    if CLASSIFY.load(Ordering::Relaxed) {
        CLASSIFYING.with(|c| c.set(true));
        let trace = std::backtrace::Backtrace::force_capture().to_string();
        if trace.contains("crossbeam_deque") {
            QUEUE.fetch_add(1, Ordering::Relaxed);
        } else if trace.contains("particle_drag_fmu::") {
            OURS.fetch_add(1, Ordering::Relaxed);
            let mut first = FIRST_OURS.lock().unwrap_or_else(|e| e.into_inner());
            if first.is_empty() {
                *first = trace;
            }
        }
        CLASSIFYING.with(|c| c.set(false));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: AllocLayout) -> *mut u8 {
        counted();
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: AllocLayout) {
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: AllocLayout, new_size: usize) -> *mut u8 {
        counted();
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

/// The FMU's own allocations in each of `steps` doSteps after `warm` doSteps (and after the first
/// escape), rayon's queue's in all of them, and the parcels that left during them.
fn allocations_per_step(text: &str, threads: i32, warm: usize, steps: usize) -> (Vec<u64>, u64, u64) {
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
    // Steady state: `warm` steps, and at least one in which parcels left (the escape path keeps
    // its buffers from the first escape on; the cloud only shrinks, so they never grow again).
    let mut warmed = 0;
    while warmed < warm || escaped(&mut i) == 0 {
        let t = i.last_successful_time();
        assert_eq!(i.do_step(t, h).unwrap(), Status::Ok);
        warmed += 1;
        assert!(warmed < 1000, "no parcel left in 1000 steps");
    }
    let before = escaped(&mut i);
    let queue = QUEUE.load(Ordering::Relaxed);
    let mut counts = Vec::with_capacity(steps);
    for _ in 0..steps {
        let t = i.last_successful_time();
        let start = OURS.load(Ordering::Relaxed);
        CLASSIFY.store(true, Ordering::Relaxed);
        let status = i.do_step(t, h).unwrap();
        CLASSIFY.store(false, Ordering::Relaxed);
        counts.push(OURS.load(Ordering::Relaxed) - start);
        assert_eq!(status, Status::Ok);
    }
    let left = escaped(&mut i) - before;
    (counts, QUEUE.load(Ordering::Relaxed) - queue, left)
}

// One test function: the counter is global, so two tests running at once would count each other.
#[test]
fn a_cloud_do_step_allocates_nothing_in_steady_state() {
    // The classifier sees this crate's frames (a build without symbols would pass for nothing).
    CLASSIFY.store(true, Ordering::Relaxed);
    let parsed = Scene::parse("probe.toml", "[model]\nname = \"Probe\"\n");
    CLASSIFY.store(false, Ordering::Relaxed);
    assert!(parsed.is_ok() && OURS.swap(0, Ordering::Relaxed) > 0, "the backtraces do not name particle_drag_fmu");
    FIRST_OURS.lock().unwrap_or_else(|e| e.into_inner()).clear();
    on_the_calling_thread();
    fed_clouds();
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
        let (counts, queue, left) = allocations_per_step(&scene(count, method), 1, 3, 40);
        assert!(left > 0, "{count} parcels, {method}: no parcel left while counting, so the escapes went untested");
        let first = FIRST_OURS.lock().unwrap_or_else(|e| e.into_inner()).clone();
        assert!(
            counts.iter().all(|&c| c == 0) && queue == 0,
            "{count} parcels, {method}: allocations per doStep {counts:?} ({queue} by a job queue); the first:\n{first}"
        );
    }
}

/// [`scene`] fed while it runs, with walls that deposit and reflect: the feed fills the slots
/// the parcels leave, each newcomer integrated from its own time and meeting the walls.
fn fed(count: usize, method: &str) -> String {
    // (It starts a third full, so that no slot is lacking: a refusal's warning is a message.)
    scene(count, method).replace(&format!("count = {count}\n"), &format!("count = {count}\ninitial = {}\n", count / 3)).replace(
        "faces = [\"top\", \"bottom\"]\n",
        "faces = [\"top\", \"bottom\"]\nwalls = { west = \"reflect\", east = \"deposit\" }\nsize_classes = [4e-5, 8e-5]\n",
    ) + "[cloud.injection]\nmass_flow = 2e-6\nparcel_mass = 4e-9\n\
         position = { box = { min = [0.2, 0.2, 0.2], max = [0.8, 0.8, 0.8] } }\n\
         velocity = { box = { min = [-3.0, -3.0, -3.0], max = [3.0, 3.0, 3.0] } }\n\
         radius = { lognormal = { median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 } }\n"
}

fn fed_clouds() {
    // A fed cloud: injection (a few parcels a step), crossings, walls and size classes counted.
    for (count, method) in
        [(300, "method = \"exponential_euler\"\nstep = 0.0005\n"), (300, "method = \"exponential_rosenbrock\"\n")]
    {
        let (counts, queue, left) = allocations_per_step(&fed(count, method), 1, 10, 40);
        assert!(left > 0, "fed, {method}: no parcel left while counting");
        let first = FIRST_OURS.lock().unwrap_or_else(|e| e.into_inner()).clone();
        assert!(
            counts.iter().all(|&c| c == 0) && queue == 0,
            "fed, {count} slots, {method}: allocations per doStep {counts:?} ({queue} by a job queue); the first:\n{first}"
        );
    }
}

fn on_its_own_threads() {
    // On a pool our step allocates nothing either (the chunks' results and buffers are kept); what
    // remains is rayon's: handing the step to the pool pushes onto crossbeam's job queue, which
    // allocates a block of job slots when one fills (measured: 3 in 200 doSteps).
    let steps = 200;
    let (counts, queue, left) =
        allocations_per_step(&scene(4000, "method = \"exponential_euler\"\nstep = 0.0005\n"), 2, 3, steps);
    assert!(left > 0, "no parcel left while counting, so the escapes went untested");
    let first = FIRST_OURS.lock().unwrap_or_else(|e| e.into_inner()).clone();
    assert!(counts.iter().all(|&c| c == 0), "our allocations per doStep on a pool {counts:?}; the first:\n{first}");
    // Far fewer than one a step: a block serves 63 jobs.
    assert!(queue <= steps as u64 / 10, "rayon's queue allocated {queue} times in {steps} doSteps");
    // Fed, on the pool: the newcomers are drawn and integrated there too.
    // (Two newcomers a step, so that they arrive on the pool; fewer than leave, so that the cloud
    // does not grow: a cloud that grows into new chunks allocates their buffers, once.)
    let text =
        fed(4000, "method = \"exponential_euler\"\nstep = 0.0005\n").replace("mass_flow = 2e-6", "mass_flow = 4e-6");
    let (counts, _, left) = allocations_per_step(&text, 2, 10, 50);
    assert!(left > 0, "fed on a pool: no parcel left while counting");
    let first = FIRST_OURS.lock().unwrap_or_else(|e| e.into_inner()).clone();
    assert!(
        counts.iter().all(|&c| c == 0),
        "fed, our allocations per doStep on a pool {counts:?}; the first:\n{first}"
    );
}
