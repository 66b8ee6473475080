//! The model behind the FMU: the variable table, the life cycle and the safe instance API.

pub mod fmu_states;
pub mod instance;
pub mod layout;
pub mod lifecycle;
pub mod logging;
pub mod snapshot;
pub mod variables;

pub use instance::{CallResult, Failure, Instance};
pub use lifecycle::{Call, States};
pub use logging::{LogCategory, LogSink, Status};
