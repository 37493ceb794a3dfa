//! Logging through the master's callback, per category, honouring `loggingOn` and
//! `fmi2SetDebugLogging`.
//!
//! Policy (as the Modelica Reference FMUs do): `logStatusError` and `logStatusWarning` are on from
//! `fmi2Instantiate` whatever `loggingOn` says, so a refused call is always explained;
//! `logEvents` and `logAll` follow `loggingOn`. `fmi2SetDebugLogging(c, on, 0, NULL)` sets every
//! category to `on`; with `on` and a list, the list replaces the enabled set (FMI 2.0, 2.1.5: "only
//! debug messages according to the categories argument shall be output", so a master that lists
//! only `logStatusWarning` silences the errors); with `off` and a list, the listed ones go off.

use crate::fmi3::types::fmi3LogMessageCallback;
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::cell::RefCell;
use std::ffi::{c_void, CStr, CString};
use std::fmt::{self, Write as _};

/// The log categories every FMU of the project declares (names as in `logCategories`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LogCategory {
    /// `logStatusError`
    Error,
    /// `logStatusWarning`
    Warning,
    /// `logEvents`: trim results, saturation, limits reached
    Events,
    /// `logAll`: verbose, every call
    All,
}

impl LogCategory {
    /// Every category, in the order of `logCategories`.
    pub const ALL: [LogCategory; 4] = [
        LogCategory::Error,
        LogCategory::Warning,
        LogCategory::Events,
        LogCategory::All,
    ];

    /// The category name as declared in `modelDescription.xml`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            LogCategory::Error => "logStatusError",
            LogCategory::Warning => "logStatusWarning",
            LogCategory::Events => "logEvents",
            LogCategory::All => "logAll",
        }
    }

    /// The category with this declared name.
    #[must_use]
    pub fn from_name(name: &str) -> Option<LogCategory> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The status passed to the logger with a message of this category.
    #[must_use]
    pub fn status(self) -> fmi2Status {
        match self {
            LogCategory::Error => fmi2Status::Error,
            LogCategory::Warning => fmi2Status::Warning,
            LogCategory::Events | LogCategory::All => fmi2Status::Ok,
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    fn c_name(self) -> &'static CStr {
        match self {
            LogCategory::Error => c"logStatusError",
            LogCategory::Warning => c"logStatusWarning",
            LogCategory::Events => c"logEvents",
            LogCategory::All => c"logAll",
        }
    }
}

/// `componentEnvironment`: a pointer owned by the master, only ever handed back to its logger.
#[derive(Debug, Clone, Copy)]
struct Environment(fmi2ComponentEnvironment);

// SAFETY: the layer never dereferences the pointer; it only passes it back to the master's logger,
// and FMI lets a master drive an instance from any thread (one at a time).
unsafe impl Send for Environment {}

impl Default for Environment {
    fn default() -> Self {
        Environment(std::ptr::null_mut::<c_void>())
    }
}

/// The master's logging callback: FMI 2.0's is C-variadic and takes the instance name, FMI 3.0's
/// takes the finished message (its `instanceEnvironment` identifies the instance).
#[derive(Debug, Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

/// Hands messages to the master's logger with the instance name and componentEnvironment.
///
/// `Logger::default()` logs nothing (for unit tests of models outside an FMU).
///
/// Messages are assembled in a buffer the logger keeps, so that logging (the verbose line on
/// every call in particular) allocates nothing once the buffer has grown to the longest message.
#[derive(Debug, Default)]
pub struct Logger {
    callback: Option<Sink>,
    environment: Environment,
    instance_name: CString,
    enabled: [bool; 4],
    buffer: RefCell<String>,
}

impl Logger {
    /// A logger for an instance, with categories enabled per `loggingOn` (see the module docs).
    #[must_use]
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: callback.map(Sink::Fmi2),
            environment: Environment(environment),
            instance_name: to_c_string(instance_name),
            enabled: [true, true, logging_on, logging_on],
            buffer: RefCell::new(String::with_capacity(256)),
        }
    }

    /// A logger for an FMI 3.0 instance (`logMessage` and `instanceEnvironment` of
    /// fmi3InstantiateCoSimulation); categories as [`Logger::new`].
    #[must_use]
    pub fn new_fmi3(
        callback: Option<fmi3LogMessageCallback>,
        environment: *mut c_void,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: callback.map(Sink::Fmi3),
            ..Logger::new(None, environment, instance_name, logging_on)
        }
    }

    /// Whether messages of `category` currently reach the master.
    #[must_use]
    pub fn is_enabled(&self, category: LogCategory) -> bool {
        self.callback.is_some() && self.enabled[category.index()]
    }

    /// Turn one category on or off.
    pub fn set_enabled(&mut self, category: LogCategory, on: bool) {
        self.enabled[category.index()] = on;
    }

    /// Turn every category on or off.
    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; 4];
    }

    /// The instance name given to `fmi2Instantiate`.
    #[must_use]
    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    /// Logs `message` under `category` if the category is on (the text goes through `"%s"`, so a
    /// `%` in it is printed, not interpreted).
    pub fn log(&self, category: LogCategory, message: &str) {
        self.log_fmt(category, format_args!("{message}"));
    }

    /// Log a formatted message; nothing is formatted when the category is off.
    pub fn log_fmt(&self, category: LogCategory, args: fmt::Arguments<'_>) {
        if !self.is_enabled(category) {
            return;
        }
        match self.buffer.try_borrow_mut() {
            Ok(mut buf) => {
                buf.clear();
                let _ = buf.write_fmt(args);
                // The C side reads up to the first NUL: replace interior ones, then terminate.
                if buf.contains('\0') {
                    *buf = buf.replace('\0', "\u{fffd}");
                }
                buf.push('\0');
                self.emit(category, buf.as_ptr().cast());
            }
            // Only if the master's logger re-entered the FMU while we were logging.
            Err(_) => {
                let text = to_c_string(&args.to_string());
                self.emit(category, text.as_ptr());
            }
        }
    }

    fn emit(&self, category: LogCategory, text: *const std::ffi::c_char) {
        match self.callback {
            // SAFETY: the master gave this callback for this environment; `text` is
            // NUL-terminated and passed through "%s" so that a '%' in it is not a directive.
            Some(Sink::Fmi2(callback)) => unsafe {
                callback(
                    self.environment.0,
                    self.instance_name.as_ptr(),
                    category.status(),
                    category.c_name().as_ptr(),
                    c"%s".as_ptr(),
                    text,
                );
            },
            // SAFETY: as above; FMI 3.0's logger takes the message itself (fmi3Status has the
            // same codes as fmi2Status).
            Some(Sink::Fmi3(callback)) => unsafe {
                callback(
                    self.environment.0,
                    category.status() as i32,
                    category.c_name().as_ptr(),
                    text,
                );
            },
            None => {}
        }
    }
    /// Logs under `logStatusError` with status fmi2Error.
    pub fn error(&self, message: &str) {
        self.log(LogCategory::Error, message);
    }
    /// Logs under `logStatusWarning` with status fmi2Warning.
    pub fn warning(&self, message: &str) {
        self.log(LogCategory::Warning, message);
    }
    /// Logs under `logEvents` (trim results, saturation, limits reached) with status fmi2OK.
    pub fn event(&self, message: &str) {
        self.log(LogCategory::Events, message);
    }
    /// Logs under `logAll` (verbose) with status fmi2OK.
    pub fn debug(&self, message: &str) {
        self.log(LogCategory::All, message);
    }
}

/// A C string of `text`, with any interior NUL replaced so that nothing is silently truncated.
pub(crate) fn to_c_string(text: &str) -> CString {
    CString::new(text)
        .unwrap_or_else(|_| CString::new(text.replace('\0', "\u{fffd}")).unwrap_or_default())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send<T: Send>() {}

    #[test]
    fn logger_is_send() {
        assert_send::<Logger>();
    }

    #[test]
    fn category_names_round_trip() {
        for c in LogCategory::ALL {
            assert_eq!(LogCategory::from_name(c.name()), Some(c));
            assert_eq!(c.c_name().to_str().ok(), Some(c.name()));
        }
        assert_eq!(LogCategory::from_name("logNothing"), None);
    }

    #[test]
    fn default_logger_logs_nothing_and_does_not_crash() {
        let log = Logger::default();
        assert!(!log.is_enabled(LogCategory::Error));
        log.error("no callback: dropped");
    }

    #[test]
    fn interior_nul_is_replaced_not_truncated() {
        assert_eq!(to_c_string("a\0b").to_str().ok(), Some("a\u{fffd}b"));
    }
}
