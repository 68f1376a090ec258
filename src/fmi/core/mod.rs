//! The version-neutral FMI core: everything an FMU does the same way whatever its model and whatever the
//! FMI version of the face it is called through. No FMI 2 (or 3) type appears here: a face converts its
//! C arguments into these calls and [`Status`] into its own status codes.
//!
//! - [`boundary`]: what every face does with an importer's pointers before it forms a reference.
//! - [`model`]: what a model supplies ([`FmiModel`]: configuration and equations).
//! - [`variable`]: the rows of a variable table (type, causality, variability, start, slot, unit, range).
//! - [`instance`]: one instance's values, semantics and life cycle over its model.
//! - [`snapshot`]: FMU states and their versioned, checksummed serialized form.
//! - [`log`]: the importer's logger, over the log categories the model declares.
//! - [`uri`]: the resource location as a file URI.
//! - [`status`]: the status every call answers with.
//! - [`step`]: how a step may end early (events, the importer's intermediate updates).

pub mod boundary;
pub mod instance;
pub mod log;
pub mod model;
pub mod snapshot;
pub mod state;
pub mod status;
pub mod step;
pub mod uri;
pub mod variable;

pub use model::FmiModel;
pub use status::Status;
