//! The exported `extern "C"` functions, called in-process exactly as a C master would call
//! them: raw pointers, NULLs, bad arguments, unsupported functions, status queries, and many
//! instances.
//!
//! The logger in `fmi2CallbackFunctions` is variadic (`printf`-like). Stable Rust cannot define
//! a variadic function, but on the x86-64 System V and AArch64 (non-Apple) ABIs variadic
//! arguments are passed exactly like named ones, and this FMU always calls the logger as
//! `logger(env, name, status, category, "%s", text)`. So a collecting logger is an ordinary
//! `extern "C"` function with a sixth `const char*` parameter, cast to the variadic type. On
//! other targets the tests fall back to fmi-sys' C `callback_logger_handler` and skip the
//! assertions on log content.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::{CStr, CString, c_void};
use std::ptr::{null, null_mut};
use std::str::FromStr;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use fmi_schema::fmi2::Fmi2ModelDescription;
use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;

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

/// Whether the collecting logger works on this target (see the module documentation).
const COLLECTS: bool = cfg!(any(target_arch = "x86_64", all(target_arch = "aarch64", not(target_vendor = "apple"))));

/// One message delivered to the logger.
#[derive(Clone, Debug)]
struct Record {
    instance: String,
    status: fmi2Status,
    category: String,
    message: String,
}

/// The logger's environment: a marker to check that the FMU hands back the pointer it was
/// given, and the messages.
struct Log {
    magic: u64,
    records: Mutex<Vec<Record>>,
}

const MAGIC: u64 = 0x5041_5254_4943_4c45;
static BAD_ENVIRONMENT: AtomicBool = AtomicBool::new(false);

unsafe fn text(p: fmi2String) -> String {
    if p.is_null() { "<NULL>".into() } else { unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned() }
}

/// The collecting logger, with the one variadic argument this FMU passes as a named parameter.
unsafe extern "C" fn collect(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    arg: fmi2String,
) {
    let log = env as *const Log;
    if log.is_null() || unsafe { (*log).magic } != MAGIC {
        BAD_ENVIRONMENT.store(true, Ordering::SeqCst);
        return;
    }
    let message = unsafe { text(message) };
    // Only "%s" is expanded; any other format is recorded as it is (and flagged by the tests).
    let message = if message == "%s" { unsafe { text(arg) } } else { format!("<format {message:?}>") };
    let record = Record { instance: unsafe { text(instance) }, status, category: unsafe { text(category) }, message };
    unsafe { &*log }.records.lock().unwrap().push(record);
}

type Variadic = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
type Fixed = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);

fn logger() -> fmi2CallbackLogger {
    if COLLECTS {
        // SAFETY: on these ABIs a variadic call with one pointer argument after `message` passes
        // it where a sixth named pointer parameter is read (module documentation).
        Some(unsafe { std::mem::transmute::<Fixed, Variadic>(collect) })
    } else {
        Some(fmi_sys::fmi2::logger::callback_logger_handler)
    }
}

unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// A master: callbacks with a collecting logger.
struct Master {
    log: Box<Log>,
    callbacks: Box<fmi2CallbackFunctions>,
    guid: CString,
    md: Fmi2ModelDescription,
}

impl Master {
    fn new() -> Master {
        let log = Box::new(Log { magic: MAGIC, records: Mutex::new(Vec::new()) });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        });
        let md = Fmi2ModelDescription::from_str(particle_drag_fmu::description::model_description())
            .expect("the FMU's modelDescription.xml parses");
        assert_eq!(md.guid, particle_drag_fmu::description::guid());
        Master { log, callbacks, guid: CString::new(particle_drag_fmu::description::guid()).unwrap(), md }
    }

    fn vr(&self, name: &str) -> fmi2ValueReference {
        self.md.model_variable_by_name(name).unwrap_or_else(|_| panic!("no variable {name}")).value_reference
    }

    fn categories(&self) -> Vec<String> {
        self.md
            .log_categories
            .as_ref()
            .map(|c| c.categories.iter().map(|c| c.name.clone()).collect())
            .unwrap_or_default()
    }

    fn records(&self) -> Vec<Record> {
        assert!(!BAD_ENVIRONMENT.load(Ordering::SeqCst), "the logger got a componentEnvironment it was not given");
        let records = self.log.records.lock().unwrap().clone();
        let declared = self.categories();
        for r in &records {
            assert!(declared.contains(&r.category), "logged with undeclared category {:?}: {r:?}", r.category);
            assert!(!r.message.starts_with("<format"), "the logger was called with a format other than \"%s\": {r:?}");
        }
        records
    }

    fn clear(&self) {
        self.log.records.lock().unwrap().clear();
    }

    fn raw_instantiate(
        &self,
        name: fmi2String,
        kind: fmi2Type,
        guid: fmi2String,
        resources: fmi2String,
        callbacks: *const fmi2CallbackFunctions,
        logging_on: bool,
    ) -> fmi2Component {
        unsafe {
            fmi2Instantiate(name, kind, guid, resources, callbacks, fmi2False as fmi2Boolean, logging_on as fmi2Boolean)
        }
    }

    /// A Co-Simulation instance with the right GUID and no resources.
    fn instantiate(&self, name: &CStr, logging_on: bool) -> Instance {
        let c = self.raw_instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            self.guid.as_ptr(),
            null(),
            &*self.callbacks,
            logging_on,
        );
        assert!(!c.is_null(), "fmi2Instantiate({name:?}) returned NULL: {:?}", self.records());
        Instance(c)
    }

    /// An instance in StepComplete at t = 0.
    fn initialized(&self, name: &CStr) -> Instance {
        let i = self.instantiate(name, false);
        unsafe {
            ok(fmi2SetupExperiment(i.0, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
            ok(fmi2EnterInitializationMode(i.0), "fmi2EnterInitializationMode");
            ok(fmi2ExitInitializationMode(i.0), "fmi2ExitInitializationMode");
        }
        i
    }
}

/// An instance, freed on drop.
struct Instance(fmi2Component);

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) };
    }
}

fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2OK, "{what}");
}

fn error(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2Error, "{what}: expected fmi2Error");
}

/// After an fmi2Error: fmi2DoStep is refused, fmi2Reset works and a run then succeeds.
fn assert_recovers(m: &Master, i: &Instance, what: &str) {
    unsafe {
        error(fmi2DoStep(i.0, 0.0, 0.01, 1), &format!("{what}, then fmi2DoStep"));
        ok(fmi2Reset(i.0), &format!("{what}, then fmi2Reset"));
        ok(fmi2SetupExperiment(i.0, 0, 0.0, 0.0, 0, 0.0), what);
        ok(fmi2EnterInitializationMode(i.0), what);
        let v0 = 1.0;
        ok(fmi2SetReal(i.0, &m.vr("particle.initial_velocity.x"), 1, &v0), what);
        ok(fmi2ExitInitializationMode(i.0), what);
        let mut t = 0.0;
        for _ in 0..10 {
            ok(fmi2DoStep(i.0, t, 0.01, 1), what);
            t += 0.01;
        }
        let mut v = f64::NAN;
        ok(fmi2GetReal(i.0, &m.vr("particle.velocity.x"), 1, &mut v), what);
        assert!(v > 0.0 && v < v0, "{what}: after recovery v.x = {v}");
    }
}

// ---------------------------------------------------------------------------------------------

#[test]
fn instantiate_refuses_bad_arguments() {
    let m = Master::new();
    let name = c"bad";
    let guid = m.guid.as_ptr();
    let cs = fmi2Type_fmi2CoSimulation;
    let cb: *const fmi2CallbackFunctions = &*m.callbacks;
    let no_logger = fmi2CallbackFunctions { logger: None, ..*m.callbacks };
    // (what, name, type, GUID, resource location, callbacks, keyword the log must mention)
    let cases: Vec<(&str, fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, Option<&str>)> = vec![
        ("Model Exchange", name.as_ptr(), fmi2Type_fmi2ModelExchange, guid, null(), cb, Some("type")),
        ("fmuType 7", name.as_ptr(), 7, guid, null(), cb, Some("type")),
        ("wrong GUID", name.as_ptr(), cs, c"{00000000-0000-0000-0000-000000000000}".as_ptr(), null(), cb, Some("guid")),
        ("empty GUID", name.as_ptr(), cs, c"".as_ptr(), null(), cb, Some("guid")),
        ("NULL GUID", name.as_ptr(), cs, null(), null(), cb, Some("guid")),
        ("NULL instance name", null(), cs, guid, null(), cb, Some("name")),
        ("empty instance name", c"".as_ptr(), cs, guid, null(), cb, Some("name")),
        ("http: resources", name.as_ptr(), cs, guid, c"http://example.com/resources".as_ptr(), cb, Some("resource")),
        ("plain path resources", name.as_ptr(), cs, guid, c"/tmp/resources".as_ptr(), cb, Some("resource")),
        ("Windows path resources", name.as_ptr(), cs, guid, c"C:\\fmu\\resources".as_ptr(), cb, Some("resource")),
        ("NULL callbacks", name.as_ptr(), cs, guid, null(), null(), None),
        ("NULL logger", name.as_ptr(), cs, guid, null(), &no_logger, None),
    ];
    for (what, name, kind, guid, resources, callbacks, keyword) in cases {
        m.clear();
        let c = m.raw_instantiate(name, kind, guid, resources, callbacks, false);
        assert!(c.is_null(), "{what}: fmi2Instantiate accepted it");
        let records = m.records();
        match keyword {
            Some(keyword) if COLLECTS => {
                let errors: Vec<_> = records.iter().filter(|r| r.status == fmi2Status_fmi2Error).collect();
                assert!(!errors.is_empty(), "{what}: refused without an fmi2Error log message: {records:?}");
                assert!(
                    errors.iter().any(|r| r.message.to_lowercase().contains(keyword)),
                    "{what}: the message does not say what is wrong ({keyword}): {errors:?}"
                );
            }
            _ => assert!(records.is_empty(), "{what}: logged through a logger it was not given: {records:?}"),
        }
    }
}

#[test]
fn instantiate_accepts_null_and_file_resource_locations() {
    let m = Master::new();
    for resources in
        [None, Some(c"file:///tmp"), Some(c"file:///tmp/"), Some(c"file:/tmp/resources"), Some(c"FILE:///TMP")]
    {
        m.clear();
        let c = m.raw_instantiate(
            c"resources".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            m.guid.as_ptr(),
            resources.map_or(null(), CStr::as_ptr),
            &*m.callbacks,
            false,
        );
        assert!(!c.is_null(), "fmuResourceLocation {resources:?} refused: {:?}", m.records());
        let i = Instance(c);
        unsafe {
            ok(fmi2SetupExperiment(i.0, 0, 0.0, 0.0, 0, 0.0), "setup");
            ok(fmi2EnterInitializationMode(i.0), "enter");
            ok(fmi2ExitInitializationMode(i.0), "exit");
            ok(fmi2DoStep(i.0, 0.0, 0.01, 1), "step");
        }
        let errors: Vec<_> = m.records().into_iter().filter(|r| r.status != fmi2Status_fmi2OK).collect();
        assert!(errors.is_empty(), "{resources:?}: {errors:?}");
    }
    // Without memory callbacks (canNotUseMemoryManagementFunctions = true).
    let bare = fmi2CallbackFunctions { allocateMemory: None, freeMemory: None, ..*m.callbacks };
    let c = m.raw_instantiate(c"bare".as_ptr(), fmi2Type_fmi2CoSimulation, m.guid.as_ptr(), null(), &bare, false);
    assert!(!c.is_null(), "refused without allocateMemory/freeMemory: {:?}", m.records());
    drop(Instance(c));
}

#[test]
fn version_and_types_platform() {
    let version = unsafe { CStr::from_ptr(fmi2GetVersion()) };
    let platform = unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) };
    assert_eq!(version.to_str().unwrap(), "2.0");
    assert_eq!(platform.to_str().unwrap(), "default");
    // The same as the standard header's macros.
    assert_eq!(version.to_bytes_with_nul(), fmi2Version);
    assert_eq!(platform.to_bytes_with_nul(), fmi2TypesPlatform);
    // Static strings: stable across calls and instances.
    let m = Master::new();
    let _i = m.instantiate(c"v", false);
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }, version);
}

#[test]
fn null_arrays_with_nvr_above_zero_are_errors() {
    let m = Master::new();
    let real = m.vr("particle.velocity.x");
    let int = m.vr("solver.steps");
    let flag = m.vr("gravity.enabled");
    let radius = m.vr("particle.radius");
    type Get = unsafe fn(fmi2Component, *const fmi2ValueReference, bool) -> fmi2Status;
    // Getters in StepComplete; `null_vr` picks which array is NULL (the other is valid).
    let getters: [(&str, fmi2ValueReference, Get); 4] = [
        ("fmi2GetReal", real, |c, vr, null_vr| unsafe {
            let mut v = [0.0; 2];
            fmi2GetReal(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
        ("fmi2GetInteger", int, |c, vr, null_vr| unsafe {
            let mut v = [0; 2];
            fmi2GetInteger(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
        ("fmi2GetBoolean", flag, |c, vr, null_vr| unsafe {
            let mut v = [0; 2];
            fmi2GetBoolean(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
        ("fmi2GetString", real, |c, vr, null_vr| unsafe {
            let mut v = [null(); 2];
            fmi2GetString(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_mut_ptr() } else { null_mut() })
        }),
    ];
    for (what, vr, call) in getters {
        let vrs = [vr, vr];
        for null_vr in [true, false] {
            let i = m.initialized(c"null-get");
            let which = if null_vr { "vr" } else { "value" };
            error(unsafe { call(i.0, vrs.as_ptr(), null_vr) }, &format!("{what} with NULL {which}[] and nvr = 2"));
            assert_recovers(&m, &i, &format!("{what} with NULL {which}[]"));
        }
        // Both NULL.
        let i = m.initialized(c"null-get");
        let status = unsafe {
            match what {
                "fmi2GetReal" => fmi2GetReal(i.0, null(), 1, null_mut()),
                "fmi2GetInteger" => fmi2GetInteger(i.0, null(), 1, null_mut()),
                "fmi2GetBoolean" => fmi2GetBoolean(i.0, null(), 1, null_mut()),
                _ => fmi2GetString(i.0, null(), 1, null_mut()),
            }
        };
        error(status, &format!("{what} with both arrays NULL"));
        assert_recovers(&m, &i, &format!("{what} with both arrays NULL"));
    }
    // The same getters with valid arrays are fine (so the errors above are the NULLs').
    let i = m.initialized(c"valid-get");
    unsafe {
        let (mut r, mut n, mut b) = ([0.0; 2], [0; 2], [0; 2]);
        ok(fmi2GetReal(i.0, [real, real].as_ptr(), 2, r.as_mut_ptr()), "fmi2GetReal");
        ok(fmi2GetInteger(i.0, [int, int].as_ptr(), 2, n.as_mut_ptr()), "fmi2GetInteger");
        ok(fmi2GetBoolean(i.0, [flag, flag].as_ptr(), 2, b.as_mut_ptr()), "fmi2GetBoolean");
    }

    // Setters, before initialization (when parameters may be set).
    type Set = unsafe fn(fmi2Component, *const fmi2ValueReference, bool) -> fmi2Status;
    let setters: [(&str, fmi2ValueReference, Set); 4] = [
        ("fmi2SetReal", radius, |c, vr, null_vr| unsafe {
            let v = [1e-4; 2];
            fmi2SetReal(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
        ("fmi2SetInteger", int, |c, vr, null_vr| unsafe {
            let v = [1; 2];
            fmi2SetInteger(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
        ("fmi2SetBoolean", flag, |c, vr, null_vr| unsafe {
            let v = [1; 2];
            fmi2SetBoolean(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
        ("fmi2SetString", radius, |c, vr, null_vr| unsafe {
            let v = [c"x".as_ptr(); 2];
            fmi2SetString(c, if null_vr { null() } else { vr }, 2, if null_vr { v.as_ptr() } else { null() })
        }),
    ];
    for (what, vr, call) in setters {
        let vrs = [vr, vr];
        for null_vr in [true, false] {
            let i = m.instantiate(c"null-set", false);
            let which = if null_vr { "vr" } else { "value" };
            error(unsafe { call(i.0, vrs.as_ptr(), null_vr) }, &format!("{what} with NULL {which}[] and nvr = 2"));
            assert_recovers(&m, &i, &format!("{what} with NULL {which}[]"));
        }
    }
    let i = m.instantiate(c"valid-set", false);
    unsafe {
        ok(fmi2SetReal(i.0, [radius, radius].as_ptr(), 2, [1e-4, 1e-4].as_ptr()), "fmi2SetReal");
        ok(fmi2SetBoolean(i.0, [flag, flag].as_ptr(), 2, [1, 0].as_ptr()), "fmi2SetBoolean");
    }
}

#[test]
fn nvr_zero_with_null_arrays_is_ok() {
    let m = Master::new();
    for stage in ["Instantiated", "StepComplete"] {
        let i = if stage == "Instantiated" { m.instantiate(c"zero", false) } else { m.initialized(c"zero") };
        unsafe {
            ok(fmi2SetReal(i.0, null(), 0, null()), &format!("fmi2SetReal nvr = 0 in {stage}"));
            ok(fmi2SetInteger(i.0, null(), 0, null()), &format!("fmi2SetInteger nvr = 0 in {stage}"));
            ok(fmi2SetBoolean(i.0, null(), 0, null()), &format!("fmi2SetBoolean nvr = 0 in {stage}"));
            ok(fmi2SetString(i.0, null(), 0, null()), &format!("fmi2SetString nvr = 0 in {stage}"));
            if stage == "StepComplete" {
                ok(fmi2GetReal(i.0, null(), 0, null_mut()), "fmi2GetReal nvr = 0");
                ok(fmi2GetInteger(i.0, null(), 0, null_mut()), "fmi2GetInteger nvr = 0");
                ok(fmi2GetBoolean(i.0, null(), 0, null_mut()), "fmi2GetBoolean nvr = 0");
                ok(fmi2GetString(i.0, null(), 0, null_mut()), "fmi2GetString nvr = 0");
                // Nothing went wrong: stepping goes on.
                ok(fmi2DoStep(i.0, 0.0, 0.01, 1), "fmi2DoStep after the empty calls");
            } else {
                ok(fmi2SetupExperiment(i.0, 0, 0.0, 0.0, 0, 0.0), "setup after the empty calls");
            }
        }
    }
}

#[test]
fn null_instance_is_an_error_everywhere() {
    let c: fmi2Component = null_mut();
    let vr = 0;
    let (mut r, mut n, mut b, mut s) = (0.0, 0, 0, null());
    let (dv_known, mut dv_unknown) = (1.0, 0.0);
    let mut st: fmi2Status = 0;
    let mut state: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let order = 1;
    unsafe {
        let calls: Vec<(&str, fmi2Status)> = vec![
            ("fmi2SetDebugLogging", fmi2SetDebugLogging(c, 1, 0, null())),
            ("fmi2SetupExperiment", fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)),
            ("fmi2EnterInitializationMode", fmi2EnterInitializationMode(c)),
            ("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c)),
            ("fmi2Terminate", fmi2Terminate(c)),
            ("fmi2Reset", fmi2Reset(c)),
            ("fmi2GetReal", fmi2GetReal(c, &vr, 1, &mut r)),
            ("fmi2GetInteger", fmi2GetInteger(c, &vr, 1, &mut n)),
            ("fmi2GetBoolean", fmi2GetBoolean(c, &vr, 1, &mut b)),
            ("fmi2GetString", fmi2GetString(c, &vr, 1, &mut s)),
            ("fmi2SetReal", fmi2SetReal(c, &vr, 1, &r)),
            ("fmi2SetInteger", fmi2SetInteger(c, &vr, 1, &n)),
            ("fmi2SetBoolean", fmi2SetBoolean(c, &vr, 1, &b)),
            ("fmi2SetString", fmi2SetString(c, &vr, 1, &s)),
            ("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut state)),
            ("fmi2SetFMUstate", fmi2SetFMUstate(c, state)),
            ("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut state)),
            ("fmi2SerializedFMUstateSize", fmi2SerializedFMUstateSize(c, state, &mut size)),
            (
                "fmi2GetDirectionalDerivative",
                fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &dv_known, &mut dv_unknown),
            ),
            ("fmi2SetRealInputDerivatives", fmi2SetRealInputDerivatives(c, &vr, 1, &order, &r)),
            ("fmi2GetRealOutputDerivatives", fmi2GetRealOutputDerivatives(c, &vr, 1, &order, &mut r)),
            ("fmi2DoStep", fmi2DoStep(c, 0.0, 0.01, 1)),
            ("fmi2CancelStep", fmi2CancelStep(c)),
            ("fmi2GetStatus", fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut st)),
            ("fmi2GetRealStatus", fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r)),
            ("fmi2GetIntegerStatus", fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut n)),
            ("fmi2GetBooleanStatus", fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut b)),
            ("fmi2GetStringStatus", fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut s)),
        ];
        for (what, status) in calls {
            error(status, &format!("{what}(NULL, ...)"));
        }
        // Freeing NULL is a no-op.
        fmi2FreeInstance(null_mut());
    }
}

#[test]
fn set_debug_logging_checks_categories() {
    let m = Master::new();
    let declared = m.categories();
    assert!(!declared.is_empty(), "the model description declares no LogCategories");
    let set = |i: &Instance, on: bool, names: &[&CStr]| {
        let ptrs: Vec<fmi2String> = names.iter().map(|n| n.as_ptr()).collect();
        unsafe {
            fmi2SetDebugLogging(
                i.0,
                on as fmi2Boolean,
                ptrs.len(),
                if ptrs.is_empty() { null() } else { ptrs.as_ptr() },
            )
        }
    };
    let owned: Vec<CString> = declared.iter().map(|n| CString::new(n.as_str()).unwrap()).collect();
    let all: Vec<&CStr> = owned.iter().map(CString::as_c_str).collect();

    // Unknown names are refused, also next to known ones and with printf conversions in them.
    for names in [vec![c"logNothing"], vec![all[0], c"logNothing"], vec![c"%s%s%s%n%n"], vec![c""]] {
        let i = m.instantiate(c"log", false);
        m.clear();
        error(set(&i, true, &names), &format!("fmi2SetDebugLogging({names:?})"));
        if COLLECTS && !names[names.len() - 1].is_empty() {
            let last = names[names.len() - 1].to_str().unwrap();
            assert!(
                m.records().iter().any(|r| r.status == fmi2Status_fmi2Error && r.message.contains(last)),
                "no error message naming {last:?}: {:?}",
                m.records()
            );
        }
        unsafe { ok(fmi2Reset(i.0), "reset after a refused fmi2SetDebugLogging") };
    }
    // NULL array or a NULL name.
    let i = m.instantiate(c"log", false);
    error(unsafe { fmi2SetDebugLogging(i.0, 1, 2, null()) }, "fmi2SetDebugLogging with NULL categories and n = 2");
    let i = m.instantiate(c"log", false);
    let with_null = [all[0].as_ptr(), null()];
    error(unsafe { fmi2SetDebugLogging(i.0, 1, 2, with_null.as_ptr()) }, "fmi2SetDebugLogging with a NULL name");

    // Every declared category, one at a time, all together and none (= all), on and off.
    let i = m.instantiate(c"log", false);
    for on in [true, false] {
        for name in &all {
            ok(set(&i, on, &[name]), &format!("fmi2SetDebugLogging({on}, {name:?})"));
        }
        ok(set(&i, on, &all), &format!("fmi2SetDebugLogging({on}, all declared)"));
        ok(set(&i, on, &[]), &format!("fmi2SetDebugLogging({on}, none)"));
    }
    // And in every other state.
    let i = m.initialized(c"log");
    ok(set(&i, true, &all), "fmi2SetDebugLogging in StepComplete");
}

#[test]
fn debug_logging_switches_call_messages() {
    if !COLLECTS {
        return;
    }
    let m = Master::new();
    let calls_of =
        |name: &str| -> usize { m.records().iter().filter(|r| r.category == "logCalls" && r.instance == name).count() };
    let step = |i: &Instance, t: f64| unsafe { ok(fmi2DoStep(i.0, t, 0.01, 1), "fmi2DoStep") };

    // loggingOn = false: no debug messages.
    let quiet = m.initialized(c"quiet");
    m.clear();
    step(&quiet, 0.0);
    assert_eq!(calls_of("quiet"), 0, "debug messages with loggingOn = false: {:?}", m.records());
    // Switched on by category.
    unsafe { ok(fmi2SetDebugLogging(quiet.0, 1, 1, [c"logCalls".as_ptr()].as_ptr()), "on") };
    step(&quiet, 0.01);
    assert!(calls_of("quiet") >= 1, "no logCalls message after switching it on: {:?}", m.records());
    // And off again.
    unsafe { ok(fmi2SetDebugLogging(quiet.0, 0, 1, [c"logCalls".as_ptr()].as_ptr()), "off") };
    m.clear();
    step(&quiet, 0.02);
    assert_eq!(calls_of("quiet"), 0, "logCalls messages after switching it off: {:?}", m.records());

    // loggingOn = true at instantiation: debug messages from the start, under the instance's
    // own name.
    let loud = m.instantiate(c"loud", true);
    unsafe {
        ok(fmi2SetupExperiment(loud.0, 0, 0.0, 0.0, 0, 0.0), "setup");
        ok(fmi2EnterInitializationMode(loud.0), "enter");
        ok(fmi2ExitInitializationMode(loud.0), "exit");
    }
    m.clear();
    step(&loud, 0.0);
    assert!(calls_of("loud") >= 1, "no logCalls message with loggingOn = true: {:?}", m.records());
    assert_eq!(calls_of("quiet"), 0);
    // Errors are logged whatever the debug settings, under the instance's name.
    m.clear();
    error(unsafe { fmi2DoStep(quiet.0, 99.0, 0.01, 1) }, "step from a wrong time");
    let records = m.records();
    assert!(
        records
            .iter()
            .any(|r| r.status == fmi2Status_fmi2Error && r.instance == "quiet" && r.category == "logStatusError"),
        "fmi2Error without a logStatusError message: {records:?}"
    );
}

#[test]
fn unsupported_functions_are_errors() {
    let m = Master::new();
    let cs = m.md.co_simulation.as_ref().expect("a CoSimulation interface");
    let real = m.vr("particle.velocity.x");
    let input = m.vr("fluid.velocity.x");
    // What the model description declares unsupported must be refused. (Capabilities the
    // description declares are not this test's business.)
    let no_state = !cs.can_get_and_set_fmu_state.unwrap_or(false);
    let no_serialize = !cs.can_serialize_fmu_state.unwrap_or(false);
    let no_directional = !cs.provides_directional_derivative.unwrap_or(false);
    let no_input_derivatives = !cs.can_interpolate_inputs.unwrap_or(false);
    let no_output_derivatives = cs.max_output_derivative_order.unwrap_or(0) == 0;
    let synchronous = !cs.can_run_asynchronuously.unwrap_or(false);
    type Call = unsafe fn(fmi2Component, fmi2ValueReference, fmi2ValueReference) -> fmi2Status;
    let calls: [(&str, bool, Call); 10] = [
        ("fmi2GetFMUstate", no_state, |c, _, _| unsafe {
            let mut s: fmi2FMUstate = null_mut();
            fmi2GetFMUstate(c, &mut s)
        }),
        ("fmi2SetFMUstate", no_state, |c, _, _| unsafe { fmi2SetFMUstate(c, null_mut()) }),
        ("fmi2FreeFMUstate", no_state, |c, _, _| unsafe {
            let mut s: fmi2FMUstate = null_mut();
            fmi2FreeFMUstate(c, &mut s)
        }),
        ("fmi2SerializedFMUstateSize", no_serialize, |c, _, _| unsafe {
            let mut size = 0;
            fmi2SerializedFMUstateSize(c, null_mut(), &mut size)
        }),
        ("fmi2SerializeFMUstate", no_serialize, |c, _, _| unsafe {
            let mut buf = [0 as fmi2Byte; 64];
            fmi2SerializeFMUstate(c, null_mut(), buf.as_mut_ptr(), buf.len())
        }),
        ("fmi2DeSerializeFMUstate", no_serialize, |c, _, _| unsafe {
            let buf = [0 as fmi2Byte; 64];
            let mut s: fmi2FMUstate = null_mut();
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), buf.len(), &mut s)
        }),
        ("fmi2GetDirectionalDerivative", no_directional, |c, out, inp| unsafe {
            let (dv, mut du) = (1.0, 0.0);
            fmi2GetDirectionalDerivative(c, &out, 1, &inp, 1, &dv, &mut du)
        }),
        ("fmi2SetRealInputDerivatives", no_input_derivatives, |c, _, inp| unsafe {
            let (order, value) = (1, 0.5);
            fmi2SetRealInputDerivatives(c, &inp, 1, &order, &value)
        }),
        ("fmi2GetRealOutputDerivatives", no_output_derivatives, |c, out, _| unsafe {
            let (order, mut value) = (1, 0.0);
            fmi2GetRealOutputDerivatives(c, &out, 1, &order, &mut value)
        }),
        // Without asynchronous stepping there is never a step in progress to cancel.
        ("fmi2CancelStep", synchronous, |c, _, _| unsafe { fmi2CancelStep(c) }),
    ];
    let mut skipped = Vec::new();
    for (what, unsupported, call) in calls {
        if !unsupported {
            skipped.push(what);
            continue;
        }
        let i = m.initialized(c"unsupported");
        unsafe { ok(fmi2DoStep(i.0, 0.0, 0.01, 1), "a first step") };
        m.clear();
        error(unsafe { call(i.0, real, input) }, what);
        if COLLECTS {
            assert!(
                m.records().iter().any(|r| r.status == fmi2Status_fmi2Error),
                "{what}: refused without a log message"
            );
        }
        assert_recovers(&m, &i, what);
    }
    if !skipped.is_empty() {
        eprintln!("declared supported by modelDescription.xml, not checked here: {skipped:?}");
    }
}

#[test]
fn status_queries() {
    let m = Master::new();
    let i = m.initialized(c"status");
    let mut t = 0.0;
    for _ in 0..3 {
        unsafe { ok(fmi2DoStep(i.0, t, 0.01, 1), "step") };
        t += 0.01;
    }
    unsafe {
        // fmi2DoStep never returns fmi2Pending, so there is no asynchronous status to give.
        let mut st: fmi2Status = 99;
        assert_eq!(
            fmi2GetStatus(i.0, fmi2StatusKind_fmi2DoStepStatus, &mut st),
            fmi2Status_fmi2Discard,
            "fmi2GetStatus(fmi2DoStepStatus)"
        );
        assert_eq!(
            fmi2GetStatus(i.0, fmi2StatusKind_fmi2PendingStatus, &mut st),
            fmi2Status_fmi2Discard,
            "fmi2GetStatus(fmi2PendingStatus)"
        );
        let mut s: fmi2String = null();
        assert_eq!(
            fmi2GetStringStatus(i.0, fmi2StatusKind_fmi2PendingStatus, &mut s),
            fmi2Status_fmi2Discard,
            "fmi2GetStringStatus"
        );
        let mut n = 0;
        assert_eq!(
            fmi2GetIntegerStatus(i.0, fmi2StatusKind_fmi2DoStepStatus, &mut n),
            fmi2Status_fmi2Discard,
            "fmi2GetIntegerStatus"
        );
        // Kinds asked of the wrong type.
        let mut r = f64::NAN;
        assert_eq!(
            fmi2GetRealStatus(i.0, fmi2StatusKind_fmi2Terminated, &mut r),
            fmi2Status_fmi2Discard,
            "fmi2GetRealStatus(fmi2Terminated)"
        );
        let mut b = 7;
        assert_eq!(
            fmi2GetBooleanStatus(i.0, fmi2StatusKind_fmi2LastSuccessfulTime, &mut b),
            fmi2Status_fmi2Discard,
            "fmi2GetBooleanStatus(fmi2LastSuccessfulTime)"
        );

        // The kinds that are available.
        ok(
            fmi2GetRealStatus(i.0, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r),
            "fmi2GetRealStatus(fmi2LastSuccessfulTime)",
        );
        assert_eq!(r.to_bits(), t.to_bits(), "fmi2LastSuccessfulTime");
        b = 7;
        ok(fmi2GetBooleanStatus(i.0, fmi2StatusKind_fmi2Terminated, &mut b), "fmi2GetBooleanStatus(fmi2Terminated)");
        assert_eq!(b, fmi2False as fmi2Boolean, "fmi2Terminated");

        // fmi2Discard from a status query is not an error: the run goes on.
        ok(fmi2DoStep(i.0, t, 0.01, 1), "step after the status queries");
        t += 0.01;
        ok(fmi2GetRealStatus(i.0, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r), "fmi2GetRealStatus");
        assert_eq!(r.to_bits(), t.to_bits());

        // A NULL value pointer is an error (and does not crash).
        error(fmi2GetRealStatus(i.0, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()), "fmi2GetRealStatus(NULL)");
    }
    let i = m.initialized(c"status-null");
    unsafe {
        error(fmi2GetBooleanStatus(i.0, fmi2StatusKind_fmi2Terminated, null_mut()), "fmi2GetBooleanStatus(NULL)")
    };
    let i = m.initialized(c"status-null");
    unsafe { error(fmi2GetStatus(i.0, fmi2StatusKind_fmi2DoStepStatus, null_mut()), "fmi2GetStatus(NULL)") };
    assert_recovers(&m, &i, "fmi2GetStatus(NULL)");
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
