//! The FMI room: the models behind the FMI 2.0 Co-Simulation C ABI. It knows the FMI standard, not
//! helicopters or ships: every number it reports comes from [`crate::model`] (or, for the ship's motion,
//! [`crate::analysis::motion`]).
//!
//! The generic layer, the same for every model:
//! - [`model`]: what a model supplies ([`FmiModel`]: configuration and equations).
//! - `instance`: one instance's values, semantics and life cycle over its model.
//! - `snapshot`: FMU states and their versioned, checksummed serialized form.
//! - [`calls`]: the call-state machine (which function is allowed in which state).
//! - `log`: the importer's logger, with the declared log categories (every model declares the same four).
//! - `uri`: the resource location as a file URI.
//! - [`types`]: the C types of the FMI 2.0 headers.
//! - [`exports`]: the 34 functions, generic over the model, each wrapped so no panic crosses the
//!   boundary; [`crate::export_fmi2`] exports them unmangled for one model from a cdylib.
//!
//! The helideck model ([`helideck`]):
//! - [`variables`]: the default value-reference table, generated at build time from
//!   `modelDescription/modelDescription.xml` (the one source of truth).
//! - [`table`]: the variable table of any aircraft file, derived from the default one (gear and lashing
//!   variables named after the file's), built at instantiation; [`description`] writes its
//!   modelDescription.xml.
//! - [`helideck`]: the model over the layer: the aircraft and its stepping core
//!   ([`crate::model::Stepper`]), the bytes of its memory; [`binding`] copies values between the variable
//!   table and the model's `StepSettings` / `DeckState` / `StepResult` and names the model's fields (the
//!   tools use it too).
//!
//! The shipmotion model ([`shipmotion`]): the ship-motion generator of [`crate::analysis::motion`] over
//! the layer, its variables generated from `modelDescription/shipmotion.xml`.

pub mod binding;
pub mod calls;
pub mod description;
pub mod exports;
pub mod helideck;
mod instance;
mod log;
pub mod model;
pub mod shipmotion;
mod snapshot;
pub mod table;
pub mod types;
mod uri;
pub mod variables;

pub use description::model_description_xml;
pub use helideck::{AIRCRAFT_RESOURCE, DEFAULT_RESOURCE, SERIALIZED_STATE_SIZE, STATE_FORMAT_VERSION};
pub use model::FmiModel;
pub use table::{Table, TableVariable, guid_for};
pub use variables::{GUID, MODEL_DESCRIPTION_XML, MODEL_IDENTIFIER, VARIABLES, Variable};
