//! The master's logger callback as a [`LogSink`].

use std::ffi::{CStr, CString};
use std::sync::OnceLock;

use fmi_sys::fmi2::{fmi2CallbackLogger, fmi2ComponentEnvironment};

use crate::model::{LogCategory, LogSink, Status};

use super::to_c_status;

/// The category's name as the C string the master's logger receives.
fn c_name(category: LogCategory) -> &'static CStr {
    static NAMES: OnceLock<Vec<CString>> = OnceLock::new();
    let names = NAMES.get_or_init(|| {
        LogCategory::ALL.iter().map(|c| CString::new(c.name()).expect("category names have no NUL")).collect()
    });
    &names[category as usize]
}

/// Delivers messages through `fmi2CallbackFunctions.logger`.
pub(super) struct CallbackLogger {
    pub logger: fmi2CallbackLogger,
    pub environment: fmi2ComponentEnvironment,
    pub instance_name: CString,
}

impl LogSink for CallbackLogger {
    fn log(&self, status: Status, category: LogCategory, message: &str) {
        let Some(logger) = self.logger else { return };
        // A NUL inside the text would cut it short; show it instead.
        let text = CString::new(message.replace('\0', "\\0")).expect("NULs were replaced");
        // The logger is printf-like: the message goes in as an argument to "%s", never as the
        // format, so a '%' in a value or a name cannot be read as a conversion.
        unsafe {
            logger(
                self.environment,
                self.instance_name.as_ptr(),
                to_c_status(status),
                c_name(category).as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        }
    }
}
