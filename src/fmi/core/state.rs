//! An instance's state in the life cycle every FMI version's Co-Simulation shares: instantiated, in
//! initialization, stepping, terminated, or in error (and FMI 3.0's Event Mode). A face adds its own rules of which function may be
//! called in which state (FMI 2.0: [`crate::fmi::fmi2::calls`]) and names the states in its standard's
//! words ([`Words`]).

/// An instance's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CallState {
    Instantiated,
    Initialization,
    /// Between steps (FMI 2.0 "Step Complete", FMI 3.0 "Step Mode").
    Stepping,
    Terminated,
    /// Entered by every refusal (a caught internal panic included: every update is computed before it is
    /// committed, so the instance stays consistent): only getters, the FMU-state functions, reset, the
    /// logging switch and freeing remain (FMI 2.0.4 section 2.1.3).
    Error,
    /// FMI 3.0 Event Mode (a face without events never enters it).
    Event,
}

impl CallState {
    /// Every state, in code order.
    pub const ALL: [CallState; 6] = [
        CallState::Instantiated,
        CallState::Initialization,
        CallState::Stepping,
        CallState::Terminated,
        CallState::Error,
        CallState::Event,
    ];

    /// Code in a serialized FMU state (1-based; the same for every face).
    pub fn code(self) -> u8 {
        self as u8 + 1
    }

    pub fn from_code(c: u8) -> Option<CallState> {
        CallState::ALL.get(usize::from(c).checked_sub(1)?).copied()
    }
}

/// The words of one face's standard, for the core's messages: function names carry the face's prefix,
/// states and types its names.
#[derive(Debug)]
pub struct Words {
    /// "fmi2": a function is named `{prefix}{Name}` ("fmi2DoStep").
    pub prefix: &'static str,
    /// The name of each state of [`CallState::ALL`], in that order.
    pub states: [&'static str; 6],
    /// The names of the Real, Integer, Boolean and String types ("Real", or FMI 3.0's "Float64").
    pub types: [&'static str; 4],
    /// The standard's name and version, for messages: "FMI 2.0".
    pub version: &'static str,
    /// The face's tag in its serialized FMU states (after the GUID): a state serialized through one face
    /// is refused by another, with the reason ([`super::snapshot::face_refusal`]).
    pub state_tag: [u8; 4],
    /// The function that serializes a state through this face, for that reason: "fmi2SerializeFMUstate".
    pub serialize_function: &'static str,
}

impl Words {
    pub fn state(&self, s: CallState) -> &'static str {
        self.states[s as usize]
    }

    pub fn ty(&self, t: super::variable::VarType) -> &'static str {
        self.types[t as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_codes_round_trip_and_nothing_else_decodes() {
        for s in CallState::ALL {
            assert_eq!(CallState::from_code(s.code()), Some(s));
        }
        assert_eq!(CallState::from_code(0), None);
        assert_eq!(CallState::from_code(7), None);
    }
}
