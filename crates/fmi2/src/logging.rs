//! Logging through the master's callback, per category, honouring `loggingOn` and
//! `fmi2SetDebugLogging`. (Skeleton: the layer fills in the callback plumbing.)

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

/// Hands messages to the master's logger with the instance name and componentEnvironment.
#[derive(Debug, Default)]
pub struct Logger {}

impl Logger {
    pub fn log(&self, _category: LogCategory, _message: &str) {}
    pub fn error(&self, message: &str) {
        self.log(LogCategory::Error, message);
    }
    pub fn warning(&self, message: &str) {
        self.log(LogCategory::Warning, message);
    }
    pub fn event(&self, message: &str) {
        self.log(LogCategory::Events, message);
    }
    pub fn debug(&self, message: &str) {
        self.log(LogCategory::All, message);
    }
}
