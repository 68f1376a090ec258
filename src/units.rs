//! Unit conversions at the edges (command line, reports, plots, reading the reference tables): every factor is the one that
//! modelDescription.xml's UnitDefinitions declare (generated into `helideck::models::helideck::fmu::variables::factor`), so
//! the tools and an importer's display units cannot disagree. Degrees use `f64::to_degrees` /
//! `to_radians`, whose factor is the declared 57.29577951308232; g uses standard gravity, 9.80665 m/s2.

use crate::models::helideck::fmu::variables::factor;

/// lbf per N.
pub const LBF_PER_N: f64 = factor::N_TO_LBF;
/// kn per m/s.
pub const KN_PER_MPS: f64 = factor::M_PER_S_TO_KN;

/// m/s per kn.
pub const MPS_PER_KT: f64 = 1.0 / KN_PER_MPS;

pub fn kt_to_mps(kt: f64) -> f64 {
    kt / KN_PER_MPS
}

pub fn n_to_lbf(n: f64) -> f64 {
    n * LBF_PER_N
}

pub fn lbf_to_n(lbf: f64) -> f64 {
    lbf / LBF_PER_N
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degrees_and_standard_gravity_agree_with_the_declared_display_units() {
        assert_eq!(1f64.to_degrees(), factor::RAD_TO_DEG);
        let g = crate::models::helideck::STANDARD_GRAVITY;
        assert!((g * factor::M_PER_S2_TO_GN - 1.0).abs() < 1e-15, "gn factor vs 9.80665 m/s2");
        assert!((n_to_lbf(lbf_to_n(12_800.0)) - 12_800.0).abs() < 1e-9);
    }
}
