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
//!   each step one solve of the roll-affine system ([`RollSystem::normal_loads_and_slopes`]: the loads and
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

use nalgebra::Vector3;

use super::aircraft::Aircraft;
use super::conditions::{Config, DeckState};
use super::criteria::{MARGIN_FLOOR, Margins, margins_at_with, margins_with, slide_margin};
use super::equilibrium::{PreparedRef, ROTATION_TOLERANCE_RAD, RollSystem, Support};
use super::gear::{GearSet, MAX_GEAR};
use super::slide::SlideCriterion;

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
/// Roll of the two model-fitting solves either side of a level deck, rad (20 deg: near the SH-2F's calm
/// slide and lift-off angles, where the model must be best).
const FIT_RAD: f64 = 20.0 * std::f64::consts::PI / 180.0;
/// `(sin, cos)` of [`FIT_RAD`] and of twice it, as `sin_cos` gives them (the unit test below holds them
/// equal bit for bit).
const FIT_SC: (f64, f64) = (0.3420201433256687, 0.9396926207859084);
const FIT2_SC: (f64, f64) = (0.6427876096865393, 0.766044443118978);
/// Secant convergence: the secant's next correction this small, rad (6e-6 deg); the answer is that
/// corrected point (not solved again), whose error is of the order of the product of the last two
/// corrections.
const ROOT_TOLERANCE_RAD: f64 = 1e-7;
/// Convergence of the aerodynamic fixed point inside the search (started near the answer), rad: the
/// margins then carry errors of order 1e-10, far below what moves a root by 1e-8 deg.
const SEARCH_TOLERANCE_RAD: f64 = 1e-10;
/// Secant steps before the fast path gives up.
const MAX_SECANT_STEPS: u32 = 16;
/// Newton steps (calm lift-off) before the fast path gives up.
const MAX_NEWTON_STEPS: u32 = 8;
/// Newton's error estimate (with its factor of room) under which the calm lift-off root is accepted
/// without another solve, rad (1.1e-7 deg).
const NEWTON_ERROR_RAD: f64 = 2e-9;
/// Least load over share that every other wheel keeps, extrapolated to that root, for the estimate to hold.
const NEWTON_CLEAR: f64 = 1e-3;
/// Halvings of the calm slide polynomial's interval before the fast path gives up.
const MAX_SUBDIVISIONS: u32 = 40;
/// The fast root must lie this close to the model's root, rad (3 deg).
const MODEL_TRUST_RAD: f64 = 3.0 * std::f64::consts::PI / 180.0;
/// Least model margin at a coarse point below the root, on top of four times the model error seen, for the
/// point to count as clear without a solve.
const MODEL_CUSHION: f64 = 1e-3;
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

/// Margin evaluations along one side's grid, cached so that both criteria share each solve.
struct SideGrid<'a> {
    ac: &'a Aircraft,
    support: &'a Support,
    cfg: &'a Config,
    deck: DeckState,
    sign: f64,
    cache: [(u32, Margins); 48],
    used: usize,
    next: usize,
}

impl<'a> SideGrid<'a> {
    fn new(ac: &'a Aircraft, support: &'a Support, cfg: &'a Config, deck: &DeckState, sign: f64) -> SideGrid<'a> {
        let dummy = Margins { slide: 0.0, liftoff: 0.0, critical_gear: 0, pressing_n: 0.0 };
        SideGrid { ac, support, cfg, deck: *deck, sign, cache: [(u32::MAX, dummy); 48], used: 0, next: 0 }
    }

    /// Starboard and port grids sharing the level-deck solve.
    fn pair(ac: &'a Aircraft, support: &'a Support, cfg: &'a Config, deck: &DeckState) -> (SideGrid<'a>, SideGrid<'a>) {
        let mut stbd = SideGrid::new(ac, support, cfg, deck, 1.0);
        let mut port = SideGrid::new(ac, support, cfg, deck, -1.0);
        let level = stbd.at(0);
        port.cache[0] = (0, level);
        port.used = 1;
        port.next = 1;
        (stbd, port)
    }

    fn roll(&self, k: f64) -> f64 {
        self.sign * k * CELL_RAD
    }

    fn at_roll(&self, roll: f64) -> Margins {
        margins_at_with(self.ac, self.support, self.cfg, &DeckState { roll_rad: roll, ..self.deck })
    }

    fn at(&mut self, k: u32) -> Margins {
        if let Some((_, m)) = self.cache[..self.used].iter().find(|(kk, _)| *kk == k) {
            return *m;
        }
        let m = self.at_roll(self.roll(k as f64));
        self.cache[self.next] = (k, m);
        self.next = (self.next + 1) % self.cache.len();
        self.used = (self.used + 1).min(self.cache.len());
        m
    }

    fn positive(&mut self, c: Criterion, k: u32) -> bool {
        c.of(&self.at(k)) > 0.0
    }

    /// Every coarse point strictly below or at cell `k` (and `k` itself) positive.
    fn clear_below(&mut self, c: Criterion, k: u32) -> bool {
        let mut j = 0;
        while j <= k {
            if !self.positive(c, j) {
                return false;
            }
            j += COARSE_CELLS;
        }
        self.positive(c, k)
    }

    /// First root of `c` within `limit` cells, as a cell.
    fn first_cell(&mut self, c: Criterion, limit: u32, seed: Option<u32>) -> Option<u32> {
        if let Some(k) = seed {
            if k < limit && self.clear_below(c, k) && !self.positive(c, k + 1) {
                return Some(k);
            }
        }
        if !self.positive(c, 0) {
            return Some(0);
        }
        let mut lo = 0;
        loop {
            if lo >= limit {
                return None;
            }
            let hi = (lo + COARSE_CELLS).min(limit);
            if !self.positive(c, hi) {
                return Some(self.cell_in(c, lo, hi, seed));
            }
            lo = hi;
        }
    }

    /// The cell `[k, k+1]` inside `[a, b]` (margin > 0 at `a`, <= 0 at `b`) where the margin changes sign:
    /// Illinois regula falsi on the grid (a seed inside the bracket is the first guess). For a margin with
    /// one crossing in the bracket the cell is unique, whatever the path.
    fn cell_in(&mut self, c: Criterion, mut a: u32, mut b: u32, seed: Option<u32>) -> u32 {
        let mut fa = c.of(&self.at(a));
        let mut fb = c.of(&self.at(b));
        let mut guess = seed.filter(|k| *k > a && *k < b);
        let mut kept = 0i8;
        while b - a > 1 {
            let k = guess.take().unwrap_or_else(|| {
                let x = a as f64 + fa / (fa - fb) * (b - a) as f64;
                if x.is_finite() { (x.floor().max(0.0) as u32).clamp(a + 1, b - 1) } else { a + (b - a) / 2 }
            });
            let fk = c.of(&self.at(k));
            if fk > 0.0 {
                (a, fa) = (k, fk);
                if kept == 1 {
                    fb *= 0.5;
                }
                kept = 1;
            } else {
                (b, fb) = (k, fk);
                if kept == -1 {
                    fa *= 0.5;
                }
                kept = -1;
            }
        }
        a
    }

    /// The signed roll of the root inside cell `k` (0 exactly if the criterion holds on a level deck).
    fn refine(&mut self, c: Criterion, k: u32) -> f64 {
        if k == 0 && !self.positive(c, 0) {
            return 0.0;
        }
        let (mut a, mut b) = (k as f64, (k + 1) as f64);
        let (mut fa, mut fb) = (c.of(&self.at(k)), c.of(&self.at(k + 1)));
        for _ in 0..FINAL_BISECTIONS {
            let mid = 0.5 * (a + b);
            let fm = c.of(&self.at_roll(self.roll(mid)));
            if fm > 0.0 { (a, fa) = (mid, fm) } else { (b, fb) = (mid, fm) }
        }
        let t = if fa - fb > 0.0 { (fa / (fa - fb)).clamp(0.0, 1.0) } else { 1.0 };
        self.roll(a + t * (b - a))
    }
}

/// `a + b sin phi + c cos phi`, fitted through the values at 0 and +-[`FIT_RAD`].
#[derive(Debug, Clone, Copy)]
/// With the slopes at +-[`FIT_RAD`] as well (calm lift-off), `+ d sin 2phi + e cos 2phi`.
struct Wave {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
}

impl Wave {
    fn fit(v0: f64, vp: f64, vm: f64) -> Wave {
        let (s, c) = FIT_SC;
        let b = (vp - vm) / (2.0 * s);
        let c = (v0 - 0.5 * (vp + vm)) / (1.0 - c);
        Wave { a: v0 - c, b, c, d: 0.0, e: 0.0 }
    }

    /// Through the values at 0 and +-[`FIT_RAD`] and the slopes `dp`, `dm` at +-[`FIT_RAD`]: the odd part
    /// `b sin + d sin 2phi` from the odd value and the even slope, the even part `a + c cos + e cos 2phi`
    /// from the level value, the even value and the odd slope.
    fn fit_with_slopes(v0: f64, vp: f64, vm: f64, dp: f64, dm: f64) -> Wave {
        let ((s1, c1), (s2, c2)) = (FIT_SC, FIT2_SC);
        let (odd_v, odd_d) = (0.5 * (vp - vm), 0.5 * (dp + dm));
        let (even_v, even_d) = (0.5 * (vp + vm), 0.5 * (dp - dm));
        // b s1 + d s2 = odd_v; b c1 + 2 d c2 = odd_d
        let det = 2.0 * s1 * c2 - s2 * c1;
        let b = (2.0 * c2 * odd_v - s2 * odd_d) / det;
        let d = (s1 * odd_d - c1 * odd_v) / det;
        // c (1 - c1) + e (1 - c2) = v0 - even_v; c s1 + 2 e s2 = -even_d
        let det = 2.0 * s2 * (1.0 - c1) - s1 * (1.0 - c2);
        let c = (2.0 * s2 * (v0 - even_v) + (1.0 - c2) * even_d) / det;
        let e = (-(1.0 - c1) * even_d - s1 * (v0 - even_v)) / det;
        Wave { a: v0 - c - e, b, c, d, e }
    }

    /// Second derivative with respect to phi, at `(sin phi, cos phi)`.
    fn curvature(&self, s: f64, c: f64) -> f64 {
        let (s2, c2) = (2.0 * s * c, c * c - s * s);
        -self.b * s - self.c * c - 4.0 * (self.d * s2 + self.e * c2)
    }

    /// Value and derivative with respect to phi, at `(sin phi, cos phi)`, of the first harmonic alone
    /// (`d = e = 0`).
    fn at1(&self, s: f64, c: f64) -> (f64, f64) {
        (self.a + self.b * s + self.c * c, self.b * c - self.c * s)
    }

    /// Value and derivative with respect to phi, at `(sin phi, cos phi)`.
    fn at(&self, s: f64, c: f64) -> (f64, f64) {
        let (s2, c2) = (2.0 * s * c, c * c - s * s);
        (
            self.a + self.b * s + self.c * c + self.d * s2 + self.e * c2,
            self.b * c - self.c * s + 2.0 * (self.d * c2 - self.e * s2),
        )
    }
}

/// One exact solve at a roll: the margins, each wheel's load over its level-deck share, the applied load.
#[derive(Debug, Clone, Copy)]
struct Sample {
    margins: Margins,
    /// Each contact point's bilateral load over its level-deck share (the first `gear_count`).
    wheels: [f64; MAX_GEAR],
    load_n: Vector3<f64>,
    rotation: Vector3<f64>,
    converged: bool,
}

/// The margins' model on both sides of a level deck (module doc).
#[derive(Debug, Clone, Copy)]
struct Model {
    load: [Wave; 3],
    wheels: [Wave; MAX_GEAR],
    /// The wheels' waves have second harmonics (calm); otherwise their `d = e = 0` terms are skipped.
    second: bool,
    gear_count: usize,
    eta_mu: f64,
}

impl Model {
    /// The modelled margin of `c` alone (lift-off: without the derivatives).
    fn value(&self, c: Criterion, s: f64, co: f64) -> f64 {
        match c {
            Criterion::Liftoff => {
                let wheels = self.wheels[..self.gear_count].iter();
                let v = if self.second {
                    let (s2, c2) = (2.0 * s * co, co * co - s * s);
                    wheels.map(|w| w.a + w.b * s + w.c * co + w.d * s2 + w.e * c2).fold(f64::INFINITY, f64::min)
                } else {
                    wheels.map(|w| w.a + w.b * s + w.c * co).fold(f64::INFINITY, f64::min)
                };
                v.clamp(MARGIN_FLOOR, 1.0)
            }
            Criterion::Slide => self.at(c, s, co).0,
        }
    }

    /// The modelled margin of `c` and its derivative with respect to phi, clamped as the margins are.
    fn at(&self, c: Criterion, s: f64, co: f64) -> (f64, f64) {
        let (v, d) = match c {
            Criterion::Liftoff => {
                let mut best = (f64::INFINITY, 0.0);
                for w in &self.wheels[..self.gear_count] {
                    let vd = if self.second { w.at(s, co) } else { w.at1(s, co) };
                    if vd.0 < best.0 {
                        best = vd;
                    }
                }
                best
            }
            Criterion::Slide => {
                let [(fx, dfx), (fy, dfy), (fz, dfz)] = self.load.map(|w| w.at1(s, co));
                let fxy = (fx * fx + fy * fy).sqrt();
                let cap = -self.eta_mu * fz;
                if cap > 0.0 {
                    let dfxy = if fxy > 0.0 { (fx * dfx + fy * dfy) / fxy } else { 0.0 };
                    let dcap = -self.eta_mu * dfz;
                    (1.0 - fxy / cap, -(dfxy * cap - fxy * dcap) / (cap * cap))
                } else {
                    (if fxy == 0.0 { 1.0 } else { MARGIN_FLOOR }, 0.0)
                }
            }
        };
        if v > 1.0 {
            (1.0, 0.0)
        } else if v < MARGIN_FLOOR {
            (MARGIN_FLOOR, 0.0)
        } else {
            (v, d)
        }
    }

    /// The model's first root of `c` on the side `sign` as a magnitude, and the model's slope there, in the
    /// coarse interval `k` (the first whose end is not positive in `vals`, `vals[0]` at a level deck): two
    /// Newton steps on the model from the interval's chord.
    fn first_root(&self, c: Criterion, sign: f64, vals: &[f64; 13], k: usize) -> (f64, f64) {
        let (lo, hi) = ((k - 1) as f64 * COARSE_RAD, k as f64 * COARSE_RAD);
        let (fl, fh) = (vals[k - 1], vals[k]);
        let mut x = if fl - fh > 0.0 { lo + fl / (fl - fh) * COARSE_RAD } else { hi };
        let mut slope = (fh - fl) / COARSE_RAD;
        for _ in 0..2 {
            let (s, co) = x.sin_cos();
            let (v, d) = self.at(c, sign * s, co);
            let next = x - v / (sign * d);
            if !next.is_finite() || next < lo || next > hi {
                break;
            }
            (x, slope) = (next, sign * d);
        }
        (x, slope)
    }
}

/// Everything one limit search needs: the roll-independent parts of the solve, the level-deck solve, the
/// model, the exact margins at +-60 deg once needed, and the fallback grids once needed.
struct Search<'a> {
    ac: &'a Aircraft,
    support: &'a Support,
    cfg: &'a Config,
    deck: DeckState,
    /// The level-deck instant, which every solve rolls; `None` where the roll system answers instead (calm
    /// air, no lashings: its loads are not needed).
    base: Option<PreparedRef<'a>>,
    sys: Option<RollSystem<'a>>,
    level: Sample,
    fit: [Sample; 2],
    model: Option<Model>,
    bound: [Option<Margins>; 2],
    /// Boxed: the two grids' caches are kilobytes, built only on a fallback, and a search moved by value
    /// would copy them every call.
    grids: Option<Box<(SideGrid<'a>, SideGrid<'a>)>>,
    fallbacks: u8,
    solves: std::cell::Cell<u32>,
    /// The per-tyre slide criterion is in force: its margin depends on the tyre forces, not on the load
    /// alone, so the slide search is the grid's (module doc).
    tyres: bool,
}

fn side_sign(side: usize) -> f64 {
    if side == 0 { 1.0 } else { -1.0 }
}

impl<'a> Search<'a> {
    fn new(ac: &'a Aircraft, support: &'a Support, cfg: &'a Config, deck: &DeckState) -> Search<'a> {
        let deck = DeckState { roll_rad: 0.0, ..*deck };
        let sys = RollSystem::new(ac, cfg, &deck, support);
        let base = sys.is_none().then(|| support.prepare(ac, cfg, &deck));
        let gears = &support.gears;
        // without aerodynamics the level deck is one evaluation of the roll system, as every other roll
        let level = sys.as_ref().and_then(|sys| calm_sample(sys, cfg, gears, 0.0, 1.0)).unwrap_or_else(|| {
            let level = base.unwrap_or_else(|| support.prepare(ac, cfg, &deck));
            sample_of(ac, cfg, &level, Vector3::zeros())
        });
        let (fs, fc) = FIT_SC;
        // without aerodynamics each wheel's slope comes with its load from the same solve
        let mut slopes = None;
        let fit = if let Some(sys) = &sys {
            let fit = |sg: f64| calm_sample_with_slopes(sys, cfg, gears, sg * fs, fc);
            if let (Some((p, dp)), Some((m, dm))) = (fit(1.0), fit(-1.0)) {
                slopes = Some((dp, dm));
                [p, m]
            } else {
                [Sample { converged: false, ..level }; 2]
            }
        } else {
            // what `sample` gives at +-FIT_RAD, not warm-started
            let level_instant = base.unwrap_or_else(|| support.prepare(ac, cfg, &deck));
            [FIT_RAD, -FIT_RAD]
                .map(|roll| sample_of(ac, cfg, &level_instant.rolled(ac, cfg, &deck, roll), Vector3::zeros()))
        };
        let [p, m] = &fit;
        let fits = finite_sample(&level) && finite_sample(p) && finite_sample(m);
        // lashings going slack bend the margins: no model, the grid answers (module doc)
        let model = (fits && support.lashings.is_empty()).then(|| {
            let wave = |f: &dyn Fn(&Sample) -> f64| Wave::fit(f(&level), f(p), f(m));
            let gear_count = gears.len();
            Model {
                load: [wave(&|x| x.load_n.x), wave(&|x| x.load_n.y), wave(&|x| x.load_n.z)],
                wheels: std::array::from_fn(|i| match &slopes {
                    _ if i >= gear_count => Wave { a: 0.0, b: 0.0, c: 0.0, d: 0.0, e: 0.0 },
                    Some((dp, dm)) => Wave::fit_with_slopes(level.wheels[i], p.wheels[i], m.wheels[i], dp[i], dm[i]),
                    None => wave(&|x| x.wheels[i]),
                }),
                second: slopes.is_some(),
                gear_count,
                eta_mu: cfg.friction_efficiency * cfg.friction,
            }
        });
        // the level deck and the two fits
        Search {
            ac,
            support,
            cfg,
            deck,
            base,
            sys,
            level,
            fit,
            model,
            bound: [None; 2],
            grids: None,
            fallbacks: 0,
            solves: std::cell::Cell::new(3),
            tyres: ac.slide_criterion_in(cfg) == SlideCriterion::Tyres,
        }
    }

    /// One exact evaluation at `roll` (`s`, `c` its sine and cosine). Without aerodynamics, the
    /// [`RollSystem`]; with them, a solve whose fixed point starts from the rotation interpolated (in
    /// `sin phi`) between the level deck and the fit solve on that side: a function of the roll alone, so
    /// the answer does not depend on the order of the evaluations.
    fn sample(&self, roll: f64, s: f64, c: f64, warm: bool) -> Sample {
        self.solves.set(self.solves.get() + 1);
        if let Some(sys) = &self.sys {
            return calm_sample(sys, self.cfg, &self.support.gears, s, c)
                .unwrap_or(Sample { converged: false, ..self.level });
        }
        let r0 = if warm {
            let side = if s >= 0.0 { 0 } else { 1 };
            let t = s.abs() / FIT_SC.0;
            self.level.rotation + t * (self.fit[side].rotation - self.level.rotation)
        } else {
            Vector3::zeros()
        };
        // the rolled level instant, or (only where the roll system was singular) the instant prepared at this
        // roll: equal field for field
        let rolled = match &self.base {
            Some(base) => base.rolled(self.ac, self.cfg, &self.deck, roll),
            None => self.support.prepare(self.ac, self.cfg, &DeckState { roll_rad: roll, ..self.deck }),
        };
        sample_of(self.ac, self.cfg, &rolled, r0)
    }

    /// The exact margin of `c` at `roll`. Without aerodynamics the slide margin is that of the applied load
    /// alone.
    fn exact_sc(&self, c: Criterion, roll: f64, s: f64, co: f64) -> f64 {
        match (c, &self.sys) {
            (Criterion::Slide, Some(sys)) => slide_margin(self.cfg, &sys.load(s, co)),
            _ => c.of(&self.sample(roll, s, co, true).margins),
        }
    }

    fn bound_margins(&mut self, side: usize) -> Margins {
        if let Some(m) = self.bound[side] {
            return m;
        }
        let roll = side_sign(side) * SEARCH_BOUND_RAD;
        let (s, c) = roll.sin_cos();
        let m = self.sample(roll, s, c, true).margins;
        self.bound[side] = Some(m);
        m
    }

    /// The fast path for one criterion and side: `Ok(root)` when certified (module doc), `Err` otherwise.
    fn fast(&mut self, c: Criterion, side: usize) -> Result<Option<f64>, ()> {
        let sign = side_sign(side);
        if let (Criterion::Slide, Some(sys)) = (c, &self.sys) {
            return calm_slide_root(sys, self.cfg.friction_efficiency * self.cfg.friction, sign)
                .map(|root| root.map(|r| sign * r));
        }
        let model = self.model.as_ref().ok_or(())?;
        let mut vals = [0.0; 13];
        vals[0] = c.of(&self.level.margins);
        let mut first = None;
        for (k, (s, co)) in COARSE.iter().enumerate() {
            vals[k + 1] = model.value(c, sign * s, *co);
            if vals[k + 1] <= 0.0 {
                first = Some(k + 1);
                break;
            }
        }
        let Some(k) = first else {
            // no root in the model: the exact margin at 60 deg must agree, and every coarse point be clear
            let exact = c.of(&self.bound_margins(side));
            let err = (exact - vals[12]).abs();
            return if exact > 0.0 && self.clear(c, sign, &vals, 11, err) { Ok(None) } else { Err(()) };
        };
        let guess = model.first_root(c, sign, &vals, k);
        let mut err: f64 = 0.0;
        let root = match (c, &self.sys) {
            (Criterion::Liftoff, Some(sys)) => self.calm_liftoff_newton(sys, model, sign, guess.0, &mut err),
            _ => self.secant(c, model, sign, guess, &mut err),
        };
        let root = root.ok_or(())?;
        if root.is_nan() || root <= 0.0 || (root - guess.0).abs() > MODEL_TRUST_RAD {
            return Err(());
        }
        let below = (1..13).take_while(|&k| (k as f64) * COARSE_RAD < root).count();
        if self.clear(c, sign, &vals, below, err) { Ok(Some(sign * root)) } else { Err(()) }
    }

    /// Without aerodynamics, Newton's method on the exact lift-off margin (the least wheel load over its
    /// share, unclamped) from the model's root, the derivative that of the critical wheel from the same
    /// solve ([`RollSystem::normal_loads_and_slopes`]); converged when the next correction is under
    /// [`ROOT_TOLERANCE_RAD`], which is then applied (its error is of the order of the square of the last
    /// correction). `err` gathers the model's error at the evaluated points.
    fn calm_liftoff_newton(&self, sys: &RollSystem, model: &Model, sign: f64, x0: f64, err: &mut f64) -> Option<f64> {
        let gears = self.support.gears.as_slice();
        let mut x = x0;
        for _ in 0..MAX_NEWTON_STEPS {
            let (s, co) = x.sin_cos();
            self.solves.set(self.solves.get() + 1);
            let (n, dn) = sys.normal_loads_and_slopes(sign * s, co)?;
            let (mut m, mut dm, mut critical) = (f64::INFINITY, 0.0, 0);
            for (i, g) in gears.iter().enumerate() {
                let v = n[i] / g.preload_n;
                if v < m {
                    (m, dm, critical) = (v, dn[i] / g.preload_n, i);
                }
            }
            *err = err.max((m.clamp(MARGIN_FLOOR, 1.0) - model.at(Criterion::Liftoff, sign * s, co).0).abs());
            let delta = -m / (sign * dm);
            let next = x + delta;
            if !next.is_finite() {
                return None;
            }
            if delta.abs() <= ROOT_TOLERANCE_RAD {
                return Some(next);
            }
            // Newton's own error estimate for `next`, |f''| delta^2 / (2 |f'|), with f'' the model's (its
            // error is the model's: a factor 4 of room), while every other wheel stays clearly loaded
            let curvature = model.wheels[critical].curvature(sign * s, co);
            let estimate = 4.0 * curvature.abs() * delta * delta / (2.0 * dm.abs());
            let others_clear = (0..gears.len())
                .all(|i| i == critical || (n[i] + dn[i] * sign * delta) / gears[i].preload_n > NEWTON_CLEAR);
            if estimate <= NEWTON_ERROR_RAD && others_clear {
                return Some(next);
            }
            x = next.clamp(0.0, SEARCH_BOUND_RAD);
        }
        None
    }

    /// A secant iteration on the exact margin from the model's root and slope (`guess`); `err` gathers the
    /// model's error at the evaluated points.
    fn secant(&self, c: Criterion, model: &Model, sign: f64, guess: (f64, f64), err: &mut f64) -> Option<f64> {
        let mut f = |x: f64| {
            let (s, co) = x.sin_cos();
            let v = self.exact_sc(c, sign * x, sign * s, co);
            *err = err.max((v - model.at(c, sign * s, co).0).abs());
            v
        };
        let (x0, slope) = guess;
        let (mut x0, mut f0) = (x0, f(x0));
        let mut x1 = (x0 - f0 / slope).clamp(0.0, SEARCH_BOUND_RAD);
        let mut root = None;
        if f0 == 0.0 {
            root = Some(x0);
        } else if x1.is_finite() {
            for _ in 0..MAX_SECANT_STEPS {
                let f1 = f(x1);
                if f1 == 0.0 {
                    root = Some(x1);
                    break;
                }
                let x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
                if !x2.is_finite() {
                    break;
                }
                if (x2 - x1).abs() <= ROOT_TOLERANCE_RAD {
                    // a secant correction this small is the error of x1; x2's is of the order of the
                    // product of the last two corrections
                    root = Some(x2);
                    break;
                }
                (x0, f0) = (x1, f1);
                x1 = x2.clamp(0.0, SEARCH_BOUND_RAD);
            }
        }
        root
    }

    /// The first `n` coarse points (5, 10, ... deg) on the side `sign` hold a positive margin: the model's
    /// value exceeds four times the model error seen (`err`) plus [`MODEL_CUSHION`], or else the exact
    /// margin there (one solve) is positive, as the grid search requires of its coarse points.
    fn clear(&self, c: Criterion, sign: f64, vals: &[f64; 13], n: usize, err: f64) -> bool {
        let cushion = MODEL_CUSHION + 4.0 * err;
        (1..=n).all(|k| {
            let (s, co) = COARSE[k - 1];
            vals[k] > cushion || self.exact_sc(c, sign * k as f64 * COARSE_RAD, sign * s, co) > 0.0
        })
    }

    /// The first root of `c` on one side, as a signed roll, and its grid cell (the seed for the next step).
    fn side(&mut self, c: Criterion, side: usize, seed: Option<u32>) -> (Option<f64>, Option<u32>) {
        // the per-tyre slide margin goes to the grid by design (not a fallback), which tests the level deck
        let by_grid = c == Criterion::Slide && self.tyres;
        let level = c.of(&self.level.margins);
        if !by_grid && (level.is_nan() || level <= 0.0) {
            return (Some(0.0), Some(0));
        }
        match if by_grid { Err(()) } else { self.fast(c, side) } {
            Ok(root) => (root, root.map(|r| ((r.abs() / CELL_RAD) as u32).min(MAX_CELLS - 1))),
            Err(()) => {
                self.fallbacks += u8::from(!by_grid);
                let (ac, support, cfg, deck) = (self.ac, self.support, self.cfg, self.deck);
                let (stbd, port) =
                    &mut **self.grids.get_or_insert_with(|| Box::new(SideGrid::pair(ac, support, cfg, &deck)));
                let grid = if side == 0 { stbd } else { port };
                let k = grid.first_cell(c, MAX_CELLS, seed);
                (k.map(|k| grid.refine(c, k)), k)
            }
        }
    }

    /// Both sides of `c` with the tie rule (module doc).
    fn both(&mut self, c: Criterion, seed: [Option<u32>; 2]) -> (Option<f64>, [Option<u32>; 2]) {
        let (p, kp) = self.side(c, 0, seed[0]);
        let (m, km) = self.side(c, 1, seed[1]);
        let roll = tie(p, m);
        (roll, [kp, km])
    }

    fn pick(&mut self, c: Criterion, side: Side) -> Option<f64> {
        match side {
            Side::Starboard => self.side(c, 0, None).0,
            Side::Port => self.side(c, 1, None).0,
            Side::Both => self.both(c, [None, None]).0,
        }
    }

    /// 60 deg with the sign of the side whose margin is lower there.
    fn no_root(&mut self, c: Criterion) -> f64 {
        let (ms, mp) = if c == Criterion::Slide && self.tyres {
            let at = |roll: f64| {
                margins_at_with(self.ac, self.support, self.cfg, &DeckState { roll_rad: roll, ..self.deck })
            };
            (c.of(&at(SEARCH_BOUND_RAD)), c.of(&at(-SEARCH_BOUND_RAD)))
        } else {
            (c.of(&self.bound_margins(0)), c.of(&self.bound_margins(1)))
        };
        if mp < ms { -SEARCH_BOUND_RAD } else { SEARCH_BOUND_RAD }
    }
}

/// The tie rule (module doc): port wins iff `|port| < |starboard| - 0.01 deg`.
fn tie(starboard: Option<f64>, port: Option<f64>) -> Option<f64> {
    match (starboard, port) {
        (Some(p), Some(m)) => Some(if m.abs() < p.abs() - CELL_RAD { m } else { p }),
        (p, None) => p,
        (None, m) => m,
    }
}

/// A sample the model can be fitted through: converged, its load and every wheel finite.
fn finite_sample(x: &Sample) -> bool {
    x.converged && x.load_n.iter().all(|v| v.is_finite()) && x.wheels.iter().all(|v| v.is_finite())
}

/// One evaluation of the roll system at `(sin phi, cos phi)` as a [`Sample`]; `None` where it is singular.
fn calm_sample(sys: &RollSystem, cfg: &Config, gears: &GearSet, s: f64, c: f64) -> Option<Sample> {
    let n = sys.normal_loads(s, c)?;
    let mut wheels = [0.0; MAX_GEAR];
    for (i, g) in gears.as_slice().iter().enumerate() {
        wheels[i] = n[i] / g.preload_n;
    }
    Some(calm_margins(cfg, gears, sys.load(s, c), wheels))
}

/// [`calm_sample`] with each wheel's slope (d/dphi of its load over its share).
fn calm_sample_with_slopes(
    sys: &RollSystem,
    cfg: &Config,
    gears: &GearSet,
    s: f64,
    c: f64,
) -> Option<(Sample, [f64; MAX_GEAR])> {
    let (n, dn) = sys.normal_loads_and_slopes(s, c)?;
    let (mut wheels, mut slopes) = ([0.0; MAX_GEAR], [0.0; MAX_GEAR]);
    for (i, g) in gears.as_slice().iter().enumerate() {
        (wheels[i], slopes[i]) = (n[i] / g.preload_n, dn[i] / g.preload_n);
    }
    Some((calm_margins(cfg, gears, sys.load(s, c), wheels), slopes))
}

/// The calm [`Sample`] of an applied load and the wheels' loads over their shares: the slide margin of the
/// load alone, the lift-off margin of the least loaded wheel.
fn calm_margins(cfg: &Config, gears: &GearSet, load_n: Vector3<f64>, wheels: [f64; MAX_GEAR]) -> Sample {
    let liftoff = wheels[..gears.len()].iter().copied().fold(f64::INFINITY, f64::min);
    let margins = Margins {
        slide: slide_margin(cfg, &load_n),
        liftoff: liftoff.clamp(MARGIN_FLOOR, 1.0),
        critical_gear: 0,
        pressing_n: -load_n.z,
    };
    Sample { margins, wheels, load_n, rotation: Vector3::zeros(), converged: true }
}

/// Without aerodynamics, the slide margin's first root on the side `sign` as a magnitude (module doc,
/// "Calm slide"): `Ok(None)` when there is none within 60 deg, `Err` when the polynomial does not settle it
/// (then the grid answers).
///
/// With `t = tan(phi / 2) = sign tau`, `(1 + tau^2) F_j = l_j(tau)`, a quadratic, and the margin is not
/// positive exactly where `P(tau) = l_x^2 + l_y^2 - (eta mu)^2 l_z^2 >= 0` (where the load stops pressing,
/// `l_z = 0`, `P >= 0` already). `P` is a quartic: its Bernstein coefficients on `[0, tan 30 deg]`, halved
/// by de Casteljau's algorithm leftmost first, certify intervals without a root (all coefficients negative)
/// and isolate the first one (one sign change), which a Newton iteration kept inside its bracket finishes
/// to round-off.
fn calm_slide_root(sys: &RollSystem, eta_mu: f64, sign: f64) -> Result<Option<f64>, ()> {
    let [a, b, c] = sys.force;
    let weight = [1.0, 1.0, -eta_mu * eta_mu];
    let l: [[f64; 3]; 3] = std::array::from_fn(|j| [a[j] + c[j], 2.0 * sign * b[j], a[j] - c[j]]);
    let t_max = (0.5 * SEARCH_BOUND_RAD).tan();
    let mut coef = [0.0; 5];
    for (l, w) in l.iter().zip(weight) {
        // Bernstein coefficients of l_j(t_max u) on u in [0, 1], then of its square
        let (b0, b1, b2) = (l[0], l[0] + 0.5 * l[1] * t_max, l[0] + l[1] * t_max + l[2] * t_max * t_max);
        coef[0] += w * b0 * b0;
        coef[1] += w * b0 * b1;
        coef[2] += w * (b0 * b2 + 2.0 * b1 * b1) / 3.0;
        coef[3] += w * b1 * b2;
        coef[4] += w * b2 * b2;
    }
    if coef.iter().any(|v| !v.is_finite()) || coef[0] >= 0.0 {
        return Err(());
    }
    let p = |tau: f64| {
        let (mut v, mut d) = (0.0, 0.0);
        for (l, w) in l.iter().zip(weight) {
            let q = l[0] + tau * (l[1] + tau * l[2]);
            v += w * q * q;
            d += w * 2.0 * q * (l[1] + 2.0 * tau * l[2]);
        }
        (v, d)
    };
    let Some((u0, u1)) = first_sign_change(coef, 0.0, 1.0, 0)? else { return Ok(None) };
    let (mut lo, mut hi) = (u0 * t_max, u1 * t_max);
    let mut x = 0.5 * (lo + hi);
    for _ in 0..200 {
        let (v, d) = p(x);
        if v >= 0.0 {
            hi = x
        } else {
            lo = x
        }
        let mut next = x - v / d;
        if next.is_nan() || next <= lo || next >= hi {
            next = 0.5 * (lo + hi);
        }
        let done = (next - x).abs() <= 4.0 * f64::EPSILON * x || next == lo || next == hi;
        x = next;
        if done {
            return Ok(Some(2.0 * x.atan()));
        }
    }
    Err(())
}

/// The first subinterval of `[u0, u1]` holding a root of the quartic whose Bernstein coefficients there are
/// `cf` (`cf[0] < 0`): `Ok(None)` when every coefficient is negative; the interval itself when its
/// coefficients change sign once (one root, `cf[4] >= 0`); otherwise the halves by de Casteljau's algorithm,
/// left first. `Err` past [`MAX_SUBDIVISIONS`] halvings.
fn first_sign_change(cf: [f64; 5], u0: f64, u1: f64, depth: u32) -> Result<Option<(f64, f64)>, ()> {
    let neg = cf.map(|v| v < 0.0);
    if neg.iter().all(|n| *n) {
        return Ok(None);
    }
    let changes = neg.windows(2).filter(|w| w[0] != w[1]).count();
    if changes == 1 && neg[0] && !neg[4] {
        return Ok(Some((u0, u1)));
    }
    if !neg[0] || depth >= MAX_SUBDIVISIONS {
        return Err(());
    }
    let (mut left, mut right, mut t) = ([0.0; 5], [0.0; 5], cf);
    for (r, l) in left.iter_mut().enumerate() {
        *l = t[0];
        right[4 - r] = t[4 - r];
        for i in 0..4 - r {
            t[i] = 0.5 * (t[i] + t[i + 1]);
        }
    }
    let mid = 0.5 * (u0 + u1);
    match first_sign_change(left, u0, mid, depth + 1)? {
        Some(found) => Ok(Some(found)),
        None => first_sign_change(right, mid, u1, depth + 1),
    }
}

fn sample_of(ac: &Aircraft, cfg: &Config, p: &PreparedRef, r0: Vector3<f64>) -> Sample {
    let eq = p.solve_from(r0, if r0 == Vector3::zeros() { ROTATION_TOLERANCE_RAD } else { SEARCH_TOLERANCE_RAD });
    let margins = margins_with(ac, p.gears, cfg, &eq);
    let mut wheels = [0.0; MAX_GEAR];
    for (i, w) in wheels[..p.gears.len()].iter_mut().enumerate() {
        *w = eq.gear_force_n[i].z / p.gears[i].preload_n;
    }
    Sample { margins, wheels, load_n: eq.load_n, rotation: eq.rotation_rad, converged: eq.converged }
}

/// The first root of one criterion on one side (or both, with the tie rule).
pub fn first_root(ac: &Aircraft, cfg: &Config, deck: &DeckState, c: Criterion, side: Side) -> Option<f64> {
    let support = Support::new(ac, cfg);
    Search::new(ac, &support, cfg, deck).pick(c, side)
}

/// The first roots of both criteria (slide, lift-off) on one side, sharing every solve between them; each
/// equals [`first_root`] for that criterion and side.
pub fn first_roots(ac: &Aircraft, cfg: &Config, deck: &DeckState, side: Side) -> [Option<f64>; 2] {
    let support = Support::new(ac, cfg);
    let mut s = Search::new(ac, &support, cfg, deck);
    [s.pick(Criterion::Slide, side), s.pick(Criterion::Liftoff, side)]
}

/// Both limit angles over both sides, as the FMU reports them: where a side has no root within 60 deg,
/// 60 deg with the sign of the side whose margin is lower there. The seed (cells of the previous step) is
/// used only by the grid fallback, where it changes the work, not the answer.
pub fn limit_angles(ac: &Aircraft, cfg: &Config, deck: &DeckState, seed: Option<&LimitSeed>) -> LimitAngles {
    limit_angles_with(ac, &Support::new(ac, cfg), cfg, deck, seed)
}

/// [`limit_angles`] on a support built for this configuration ([`Support::new`]`(ac, cfg)`, kept between
/// calls): the same answer, bit for bit.
pub fn limit_angles_with(
    ac: &Aircraft,
    support: &Support,
    cfg: &Config,
    deck: &DeckState,
    seed: Option<&LimitSeed>,
) -> LimitAngles {
    let seed = seed.copied().unwrap_or_default();
    let mut s = Search::new(ac, support, cfg, deck);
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

/// The grid search alone (the fallback for every criterion and side), with the same tie rule: the
/// reference the fast path is tested against.
#[doc(hidden)]
pub fn limit_angles_by_grid(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> LimitAngles {
    let support = Support::new(ac, cfg);
    let (mut stbd, mut port) = SideGrid::pair(ac, &support, cfg, deck);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_constants_are_sin_cos_bit_for_bit() {
        assert_eq!(FIT_RAD.sin_cos(), FIT_SC);
        assert_eq!((2.0 * FIT_RAD).sin_cos(), FIT2_SC);
    }
}
