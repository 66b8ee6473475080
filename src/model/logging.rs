//! Log categories, statuses and the sink that carries messages to the master.

/// Status of an FMI call, mirroring `fmi2Status` (without `fmi2Pending`: calls are synchronous).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// All well.
    Ok,
    /// Something is not quite right, but the computation can go on.
    Warning,
    /// The step could not be completed; the last good state is kept.
    Discard,
    /// The instance cannot go on (only diagnostics, reset and free).
    Error,
    /// The instance is broken (only free).
    Fatal,
}

/// The log categories declared in `<LogCategories>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogCategory {
    /// Calls that return fmi2Warning.
    StatusWarning,
    /// Calls that return fmi2Discard.
    StatusDiscard,
    /// Calls that return fmi2Error.
    StatusError,
    /// Calls that return fmi2Fatal.
    StatusFatal,
    /// Every fmi2 call with its arguments, and the values a getter returned.
    Calls,
    /// Integrator statistics of each step.
    Solver,
}

impl LogCategory {
    /// Every category, in declaration order.
    pub const ALL: [LogCategory; 6] = [
        LogCategory::StatusWarning,
        LogCategory::StatusDiscard,
        LogCategory::StatusError,
        LogCategory::StatusFatal,
        LogCategory::Calls,
        LogCategory::Solver,
    ];

    /// The category's name in the model description and in fmi2SetDebugLogging.
    pub const fn name(self) -> &'static str {
        match self {
            LogCategory::StatusWarning => "logStatusWarning",
            LogCategory::StatusDiscard => "logStatusDiscard",
            LogCategory::StatusError => "logStatusError",
            LogCategory::StatusFatal => "logStatusFatal",
            LogCategory::Calls => "logCalls",
            LogCategory::Solver => "logSolver",
        }
    }

    /// What the category holds.
    pub const fn description(self) -> &'static str {
        match self {
            LogCategory::StatusWarning => "Messages of calls that return fmi2Warning",
            LogCategory::StatusDiscard => "Messages of calls that return fmi2Discard",
            LogCategory::StatusError => "Messages of calls that return fmi2Error",
            LogCategory::StatusFatal => "Messages of calls that return fmi2Fatal",
            LogCategory::Calls => {
                "Every fmi2 call with its arguments (variables by name, values, times), and the values a getter returned (debug)"
            }
            LogCategory::Solver => "Integrator statistics of every communication step (debug)",
        }
    }

    /// The category named `name`, if it is declared.
    pub fn parse(name: &str) -> Option<LogCategory> {
        LogCategory::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The category of a status message.
    pub const fn for_status(status: Status) -> LogCategory {
        match status {
            Status::Ok | Status::Warning => LogCategory::StatusWarning,
            Status::Discard => LogCategory::StatusDiscard,
            Status::Error => LogCategory::StatusError,
            Status::Fatal => LogCategory::StatusFatal,
        }
    }

    /// Whether the category is on before the master says otherwise. Status messages are; the
    /// debug categories follow `loggingOn`.
    pub const fn on_by_default(self, logging_on: bool) -> bool {
        match self {
            LogCategory::Calls | LogCategory::Solver => logging_on,
            _ => true,
        }
    }
}

/// Where log messages go: the master's logger callback, or a test's collector.
pub trait LogSink {
    /// Delivers one message.
    fn log(&self, status: Status, category: LogCategory, message: &str);
}
