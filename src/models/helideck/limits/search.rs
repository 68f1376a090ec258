//! The fast path of the limit search (module doc of [`super`]): from the model's first root, a secant
//! iteration on the exact margin (Newton on the roll-affine system in calm air), certified against the
//! model at the coarse points below it, or handed to the grid search.

use nalgebra::Vector3;

use crate::models::helideck::criteria::{MARGIN_FLOOR, Margins, slide_margin};
use crate::models::helideck::equilibrium::{Instant, ROTATION_TOLERANCE_RAD, RollSystem};
use crate::models::helideck::gear::MAX_GEAR;
use crate::models::helideck::slide::SlideCriterion;

use super::closed_form::{calm_sample, calm_sample_with_slopes, calm_slide_root};
use super::grid::SideGrid;
use super::model::{FIT_RAD, FIT_SC, Model, Sample, Wave, finite_sample};
use super::{CELL_RAD, COARSE, COARSE_RAD, Criterion, MAX_CELLS, SEARCH_BOUND_RAD, Side, tie};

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
/// The fast root must lie this close to the model's root, rad (3 deg).
const MODEL_TRUST_RAD: f64 = 3.0 * std::f64::consts::PI / 180.0;
/// Least model margin at a coarse point below the root, on top of four times the model error seen, for the
/// point to count as clear without a solve.
const MODEL_CUSHION: f64 = 1e-3;

/// Everything one limit search needs: the instant whose ship roll it varies (every exact solve is that
/// instant rolled), the level-deck solve, the model, the exact margins at +-60 deg once needed, and the
/// fallback grids once needed.
pub(super) struct Search<'a> {
    at: &'a Instant<'a>,
    /// The instant as a function of the roll; `None` with aerodynamics or lashings (then each evaluation is
    /// a solve of the rolled instant).
    sys: Option<RollSystem<'a>>,
    level: Sample,
    fit: [Sample; 2],
    model: Option<Model>,
    bound: [Option<Margins>; 2],
    /// Boxed: the two grids' caches are kilobytes, built only on a fallback, and a search moved by value
    /// would copy them every call.
    grids: Option<Box<(SideGrid<'a>, SideGrid<'a>)>>,
    pub(super) fallbacks: u8,
    pub(super) solves: std::cell::Cell<u32>,
    /// The per-tyre slide criterion is in force: its margin depends on the tyre forces, not on the load
    /// alone, so the slide search is the grid's (module doc).
    tyres: bool,
}

fn side_sign(side: usize) -> f64 {
    if side == 0 { 1.0 } else { -1.0 }
}

impl<'a> Search<'a> {
    pub(super) fn new(at: &'a Instant<'a>) -> Search<'a> {
        let (ac, cfg, gears) = (at.aircraft(), at.config(), at.gears());
        let sys = RollSystem::of(at);
        // without aerodynamics the level deck is one evaluation of the roll system, as every other roll
        let level = sys
            .as_ref()
            .and_then(|sys| calm_sample(sys, cfg, gears, 0.0, 1.0))
            .unwrap_or_else(|| sample_of(&at.rolled(0.0), Vector3::zeros()));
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
            [FIT_RAD, -FIT_RAD].map(|roll| sample_of(&at.rolled(roll), Vector3::zeros()))
        };
        let [p, m] = &fit;
        let fits = finite_sample(&level) && finite_sample(p) && finite_sample(m);
        // lashings going slack bend the margins: no model, the grid answers (module doc)
        let model = (fits && at.lashings().is_empty()).then(|| {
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
            at,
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
            return calm_sample(sys, self.at.config(), self.at.gears(), s, c)
                .unwrap_or(Sample { converged: false, ..self.level });
        }
        let r0 = if warm {
            let side = if s >= 0.0 { 0 } else { 1 };
            let t = s.abs() / FIT_SC.0;
            self.level.rotation + t * (self.fit[side].rotation - self.level.rotation)
        } else {
            Vector3::zeros()
        };
        sample_of(&self.at.rolled(roll), r0)
    }

    /// The exact margin of `c` at `roll`. Without aerodynamics the slide margin is that of the applied load
    /// alone.
    fn exact_sc(&self, c: Criterion, roll: f64, s: f64, co: f64) -> f64 {
        match (c, &self.sys) {
            (Criterion::Slide, Some(sys)) => slide_margin(self.at.config(), &sys.load(s, co)),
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
            let cfg = self.at.config();
            return calm_slide_root(sys, cfg.friction_efficiency * cfg.friction, sign)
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
        let gears = self.at.gears().as_slice();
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
                let at = self.at;
                let (stbd, port) = &mut **self.grids.get_or_insert_with(|| Box::new(SideGrid::pair(at)));
                let grid = if side == 0 { stbd } else { port };
                let k = grid.first_cell(c, MAX_CELLS, seed);
                (k.map(|k| grid.refine(c, k)), k)
            }
        }
    }

    /// Both sides of `c` with the tie rule (module doc).
    pub(super) fn both(&mut self, c: Criterion, seed: [Option<u32>; 2]) -> (Option<f64>, [Option<u32>; 2]) {
        let (p, kp) = self.side(c, 0, seed[0]);
        let (m, km) = self.side(c, 1, seed[1]);
        let roll = tie(p, m);
        (roll, [kp, km])
    }

    pub(super) fn pick(&mut self, c: Criterion, side: Side) -> Option<f64> {
        match side {
            Side::Starboard => self.side(c, 0, None).0,
            Side::Port => self.side(c, 1, None).0,
            Side::Both => self.both(c, [None, None]).0,
        }
    }

    /// 60 deg with the sign of the side whose margin is lower there.
    pub(super) fn no_root(&mut self, c: Criterion) -> f64 {
        let (ms, mp) = if c == Criterion::Slide && self.tyres {
            let at = |roll: f64| self.at.rolled(roll).margins();
            (c.of(&at(SEARCH_BOUND_RAD)), c.of(&at(-SEARCH_BOUND_RAD)))
        } else {
            (c.of(&self.bound_margins(0)), c.of(&self.bound_margins(1)))
        };
        if mp < ms { -SEARCH_BOUND_RAD } else { SEARCH_BOUND_RAD }
    }
}

/// One exact solve of an instant as a [`Sample`], the fixed point started from `r0` (stopped at
/// [`SEARCH_TOLERANCE_RAD`] when warm-started, else as [`Instant::solve`]).
fn sample_of(at: &Instant, r0: Vector3<f64>) -> Sample {
    let eq = at.solve_from(r0, if r0 == Vector3::zeros() { ROTATION_TOLERANCE_RAD } else { SEARCH_TOLERANCE_RAD });
    let margins = at.margins_of(&eq);
    let gears = at.gears();
    let mut wheels = [0.0; MAX_GEAR];
    for (i, w) in wheels[..gears.len()].iter_mut().enumerate() {
        *w = eq.gear_force_n[i].z / gears[i].preload_n;
    }
    Sample { margins, wheels, load_n: eq.load_n, rotation: eq.rotation_rad, converged: eq.converged }
}
