//! The FMI 3.0 Co-Simulation face over the version-neutral core ([`crate::fmi::core`]).

pub mod description;
