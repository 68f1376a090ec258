//! The status every call of the core answers, whatever the FMI version of the face: each face maps it to
//! its own codes (FMI 2.0 `fmi2Status`, FMI 3.0 `fmi3Status` have the same five, in the same order).

/// How a call went (FMI 2.0.4 section 2.1.3, FMI 3.0 section 2.2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Status {
    /// The standard's word, for messages ("OK", "Warning", ...).
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "OK",
            Status::Warning => "Warning",
            Status::Discard => "Discard",
            Status::Error => "Error",
            Status::Fatal => "Fatal",
        }
    }
}
