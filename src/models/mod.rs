//! The models behind the FMUs, one folder each: its physics, its FMU binding (an [`crate::fmi::FmiModel`]
//! over the version-neutral core) and its variable table, generated from `modelDescription/<model>.xml`.
//!
//! - [`helideck`]: the helicopter on its landing gear on a moving deck (MODEL.md), the crate's subject.
//! - [`shipmotion`]: the ship-motion generator at the landing spot (MOTION.md), the system's second FMU.
//!
//! A model imports the FMI core, never another model's FMU binding; docs/CONTRIBUTING.md ("Adding a
//! model") says which files a third one touches.

pub mod helideck;
pub mod shipmotion;
