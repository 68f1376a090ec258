//! The FMI room: models behind FMI C ABIs. It knows the FMI standards, not helicopters or ships: every
//! number it reports comes from a model of [`crate::models`].
//!
//! - [`core`]: version-neutral, the same for every model and every FMI version: what a model supplies
//!   ([`FmiModel`]), the variable table's rows, an instance's values, semantics and life cycle, FMU-state
//!   snapshots and their serialized form, logging, resource URIs, and a version-neutral [`Status`].
//! - [`fmi2`]: the FMI 2.0 Co-Simulation face over the core: the C types of the headers, the one list of
//!   the 34 functions with their call-state rules, and the exports ([`crate::export_fmi2`] exports them
//!   unmangled for one model from a cdylib, `src/fmus/<model>`).
//! - [`fmi3`]: the FMI 3.0 Co-Simulation face over the same core, exported from the same binary
//!   ([`crate::export_fmi3`]): the C types of the headers, the one list of the 75 functions of the C API
//!   with their call-state rules, and the exports (Model Exchange, Scheduled Execution, clocks and arrays
//!   refused with the reason); its model description is written from the same variable table as FMI 2's
//!   ([`fmi3::description`]).

pub mod core;
pub mod fmi2;
pub mod fmi3;

/// The words of every face this crate exports (a serialized FMU state names the face it was made through).
pub static FACES: [&core::state::Words; 2] = [&fmi2::calls::WORDS, &fmi3::calls::WORDS];

pub use core::model::{FmiModel, Slots, TableVariable, ValueArrays};
