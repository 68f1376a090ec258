//! Quasi-steady equilibrium of the rigid helicopter on linear gear springs and lashings (MODEL.md sections 4
//! and 10): the 6x6 system over the contact points and the taut lashings, the fixed point on the
//! aerodynamics, lashings going slack and, with four or more contact points, one-sided contact.
//!
//! Files: [`blocks`] the stiffness blocks of one stance, its linear solve and its stability;
//! [`instant`] a configuration's support and the instant prepared on it (gravity, inertia, the
//! aerodynamic inputs): [`Instant`], the model's entry object; [`solve`](mod@solve) the fixed point, lashings going slack and one-sided contact;
//! [`roll`] the roll-affine system of a calm instant.

use nalgebra::{Vector2, Vector3};

use super::aircraft::Aircraft;
use super::conditions::{Config, DeckState};
use super::gear::{GearSet, LashSet, MAX_GEAR, MAX_LASHING, Mask};

pub mod blocks;
pub mod instant;
pub mod roll;
pub mod solve;

pub use blocks::Blocks;
pub use instant::{Instant, Support, has_air, inertial_load};
pub use roll::RollSystem;
pub use solve::MAX_STANCE_ROTATION_RAD;

/// Convergence of the fixed-point iteration on the aerodynamics: `|delta r| < 1e-12 rad`.
pub const ROTATION_TOLERANCE_RAD: f64 = 1e-12;
/// Passes before the iteration is declared not converged (5-6 suffice at 40 kt).
pub const MAX_PASSES: u32 = 60;

/// The solution for one instant (all H axes): with every contact point bilateral (the "3-wheel solution" of
/// MODEL.md section 5 for three points), or after one-sided contact ([`Instant::solve_one_sided`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// `u`: c.g. displacement from its level-deck position, m.
    pub displacement_m: Vector3<f64>,
    /// `r`: small rotation of the helicopter on its gear, rad.
    pub rotation_rad: Vector3<f64>,
    /// Force of the deck on the helicopter at each contact point (x drag, y side, z normal), file order; the
    /// first [`Equilibrium::gear_count`] are meaningful. Normal components may be negative in the bilateral
    /// solution; a point taken out by one-sided contact carries zero.
    pub gear_force_n: [Vector3<f64>; MAX_GEAR],
    pub gear_count: usize,
    /// The contact points in the system (all, unless one-sided contact took some out).
    pub active_gear: Mask,
    /// Tension of each lashing, N, file order (zero when slack or not lashed).
    pub lashing_tension_n: [f64; MAX_LASHING],
    pub lashing_count: usize,
    /// The taut lashings.
    pub active_lashing: Mask,
    /// Total applied load on the helicopter (gravity, ship-motion inertia, aerodynamics), N.
    pub load_n: Vector3<f64>,
    /// Total applied moment about the c.g. (inertia, aerodynamics), N m.
    pub moment_nm: Vector3<f64>,
    /// Fixed-point passes used.
    pub passes: u32,
    /// False when the linear system was singular or the iteration did not settle: no equilibrium.
    pub converged: bool,
}

/// Where the contact points' normal loads act together in the deck plane (H axes): the load line of
/// MODEL.md section 10. `None` when nothing presses on the deck.
pub fn normal_centre(gears: &GearSet, eq: &Equilibrium) -> Option<Vector2<f64>> {
    let mut total = 0.0;
    let mut moment = Vector2::zeros();
    for (g, f) in gears.as_slice().iter().zip(&eq.gear_force_n) {
        total += f.z;
        moment += g.point_m.xy() * f.z;
    }
    (total > 0.0).then(|| moment / total)
}

impl Equilibrium {
    /// The contact forces of the aircraft's points (the first `gear_count`).
    pub fn gear_forces(&self) -> &[Vector3<f64>] {
        &self.gear_force_n[..self.gear_count]
    }

    /// The force of each lashing on the helicopter, N, H axes.
    pub fn lashing_force_n(&self, lashings: &LashSet, j: usize) -> Vector3<f64> {
        self.lashing_tension_n[j] * lashings.as_slice()[j].direction
    }
}

pub(crate) fn finite_or_zero(v: Vector3<f64>) -> Vector3<f64> {
    if v.iter().all(|c| c.is_finite()) { v } else { Vector3::zeros() }
}

/// The 3-wheel equilibrium for one instant ([`Instant::solve`] of a fresh instant; the solve itself allocates
/// nothing).
pub fn solve(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Equilibrium {
    Instant::new(ac, cfg, deck).solve()
}
