//! The gear's static stability (MODEL.md section 5, "Gear stability"): the weight at which the level-deck
//! system stops being positive definite, the warning short of it, and the checks that refuse a data file or
//! a mass override on which no equilibrium exists.

use nalgebra::{Matrix3, Vector3};

use super::{Aircraft, DataError, err};
use crate::models::helideck::frames::STANDARD_GRAVITY;
use crate::models::helideck::gear;

/// The rotation the gear loses first as the weight grows (see [`Aircraft::stability_limit`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StabilityAxis {
    Roll,
    Pitch,
    Yaw,
}

impl StabilityAxis {
    pub fn name(self) -> &'static str {
        match self {
            StabilityAxis::Roll => "roll",
            StabilityAxis::Pitch => "pitch",
            StabilityAxis::Yaw => "yaw",
        }
    }
}

/// The gear's static stability limit: the weight at which `W h` reaches the gear's roll or pitch
/// stiffness, so that the 6x6 system `K + G(W)` of MODEL.md section 4 (level deck, calm) stops being
/// positive definite. At and above it no equilibrium exists and the answers would be nonsense.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityLimit {
    pub weight_n: f64,
    pub axis: StabilityAxis,
    /// Locked or castoring tail wheel, whichever gives the lower limit.
    pub tail_wheel_locked: bool,
}

/// Fraction of the stability weight from which helideck warns (command line on standard error, FMU in its
/// log), where the small-rotation model (MODEL.md section 4: `sin r = r`, loads in the undeflected
/// geometry) stops being accurate. Rotations on the gear grow as `1 / (1 - W / W_limit)`; at 0.25 of the
/// limit the SH-2F's helicopter roll on its gear at the lift-off threshold (level calm deck, friction 0.5)
/// is 9.0 deg and passes 10 deg at 0.28, against 5.8 deg at its 12,800 lbf gross weight (0.164). Origin:
/// helideck's judgement, measured with the built-in data; for the SH-2F 0.25 is 19,490 lbf.
pub const STABILITY_WARNING_FRACTION: f64 = 0.25;

impl Aircraft {
    /// The gear's static stability limit ([`StabilityLimit`]): the smallest weight at which the Schur
    /// complement `K22 - (K12^T + skew(F)) K11^-1 K12` of the level-deck system (F = -W z, the weight)
    /// becomes singular, for a locked and a castoring tail wheel, unlashed. The gear stiffness does not depend
    /// on the weight, so the matrix is `S0 + W skew(z) K11^-1 K12`: its determinant is scanned upward in 1 %
    /// steps from 1 N and the first sign change bisected to 1e-12 relative.
    pub fn stability_limit(&self) -> StabilityLimit {
        let mut best = StabilityLimit { weight_n: f64::INFINITY, axis: StabilityAxis::Roll, tail_wheel_locked: true };
        for locked in [true, false] {
            let gears = self.gears(locked);
            let k = gear::gear_stiffness(gears.as_slice(), gear::all(gears.len()));
            let k11_inv = k.fixed_view::<3, 3>(0, 0).diagonal().map(|d| 1.0 / d);
            let k12 = k.fixed_view::<3, 3>(0, 3).into_owned();
            let k22 = k.fixed_view::<3, 3>(3, 3).into_owned();
            let k11_inv_k12 = Matrix3::from_fn(|i, j| k11_inv[i] * k12[(i, j)]);
            let s0: Matrix3<f64> = k22 - k12.transpose() * k11_inv_k12;
            let m: Matrix3<f64> = Vector3::<f64>::z().cross_matrix() * k11_inv_k12;
            let schur = |w: f64| -> Matrix3<f64> { s0 + m * w };
            let det = |w: f64| schur(w).determinant();
            let (mut lo, mut hi) = (0.0, 1.0);
            while det(hi) > 0.0 && hi < 1e15 {
                lo = hi;
                hi *= 1.01;
            }
            if det(hi) > 0.0 {
                continue;
            }
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if det(mid) > 0.0 {
                    lo = mid
                } else {
                    hi = mid
                }
                if hi - lo <= 1e-12 * hi {
                    break;
                }
            }
            if hi < best.weight_n {
                // The lost rotation: the null vector of the singular matrix (cross product of its two
                // largest rows), read by its largest component.
                let s = schur(hi);
                let rows = [s.row(0).transpose(), s.row(1).transpose(), s.row(2).transpose()];
                let null = [rows[0].cross(&rows[1]), rows[1].cross(&rows[2]), rows[2].cross(&rows[0])]
                    .into_iter()
                    .max_by(|a, b| a.norm().total_cmp(&b.norm()))
                    .unwrap_or_else(Vector3::x);
                let axis = match null.iamax() {
                    0 => StabilityAxis::Roll,
                    1 => StabilityAxis::Pitch,
                    _ => StabilityAxis::Yaw,
                };
                best = StabilityLimit { weight_n: hi, axis, tail_wheel_locked: locked };
            }
        }
        best
    }
    /// The gross mass (kg) from which helideck warns: [`STABILITY_WARNING_FRACTION`] of the limit.
    pub fn stability_warning_mass_kg(&self) -> f64 {
        STABILITY_WARNING_FRACTION * self.stability_limit().weight_n / STANDARD_GRAVITY
    }

    /// A warning when this aircraft's weight is past [`STABILITY_WARNING_FRACTION`] of its stability limit.
    pub fn stability_warning(&self) -> Option<String> {
        let lim = self.stability_limit();
        let ratio = self.weight_n / lim.weight_n;
        (ratio >= STABILITY_WARNING_FRACTION).then(|| {
            format!(
                "gross mass {:.1} kg is {:.0} % of the gear's static {} stability limit {:.1} kg: rotations on the gear are \
                 amplified {:.1} times by the weight's overturning moment and the small-rotation model loses accuracy \
                 (helideck warns from {:.0} %)",
                self.mass_kg(),
                100.0 * ratio,
                lim.axis.name(),
                lim.weight_n / STANDARD_GRAVITY,
                1.0 / (1.0 - ratio),
                100.0 * STABILITY_WARNING_FRACTION
            )
        })
    }

    /// Refuses a weight at or above the stability limit (`field` names it in the error, `given` is its value
    /// in the unit it was given in, `56937.24 N` or `5806 kg`; the limit is stated in that unit first).
    pub(super) fn check_stability(&self, field: &str, given: &str) -> Result<(), DataError> {
        let lim = self.stability_limit();
        if self.weight_n >= lim.weight_n {
            let kg = lim.weight_n / STANDARD_GRAVITY;
            let limit = if given.ends_with(" N") {
                format!("{:.0} N ({kg:.1} kg)", lim.weight_n)
            } else {
                format!("{kg:.1} kg ({:.0} N)", lim.weight_n)
            };
            return Err(err(
                field,
                format!(
                    "value {given} is at or above the gear's static {} stability limit {limit}: W h reaches \
                     the gear's {} stiffness{}, the 6x6 system is no longer positive definite and no equilibrium exists",
                    lim.axis.name(),
                    lim.axis.name(),
                    if lim.tail_wheel_locked { "" } else { " (tail wheel castoring)" }
                ),
            ));
        }
        Ok(())
    }

    /// Refuses geometry on which no equilibrium exists (wheels on one line, no stiffness about an axis).
    pub(super) fn check_gear(&self) -> Result<(), DataError> {
        for locked in [true, false] {
            let gears = self.gears(locked);
            let k = gear::gear_stiffness(gears.as_slice(), gear::all(gears.len()));
            if !gear::definite(&k) {
                let field = if self.three_wheel().is_some() { "geometry" } else { "gear" };
                let when = if locked { "" } else { " with the locked tyres castoring (tailWheel.locked = false)" };
                return Err(err(
                    field,
                    format!(
                        "the gear gives no stiffness about some axis{when} (wheels on one line, or no tyre that holds fore-aft and one that holds sideways?): no equilibrium exists"
                    ),
                ));
            }
        }
        Ok(())
    }
}
