//! Test-only support for the particle-drag FMU: a logger that collects what an FMU logs.
//!
//! The logger in `fmi2CallbackFunctions` is variadic (`printf`-like) and stable Rust cannot
//! define a variadic function, so the logger itself is a few lines of C (`src/logger.c`,
//! compiled by `build.rs` with the `cc` crate). It expands the format with its arguments
//! (`vsnprintf`) on every target and hands the text to the [`Log`] whose address the master gave
//! the FMU as `componentEnvironment`.
//!
//! This crate is a dev-dependency of the FMU crate only: nothing in it is linked into the FMU.

#![deny(missing_docs)]

use std::ffi::{CStr, c_char, c_uint, c_void};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard, PoisonError};

use fmi_sys::fmi2::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2String};

/// What the logger's `instanceName`, `category` or `message` becomes when it is a NULL pointer.
pub const NULL_TEXT: &str = "<NULL>";

/// One message delivered to the logger.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Record {
    /// The instance name the FMU passed.
    pub instance: String,
    /// The status the FMU passed.
    pub status: fmi2Status,
    /// The log category the FMU passed.
    pub category: String,
    /// The format string the FMU passed, before expansion.
    pub format: String,
    /// The message: the format expanded with its arguments.
    pub message: String,
}

/// Marks a `componentEnvironment` that points to a [`Log`].
const MAGIC: u64 = 0x5041_5254_4943_4c45;

/// Messages of the instances whose `componentEnvironment` is this log's [`Log::environment`].
///
/// An FMU keeps the address, so a `Log` must not move while instances use it: make it a
/// `static` or keep it in a `Box`.
#[repr(C)]
pub struct Log {
    magic: u64,
    records: Mutex<Vec<Record>>,
}

impl Log {
    /// An empty log.
    pub const fn new() -> Log {
        Log { magic: MAGIC, records: Mutex::new(Vec::new()) }
    }

    /// The `componentEnvironment` to give the FMU together with [`logger`].
    pub fn environment(&self) -> fmi2ComponentEnvironment {
        self as *const Log as *mut c_void
    }

    /// Every message logged so far, oldest first.
    pub fn records(&self) -> Vec<Record> {
        self.lock().clone()
    }

    /// Forgets the messages logged so far.
    pub fn clear(&self) {
        self.lock().clear();
    }

    fn lock(&self) -> MutexGuard<'_, Vec<Record>> {
        self.records.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

impl Default for Log {
    fn default() -> Log {
        Log::new()
    }
}

/// How many messages arrived with a `componentEnvironment` that is not a [`Log`]'s (they are
/// dropped): an FMU must hand back the pointer it was given.
pub fn foreign_environments() -> usize {
    FOREIGN.load(Ordering::SeqCst)
}

static FOREIGN: AtomicUsize = AtomicUsize::new(0);

/// The collecting logger, for `fmi2CallbackFunctions::logger`; its `componentEnvironment` must
/// be a [`Log::environment`].
pub fn logger() -> fmi2CallbackLogger {
    Some(particle_drag_test_support_logger)
}

unsafe extern "C" {
    /// In `src/logger.c`.
    fn particle_drag_test_support_logger(
        environment: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        ...
    );
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() { NULL_TEXT.into() } else { unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned() }
}

/// Called by the C logger with the expanded message (`message` is NULL if it could not be
/// formatted).
#[unsafe(no_mangle)]
unsafe extern "C" fn particle_drag_test_support_record(
    environment: *mut c_void,
    instance: *const c_char,
    status: c_uint,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let log = environment as *const Log;
    // SAFETY: a non-NULL environment is read as a Log only to check its marker (a foreign
    // pointer the FMU made up may still crash here; a wrong one of ours is caught).
    if log.is_null() || unsafe { (*log).magic } != MAGIC {
        FOREIGN.fetch_add(1, Ordering::SeqCst);
        return;
    }
    let record = unsafe {
        Record {
            instance: text(instance),
            status,
            category: text(category),
            format: text(format),
            message: text(message),
        }
    };
    unsafe { &*log }.lock().push(record);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_format_is_expanded_with_its_arguments() {
        let log = Box::new(Log::new());
        let long = "x".repeat(5000);
        let long_c = std::ffi::CString::new(long.clone()).unwrap();
        unsafe {
            let log_fn = logger().unwrap();
            log_fn(log.environment(), c"i".as_ptr(), 3, c"logStatusError".as_ptr(), c"%s".as_ptr(), c"a %s b".as_ptr());
            log_fn(log.environment(), c"i".as_ptr(), 0, c"logCalls".as_ptr(), c"%d|%.3f|%s".as_ptr(), -7, 2.5f64, c"z");
            log_fn(log.environment(), std::ptr::null(), 1, std::ptr::null(), c"[%s]".as_ptr(), long_c.as_ptr());
            log_fn(std::ptr::null_mut(), c"i".as_ptr(), 0, c"logCalls".as_ptr(), c"lost".as_ptr());
        }
        let records = log.records();
        assert_eq!(records.len(), 3, "{records:?}");
        assert_eq!(
            records[0],
            Record {
                instance: "i".into(),
                status: 3,
                category: "logStatusError".into(),
                format: "%s".into(),
                message: "a %s b".into()
            }
        );
        assert_eq!(records[1].message, "-7|2.500|z");
        assert_eq!(records[1].format, "%d|%.3f|%s");
        assert_eq!((records[2].instance.as_str(), records[2].category.as_str()), (NULL_TEXT, NULL_TEXT));
        assert_eq!(records[2].message, format!("[{long}]"));
        assert!(foreign_environments() >= 1);
        log.clear();
        assert!(log.records().is_empty());
    }
}
