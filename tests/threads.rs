//! Each instance's own worker threads: sized by `cloud.threads`, started by the first parallel
//! step, and gone when fmi2FreeInstance returns. Alone in its test binary, so that no other
//! test's threads come and go while it counts this process's.

use std::ffi::CString;

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use particle_drag_test_support::{Log, logger};

static LOG: Log = Log::new();

/// Threads of this process now.
fn threads() -> usize {
    std::fs::read_dir("/proc/self/task").expect("Linux /proc").count()
}

/// Threads of this process once the count has settled at `want`, or after a second: a joined
/// thread can stay listed for a moment while the kernel releases it.
fn threads_settled_at(want: usize) -> usize {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(1);
    loop {
        let now = threads();
        if now == want || std::time::Instant::now() > deadline {
            return now;
        }
        std::thread::yield_now();
    }
}

/// A cloud of 2048 parcels (above the 1024 from which a step runs in parallel).
const SCENE: &str = "[model]\nname = \"Threads\"\n[cloud]\ncount = 2048\nseed = 3\n\
                     radius = { lognormal = { median = 3e-5, geometric_std = 1.5 } }\n\
                     initial_position = { box = { min = [0.0, 0.0, 0.0], max = [1.0, 1.0, 1.0] } }\n\
                     [effects.gravity]\n[solver]\nmethod = \"exponential_euler\"\nstep = 0.01\n";

#[test]
fn a_thousand_instances_run_on_pools_of_their_own_size_and_leave_no_thread_behind() {
    let dir = std::env::temp_dir().join(format!("pdfmu threads {}", std::process::id())).join("resources");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("scene.toml"), SCENE).unwrap();
    let location = CString::new(format!("file://{}", dir.display().to_string().replace(' ', "%20"))).unwrap();
    let layout = particle_drag_fmu::model::layout::Layout::build(
        &particle_drag_fmu::scene::Scene::parse("scene.toml", SCENE).unwrap(),
    )
    .unwrap();
    let guid = CString::new(particle_drag_fmu::description::Description::guid_of(&layout)).unwrap();
    let threads_vr = layout.find("cloud.threads").expect("a cloud has cloud.threads");
    let count_vr = layout.find("cloud.count").expect("cloud.count is on by default");
    let callbacks = fmi2CallbackFunctions {
        logger: logger(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: LOG.environment(),
    };
    let before = threads();
    for k in 0..1000 {
        // 2, 3 or 4 threads, or 0 (rayon's choice: one per core here).
        let asked = [2, 3, 4, 0][k % 4];
        let name = CString::new(format!("cloud{k}")).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                location.as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instance {k}: {:?}", LOG.records());
        unsafe {
            assert_eq!(fmi2SetInteger(c, &threads_vr, 1, &asked), fmi2Status_fmi2OK);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
            // Initialization started no thread: the pool comes with the first parallel step.
            assert_eq!(threads(), before, "instance {k} started threads before its first step");
            assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), fmi2Status_fmi2OK);
            let want = if asked == 0 { std::thread::available_parallelism().unwrap().get() } else { asked as usize };
            assert_eq!(threads(), before + want, "instance {k}: cloud.threads = {asked}");
            let mut count = 0;
            assert_eq!(fmi2GetInteger(c, &count_vr, 1, &mut count), fmi2Status_fmi2OK);
            assert_eq!(count, 2048);
            fmi2FreeInstance(c);
        }
        // fmi2FreeInstance joined the pool: every one of its threads has ended.
        assert_eq!(threads_settled_at(before), before, "instance {k} left threads behind");
    }
    std::fs::remove_dir_all(dir.parent().unwrap()).ok();
}
