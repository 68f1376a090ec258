//! Gear as data (MODEL.md sections 4 and 10): contact points with their tyre law, lashings with their
//! tension-only law, the stiffness they give about the c.g., the level-deck preloads of any layout and the
//! support-polygon tests of one-sided contact. No aircraft-file parsing here (aircraft/) and no
//! equilibrium solve (equilibrium/); both use these laws.

use nalgebra::{Matrix3, Matrix6, Vector2, Vector3, Vector6};
use std::ops::AddAssign;

use super::frames::skew;

/// Most contact points an aircraft may have (skids as several points included). The step allocates
/// nothing: every per-gear array in the model has this capacity.
pub const MAX_GEAR: usize = 8;
/// Most lashings an aircraft may carry.
pub const MAX_LASHING: usize = 8;

/// What a tyre holds in the deck plane (INTERFACE.md "Aircraft data file, schema 2").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Tyre {
    /// Holds fore-aft and sideways (kx and ky as given).
    Braked,
    /// Holds sideways only and rolls freely fore-aft (kx = 0); becomes castoring when the FMU's
    /// `tailWheel.locked` is false.
    Locked,
    /// Holds neither (kx = ky = 0).
    Castoring,
}

impl Tyre {
    pub fn parse(s: &str) -> Option<Tyre> {
        match s {
            "braked" => Some(Tyre::Braked),
            "locked" => Some(Tyre::Locked),
            "castoring" => Some(Tyre::Castoring),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Tyre::Braked => "braked",
            Tyre::Locked => "locked",
            Tyre::Castoring => "castoring",
        }
    }

    /// The in-plane stiffness this tyre keeps of `(kx, ky, kz)`; `lock_engaged` is the FMU's `tailWheel.locked`.
    pub fn stiffness(self, k: Vector3<f64>, lock_engaged: bool) -> Vector3<f64> {
        match (self, lock_engaged) {
            (Tyre::Braked, _) => k,
            (Tyre::Locked, true) => Vector3::new(0.0, k.y, k.z),
            (Tyre::Locked, false) | (Tyre::Castoring, _) => Vector3::new(0.0, 0.0, k.z),
        }
    }
}

/// One contact point ready for the solve: position relative to the c.g. (H axes, level-deck static state),
/// diagonal stiffness (tyre fore-aft, tyre lateral, gear vertical) and the level-deck preload it carries
/// (MODEL.md section 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gear {
    pub point_m: Vector3<f64>,
    /// (kx, ky, kz) in N/m, after the tyre law.
    pub stiffness_npm: Vector3<f64>,
    /// Vertical preload of the level, still, calm state (N), `F0` of MODEL.md section 4.
    pub preload_n: f64,
}

impl Gear {
    const ZERO: Gear =
        Gear { point_m: Vector3::new(0.0, 0.0, 0.0), stiffness_npm: Vector3::new(0.0, 0.0, 0.0), preload_n: 0.0 };
}

/// The contact points of one instant, in file order, with fixed capacity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearSet {
    gear: [Gear; MAX_GEAR],
    n: usize,
}

impl GearSet {
    /// Panics beyond [`MAX_GEAR`] points (the data file refuses more).
    pub fn new(points: &[Gear]) -> GearSet {
        let mut gear = [Gear::ZERO; MAX_GEAR];
        gear[..points.len()].copy_from_slice(points);
        GearSet { gear, n: points.len() }
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    pub fn as_slice(&self) -> &[Gear] {
        &self.gear[..self.n]
    }
}

impl std::ops::Index<usize> for GearSet {
    type Output = Gear;
    fn index(&self, i: usize) -> &Gear {
        &self.as_slice()[i]
    }
}

/// A set of indices below 16, as a bit mask (the active contacts or lashings of a solve).
pub type Mask = u16;

/// All of the first `n` indices.
pub fn all(n: usize) -> Mask {
    ((1u32 << n) - 1) as Mask
}

/// One lashing ready for the solve, H axes about the c.g. in the level static state (MODEL.md section 10):
/// tension `T = max(0, t0 + k (L - L0))`, linearised about the static state as the gear springs are, so that
/// `T = t0 - k e . (u + r x p)` and the force on the helicopter is `T e`, `e` the unit vector from the
/// aircraft point toward the deck point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lashing {
    pub point_m: Vector3<f64>,
    pub direction: Vector3<f64>,
    pub stiffness_npm: f64,
    pub pretension_n: f64,
    pub breaking_load_n: f64,
}

impl Lashing {
    const ZERO: Lashing = Lashing {
        point_m: Vector3::new(0.0, 0.0, 0.0),
        direction: Vector3::new(0.0, 0.0, 0.0),
        stiffness_npm: 0.0,
        pretension_n: 0.0,
        breaking_load_n: 1.0,
    };

    /// The tension at displacement `u`, rotation `r` (may be negative: the lashing would be slack).
    pub fn tension(&self, u: &Vector3<f64>, r: &Vector3<f64>) -> f64 {
        self.pretension_n - self.stiffness_npm * self.direction.dot(&(u + r.cross(&self.point_m)))
    }
}

/// The lashings of one instant with fixed capacity (empty when the helicopter is not lashed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LashSet {
    lash: [Lashing; MAX_LASHING],
    n: usize,
}

impl LashSet {
    pub const EMPTY: LashSet = LashSet { lash: [Lashing::ZERO; MAX_LASHING], n: 0 };

    pub fn new(items: &[Lashing]) -> LashSet {
        let mut lash = [Lashing::ZERO; MAX_LASHING];
        lash[..items.len()].copy_from_slice(items);
        LashSet { lash, n: items.len() }
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    pub fn as_slice(&self) -> &[Lashing] {
        &self.lash[..self.n]
    }
}

/// `sum_i T_i^T K_i T_i` with `T_i = [I, -skew(p_i)]` over the gears in `active`: the gear stiffness about
/// the c.g. (MODEL.md section 4).
pub fn gear_stiffness(gears: &[Gear], active: Mask) -> Matrix6<f64> {
    let mut k = Matrix6::zeros();
    for (i, g) in gears.iter().enumerate() {
        if active & (1 << i) != 0 {
            add_spring(&mut k, &Matrix3::from_diagonal(&g.stiffness_npm), &g.point_m);
        }
    }
    k
}

/// Adds the lashings in `active` to a stiffness: each an axial spring `k e e^T` at its aircraft point.
pub fn add_lashing_stiffness(k: &mut Matrix6<f64>, lashings: &[Lashing], active: Mask) {
    for (j, l) in lashings.iter().enumerate() {
        if active & (1 << j) != 0 {
            add_spring(k, &(l.stiffness_npm * l.direction * l.direction.transpose()), &l.point_m);
        }
    }
}

/// `T^T K T = [[K, -K S], [S K, -S K S]]`, `S = skew(p)`.
fn add_spring(k: &mut Matrix6<f64>, ki: &Matrix3<f64>, p: &Vector3<f64>) {
    let s = skew(p);
    let ks = ki * s;
    let sk = s * ki;
    k.fixed_view_mut::<3, 3>(0, 0).add_assign(ki);
    k.fixed_view_mut::<3, 3>(0, 3).add_assign(&(-ks));
    k.fixed_view_mut::<3, 3>(3, 0).add_assign(&sk);
    k.fixed_view_mut::<3, 3>(3, 3).add_assign(&(-(s * ks)));
}

/// `[sum F0_i ; sum p_i x F0_i]` over the gears in `active` (vertical preloads) and the lashings in
/// `lashed` (pretension along each lashing).
pub fn preload(gears: &[Gear], active: Mask, lashings: &[Lashing], lashed: Mask) -> Vector6<f64> {
    let mut out = Vector6::zeros();
    for (i, g) in gears.iter().enumerate() {
        if active & (1 << i) != 0 {
            let f0 = Vector3::new(0.0, 0.0, g.preload_n);
            out.fixed_rows_mut::<3>(0).add_assign(&f0);
            out.fixed_rows_mut::<3>(3).add_assign(&g.point_m.cross(&f0));
        }
    }
    for (j, l) in lashings.iter().enumerate() {
        if lashed & (1 << j) != 0 {
            let t0 = l.pretension_n * l.direction;
            out.fixed_rows_mut::<3>(0).add_assign(&t0);
            out.fixed_rows_mut::<3>(3).add_assign(&l.point_m.cross(&t0));
        }
    }
    out
}

/// Level-deck static preloads of contact points with vertical stiffness `kz` (MODEL.md section 10): the
/// rigid body's heave `w` and small rotations that carry the weight `W` with no moment about the c.g.,
/// `F0_i = kz_i (w + a_y y_i - a_x x_i)`. Three points give the lever rule whatever their stiffness; more are
/// statically indeterminate and share by stiffness. `None` when the points give no support (on one line).
pub fn static_preloads(points: &[(Vector2<f64>, f64)], weight_n: f64) -> Option<[f64; MAX_GEAR]> {
    static_preloads_for(points, Vector3::new(weight_n, 0.0, 0.0))
}

/// Vertical preloads that carry `(sum F0_i, sum y_i F0_i, sum x_i F0_i) = target`, shared as in
/// [`static_preloads`].
pub fn static_preloads_for(points: &[(Vector2<f64>, f64)], target: Vector3<f64>) -> Option<[f64; MAX_GEAR]> {
    // unknowns (w, a_y, a_x) with d_i = w + a_y y_i - a_x x_i: sum k d (1, y, x) = target
    let mut a = Matrix3::zeros();
    for (p, kz) in points {
        let row = Vector3::new(1.0, p.y, p.x);
        let col = Vector3::new(1.0, p.y, -p.x);
        a += *kz * row * col.transpose();
    }
    let sol = a.try_inverse()? * target;
    let mut out = [0.0; MAX_GEAR];
    for (o, (p, kz)) in out.iter_mut().zip(points) {
        *o = kz * (sol.x + sol.y * p.y - sol.z * p.x);
    }
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// The contact points' preloads with the lashings' pretension added (MODEL.md section 10): the level static
/// state of a lashed helicopter is the one in which every lashing holds its pretension `t0`, so the gear
/// carries the weight plus the lashings' downward pull, and their moment. The vertical part only: a
/// pretension set whose in-plane pulls do not cancel leaves the tyres a small in-plane load, found by the
/// solve.
pub fn lashed_preloads(gears: &mut GearSet, lashings: &LashSet, weight_n: f64) {
    if lashings.is_empty() {
        return;
    }
    let mut pull = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for l in lashings.as_slice() {
        let f = l.pretension_n * l.direction;
        pull += f;
        moment += l.point_m.cross(&f);
    }
    // sum F0 = W - P_z; sum y F0 = -M_x; sum x F0 = M_y
    let target = Vector3::new(weight_n - pull.z, -moment.x, moment.y);
    let mut pts = [(Vector2::zeros(), 0.0); MAX_GEAR];
    for (p, g) in pts.iter_mut().zip(gears.as_slice()) {
        *p = (g.point_m.xy(), g.stiffness_npm.z);
    }
    if let Some(f0) = static_preloads_for(&pts[..gears.len()], target) {
        for (g, f) in gears.gear[..gears.n].iter_mut().zip(f0) {
            g.preload_n = f;
        }
    }
}

/// Twice the signed area of the triangle (a, b, c): > 0 counter-clockwise.
fn cross2(a: &Vector2<f64>, b: &Vector2<f64>, c: &Vector2<f64>) -> f64 {
    (b - a).perp(&(c - a))
}

/// The convex hull of `points` (counter-clockwise, collinear points dropped), at most [`MAX_GEAR`] long.
pub fn hull(points: &[Vector2<f64>]) -> ([Vector2<f64>; MAX_GEAR], usize) {
    let mut p = [Vector2::zeros(); MAX_GEAR];
    let n = points.len().min(MAX_GEAR);
    p[..n].copy_from_slice(&points[..n]);
    p[..n].sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    // Andrew's monotone chain; buffer of 2n
    let mut h = [Vector2::zeros(); 2 * MAX_GEAR];
    let mut k = 0;
    for q in &p[..n] {
        while k >= 2 && cross2(&h[k - 2], &h[k - 1], q) <= 0.0 {
            k -= 1;
        }
        h[k] = *q;
        k += 1;
    }
    let lower = k + 1;
    for i in (0..n.saturating_sub(1)).rev() {
        while k >= lower && cross2(&h[k - 2], &h[k - 1], &p[i]) <= 0.0 {
            k -= 1;
        }
        h[k] = p[i];
        k += 1;
    }
    let k = k.saturating_sub(1).min(MAX_GEAR);
    let mut out = [Vector2::zeros(); MAX_GEAR];
    out[..k].copy_from_slice(&h[..k]);
    (out, k)
}

/// Distance of `q` inside the convex polygon `poly` (counter-clockwise): the least distance to an edge,
/// negative outside; `-inf` for fewer than three vertices (no area: no support).
pub fn depth_inside(poly: &[Vector2<f64>], q: &Vector2<f64>) -> f64 {
    if poly.len() < 3 {
        return f64::NEG_INFINITY;
    }
    let mut depth = f64::INFINITY;
    for i in 0..poly.len() {
        let a = poly[i];
        let b = poly[(i + 1) % poly.len()];
        let d = cross2(&a, &b, q) / (b - a).norm();
        depth = depth.min(d);
    }
    depth
}

/// Is a stiffness about the c.g. positive definite after Jacobi scaling (MODEL.md section 10: the tyre and
/// oleo stiffnesses span 1e0..1e12 N/m, so the scaled matrix's least eigenvalue, not the raw one's, says
/// whether some rigid motion meets no spring)? False when a diagonal entry is not positive.
pub fn definite(k: &Matrix6<f64>) -> bool {
    let d = k.diagonal();
    d.iter().all(|x| *x > 0.0) && {
        let s = d.map(|x| 1.0 / x.sqrt());
        let scaled = Matrix6::from_fn(|i, j| k[(i, j)] * s[i] * s[j]);
        // 1e-9: the data-file loader's bound since schema 2, well above round-off (1e-16)
        scaled.symmetric_eigenvalues().min() > 1e-9
    }
}

/// Is the load line through `centre` (deck plane, H axes) inside the support polygon of the gears in
/// `active`, with at least three of them not on one line (MODEL.md section 10, stable support)?
pub fn stable_support(gears: &[Gear], active: Mask, centre: &Vector2<f64>) -> bool {
    let mut pts = [Vector2::zeros(); MAX_GEAR];
    let mut n = 0;
    for (i, g) in gears.iter().enumerate() {
        if active & (1 << i) != 0 {
            pts[n] = g.point_m.xy();
            n += 1;
        }
    }
    let (h, k) = hull(&pts[..n]);
    depth_inside(&h[..k], centre) > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_points_give_the_lever_rule_whatever_their_stiffness() {
        let pts = [(Vector2::new(1.0, -1.5), 1e5), (Vector2::new(1.0, 1.5), 3e5), (Vector2::new(-4.0, 0.0), 7e4)];
        let f = static_preloads(&pts, 1000.0).unwrap();
        // tail: a / wb = 1 / 5 of the weight; mains share the rest equally (no roll moment)
        assert!((f[2] - 200.0).abs() < 1e-9, "{f:?}");
        assert!((f[0] - 400.0).abs() < 1e-9 && (f[1] - 400.0).abs() < 1e-9, "{f:?}");
    }

    #[test]
    fn four_points_carry_the_weight_with_no_moment() {
        let pts = [
            (Vector2::new(2.0, -1.0), 1e5),
            (Vector2::new(2.0, 1.0), 2e5),
            (Vector2::new(-3.0, -1.2), 1e5),
            (Vector2::new(-3.0, 1.2), 1e5),
        ];
        let f = static_preloads(&pts, 5e4).unwrap();
        let sum: f64 = f.iter().sum();
        let mx: f64 = pts.iter().zip(&f).map(|((p, _), f)| p.y * f).sum();
        let my: f64 = pts.iter().zip(&f).map(|((p, _), f)| p.x * f).sum();
        assert!((sum - 5e4).abs() < 1e-6 && mx.abs() < 1e-6 && my.abs() < 1e-6, "{f:?}");
    }

    #[test]
    fn points_on_one_line_give_no_support() {
        let pts = [(Vector2::new(1.0, 0.0), 1e5), (Vector2::new(0.0, 0.0), 1e5), (Vector2::new(-2.0, 0.0), 1e5)];
        assert!(static_preloads(&pts, 1e4).is_none());
        let (h, k) = hull(&[Vector2::new(1.0, 0.0), Vector2::new(0.0, 0.0), Vector2::new(-2.0, 0.0)]);
        assert_eq!(depth_inside(&h[..k], &Vector2::zeros()), f64::NEG_INFINITY);
    }

    #[test]
    fn the_support_polygon_holds_a_centre_inside_and_not_one_outside() {
        let sq = [
            Vector2::new(1.0, 1.0),
            Vector2::new(-1.0, 1.0),
            Vector2::new(-1.0, -1.0),
            Vector2::new(1.0, -1.0),
            Vector2::new(0.0, 1.0),
        ];
        let (h, k) = hull(&sq);
        assert_eq!(k, 4, "the collinear point is not a vertex");
        assert!((depth_inside(&h[..k], &Vector2::new(0.5, 0.0)) - 0.5).abs() < 1e-12);
        assert!(depth_inside(&h[..k], &Vector2::new(1.5, 0.0)) < 0.0);
    }
}
