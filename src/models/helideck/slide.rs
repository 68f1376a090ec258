//! The slide criteria (MODEL.md sections 5 and 10): the lumped criterion on the total in-plane load, and the
//! per-tyre criterion, the friction limit surface of the contact set.
//!
//! Per tyre: the helicopter holds while some set of tyre forces, each within its tyre's capacity, balances
//! the in-plane force and yaw moment that the spring solution asks of the tyres. A braked tyre may carry any
//! in-plane force `|f_i| <= c_i`, a locked tyre a lateral one only (`f_i = (0, f_y)`, `|f_y| <= c_i`), a
//! castoring tyre none; `c_i = eta mu N_i` (zero for a wheel off the deck). The asked-for load is the wrench
//! `w = (sum f_x, sum f_y, sum (x_i f_y - y_i f_x))` of the spring solution's tyre forces, about the c.g.'s
//! deck point. The criterion's number is `s`, the largest factor by which `w` can grow and still be held,
//! and the margin `1 - 1/s` (1 for no load, 0 at the limit).
//!
//! By duality (the upper-bound theorem of limit analysis: the load's power in any rigid in-plane motion
//! of the helicopter against the friction it dissipates) `s = min over twists d with d . w = 1 of
//! sum_i c_i |v_i(d)|`, `v_i(d) = (d_x - d_m y_i, d_y + d_m x_i)` the velocity of tyre `i`'s patch under
//! the twist (only its lateral component for a locked tyre). The twists with `d . w = 1` are a plane, so
//! this is a convex minimisation in two unknowns: a sum of norms (a generalised Fermat-Weber problem),
//! solved here by Newton's method on the smoothed sum `sum c_i sqrt(|v_i|^2 + eps^2)` with `eps` lowered
//! from 1e-2 to 1e-12 (relative), each stage started at the last. The answer is the exact sum at the final
//! twist: never below the true minimum, and above it by at most `1e-12` of the total capacity over `|w|`.

use nalgebra::{Matrix2, Matrix3x2, Vector2, Vector3};

/// Which slide criterion (the FMU's `slide.criterion`, the aircraft file's `[friction] slide_criterion`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SlideCriterion {
    /// `|F_xy| >= eta mu N` on the total in-plane load (MODEL.md section 5): the reference analysis's, on
    /// which the SH-2F's `eta` was fitted.
    Lumped = 1,
    /// Each tyre within its own capacity and law (MODEL.md section 10, "Slide per tyre").
    Tyres = 2,
}

impl SlideCriterion {
    pub fn from_code(code: i32) -> Option<SlideCriterion> {
        match code {
            1 => Some(SlideCriterion::Lumped),
            2 => Some(SlideCriterion::Tyres),
            _ => None,
        }
    }

    pub fn parse(s: &str) -> Option<SlideCriterion> {
        match s {
            "lumped" => Some(SlideCriterion::Lumped),
            "tyres" => Some(SlideCriterion::Tyres),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            SlideCriterion::Lumped => "lumped",
            SlideCriterion::Tyres => "tyres",
        }
    }
}

/// What one tyre may carry in the deck plane (H axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreHold {
    /// The patch's position relative to the c.g., deck plane (H axes x, y), m.
    pub point_m: Vector2<f64>,
    /// `eta mu N_i`, N (0 for a wheel off the deck).
    pub capacity_n: f64,
    /// Holds fore-aft (a braked tyre).
    pub holds_x: bool,
    /// Holds sideways (a braked or locked tyre).
    pub holds_y: bool,
}

/// Lowest smoothing of the sum of norms, relative to the twist's scale.
const EPS_FINAL: f64 = 1e-12;
/// Newton steps allowed per smoothing stage.
const STEPS_PER_STAGE: u32 = 40;

/// The largest factor `s` by which the asked-for wrench `(force_n, moment_nm)` (in-plane force, yaw moment
/// about the c.g.'s deck point) can grow and still be held by the tyres (module doc). `f64::INFINITY` for
/// no load; 0 when no admissible set of tyre forces carries any of it.
pub fn hold_factor(tyres: &[TyreHold], force_n: Vector2<f64>, moment_nm: f64) -> f64 {
    let total: f64 = tyres.iter().map(|t| t.capacity_n.max(0.0)).sum();
    // the moment in force units over a length of the layout, so both parts of the twist are O(1)
    let len = tyres.iter().map(|t| t.point_m.norm()).fold(0.0, f64::max).max(1e-3);
    let w = Vector3::new(force_n.x, force_n.y, moment_nm / len);
    let wn = w.norm();
    if wn == 0.0 {
        return f64::INFINITY;
    }
    if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) || !wn.is_finite() {
        return 0.0;
    }
    let what = w / wn;
    // the plane d . what = 1: d = what + B z, B an orthonormal basis of what's complement
    let seed = if what.x.abs() < 0.6 { Vector3::x() } else { Vector3::y() };
    let e1 = (seed - what * what.dot(&seed)).normalize();
    let e2 = what.cross(&e1);
    let basis = Matrix3x2::from_columns(&[e1, e2]);
    // each tyre's patch velocity v = A d, A = [[1, 0, -y/len], [0, 1, x/len]]: v = A what + (A B) z
    let mut rows = [(Vector2::zeros(), Matrix2::zeros(), 0.0, false, false); super::gear::MAX_GEAR];
    let mut n = 0;
    for t in tyres {
        let c = t.capacity_n.max(0.0) / total;
        if c == 0.0 || !(t.holds_x || t.holds_y) {
            continue;
        }
        let (px, py) = (t.point_m.x / len, t.point_m.y / len);
        let a = nalgebra::Matrix2x3::new(1.0, 0.0, -py, 0.0, 1.0, px);
        rows[n] = (a * what, a * basis, c, t.holds_x, t.holds_y);
        n += 1;
    }
    let rows = &rows[..n];
    if rows.is_empty() {
        return 0.0;
    }
    // the sum of norms (eps = 0) or its smoothing, with gradient and Hessian in z
    let value = |z: &Vector2<f64>, eps: f64| -> f64 {
        rows.iter()
            .map(|(b, g, c, hx, hy)| {
                let v = b + g * z;
                let (vx, vy) = (if *hx { v.x } else { 0.0 }, if *hy { v.y } else { 0.0 });
                c * (vx * vx + vy * vy + eps * eps).sqrt()
            })
            .sum()
    };
    let newton = |z: &Vector2<f64>, eps: f64| -> (Vector2<f64>, Matrix2<f64>) {
        let mut grad = Vector2::zeros();
        let mut hess = Matrix2::zeros();
        for (b, g, c, hx, hy) in rows {
            let v = b + g * z;
            let r = Vector2::new(if *hx { v.x } else { 0.0 }, if *hy { v.y } else { 0.0 });
            // J = P G: the rows of G the tyre holds along
            let j = Matrix2::from_rows(&[
                if *hx { g.row(0).into_owned() } else { nalgebra::RowVector2::zeros() },
                if *hy { g.row(1).into_owned() } else { nalgebra::RowVector2::zeros() },
            ]);
            let q = (r.norm_squared() + eps * eps).sqrt();
            let jr = j.transpose() * r;
            grad += *c * jr / q;
            // J^T (I / q - r r^T / q^3) J
            hess += *c * (j.transpose() * j / q - jr * jr.transpose() / (q * q * q));
        }
        (grad, hess)
    };
    let mut z = Vector2::zeros();
    let mut eps = 1e-2;
    while eps >= EPS_FINAL * 0.5 {
        let mut f = value(&z, eps);
        for _ in 0..STEPS_PER_STAGE {
            let (g, h) = newton(&z, eps);
            let reg = 1e-14 * (h.trace().abs() + 1.0);
            let step = match (h + Matrix2::identity() * reg).try_inverse() {
                Some(inv) => -(inv * g),
                None => -g,
            };
            if !step.iter().all(|x| x.is_finite()) {
                break;
            }
            // backtracking on the smoothed sum
            let mut t = 1.0;
            let mut moved = false;
            for _ in 0..60 {
                let trial = z + step * t;
                let ft = value(&trial, eps);
                if ft <= f + 1e-4 * t * g.dot(&step) {
                    z = trial;
                    f = ft;
                    moved = true;
                    break;
                }
                t *= 0.5;
            }
            if !moved || (step * t).norm() <= 1e-15 * (1.0 + z.norm()) {
                break;
            }
        }
        eps *= 1e-2;
    }
    let m = value(&z, 0.0);
    // s = min h / |w| in the units of the capacities (normalised by their total)
    m * total / wn
}

/// The per-tyre slide margin `1 - 1/s` (module doc), not clamped.
pub fn tyre_margin(tyres: &[TyreHold], force_n: Vector2<f64>, moment_nm: f64) -> f64 {
    let s = hold_factor(tyres, force_n, moment_nm);
    if s.is_infinite() { 1.0 } else { 1.0 - 1.0 / s }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn braked(x: f64, y: f64, c: f64) -> TyreHold {
        TyreHold { point_m: Vector2::new(x, y), capacity_n: c, holds_x: true, holds_y: true }
    }

    #[test]
    fn braked_tyres_under_a_force_through_their_centre_hold_their_whole_capacity() {
        // four equal braked tyres symmetric about the c.g.: any pure force through the c.g. is held up to
        // the sum of the capacities (the lumped criterion), in every direction
        let t =
            [braked(1.0, 1.0, 100.0), braked(1.0, -1.0, 100.0), braked(-1.0, 1.0, 100.0), braked(-1.0, -1.0, 100.0)];
        for k in 0..12 {
            let a = k as f64 * 0.5;
            let s = hold_factor(&t, Vector2::new(a.cos(), a.sin()) * 100.0, 0.0);
            assert!((s - 4.0).abs() < 1e-9, "direction {a}: {s}");
        }
    }

    #[test]
    fn a_pure_moment_is_held_by_the_capacities_times_their_radii() {
        // rotation about the c.g.: each tyre's friction opposes with c_i r_i
        let t = [braked(2.0, 0.0, 50.0), braked(-1.0, 1.5, 80.0), braked(-1.0, -1.5, 80.0)];
        let cap: f64 = t.iter().map(|x| x.capacity_n * x.point_m.norm()).sum();
        // the pure-rotation twist is optimal only when the tyres' friction forces balance (sum c_i e_i = 0)
        // for rotation about the c.g.; check the bound and an exact case separately
        let s = hold_factor(&t, Vector2::zeros(), 100.0);
        assert!(s <= cap / 100.0 + 1e-9, "{s} vs {}", cap / 100.0);
        let sym = [braked(1.0, 0.0, 10.0), braked(-1.0, 0.0, 10.0), braked(0.0, 2.0, 5.0), braked(0.0, -2.0, 5.0)];
        let s = hold_factor(&sym, Vector2::zeros(), 1.0);
        assert!((s - 40.0).abs() < 1e-8, "{s}");
    }

    #[test]
    fn a_castoring_nose_leaves_the_side_load_and_its_moment_to_the_mains() {
        // nose castoring at x = 3 (carries nothing), mains braked at x = -1, y = +-1.5 with capacity c each.
        // A side force F through the c.g. (1 m ahead of the mains) asks the mains for F and, about their
        // axle centre, the moment F * 1. Exact answer by the ICR construction is below 2c / F; check that
        // the criterion is strictly below the lumped 2c / F and that the answer is held by some forces.
        let c = 1000.0;
        let t = [
            TyreHold { point_m: Vector2::new(3.0, 0.0), capacity_n: 500.0, holds_x: false, holds_y: false },
            braked(-1.0, 1.5, c),
            braked(-1.0, -1.5, c),
        ];
        let f = 100.0;
        let s = hold_factor(&t, Vector2::new(0.0, f), 0.0);
        assert!(s < 2.0 * c / f * 0.999, "{s}");
        // primal check: at the factor s the mains must carry (0, s F) and moment 0 about the c.g.:
        // symmetric split f_y = sF/2 each, plus opposite fore-aft forces +-q giving the yaw couple:
        // moment about c.g. of (q_x, F/2) at (-1, 1.5) and (-q_x, F/2) at (-1, -1.5):
        // sum (x f_y - y f_x) = -sF/2 - sF/2 - 1.5 q - 1.5 q = 0 -> q = -sF/3; |f| = sqrt((sF/2)^2+(sF/3)^2)
        let need = ((s * f / 2.0).powi(2) + (s * f / 3.0).powi(2)).sqrt();
        assert!((need - c).abs() < 1e-6 * c, "the symmetric split is the optimum: {need} vs {c}");
    }

    #[test]
    fn a_locked_tail_wheel_holds_no_fore_aft_load() {
        // SH-2F-like: braked mains ahead, locked tail behind; a fore-aft force is carried by the mains only
        let t = [
            braked(1.06, 1.65, 300.0),
            braked(1.06, -1.65, 300.0),
            TyreHold { point_m: Vector2::new(-4.07, 0.0), capacity_n: 150.0, holds_x: false, holds_y: true },
        ];
        let s = hold_factor(&t, Vector2::new(100.0, 0.0), 0.0);
        // a pure fore-aft translation loses the tail's share; rotations cannot do better than the mains'
        assert!(s <= 6.0 + 1e-9 && s > 5.0, "{s}");
        // a pure side force through the c.g.: every tyre can hold laterally
        let lumped = 750.0 / 100.0;
        let s = hold_factor(&t, Vector2::new(0.0, 100.0), 0.0);
        assert!(s <= lumped + 1e-9 && s > 0.9 * lumped, "{s} vs {lumped}");
    }

    #[test]
    fn no_load_is_held_forever_and_no_capacity_holds_nothing() {
        let t = [braked(1.0, 0.0, 10.0), braked(-1.0, 1.0, 10.0), braked(-1.0, -1.0, 10.0)];
        assert_eq!(hold_factor(&t, Vector2::zeros(), 0.0), f64::INFINITY);
        let none = [braked(1.0, 0.0, 0.0), braked(-1.0, 1.0, 0.0), braked(-1.0, -1.0, 0.0)];
        assert_eq!(hold_factor(&none, Vector2::new(1.0, 0.0), 0.0), 0.0);
    }
}
