//! The FMI 2.0 Co-Simulation life cycle: one bit per state, one mask per function.
//!
//! The whole legal call sequence is the table in [`Call::allowed_in`]; every exported
//! function checks it before doing anything else.

/// A set of life-cycle states, one bit each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(u8);

impl States {
    /// After fmi2Instantiate or fmi2Reset: start values may be set.
    pub const INSTANTIATED: States = States(1 << 0);
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    pub const INITIALIZATION_MODE: States = States(1 << 1);
    /// Initialized and ready for fmi2DoStep.
    pub const STEP_COMPLETE: States = States(1 << 2);
    /// The last fmi2DoStep returned fmi2Discard.
    pub const STEP_FAILED: States = States(1 << 3);
    /// After fmi2Terminate.
    pub const TERMINATED: States = States(1 << 4);
    /// A function returned fmi2Error: only diagnostics, reset and free remain.
    pub const ERROR: States = States(1 << 5);
    /// A function returned fmi2Fatal: only free remains.
    pub const FATAL: States = States(1 << 6);

    /// The union of two sets.
    pub const fn or(self, other: States) -> States {
        States(self.0 | other.0)
    }

    /// The raw bits.
    pub const fn bits(self) -> u8 {
        self.0
    }

    /// The single state with these bits, if they name one.
    pub fn from_bits(bits: u8) -> Option<States> {
        (bits.count_ones() == 1 && bits < (1 << 7)).then_some(States(bits))
    }

    /// Whether `state` is in this set.
    pub const fn contains(self, state: States) -> bool {
        self.0 & state.0 != 0
    }

    /// Name of a single state, for log messages.
    pub fn name(self) -> &'static str {
        match self {
            States::INSTANTIATED => "Instantiated",
            States::INITIALIZATION_MODE => "InitializationMode",
            States::STEP_COMPLETE => "StepComplete",
            States::STEP_FAILED => "StepFailed",
            States::TERMINATED => "Terminated",
            States::ERROR => "Error",
            States::FATAL => "Fatal",
            _ => "(several states)",
        }
    }
}

/// Every function of the FMI 2.0 Co-Simulation API that takes an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const ANY_LIVE_OK: States = States::INSTANTIATED
    .or(States::INITIALIZATION_MODE)
    .or(States::STEP_COMPLETE)
    .or(States::STEP_FAILED)
    .or(States::TERMINATED);
const ANY_LIVE: States = ANY_LIVE_OK.or(States::ERROR);
const INITIALIZED: States = States::STEP_COMPLETE.or(States::STEP_FAILED).or(States::TERMINATED);
const SETTABLE: States = States::INSTANTIATED.or(States::INITIALIZATION_MODE).or(States::STEP_COMPLETE);
const READABLE: States = States::INITIALIZATION_MODE.or(INITIALIZED).or(States::ERROR);

impl Call {
    /// The states in which the call is legal (FMI 2.0.4, section 4.2.4, and the Modelica
    /// Reference-FMUs).
    pub const fn allowed_in(self) -> States {
        match self {
            Call::FreeInstance => ANY_LIVE.or(States::FATAL),
            Call::SetDebugLogging | Call::Reset => ANY_LIVE,
            Call::SetupExperiment | Call::EnterInitializationMode => States::INSTANTIATED,
            Call::ExitInitializationMode => States::INITIALIZATION_MODE,
            Call::Terminate => States::STEP_COMPLETE.or(States::STEP_FAILED),
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => READABLE,
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => SETTABLE,
            // The standard's table allows every FMU-state call in the Error state, fmi2GetFMUstate
            // included (a state taken there restores the Error state: useful for diagnosis).
            Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => ANY_LIVE,
            Call::GetDirectionalDerivative => READABLE,
            Call::SetRealInputDerivatives => SETTABLE,
            Call::GetRealOutputDerivatives => INITIALIZED.or(States::ERROR),
            Call::DoStep => States::STEP_COMPLETE,
            // A synchronous FMU is never in StepInProgress: where a master might try, the call
            // is refused with an explanation rather than as a bare illegal sequence.
            Call::CancelStep => INITIALIZED,
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => INITIALIZED,
        }
    }

    /// The C name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn after_fatal_only_free_is_allowed() {
        let all = [
            Call::SetDebugLogging,
            Call::FreeInstance,
            Call::SetupExperiment,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::Reset,
            Call::GetReal,
            Call::SetReal,
            Call::GetFMUstate,
            Call::DoStep,
            Call::CancelStep,
            Call::GetStatus,
        ];
        for call in all {
            assert_eq!(call.allowed_in().contains(States::FATAL), call == Call::FreeInstance, "{call:?}");
        }
    }

    #[test]
    fn after_error_no_step_and_no_set_is_allowed() {
        for call in [Call::DoStep, Call::SetReal, Call::SetBoolean, Call::ExitInitializationMode, Call::Terminate] {
            assert!(!call.allowed_in().contains(States::ERROR), "{call:?}");
        }
        for call in [Call::GetReal, Call::Reset, Call::FreeInstance, Call::GetFMUstate, Call::SetFMUstate] {
            assert!(call.allowed_in().contains(States::ERROR), "{call:?}");
        }
    }
}
