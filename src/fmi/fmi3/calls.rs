//! The FMI 3.0 Co-Simulation call-state machine (FMI 3.0 sections 3.1 "common states" and 4.2 "state
//! machine for Co-Simulation"): for every function the set of states in which it may be called, as a
//! bitmask, taken from the one list of the functions ([`crate::fmi3_functions`]). A call outside its set is
//! refused with fmi3Error and an "illegal call sequence" message.
//!
//! The core's states ([`CallState`]) are FMI 3.0's Instantiated, Initialization Mode, Step Mode, Event Mode,
//! Terminated, and the Error state every refusal enters (FMI 3.0 section 2.2.4: after fmi3Error only a
//! restored FMU state or fmi3Reset continues; reading stays allowed for debugging). helideck never enters
//! Configuration or Reconfiguration Mode (it has no structural parameters: fmi3EnterConfigurationMode is
//! refused), and Intermediate Update Mode lasts exactly as long as the importer's intermediate-update
//! callback runs inside fmi3DoStep, where [`super::exports`] refuses every call back into the instance
//! (the FMU asks for no intermediate variable: `intermediateVariableGetAllowed` and
//! `intermediateVariableSetRequested` are false). Those states keep their bits so the table reads like the
//! standard's. A Model Exchange or Scheduled Execution function carries its interface's bit instead of any
//! state's: it is refused as the interface this FMU does not provide.

use crate::fmi::core::state::{CallState, Words};

const START: u16 = 1 << 0;
const INSTANTIATED: u16 = 1 << 1;
const CONFIGURATION_MODE: u16 = 1 << 2;
const INITIALIZATION_MODE: u16 = 1 << 3;
const EVENT_MODE: u16 = 1 << 4;
const STEP_MODE: u16 = 1 << 5;
const INTERMEDIATE_UPDATE_MODE: u16 = 1 << 6;
const RECONFIGURATION_MODE: u16 = 1 << 7;
const TERMINATED: u16 = 1 << 8;
const ERROR: u16 = 1 << 9;
const FATAL: u16 = 1 << 10;
/// Not a state: the function belongs to Model Exchange.
pub const MODEL_EXCHANGE: u16 = 1 << 14;
/// Not a state: the function belongs to Scheduled Execution.
pub const SCHEDULED_EXECUTION: u16 = 1 << 15;

/// Any state (fmi3GetVersion, which takes no instance).
const ANY: u16 = (1 << 11) - 1;
/// The super state FMU State Settable: an instance exists and is not broken (Intermediate Update Mode is
/// not in it).
const LIVE: u16 = INSTANTIATED
    | CONFIGURATION_MODE
    | INITIALIZATION_MODE
    | EVENT_MODE
    | STEP_MODE
    | RECONFIGURATION_MODE
    | TERMINATED
    | ERROR;
/// fmi3Get{VariableType}: Initialization, Event, Step and Intermediate Update Mode, Terminated (and Error,
/// for debugging).
const READABLE: u16 = INITIALIZATION_MODE | EVENT_MODE | STEP_MODE | INTERMEDIATE_UPDATE_MODE | TERMINATED | ERROR;
/// fmi3Set{VariableType}: every state before termination (which variables, the causality and
/// variability decide).
const SETTABLE: u16 = INSTANTIATED
    | CONFIGURATION_MODE
    | INITIALIZATION_MODE
    | EVENT_MODE
    | STEP_MODE
    | INTERMEDIATE_UPDATE_MODE
    | RECONFIGURATION_MODE;
/// The directional and adjoint derivatives: Initialization, Event and Step Mode, Terminated (and Error).
const DERIVABLE: u16 = INITIALIZATION_MODE | EVENT_MODE | STEP_MODE | TERMINATED | ERROR;
/// The variable-dependency inquiries: any state of an instance outside (re)configuration.
const INFORMED: u16 = INSTANTIATED | INITIALIZATION_MODE | EVENT_MODE | STEP_MODE | TERMINATED | ERROR;

/// FMI 3.0's words for the core's messages.
pub static WORDS: Words = Words {
    prefix: "fmi3",
    states: ["Instantiated", "Initialization Mode", "Step Mode", "Terminated", "Error", "Event Mode"],
    types: ["Float64", "Int32", "Boolean", "String"],
    version: "FMI 3.0",
    state_tag: *b"FMI3",
    serialize_function: "fmi3SerializeFMUState",
};

fn bit(state: CallState) -> u16 {
    match state {
        CallState::Instantiated => INSTANTIATED,
        CallState::Initialization => INITIALIZATION_MODE,
        CallState::Stepping => STEP_MODE,
        CallState::Terminated => TERMINATED,
        CallState::Error => ERROR,
        CallState::Event => EVENT_MODE,
    }
}

crate::fmi3_functions!(@list [calls]);

impl Function {
    pub fn allows(self, state: CallState) -> bool {
        self.allowed() & bit(state) != 0
    }

    /// The interface other than Co-Simulation the function belongs to, if any.
    pub fn foreign_interface(self) -> Option<&'static str> {
        let mask = self.allowed();
        if mask & MODEL_EXCHANGE != 0 {
            Some("Model Exchange")
        } else if mask & SCHEDULED_EXECUTION != 0 {
            Some("Scheduled Execution")
        } else {
            None
        }
    }

    /// The states the call is allowed in, as text for the illegal-call-sequence message.
    pub fn allowed_names(self) -> String {
        const NAMES: [(u16, &str); 11] = [
            (START, "before instantiation"),
            (INSTANTIATED, "Instantiated"),
            (CONFIGURATION_MODE, "Configuration Mode"),
            (INITIALIZATION_MODE, "Initialization Mode"),
            (EVENT_MODE, "Event Mode"),
            (STEP_MODE, "Step Mode"),
            (INTERMEDIATE_UPDATE_MODE, "Intermediate Update Mode"),
            (RECONFIGURATION_MODE, "Reconfiguration Mode"),
            (TERMINATED, "Terminated"),
            (ERROR, "Error"),
            (FATAL, "Fatal"),
        ];
        let mask = self.allowed();
        let names: Vec<&str> = NAMES.iter().filter(|(b, _)| mask & b != 0).map(|(_, n)| *n).collect();
        if names.is_empty() { "no Co-Simulation state".into() } else { names.join(", ") }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_list_has_the_75_functions_of_the_standard_each_once() {
        assert_eq!(Function::ALL.len(), 75);
        let mut names: Vec<&str> = Function::ALL.iter().map(|f| f.name()).collect();
        for n in &names {
            assert!(n.starts_with("fmi3"), "{n}");
        }
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 75);
        let types = [
            "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64", "Boolean",
            "String", "Binary", "Clock",
        ];
        for t in types {
            for dir in ["Get", "Set"] {
                let f = format!("fmi3{dir}{t}");
                assert!(names.contains(&f.as_str()), "{f}");
            }
        }
    }

    #[test]
    fn the_state_names_are_the_standards() {
        for s in CallState::ALL {
            let name = WORDS.state(s);
            assert_eq!(Function::fmi3DoStep.allows(s), name == "Step Mode", "{name}");
            assert_eq!(Function::fmi3EnterStepMode.allows(s), name == "Event Mode", "{name}");
            assert_eq!(Function::fmi3UpdateDiscreteStates.allows(s), name == "Event Mode", "{name}");
        }
    }

    #[test]
    fn stepping_is_allowed_only_in_step_mode_and_event_mode_is_entered_from_it() {
        assert!(Function::fmi3DoStep.allows(CallState::Stepping));
        for s in [
            CallState::Instantiated,
            CallState::Initialization,
            CallState::Event,
            CallState::Terminated,
            CallState::Error,
        ] {
            assert!(!Function::fmi3DoStep.allows(s), "{s:?}");
        }
        assert!(Function::fmi3EnterEventMode.allows(CallState::Stepping));
        assert!(!Function::fmi3EnterEventMode.allows(CallState::Event));
        assert!(Function::fmi3Terminate.allows(CallState::Event));
        assert!(!Function::fmi3Terminate.allows(CallState::Terminated));
    }

    #[test]
    fn model_exchange_and_scheduled_execution_functions_are_allowed_in_no_co_simulation_state() {
        use Function::*;
        let me = [
            fmi3EnterContinuousTimeMode,
            fmi3CompletedIntegratorStep,
            fmi3SetTime,
            fmi3SetContinuousStates,
            fmi3GetContinuousStateDerivatives,
            fmi3GetEventIndicators,
            fmi3GetContinuousStates,
            fmi3GetNominalsOfContinuousStates,
            fmi3GetNumberOfEventIndicators,
            fmi3GetNumberOfContinuousStates,
        ];
        for f in me {
            assert_eq!(f.foreign_interface(), Some("Model Exchange"), "{f:?}");
            assert!(CallState::ALL.iter().all(|s| !f.allows(*s)), "{f:?}");
        }
        assert_eq!(fmi3ActivateModelPartition.foreign_interface(), Some("Scheduled Execution"));
        assert!(CallState::ALL.iter().all(|s| !fmi3ActivateModelPartition.allows(*s)));
        let foreign = Function::ALL.iter().filter(|f| f.foreign_interface().is_some()).count();
        assert_eq!(foreign, 10 + 1 + 2, "ME functions, ActivateModelPartition, the two other instantiations");
    }

    #[test]
    fn after_an_error_only_reading_restoring_resetting_logging_and_freeing_remain() {
        use Function::*;
        for f in [fmi3DoStep, fmi3SetFloat64, fmi3Terminate, fmi3ExitInitializationMode, fmi3EnterEventMode] {
            assert!(!f.allows(CallState::Error), "{f:?}");
        }
        for f in [fmi3GetFloat64, fmi3SetFMUState, fmi3GetFMUState, fmi3Reset, fmi3FreeInstance, fmi3SetDebugLogging] {
            assert!(f.allows(CallState::Error), "{f:?}");
        }
        let names: Vec<&str> =
            Function::ALL.into_iter().filter(|f| f.allows(CallState::Error)).map(|f| f.name()).collect();
        assert!(
            names.iter().all(|n| n.starts_with("fmi3Get")
                || n.contains("FMUState")
                || n.contains("Reset")
                || n.contains("FreeInstance")
                || n.contains("SetDebugLogging")),
            "{names:?}"
        );
    }
}
