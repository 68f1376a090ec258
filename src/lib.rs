//! helideck: when a helicopter standing on a moving ship deck will slide or tip.
//!
//! Rooms (see README): [`model`] is the physics (pure, allocation-free per solve); [`analysis`] answers
//! analyst questions on top of it (thresholds, calibration); `fmi` is the FMI 2.0 Co-Simulation C ABI.
//!
//! Citations such as "MODEL.md section 5", "INTERFACE.md", "MOTION.md" and "FMI-NOTES.md" in this crate's
//! comments mean the repository's own `docs/` files (docs/MODEL.md and so on).

pub mod analysis;
pub mod fmi;
pub mod model;
pub mod units;

// The helideck model's 34 FMI functions, exported from this crate's cdylib (binaries/linux64/helideck.so).
// Another model's cdylib (src/fmus/shipmotion) links this crate without them: a shared library exports
// one model's functions only.
#[cfg(feature = "exports")]
export_fmi2!(crate::fmi::helideck::Helideck);
