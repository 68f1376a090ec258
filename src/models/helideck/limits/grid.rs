//! The fallback grid search (module doc of [`super`]): a fixed grid of 0.01-deg cells, coarse points each
//! 5 deg scanned outward from a level deck, the bracketing interval narrowed to one cell by regula falsi on
//! the grid, and the root inside the cell by bisection and a final linear interpolation.

use crate::models::helideck::criteria::Margins;
use crate::models::helideck::equilibrium::Instant;

use super::{CELL_RAD, COARSE_CELLS, Criterion, FINAL_BISECTIONS};

/// Margin evaluations along one side's grid, cached so that both criteria share each solve.
pub(super) struct SideGrid<'a> {
    /// The instant whose ship roll the grid varies.
    at: &'a Instant<'a>,
    sign: f64,
    cache: [(u32, Margins); 48],
    used: usize,
    next: usize,
}

impl<'a> SideGrid<'a> {
    pub(super) fn new(at: &'a Instant<'a>, sign: f64) -> SideGrid<'a> {
        let dummy = Margins { slide: 0.0, liftoff: 0.0, critical_gear: 0, pressing_n: 0.0 };
        SideGrid { at, sign, cache: [(u32::MAX, dummy); 48], used: 0, next: 0 }
    }

    /// Starboard and port grids sharing the level-deck solve.
    pub(super) fn pair(at: &'a Instant<'a>) -> (SideGrid<'a>, SideGrid<'a>) {
        let mut stbd = SideGrid::new(at, 1.0);
        let mut port = SideGrid::new(at, -1.0);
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
        self.at.rolled(roll).margins()
    }

    pub(super) fn at(&mut self, k: u32) -> Margins {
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
    pub(super) fn first_cell(&mut self, c: Criterion, limit: u32, seed: Option<u32>) -> Option<u32> {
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
    pub(super) fn refine(&mut self, c: Criterion, k: u32) -> f64 {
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
