//! helideck: when a helicopter standing on a moving ship deck will slide or tip.
//!
//! Rooms, each importing only the ones listed before it (docs/CONTRIBUTING.md):
//! - [`units`]: the unit conversions of the edges (degrees, knots, pounds);
//! - [`fmi`]: the version-neutral FMI core and its FMI 2.0 face; it knows no model;
//! - [`models`]: one folder per model behind an FMU (physics, FMU binding, variable table): the helicopter
//!   on its deck ([`models::helideck`]) and the ship-motion generator ([`models::shipmotion`]);
//! - [`analysis`]: analyst questions answered with the models (thresholds, calibration, envelopes).
//!
//! The FMU binaries are thin cdylibs over this library, one per model (`src/fmus/<model>`); the command
//! line is `src/main.rs` over `src/tools`.
//!
//! Citations such as "MODEL.md section 5", "INTERFACE.md", "MOTION.md" and "FMI-NOTES.md" in this crate's
//! comments mean the repository's own `docs/` files (docs/MODEL.md and so on).

pub mod analysis;
pub mod fmi;
pub mod models;
pub mod units;
