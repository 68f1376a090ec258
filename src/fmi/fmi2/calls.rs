//! The FMI 2.0 Co-Simulation call-state machine (FMI 2.0.4 section 4.2.4): for every function the set of
//! states in which it may be called, as a bitmask (the idea of the Reference FMUs' fmi2Functions.c),
//! taken from the one list of the functions ([`crate::fmi2_functions`]). A call outside its set is
//! refused with fmi2Error and an "illegal call sequence" message.
//!
//! The core's states ([`CallState`]) are FMI 2.0's Instantiated, Initialization Mode, Step Complete,
//! Terminated and Error. helideck never runs a step asynchronously and never returns fmi2Discard, so the
//! standard's stepInProgress, stepFailed and stepCanceled states never occur; they keep their bits so the
//! table reads like the standard's.

use crate::fmi::core::state::{CallState, Words};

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

/// Any state (the inquiry functions, which take no instance).
const ANY: u16 = (1 << 10) - 1;
/// States in which an instance exists and is not broken.
const LIVE: u16 = INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
const READABLE: u16 = INITIALIZATION_MODE | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;

/// FMI 2.0's words for the core's messages.
pub static WORDS: Words = Words {
    prefix: "fmi2",
    states: [
        "Instantiated",
        "Initialization Mode",
        "Step Complete",
        "Terminated",
        "Error",
        "Event Mode (FMI 3.0 only)",
    ],
    types: ["Real", "Integer", "Boolean", "String"],
    version: "FMI 2.0",
    state_tag: *b"FMI2",
    serialize_function: "fmi2SerializeFMUstate",
};

fn bit(state: CallState) -> u16 {
    match state {
        CallState::Instantiated => INSTANTIATED,
        CallState::Initialization => INITIALIZATION_MODE,
        CallState::Stepping => STEP_COMPLETE,
        CallState::Terminated => TERMINATED,
        CallState::Error => ERROR,
        // never entered through this face
        CallState::Event => 0,
    }
}

crate::fmi2_functions!(@list [calls]);

impl Function {
    pub fn allows(self, state: CallState) -> bool {
        self.allowed() & bit(state) != 0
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
    fn the_list_has_the_34_functions_of_the_standard() {
        assert_eq!(Function::ALL.len(), 34);
        for f in Function::ALL {
            assert!(f.name().starts_with("fmi2"), "{}", f.name());
        }
    }

    #[test]
    fn the_state_names_are_the_standards() {
        for s in CallState::ALL {
            let name = WORDS.state(s);
            let f = Function::fmi2DoStep;
            assert_eq!(f.allows(s), name == "Step Complete", "{name}");
        }
    }

    #[test]
    fn stepping_is_allowed_only_after_initialization_and_before_termination() {
        assert!(Function::fmi2DoStep.allows(CallState::Stepping));
        for s in [CallState::Instantiated, CallState::Initialization, CallState::Terminated, CallState::Error] {
            assert!(!Function::fmi2DoStep.allows(s), "{s:?}");
        }
    }

    #[test]
    fn after_an_error_only_reading_restoring_resetting_and_freeing_remain() {
        let allowed: Vec<Function> = Function::ALL.into_iter().filter(|f| f.allows(CallState::Error)).collect();
        use Function::*;
        let mut names: Vec<&str> = allowed.iter().map(|f| f.name()).collect();
        names.sort();
        for f in [fmi2DoStep, fmi2SetReal, fmi2Terminate, fmi2ExitInitializationMode, fmi2Instantiate] {
            assert!(!f.allows(CallState::Error), "{f:?}");
        }
        for f in [fmi2GetReal, fmi2SetFMUstate, fmi2GetFMUstate, fmi2Reset, fmi2FreeInstance, fmi2SetDebugLogging] {
            assert!(f.allows(CallState::Error), "{f:?}");
        }
        assert!(
            names.iter().all(|n| n.starts_with("fmi2Get")
                || n.contains("FMUstate")
                || n.contains("Reset")
                || n.contains("FreeInstance")
                || n.contains("SetDebugLogging")
                || n.contains("GetTypesPlatform")
                || n.contains("GetVersion")),
            "{names:?}"
        );
    }
}
