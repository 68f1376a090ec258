//! Unit conversions at the edge (command line, reports). Factors as INTERFACE.md declares them.
#![allow(dead_code)]

/// lbf per N.
pub const LBF_PER_N: f64 = 0.22480894309971047;
/// kn per m/s.
pub const KN_PER_MPS: f64 = 1.9438444924406046;

pub fn kt_to_mps(kt: f64) -> f64 {
    kt / KN_PER_MPS
}

pub fn n_to_lbf(n: f64) -> f64 {
    n * LBF_PER_N
}

pub fn lbf_to_n(lbf: f64) -> f64 {
    lbf / LBF_PER_N
}
