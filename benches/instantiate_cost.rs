//! What fmi2Instantiate costs for a cloud scene of 10³…10⁵ parcels: its time (median of several
//! calls, each instance freed again), the memory it allocates on the way (peak) and keeps (the
//! instance), and, for comparison, what initialization then costs (fmi2SetupExperiment, Enter- and
//! ExitInitializationMode: the cloud is drawn there). The goal (issue O): a 10⁵-parcel scene
//! instantiated in at most 5 ms, with memory that grows with the count only by the cloud itself.
//!
//! `cargo bench --bench instantiate_cost`. Prints one row per cloud size; nothing is asserted
//! (timings belong here, not in a test).

use std::alloc::{GlobalAlloc, Layout as AllocLayout, System};
use std::ffi::CString;
use std::sync::atomic::{AtomicIsize, AtomicUsize, Ordering};
use std::time::Instant;

use fmi_sys::fmi2::*;
use particle_drag_fmu::description::Description;
use particle_drag_fmu::fmi2::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance, fmi2Instantiate,
    fmi2SetupExperiment,
};
use particle_drag_fmu::model::layout::Layout;
use particle_drag_fmu::scene::Scene;
use particle_drag_test_support::{Log, logger};

/// The system allocator, keeping the bytes in use and their peak.
struct Measuring;

static IN_USE: AtomicIsize = AtomicIsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(bytes: usize) {
    let now = IN_USE.fetch_add(bytes as isize, Ordering::Relaxed) + bytes as isize;
    PEAK.fetch_max(now.max(0) as usize, Ordering::Relaxed);
}

unsafe impl GlobalAlloc for Measuring {
    unsafe fn alloc(&self, layout: AllocLayout) -> *mut u8 {
        grew(layout.size());
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: AllocLayout) {
        IN_USE.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: AllocLayout, new_size: usize) -> *mut u8 {
        IN_USE.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        grew(new_size);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Measuring = Measuring;

static LOG: Log = Log::new();

/// A drawn cloud of `count` parcels: log-normal radii, uniform densities, positions in a box.
fn scene(count: usize) -> String {
    format!(
        "[model]\nname = \"Instantiate\"\n[fluid]\nvelocity = [0.0, 0.0, 0.3]\n[cloud]\ncount = {count}\nseed = 1\n\
         radius = {{ lognormal = {{ median = 3e-5, geometric_std = 1.6, min = 1e-5, max = 1e-4 }} }}\n\
         density = {{ uniform = {{ min = 2000.0, max = 3000.0 }} }}\n\
         initial_position = {{ box = {{ min = [0.0, 0.0, 0.0], max = [1.0, 1.0, 1.0] }} }}\n\
         [cloud.domain]\nmin = [-1.0, -1.0, -1.0]\nmax = [2.0, 2.0, 2.0]\nfaces = [\"top\", \"bottom\"]\n\
         [effects.gravity]\n"
    )
}

/// The 10⁵-parcel cloud's doStep through the C ABI, with the default threads: drag and gravity,
/// exponential Euler at 1e-4 s (10 internal steps per doStep of 1 ms), and the default method.
/// Only C calls that every build of the FMU has, so that two builds' binaries can be compared.
fn do_steps(root: &std::path::Path, callbacks: &fmi2CallbackFunctions) {
    println!();
    println!("fmi2DoStep of 10⁵ parcels (1 ms each, after 3 unmeasured; default threads), median of 15:");
    println!();
    println!("| method | doStep [ms] | per parcel [ns] |");
    println!("|---|---:|---:|");
    for (label, solver) in [
        ("exponential Euler, 10 internal steps", "[solver]\nmethod = \"exponential_euler\"\nstep = 1e-4\n"),
        ("default (exponential Rosenbrock)", ""),
    ] {
        let text = format!("{}{solver}", scene(100_000));
        let dir = root.join(format!("step {}", label.len())).join("resources");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("scene.toml"), &text).unwrap();
        let location = CString::new(format!("file://{}", dir.display().to_string().replace(' ', "%20"))).unwrap();
        let layout = Layout::build(&Scene::parse("scene.toml", &text).unwrap()).unwrap();
        let guid = CString::new(Description::guid_of(&layout)).unwrap();
        // SAFETY: valid C strings and callbacks that outlive the instance; the instance is live
        // until freed at the end.
        let mut times = unsafe {
            let c = fmi2Instantiate(
                c"step".as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                location.as_ptr(),
                callbacks,
                0,
                0,
            );
            assert!(!c.is_null(), "{:?}", LOG.records());
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
            let mut times = Vec::new();
            for k in 0..18 {
                let start = Instant::now();
                assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, 1), fmi2Status_fmi2OK);
                if k >= 3 {
                    times.push(start.elapsed().as_secs_f64());
                }
            }
            fmi2FreeInstance(c);
            times
        };
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        println!("| {label} | {:.2} | {:.0} |", median * 1e3, median / 1e5 * 1e9);
    }
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let callbacks = fmi2CallbackFunctions {
        logger: logger(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: LOG.environment(),
    };
    let root = std::env::temp_dir().join(format!("pdfmu instantiate {}", std::process::id()));
    println!("fmi2Instantiate of a drawn cloud scene (resources/scene.toml read, layout built, GUID computed and");
    println!("checked), then initialization (which draws the cloud) and fmi2FreeInstance; medians of the runs;");
    println!("memory from a counting allocator, during fmi2Instantiate:");
    println!();
    println!(
        "| parcels | runs | fmi2Instantiate [ms] | the GUID alone [ms] | peak allocated [kB] | kept [kB] | initialization [ms] |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|");
    for count in [1_000, 10_000, 100_000] {
        let text = scene(count);
        let dir = root.join(count.to_string()).join("resources");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("scene.toml"), &text).unwrap();
        let location = CString::new(format!("file://{}", dir.display().to_string().replace(' ', "%20"))).unwrap();
        let layout = Layout::build(&Scene::parse("scene.toml", &text).unwrap()).unwrap();
        let guid = CString::new(Description::guid_of(&layout)).unwrap();
        let runs = if count >= 100_000 { 11 } else { 31 };
        let (mut times, mut guid_times, mut init_times) = (Vec::new(), Vec::new(), Vec::new());
        let (mut peak, mut kept) = (0usize, 0isize);
        for _ in 0..runs {
            let start = Instant::now();
            std::hint::black_box(Description::guid_of(&layout));
            guid_times.push(start.elapsed().as_secs_f64());
            let before = IN_USE.load(Ordering::Relaxed);
            PEAK.store(before.max(0) as usize, Ordering::Relaxed);
            let start = Instant::now();
            // SAFETY: valid C strings, and callbacks that outlive the instance.
            let c = unsafe {
                fmi2Instantiate(
                    c"bench".as_ptr(),
                    fmi2Type_fmi2CoSimulation,
                    guid.as_ptr(),
                    location.as_ptr(),
                    &callbacks,
                    0,
                    0,
                )
            };
            times.push(start.elapsed().as_secs_f64());
            assert!(!c.is_null(), "{:?}", LOG.records());
            peak = PEAK.load(Ordering::Relaxed) - before.max(0) as usize;
            kept = IN_USE.load(Ordering::Relaxed) - before;
            let start = Instant::now();
            // SAFETY: a live instance.
            unsafe {
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
                assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
                assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
            }
            init_times.push(start.elapsed().as_secs_f64());
            // SAFETY: a live instance, freed once.
            unsafe { fmi2FreeInstance(c) };
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2] * 1e3
        };
        println!(
            "| {count} | {runs} | {:.3} | {:.4} | {:.1} | {:.1} | {:.2} |",
            median(&mut times),
            median(&mut guid_times),
            peak as f64 / 1e3,
            kept as f64 / 1e3,
            median(&mut init_times)
        );
    }
    do_steps(&root, &callbacks);
    std::fs::remove_dir_all(root).ok();
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!();
    println!("load average: {}", load.split_whitespace().take(3).collect::<Vec<_>>().join(" "));
}
