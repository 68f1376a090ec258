//! The calm air's exact forms (module doc of [`super`], "Calm slide" and "Calm lift-off"): without
//! aerodynamics the applied load is affine in `(sin phi, cos phi)`, so the slide margin's first root is that
//! of a quartic in `tan(phi / 2)`, and each sample is one evaluation of the roll-affine system.

use nalgebra::Vector3;

use crate::models::helideck::conditions::Config;
use crate::models::helideck::criteria::{MARGIN_FLOOR, Margins, slide_margin};
use crate::models::helideck::equilibrium::RollSystem;
use crate::models::helideck::gear::{GearSet, MAX_GEAR};

use super::SEARCH_BOUND_RAD;
use super::model::Sample;

/// Halvings of the calm slide polynomial's interval before the fast path gives up.
const MAX_SUBDIVISIONS: u32 = 40;

/// One evaluation of the roll system at `(sin phi, cos phi)` as a [`Sample`]; `None` where it is singular.
pub(super) fn calm_sample(sys: &RollSystem, cfg: &Config, gears: &GearSet, s: f64, c: f64) -> Option<Sample> {
    let n = sys.normal_loads(s, c)?;
    let mut wheels = [0.0; MAX_GEAR];
    for (i, g) in gears.as_slice().iter().enumerate() {
        wheels[i] = n[i] / g.preload_n;
    }
    Some(calm_margins(cfg, gears, sys.load(s, c), wheels))
}

/// [`calm_sample`] with each wheel's slope (d/dphi of its load over its share).
pub(super) fn calm_sample_with_slopes(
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
pub(super) fn calm_slide_root(sys: &RollSystem, eta_mu: f64, sign: f64) -> Result<Option<f64>, ()> {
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
