//! The model behind the FMU: the variable layout built from a scene, the life cycle, the safe
//! instance API and its FMU states.

pub mod body;
pub mod cloud;
pub mod fmu_states;
pub mod instance;
pub mod layout;
pub mod lifecycle;
pub mod logging;
pub mod snapshot;
pub mod variables;
pub mod workers;

pub use body::Body;
pub use instance::{CallResult, Failure, Instance};
pub use lifecycle::{Call, States};
pub use logging::{LogCategory, LogSink, Status};
