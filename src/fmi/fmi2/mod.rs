//! The FMI 2.0 Co-Simulation face over the version-neutral core ([`crate::fmi::core`]):
//!
//! - [`types`]: the C types of the FMI 2.0 headers.
//! - [`calls`]: the one list of the 34 functions ([`crate::fmi2_functions`]) and the call-state machine
//!   (which function is allowed in which state).
//! - [`exports`]: the 34 functions, generic over the model, each wrapped so no panic crosses the
//!   boundary; [`crate::export_fmi2`] exports them unmangled for one model from a cdylib.

pub mod calls;
pub mod description;
pub mod exports;
pub mod functions;
pub mod types;
