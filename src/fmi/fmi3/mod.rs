//! The FMI 3.0 Co-Simulation face over the version-neutral core ([`crate::fmi::core`]), beside FMI 2.0's
//! ([`crate::fmi::fmi2`]) and exported from the same binary:
//!
//! - [`types`]: the C types of the FMI 3.0 headers.
//! - [`functions`]: the one list of the 75 functions of the FMI 3.0 C API ([`crate::fmi3_functions`]).
//! - [`calls`]: the Co-Simulation call-state machine (which function is allowed in which state).
//! - [`exports`]: the 75 functions, generic over the model, each wrapped so no panic crosses the boundary
//!   and no call made back into the FMU from the importer's intermediate-update callback aliases the
//!   instance; [`crate::export_fmi3`] exports them unmangled for one model from a cdylib.
//! - [`description`]: the FMI 3.0 model description, written from the same variable table as FMI 2's.

pub mod calls;
pub mod description;
pub mod exports;
pub mod functions;
pub mod types;
