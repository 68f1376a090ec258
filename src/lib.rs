//! helideck: when a helicopter standing on a moving ship deck will slide or tip.
//!
//! Rooms (see README): [`model`] is the physics (pure, allocation-free per solve); [`analysis`] answers
//! analyst questions on top of it (thresholds, calibration); `fmi` is the FMI 2.0 Co-Simulation C ABI.

pub mod analysis;
pub mod fmi;
pub mod model;
pub mod units;
