//! Limit angles (MODEL.md section 5): the signed ship roll of smallest magnitude within 60 deg at which
//! sliding, or wheel lift-off, would start with every other input held.
//!
//! The search works on a fixed grid of 0.01-deg cells, `roll_k = sign * k * 0.01 deg`. A cell holds the first
//! root when its lower end has a positive margin and its upper end does not, and every coarse point
//! (each 5 deg) below it is positive. Unseeded, the coarse points are scanned outward from a level deck and
//! the bracketing 5-deg interval is narrowed to one cell by regula falsi on the grid. A seed (the cells found on the previous step)
//! is only tried first: it is accepted by exactly that test, so it changes the work, not the answer, for a
//! margin with one crossing per 5-deg interval. Inside the cell a fixed number of bisections and a final
//! linear interpolation give the angle, from the same grid values whatever the history.

use super::aircraft::Aircraft;
use super::conditions::{Config, DeckState};
use super::criteria::{Margins, margins_at};

/// Grid cell, rad (0.01 deg).
pub const CELL_RAD: f64 = 0.01 * std::f64::consts::PI / 180.0;
/// Cells from a level deck to the 60-deg search bound.
pub const MAX_CELLS: u32 = 6000;
/// Cells per coarse interval (5 deg).
pub const COARSE_CELLS: u32 = 500;
/// Bisections inside the final cell before the linear interpolation.
pub const FINAL_BISECTIONS: u32 = 1;
/// The search bound, rad (60 deg).
pub const SEARCH_BOUND_RAD: f64 = MAX_CELLS as f64 * CELL_RAD;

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
    /// The signed angle of smaller magnitude (ties within a cell to starboard).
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
}

/// Margin evaluations along one side's grid, cached so that both criteria share each solve.
struct SideGrid<'a> {
    ac: &'a Aircraft,
    cfg: &'a Config,
    deck: DeckState,
    sign: f64,
    cache: [(u32, Margins); 48],
    used: usize,
    next: usize,
}

impl<'a> SideGrid<'a> {
    fn new(ac: &'a Aircraft, cfg: &'a Config, deck: &DeckState, sign: f64) -> SideGrid<'a> {
        let dummy = Margins { slide: 0.0, liftoff: 0.0, critical_wheel: super::Wheel::Right, pressing_n: 0.0 };
        SideGrid { ac, cfg, deck: *deck, sign, cache: [(u32::MAX, dummy); 48], used: 0, next: 0 }
    }

    /// Starboard and port grids sharing the level-deck solve.
    fn pair(ac: &'a Aircraft, cfg: &'a Config, deck: &DeckState) -> (SideGrid<'a>, SideGrid<'a>) {
        let mut stbd = SideGrid::new(ac, cfg, deck, 1.0);
        let mut port = SideGrid::new(ac, cfg, deck, -1.0);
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
        margins_at(self.ac, self.cfg, &DeckState { roll_rad: roll, ..self.deck })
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

/// The first root of one criterion on one side (or both), seeded or not.
pub fn first_root(ac: &Aircraft, cfg: &Config, deck: &DeckState, c: Criterion, side: Side) -> Option<f64> {
    let (roll, _) = search(ac, cfg, deck, c, side, [None, None], &mut None);
    roll
}

/// The first roots of both criteria (slide, lift-off) on one side, sharing every solve between them; each
/// equals [`first_root`] for that criterion and side.
pub fn first_roots(ac: &Aircraft, cfg: &Config, deck: &DeckState, side: Side) -> [Option<f64>; 2] {
    let mut grids = Some(SideGrid::pair(ac, cfg, deck));
    let (slide, _) = search(ac, cfg, deck, Criterion::Slide, side, [None, None], &mut grids);
    let (liftoff, _) = search(ac, cfg, deck, Criterion::Liftoff, side, [None, None], &mut grids);
    [slide, liftoff]
}

/// Searches one criterion; returns the signed roll (None when neither side reaches it within 60 deg) and the
/// cells found per side.
fn search<'a>(
    ac: &'a Aircraft,
    cfg: &'a Config,
    deck: &DeckState,
    c: Criterion,
    side: Side,
    seed: [Option<u32>; 2],
    grids: &mut Option<(SideGrid<'a>, SideGrid<'a>)>,
) -> (Option<f64>, [Option<u32>; 2]) {
    let mut local = None;
    let grids = match grids {
        Some(g) => g,
        None => local.insert(SideGrid::pair(ac, cfg, deck)),
    };
    let (stbd, port) = grids;
    match side {
        Side::Starboard => {
            let k = stbd.first_cell(c, MAX_CELLS, seed[0]);
            (k.map(|k| stbd.refine(c, k)), [k, None])
        }
        Side::Port => {
            let k = port.first_cell(c, MAX_CELLS, seed[1]);
            (k.map(|k| port.refine(c, k)), [None, k])
        }
        Side::Both => {
            let kp = stbd.first_cell(c, MAX_CELLS, seed[0]);
            // port wins only by more than a cell: search it no further than that
            let port_limit = kp.map_or(MAX_CELLS, |k| k.saturating_sub(1));
            let km = port.first_cell(c, port_limit, seed[1]);
            match (kp, km) {
                (_, Some(m)) if kp.is_none_or(|p| m + 2 <= p) => (Some(port.refine(c, m)), [kp, km]),
                (Some(p), _) => (Some(stbd.refine(c, p)), [kp, km]),
                (None, _) => (None, [kp, km]),
            }
        }
    }
}

/// Both limit angles over both sides, as the FMU reports them: where a side has no root within 60 deg,
/// 60 deg with the sign of the side whose margin is lower there.
pub fn limit_angles(ac: &Aircraft, cfg: &Config, deck: &DeckState, seed: Option<&LimitSeed>) -> LimitAngles {
    let seed = seed.copied().unwrap_or_default();
    let mut grids = Some(SideGrid::pair(ac, cfg, deck));
    let (slide, slide_cells) = search(ac, cfg, deck, Criterion::Slide, Side::Both, seed.slide, &mut grids);
    let (liftoff, liftoff_cells) = search(ac, cfg, deck, Criterion::Liftoff, Side::Both, seed.liftoff, &mut grids);
    let (stbd, port) = grids.as_mut().expect("grids set above");
    let mut no_root = |c: Criterion| {
        let ms = c.of(&stbd.at(MAX_CELLS));
        let mp = c.of(&port.at(MAX_CELLS));
        if mp < ms { -SEARCH_BOUND_RAD } else { SEARCH_BOUND_RAD }
    };
    let slide_roll_rad = slide.unwrap_or_else(|| no_root(Criterion::Slide));
    let liftoff_roll_rad = liftoff.unwrap_or_else(|| no_root(Criterion::Liftoff));
    LimitAngles { slide_roll_rad, liftoff_roll_rad, seed: LimitSeed { slide: slide_cells, liftoff: liftoff_cells } }
}
