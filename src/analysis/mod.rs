//! Analyst questions answered with the model: threshold rolls for one condition, calibration against
//! the reference tables. Pure functions; printing and files belong to the tools.

pub mod calibration;
pub mod compare;
pub mod dynamic;
pub mod envelope;
pub mod estimates;
pub mod simulate;
pub mod thresholds;
