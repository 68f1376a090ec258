//! Limit angles (MODEL.md section 5): the signed ship roll of smallest magnitude within 60 deg at which
//! sliding, or wheel lift-off, would start with every other input held.
//!
//! Fast path (every call). Three evaluations, at a level deck and at +-20 deg, fit a model of each margin:
//! per wheel (lift-off) a sinusoid `a + b sin phi + c cos phi` through the three loads, or, without
//! aerodynamics, where each evaluation also gives every wheel's slope, `+ d sin 2phi + e cos 2phi` through
//! the loads and the slopes at +-20 deg; for the slide margin a sinusoid per component of the load. The
//! model's first root on each side is the first guess. Every step is a function of the current inputs
//! only: no seed is used, so the answer is the same bits from a fresh instance, a restored one, any thread.
//!
//! - Calm slide (no aerodynamics): no solve and no model. The load is `F = A + sin(phi) B + cos(phi) C`
//!   exactly, so the margin is not positive exactly where the quartic
//!   `P(tau) = l_x^2 + l_y^2 - (eta mu)^2 l_z^2 >= 0`, `l_j = (1 + tau^2) F_j` at `tan(phi / 2) = +-tau`.
//!   Its Bernstein coefficients on `[0, tan 30 deg]`, halved leftmost first, certify intervals without a
//!   root (all negative) and isolate the first root (one sign change), which a bracketed Newton iteration
//!   finishes to round-off (`calm_slide_root`). The certification is exact up to round-off: no root is
//!   missed.
//! - Calm lift-off: Newton's method on the exact lift-off margin (the least wheel load over its share),
//!   each step one solve of the roll-affine system ([`RollSystem::normal_loads_and_slopes`](super::equilibrium::RollSystem::normal_loads_and_slopes): the loads and
//!   their analytic derivatives from one inverse), from the model's root. The root is accepted when the next
//!   correction is under 1e-7 rad, or, after one solve, when Newton's own error estimate for the corrected
//!   point, `|f''| delta^2 / (2 |f'|)` with `f''` the model's, times 4, is under 2e-9 rad (1e-7 deg) and
//!   every other wheel stays loaded there; the corrected point is the answer (not solved again). At a level
//!   calm deck: one solve per side.
//! - With aerodynamics: a secant iteration on the exact margin (each step one solve, the fixed point warm
//!   started and stopped at 1e-10 rad), until its next correction is under 1e-7 rad, which is then applied
//!   (error of the order of the product of the last two corrections).
//!
//! Certification (every path but the calm slide's). The fast root is kept only when (a) the iteration
//! converged, (b) it lies within 3 deg of the model's root, and (c) every coarse point (each 5 deg) below it
//! is clear: the model's margin there exceeds 1e-3 plus four times the largest model error seen at the
//! iteration's own evaluations, or else the exact margin there is positive (the grid search's own test of
//! its coarse points). A side without a model root needs every coarse point clear and the exact margin
//! positive at 60 deg (the one solve there is made only then). Otherwise that criterion and side fall back
//! to the grid search below (counted in [`LimitAngles::fallbacks`]; about 1.3 % of criterion-sides over
//! tests/limits.rs's random conditions; lashed configurations always, since lashings going slack bend the
//! margins away from any model). This certifies as much as the grid does (a sign change between two coarse
//! points that the model does not see is missed by both), not more.
//!
//! Fallback grid search: a fixed grid of 0.01-deg cells, `roll_k = sign * k * 0.01 deg`. A cell holds the
//! first root when its lower end has a positive margin and its upper end does not, and every coarse point
//! (each 5 deg) below it is positive. The coarse points are scanned outward from a level deck and the
//! bracketing 5-deg interval is narrowed to one cell by regula falsi on the grid (a seed, the cell found on
//! the previous step, is tried first and changes only the work). Inside the cell a fixed number of
//! bisections and a final linear interpolation give the angle.
//!
//! Tie rule (both sides): port (negative roll) wins iff `|port| < |starboard| - 0.01 deg`, comparing the
//! final angles; otherwise starboard. A mirrored condition therefore gives the negated angle except where
//! the two sides are within 0.01 deg, where both answers are on the starboard side.
//!
//! Files: `search.rs` the fast path (the model's roots finished on the exact margin and certified),
//! `model.rs` the margins' model fitted through three solves, `closed_form.rs` the calm air's exact forms
//! (the slide quartic, the roll-affine samples), `grid.rs` the fallback grid search.

use super::aircraft::Aircraft;
use super::conditions::{Config, DeckState};
use super::criteria::Margins;
use super::equilibrium::Instant;

mod closed_form;
mod grid;
mod model;
mod search;

use grid::SideGrid;
use search::Search;

/// Grid cell, rad (0.01 deg).
pub const CELL_RAD: f64 = 0.01 * std::f64::consts::PI / 180.0;
/// Cells from a level deck to the 60-deg search bound.
pub const MAX_CELLS: u32 = 6000;
/// Cells per coarse interval (5 deg).
pub const COARSE_CELLS: u32 = 500;
/// Bisections inside the final cell before the linear interpolation (grid fallback).
pub const FINAL_BISECTIONS: u32 = 1;
/// The search bound, rad (60 deg).
pub const SEARCH_BOUND_RAD: f64 = MAX_CELLS as f64 * CELL_RAD;
/// `(sin, cos)` of the coarse points 5, 10, ..., 60 deg.
const COARSE: [(f64, f64); 12] = [
    (0.08715574274765817, 0.9961946980917455),
    (0.17364817766693033, 0.984807753012208),
    (0.25881904510252074, 0.9659258262890683),
    (0.3420201433256687, 0.9396926207859084),
    (0.42261826174069944, 0.9063077870366499),
    (0.49999999999999994, 0.8660254037844387),
    (0.573576436351046, 0.8191520442889918),
    (0.6427876096865393, 0.766044443118978),
    (std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2),
    (0.766044443118978, 0.6427876096865394),
    (0.8191520442889918, 0.5735764363510462),
    (0.8660254037844386, 0.5000000000000001),
];
/// Coarse interval, rad (5 deg).
const COARSE_RAD: f64 = COARSE_CELLS as f64 * CELL_RAD;
/// Which criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    Slide,
    Liftoff,
}

impl Criterion {
    fn of(self, m: &Margins) -> f64 {
        match self {
            Criterion::Slide => m.slide,
            Criterion::Liftoff => m.liftoff,
        }
    }
}

/// Which side of a level deck to search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Positive roll, starboard side down.
    Starboard,
    /// Negative roll, port side down.
    Port,
    /// The signed angle of smaller magnitude (ties within 0.01 deg to starboard).
    Both,
}

/// A first root on one side: the grid cell `[k, k+1]` holding it (k = 0 and `at_level` when the
/// criterion is already met on a level deck) and the signed roll.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    pub cell: u32,
    pub roll_rad: f64,
}

/// Cells found on the previous step, per criterion and side (`[starboard, port]`): speeds up the next
/// search, never changes its answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LimitSeed {
    pub slide: [Option<u32>; 2],
    pub liftoff: [Option<u32>; 2],
}

/// Both limit angles, signed (MODEL.md section 5), and the seed for the next step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitAngles {
    pub slide_roll_rad: f64,
    pub liftoff_roll_rad: f64,
    pub seed: LimitSeed,
    /// Criterion-sides (of 4) that the fast path could not certify and the grid search answered.
    pub fallbacks: u8,
    /// Solves of the 3-wheel system the fast path made (the level deck's included; the slide margin's
    /// load-only evaluations and the grid fallback's solves not counted).
    pub solves: u32,
}

/// The tie rule (module doc): port wins iff `|port| < |starboard| - 0.01 deg`.
fn tie(starboard: Option<f64>, port: Option<f64>) -> Option<f64> {
    match (starboard, port) {
        (Some(p), Some(m)) => Some(if m.abs() < p.abs() - CELL_RAD { m } else { p }),
        (p, None) => p,
        (None, m) => m,
    }
}

/// Both limit angles of the instant `deck` ([`Instant::limits`] of a fresh instant).
pub fn limit_angles(ac: &Aircraft, cfg: &Config, deck: &DeckState, seed: Option<&LimitSeed>) -> LimitAngles {
    Instant::new(ac, cfg, deck).limits(seed)
}

/// The limit angles of an instant: the ship roll at which its slide and lift-off criteria are first met,
/// every other input as in the instant (its own roll does not enter).
impl Instant<'_> {
    /// Both limit angles over both sides, as the FMU reports them: where a side has no root within 60 deg,
    /// 60 deg with the sign of the side whose margin is lower there. The seed (cells of the previous step)
    /// is used only by the grid fallback, where it changes the work, not the answer.
    pub fn limits(&self, seed: Option<&LimitSeed>) -> LimitAngles {
        let seed = seed.copied().unwrap_or_default();
        let mut s = Search::new(self);
        let (slide, slide_cells) = s.both(Criterion::Slide, seed.slide);
        let (liftoff, liftoff_cells) = s.both(Criterion::Liftoff, seed.liftoff);
        let slide_roll_rad = slide.unwrap_or_else(|| s.no_root(Criterion::Slide));
        let liftoff_roll_rad = liftoff.unwrap_or_else(|| s.no_root(Criterion::Liftoff));
        LimitAngles {
            slide_roll_rad,
            liftoff_roll_rad,
            seed: LimitSeed { slide: slide_cells, liftoff: liftoff_cells },
            fallbacks: s.fallbacks,
            solves: s.solves.get(),
        }
    }

    /// The first root of one criterion on one side (or both, with the tie rule); `None` within 60 deg.
    pub fn first_root(&self, c: Criterion, side: Side) -> Option<f64> {
        Search::new(self).pick(c, side)
    }

    /// The first roots of both criteria (slide, lift-off) on one side, sharing every solve between them;
    /// each equals [`Instant::first_root`] for that criterion and side.
    pub fn first_roots(&self, side: Side) -> [Option<f64>; 2] {
        let mut s = Search::new(self);
        [s.pick(Criterion::Slide, side), s.pick(Criterion::Liftoff, side)]
    }

    /// The grid search alone (the fallback for every criterion and side), with the same tie rule: the
    /// reference the fast path is tested against.
    #[doc(hidden)]
    pub fn limits_by_grid(&self) -> LimitAngles {
        let (mut stbd, mut port) = SideGrid::pair(self);
        let mut one = |c: Criterion| {
            let kp = stbd.first_cell(c, MAX_CELLS, None);
            let km = port.first_cell(c, MAX_CELLS, None);
            let p = kp.map(|k| stbd.refine(c, k));
            let m = km.map(|k| port.refine(c, k));
            let roll = tie(p, m);
            let roll = roll.unwrap_or_else(|| {
                let (ms, mp) = (c.of(&stbd.at(MAX_CELLS)), c.of(&port.at(MAX_CELLS)));
                if mp < ms { -SEARCH_BOUND_RAD } else { SEARCH_BOUND_RAD }
            });
            (roll, [kp, km])
        };
        let (slide_roll_rad, slide) = one(Criterion::Slide);
        let (liftoff_roll_rad, liftoff) = one(Criterion::Liftoff);
        LimitAngles { slide_roll_rad, liftoff_roll_rad, seed: LimitSeed { slide, liftoff }, fallbacks: 4, solves: 0 }
    }
}
