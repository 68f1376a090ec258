//! The FMI 2.0 Co-Simulation call-state machine (FMI 2.0.4 section 4.2.4): the states an instance can
//! be in, and for every function the set of states in which it may be called, as a bitmask (the idea
//! of the Reference FMUs' fmi2Functions.c). A call outside its set is refused with fmi2Error and an
//! "illegal call sequence" message.
//!
//! helideck never runs a step asynchronously and never returns fmi2Discard, so the standard's
//! stepInProgress, stepFailed and stepCanceled states never occur; they keep their bits so the table
//! reads like the standard's.

/// An instance's state. `StartAndEnd` is the state before fmi2Instantiate and after fmi2FreeInstance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CallState {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    /// Entered by every fmi2Error (a caught internal panic included: every update is computed before it
    /// is committed, so the instance stays consistent): only Get*, the FMU-state functions, fmi2Reset,
    /// fmi2SetDebugLogging and fmi2FreeInstance remain (FMI 2.0.4 section 2.1.3).
    Error,
}

const START_AND_END: u16 = 1 << 0;
const INSTANTIATED: u16 = 1 << 1;
const INITIALIZATION_MODE: u16 = 1 << 2;
const STEP_COMPLETE: u16 = 1 << 3;
const STEP_IN_PROGRESS: u16 = 1 << 4;
const STEP_FAILED: u16 = 1 << 5;
const STEP_CANCELED: u16 = 1 << 6;
const TERMINATED: u16 = 1 << 7;
const ERROR: u16 = 1 << 8;
const FATAL: u16 = 1 << 9;

impl CallState {
    fn bit(self) -> u16 {
        match self {
            CallState::Instantiated => INSTANTIATED,
            CallState::InitializationMode => INITIALIZATION_MODE,
            CallState::StepComplete => STEP_COMPLETE,
            CallState::Terminated => TERMINATED,
            CallState::Error => ERROR,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            CallState::Instantiated => "Instantiated",
            CallState::InitializationMode => "Initialization Mode",
            CallState::StepComplete => "Step Complete",
            CallState::Terminated => "Terminated",
            CallState::Error => "Error",
        }
    }

    /// Code in a serialized FMU state.
    pub fn code(self) -> u8 {
        match self {
            CallState::Instantiated => 1,
            CallState::InitializationMode => 2,
            CallState::StepComplete => 3,
            CallState::Terminated => 4,
            CallState::Error => 5,
        }
    }

    pub fn from_code(c: u8) -> Option<CallState> {
        Some(match c {
            1 => CallState::Instantiated,
            2 => CallState::InitializationMode,
            3 => CallState::StepComplete,
            4 => CallState::Terminated,
            5 => CallState::Error,
            _ => return None,
        })
    }
}

/// Every FMI 2.0 common and Co-Simulation function that takes an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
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

/// States in which an instance exists and is not broken.
const LIVE: u16 = INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
const READABLE: u16 = INITIALIZATION_MODE | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;

impl Function {
    /// The states in which the standard allows the call (FMI 2.0.4 section 4.2.4, Co-Simulation table).
    pub fn allowed(self) -> u16 {
        use Function::*;
        match self {
            SetDebugLogging => LIVE | STEP_IN_PROGRESS,
            FreeInstance => LIVE | FATAL,
            SetupExperiment | EnterInitializationMode => INSTANTIATED,
            ExitInitializationMode => INITIALIZATION_MODE,
            Terminate => STEP_COMPLETE | STEP_FAILED,
            Reset => LIVE,
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => READABLE,
            SetReal | SetInteger | SetBoolean | SetString => INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE,
            GetFMUstate
            | SetFMUstate
            | FreeFMUstate
            | SerializedFMUstateSize
            | SerializeFMUstate
            | DeSerializeFMUstate => LIVE,
            SetRealInputDerivatives => INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE,
            GetRealOutputDerivatives => STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR,
            DoStep => STEP_COMPLETE,
            CancelStep => STEP_IN_PROGRESS,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED
            }
        }
    }

    pub fn allows(self, state: CallState) -> bool {
        self.allowed() & state.bit() != 0
    }

    /// The C name, for messages.
    pub fn name(self) -> &'static str {
        use Function::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            FreeInstance => "fmi2FreeInstance",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFMUstate => "fmi2GetFMUstate",
            SetFMUstate => "fmi2SetFMUstate",
            FreeFMUstate => "fmi2FreeFMUstate",
            SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            SerializeFMUstate => "fmi2SerializeFMUstate",
            DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The states the call is allowed in, as text for the illegal-call-sequence message.
    pub fn allowed_names(self) -> String {
        const NAMES: [(u16, &str); 10] = [
            (START_AND_END, "before instantiation"),
            (INSTANTIATED, "Instantiated"),
            (INITIALIZATION_MODE, "Initialization Mode"),
            (STEP_COMPLETE, "Step Complete"),
            (STEP_IN_PROGRESS, "Step In Progress"),
            (STEP_FAILED, "Step Failed"),
            (STEP_CANCELED, "Step Canceled"),
            (TERMINATED, "Terminated"),
            (ERROR, "Error"),
            (FATAL, "Fatal"),
        ];
        let mask = self.allowed();
        NAMES.iter().filter(|(b, _)| mask & b != 0).map(|(_, n)| *n).collect::<Vec<_>>().join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stepping_is_allowed_only_after_initialization_and_before_termination() {
        assert!(Function::DoStep.allows(CallState::StepComplete));
        for s in [CallState::Instantiated, CallState::InitializationMode, CallState::Terminated, CallState::Error] {
            assert!(!Function::DoStep.allows(s), "{s:?}");
        }
    }

    #[test]
    fn after_an_error_only_reading_restoring_resetting_and_freeing_remain() {
        let allowed: Vec<Function> = [
            Function::GetReal,
            Function::SetFMUstate,
            Function::GetFMUstate,
            Function::Reset,
            Function::FreeInstance,
            Function::SetDebugLogging,
        ]
        .into_iter()
        .filter(|f| f.allows(CallState::Error))
        .collect();
        assert_eq!(allowed.len(), 6);
        for f in [Function::DoStep, Function::SetReal, Function::Terminate, Function::ExitInitializationMode] {
            assert!(!f.allows(CallState::Error), "{f:?}");
        }
    }
}
