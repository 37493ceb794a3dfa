//! Test support for the `fmi2` crate: a genuine C-variadic `fmi2CallbackLogger` (compiled from
//! `c/logger.c`) that formats the message with `vsnprintf` and stores it in a [`LogCollector`]
//! passed as `componentEnvironment`.
//!
//! Stable Rust can call a C-variadic function but cannot define one, so the variadic side is C.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

/// One logger call as the master saw it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogRecord {
    /// The `instanceName` argument of the call (the FMU instance that logged).
    pub instance_name: String,
    /// The `fmi2Status` argument as its C integer: 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, 5
    /// Pending.
    pub status: i32,
    /// The `category` argument (one of the model description's log categories, e.g.
    /// `logStatusError`).
    pub category: String,
    /// The message after `vsnprintf` expanded its printf arguments (truncated to 8191 bytes by the
    /// C buffer).
    pub message: String,
}

/// Collects every logger call made with this collector as `componentEnvironment`.
#[derive(Debug, Default)]
pub struct LogCollector {
    records: Mutex<Vec<LogRecord>>,
}

impl LogCollector {
    /// An empty collector.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The pointer to pass as `componentEnvironment`.
    #[must_use]
    pub fn as_env(&self) -> *mut c_void {
        std::ptr::from_ref(self).cast_mut().cast()
    }

    /// A copy of the records so far.
    #[must_use]
    pub fn records(&self) -> Vec<LogRecord> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// Forget the records so far.
    pub fn clear(&self) {
        if let Ok(mut r) = self.records.lock() {
            r.clear();
        }
    }

    /// True if any message contains `needle`.
    #[must_use]
    pub fn contains(&self, needle: &str) -> bool {
        self.records().iter().any(|r| r.message.contains(needle))
    }

    fn push(&self, record: LogRecord) {
        if let Ok(mut r) = self.records.lock() {
            r.push(record);
        }
    }
}

/// The C-variadic logger's type (status as a C `int`, as the C enum is passed).
pub type CLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

extern "C" {
    fn fmi2_test_logger(
        env: *mut c_void,
        instance_name: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// The variadic logger, to put in `fmi2CallbackFunctions::logger`.
#[must_use]
pub fn logger() -> CLogger {
    fmi2_test_logger
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_owned()
    } else {
        // SAFETY: the C side passes NUL-terminated strings it was given or formatted.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Called by the C logger with the formatted text.
///
/// # Safety
/// `env` is NULL or points to a live [`LogCollector`]; the strings are NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi2_test_logger_sink(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: per the contract above.
    let collector = unsafe { &*env.cast::<LogCollector>() };
    collector.push(LogRecord {
        instance_name: text(instance_name),
        status,
        category: text(category),
        message: text(message),
    });
}
