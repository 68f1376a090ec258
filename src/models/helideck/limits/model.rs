//! The margins' model on both sides of a level deck (module doc of [`super`], "Fast path"): sinusoids
//! fitted through the level deck and +-20 deg, per wheel for the lift-off margin and per component of the
//! load for the slide margin, with second harmonics through the slopes in calm air; its first root is the
//! fast path's first guess.

use nalgebra::Vector3;

use crate::models::helideck::criteria::{MARGIN_FLOOR, Margins};
use crate::models::helideck::gear::MAX_GEAR;

use super::{COARSE_RAD, Criterion};

/// Roll of the two model-fitting solves either side of a level deck, rad (20 deg: near the SH-2F's calm
/// slide and lift-off angles, where the model must be best).
pub(super) const FIT_RAD: f64 = 20.0 * std::f64::consts::PI / 180.0;
/// `(sin, cos)` of [`FIT_RAD`] and of twice it, as `sin_cos` gives them (the unit test below holds them
/// equal bit for bit).
pub(super) const FIT_SC: (f64, f64) = (0.3420201433256687, 0.9396926207859084);
const FIT2_SC: (f64, f64) = (0.6427876096865393, 0.766044443118978);

/// `a + b sin phi + c cos phi`, fitted through the values at 0 and +-[`FIT_RAD`].
#[derive(Debug, Clone, Copy)]
/// With the slopes at +-[`FIT_RAD`] as well (calm lift-off), `+ d sin 2phi + e cos 2phi`.
pub(super) struct Wave {
    pub(super) a: f64,
    pub(super) b: f64,
    pub(super) c: f64,
    pub(super) d: f64,
    pub(super) e: f64,
}

impl Wave {
    pub(super) fn fit(v0: f64, vp: f64, vm: f64) -> Wave {
        let (s, c) = FIT_SC;
        let b = (vp - vm) / (2.0 * s);
        let c = (v0 - 0.5 * (vp + vm)) / (1.0 - c);
        Wave { a: v0 - c, b, c, d: 0.0, e: 0.0 }
    }

    /// Through the values at 0 and +-[`FIT_RAD`] and the slopes `dp`, `dm` at +-[`FIT_RAD`]: the odd part
    /// `b sin + d sin 2phi` from the odd value and the even slope, the even part `a + c cos + e cos 2phi`
    /// from the level value, the even value and the odd slope.
    pub(super) fn fit_with_slopes(v0: f64, vp: f64, vm: f64, dp: f64, dm: f64) -> Wave {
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
    pub(super) fn curvature(&self, s: f64, c: f64) -> f64 {
        let (s2, c2) = (2.0 * s * c, c * c - s * s);
        -self.b * s - self.c * c - 4.0 * (self.d * s2 + self.e * c2)
    }

    /// Value and derivative with respect to phi, at `(sin phi, cos phi)`, of the first harmonic alone
    /// (`d = e = 0`).
    pub(super) fn at1(&self, s: f64, c: f64) -> (f64, f64) {
        (self.a + self.b * s + self.c * c, self.b * c - self.c * s)
    }

    /// Value and derivative with respect to phi, at `(sin phi, cos phi)`.
    pub(super) fn at(&self, s: f64, c: f64) -> (f64, f64) {
        let (s2, c2) = (2.0 * s * c, c * c - s * s);
        (
            self.a + self.b * s + self.c * c + self.d * s2 + self.e * c2,
            self.b * c - self.c * s + 2.0 * (self.d * c2 - self.e * s2),
        )
    }
}

/// One exact solve at a roll: the margins, each wheel's load over its level-deck share, the applied load.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sample {
    pub(super) margins: Margins,
    /// Each contact point's bilateral load over its level-deck share (the first `gear_count`).
    pub(super) wheels: [f64; MAX_GEAR],
    pub(super) load_n: Vector3<f64>,
    pub(super) rotation: Vector3<f64>,
    pub(super) converged: bool,
}

/// The margins' model on both sides of a level deck (module doc).
#[derive(Debug, Clone, Copy)]
pub(super) struct Model {
    pub(super) load: [Wave; 3],
    pub(super) wheels: [Wave; MAX_GEAR],
    /// The wheels' waves have second harmonics (calm); otherwise their `d = e = 0` terms are skipped.
    pub(super) second: bool,
    pub(super) gear_count: usize,
    pub(super) eta_mu: f64,
}

impl Model {
    /// The modelled margin of `c` alone (lift-off: without the derivatives).
    pub(super) fn value(&self, c: Criterion, s: f64, co: f64) -> f64 {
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
    pub(super) fn at(&self, c: Criterion, s: f64, co: f64) -> (f64, f64) {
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
    pub(super) fn first_root(&self, c: Criterion, sign: f64, vals: &[f64; 13], k: usize) -> (f64, f64) {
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

/// A sample the model can be fitted through: converged, its load and every wheel finite.
pub(super) fn finite_sample(x: &Sample) -> bool {
    x.converged && x.load_n.iter().all(|v| v.is_finite()) && x.wheels.iter().all(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    pub(super) fn the_fit_constants_are_sin_cos_bit_for_bit() {
        assert_eq!(FIT_RAD.sin_cos(), FIT_SC);
        assert_eq!((2.0 * FIT_RAD).sin_cos(), FIT2_SC);
    }
}
