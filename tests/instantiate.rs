//! fmi2Instantiate through the C ABI in-process: the arguments it refuses (with a log message
//! saying what is wrong), the resource locations and callbacks it accepts, and a NULL instance
//! handed to every other function.

mod support;

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use fmi_sys::fmi2::*;
use particle_drag_fmu::fmi2::*;
use support::{Master, error, ok};

/// An fmi2Instantiate that must return NULL: (what, instance name, type, GUID, resource
/// location, callbacks, the keyword its log message must mention if there is a logger).
type Refused<'a> =
    (&'a str, fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, Option<&'a str>);

#[test]
fn instantiate_refuses_bad_arguments() {
    let m = Master::new();
    let name = c"bad";
    let guid = m.guid.as_ptr();
    let cs = fmi2Type_fmi2CoSimulation;
    let cb: *const fmi2CallbackFunctions = &*m.callbacks;
    let no_logger = fmi2CallbackFunctions { logger: None, ..*m.callbacks };
    let cases: Vec<Refused> = vec![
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
            Some(keyword) => {
                let errors: Vec<_> = records.iter().filter(|r| r.status == fmi2Status_fmi2Error).collect();
                assert!(!errors.is_empty(), "{what}: refused without an fmi2Error log message: {records:?}");
                assert!(
                    errors.iter().any(|r| r.message.to_lowercase().contains(keyword)),
                    "{what}: the message does not say what is wrong ({keyword}): {errors:?}"
                );
            }
            None => assert!(records.is_empty(), "{what}: logged through a logger it was not given: {records:?}"),
        }
    }
}

/// A resources folder holding `scene` as scene.toml, in a folder whose name has a space (so
/// that percent-encoding is exercised); removed on drop.
struct Resources(std::path::PathBuf);

impl Resources {
    fn new(tag: &str, scene: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("pdfmu {tag} {}", std::process::id())).join("resources");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("scene.toml"), scene).unwrap();
        Resources(dir)
    }

    fn path(&self) -> String {
        self.0.display().to_string()
    }
}

impl Drop for Resources {
    fn drop(&mut self) {
        std::fs::remove_dir_all(self.0.parent().unwrap()).ok();
    }
}

/// The GUID of the scene in `text`.
fn guid_of(text: &str) -> CString {
    let scene = particle_drag_fmu::scene::Scene::parse("scene.toml", text).unwrap();
    let layout = particle_drag_fmu::model::layout::Layout::build(&scene).unwrap();
    CString::new(particle_drag_fmu::description::Description::of(&layout).guid).unwrap()
}

#[test]
fn instantiate_accepts_null_and_every_form_of_file_resource_location() {
    let m = Master::new();
    let resources = Resources::new("accepts", particle_drag_fmu::scene::DEFAULT_SCENE);
    let path = resources.path();
    let encoded = path.replace(' ', "%20");
    let locations: Vec<Option<CString>> = [
        None,
        Some(format!("file://{path}")),
        Some(format!("file://{encoded}/")),
        Some(format!("file:{encoded}")),
        Some(format!("file://localhost{encoded}")),
        Some(format!("FILE://{encoded}")),
    ]
    .into_iter()
    .map(|l| l.map(|l| CString::new(l).unwrap()))
    .collect();
    for location in &locations {
        m.clear();
        let c = m.raw_instantiate(
            c"resources".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            m.guid.as_ptr(),
            location.as_ref().map_or(null(), |l| l.as_ptr()),
            &*m.callbacks,
            false,
        );
        assert!(!c.is_null(), "fmuResourceLocation {location:?} refused: {:?}", m.records());
        let i = m.adopt(c);
        unsafe {
            ok(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), "setup");
            ok(fmi2EnterInitializationMode(i.c), "enter");
            ok(fmi2ExitInitializationMode(i.c), "exit");
            ok(fmi2DoStep(i.c, 0.0, 0.01, 1), "step");
        }
        let errors: Vec<_> = m.records().into_iter().filter(|r| r.status != fmi2Status_fmi2OK).collect();
        assert!(errors.is_empty(), "{location:?}: {errors:?}");
    }
    // Without memory callbacks (canNotUseMemoryManagementFunctions = true).
    let bare = fmi2CallbackFunctions { allocateMemory: None, freeMemory: None, ..*m.callbacks };
    let c = m.raw_instantiate(c"bare".as_ptr(), fmi2Type_fmi2CoSimulation, m.guid.as_ptr(), null(), &bare, false);
    assert!(!c.is_null(), "refused without allocateMemory/freeMemory: {:?}", m.records());
    drop(m.adopt(c));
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

/// Instantiates with `guid` and resources at `location`, which must be refused with a log line
/// that contains every one of `words`.
fn refused(m: &Master, guid: &CStr, location: Option<&CStr>, words: &[&str]) {
    m.clear();
    let c = m.raw_instantiate(
        c"refused".as_ptr(),
        fmi2Type_fmi2CoSimulation,
        guid.as_ptr(),
        location.map_or(null(), CStr::as_ptr),
        &*m.callbacks,
        false,
    );
    assert!(c.is_null(), "{location:?} was accepted");
    let log: Vec<String> = m.records().into_iter().map(|r| r.message).collect();
    assert!(log.iter().any(|l| words.iter().all(|w| l.contains(w))), "{words:?} not in {log:?}");
}

#[test]
fn a_missing_corrupted_or_foreign_scene_is_a_null_instance_that_says_why() {
    let m = Master::new();
    // No scene.toml in the folder.
    let empty = std::env::temp_dir().join(format!("pdfmu-empty-{}", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    let uri = CString::new(format!("file://{}", empty.display())).unwrap();
    refused(&m, &m.guid, Some(&uri), &["fmi2Instantiate", "scene.toml", "cannot read"]);
    std::fs::remove_dir_all(&empty).ok();
    // A corrupted scene: the line and the key.
    let corrupted = Resources::new("corrupted", "[model]\nname = \"ParticleDrag\"\n[particle]\nradius = \"big\"\n");
    let uri = CString::new(format!("file://{}", corrupted.path())).unwrap();
    refused(&m, &m.guid, Some(&uri), &["resources/scene.toml:4", "particle.radius", "invalid type"]);
    // A valid scene whose GUID is not the one the master read from modelDescription.xml.
    let other = "[model]\nname = \"Other\"\n[effects.gravity]\n";
    let foreign = Resources::new("foreign", other);
    let uri = CString::new(format!("file://{}", foreign.path())).unwrap();
    refused(&m, &m.guid, Some(&uri), &["fmuGUID", "disagree", "Other"]);
    // That scene's own GUID is accepted with its resources, and refused without them.
    let theirs = guid_of(other);
    let c = m.raw_instantiate(
        c"other".as_ptr(),
        fmi2Type_fmi2CoSimulation,
        theirs.as_ptr(),
        uri.as_ptr(),
        &*m.callbacks,
        false,
    );
    assert!(!c.is_null(), "{:?}", m.records());
    drop(m.adopt(c));
    refused(&m, &theirs, None, &["fmuGUID", "default scene"]);
}
