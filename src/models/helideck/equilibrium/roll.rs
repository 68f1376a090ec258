//! The roll-affine system of a calm instant (MODEL.md sections 3-4): without aerodynamics or lashings,
//! the Schur system as a function of the ship roll alone, with each contact point's load and its slope.

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::models::helideck::frames::{DeckFrame, STANDARD_GRAVITY};
use crate::models::helideck::gear::{GearSet, MAX_GEAR};

use super::Instant;

/// `S^-1` as the adjugate's columns over the determinant, `r`, `u` ([`RollSystem`]'s Schur solve).
type SchurSolution = ([Vector3<f64>; 3], Vector3<f64>, Vector3<f64>);

/// Without aerodynamics, the system of one instant as a function of the ship roll `phi` alone (MODEL.md
/// sections 3-4): the applied force is `F = A + sin(phi) B + cos(phi) C` in H axes (gravity and inertia, the
/// moment does not depend on the roll), so the Schur system `S r = d` of an [`Instant`] has `S` and `d` affine
/// in `F`. Evaluating it needs neither the frame nor the gear stiffness again; it equals a solve of
/// the [`Instant`] at that roll to round-off (not bit for bit: `F` is summed in another order).
#[derive(Debug, Clone, Copy)]
pub struct RollSystem<'a> {
    /// `A`, `B`, `C`, N.
    pub force: [Vector3<f64>; 3],
    k11_inv: Vector3<f64>,
    /// `H = K11^-1 K12`.
    h: Matrix3<f64>,
    /// `S0 = K22 - K12^T H`.
    s0: Matrix3<f64>,
    /// `e0 = p2 + M - H^T p1`: the right-hand side's part that does not depend on `F`.
    e0: Vector3<f64>,
    preload: Vector6<f64>,
    gears: &'a GearSet,
}

impl<'a> RollSystem<'a> {
    /// The instant `at` as a function of its ship roll (its own roll does not enter); `None` when it has
    /// aerodynamics (wind or thrust: they depend on the roll otherwise) or lashings (which go slack as the
    /// roll changes).
    pub fn of(at: &'a Instant<'_>) -> Option<RollSystem<'a>> {
        let support = at.support();
        if at.has_air() || !support.lashings.is_empty() {
            return None;
        }
        let (ac, cfg, deck) = (at.aircraft(), at.config(), at.deck());
        let frame = DeckFrame::new(0.0, deck.pitch_rad, cfg.heading_rad);
        let omega = Vector3::new(deck.roll_rate_radps, deck.pitch_rate_radps, 0.0);
        let alpha = Vector3::new(deck.roll_accel_radps2, deck.pitch_accel_radps2, 0.0);
        let r_s = cfg.spot_m + Vector3::new(0.0, 0.0, ac.cg_height_m());
        let a_cg = deck.accel_deck_mps2 + alpha.cross(&r_s) + omega.cross(&omega.cross(&r_s));
        let (st, ct) = deck.pitch_rad.sin_cos();
        let w = ac.weight_n;
        // gravity in H: Rz^T (sin theta, -sin phi cos theta, -cos phi cos theta)
        let a = w * (frame.d_to_h * Vector3::new(st, 0.0, 0.0) - frame.d_to_h * a_cg / STANDARD_GRAVITY);
        let b = w * (frame.d_to_h * Vector3::new(0.0, -ct, 0.0));
        let c = w * (frame.d_to_h * Vector3::new(0.0, 0.0, -ct));
        let moment = -(ac.inertia_matrix() * (frame.d_to_h * alpha));
        let blocks = &support.blocks;
        let h = Matrix3::from_fn(|i, j| blocks.k11_inv[i] * blocks.k12[(i, j)]);
        let p1 = blocks.preload.fixed_rows::<3>(0).into_owned();
        let p2 = blocks.preload.fixed_rows::<3>(3).into_owned();
        Some(RollSystem {
            force: [a, b, c],
            k11_inv: blocks.k11_inv,
            h,
            s0: blocks.k22 - blocks.k12.transpose() * h,
            e0: p2 + moment - h.tr_mul(&p1),
            preload: blocks.preload,
            gears: &support.gears,
        })
    }

    /// The applied force at `(sin phi, cos phi)`.
    pub fn load(&self, s: f64, c: f64) -> Vector3<f64> {
        self.force[0] + s * self.force[1] + c * self.force[2]
    }

    /// The Schur system at `F`, from the roll-independent parts kept in [`RollSystem::new`]:
    /// `S = S0 - skew(F) H` and `S r = e0 - H^T F - F x (K11^-1 (p1 + F))`, `H = K11^-1 K12`,
    /// `S0 = K22 - K12^T H`; returns `S^-1` as its adjugate's columns over the determinant, `r` and `u`.
    fn schur_solve(&self, force: &Vector3<f64>) -> Option<SchurSolution> {
        let hf = Matrix3::from_columns(&[
            force.cross(&self.h.column(0).into_owned()),
            force.cross(&self.h.column(1).into_owned()),
            force.cross(&self.h.column(2).into_owned()),
        ]);
        let schur = self.s0 - hf;
        let (r0, r1, r2) = (schur.row(0).transpose(), schur.row(1).transpose(), schur.row(2).transpose());
        let cols = [r1.cross(&r2), r2.cross(&r0), r0.cross(&r1)];
        let det = r0.dot(&cols[0]);
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inv = 1.0 / det;
        let cols = cols.map(|c| c * inv);
        let b1 = self.preload.fixed_rows::<3>(0) + force;
        let d_b1 = b1.component_mul(&self.k11_inv);
        let rhs = self.e0 - self.h.tr_mul(force) - force.cross(&d_b1);
        let r = cols[0] * rhs.x + cols[1] * rhs.y + cols[2] * rhs.z;
        let u = d_b1 - self.h * r;
        Some((cols, r, u))
    }

    /// Each contact point's bilateral normal load at `(sin phi, cos phi)`, N (the first `gears.len()`);
    /// `None` when the system is singular.
    pub fn normal_loads(&self, s: f64, c: f64) -> Option<[f64; MAX_GEAR]> {
        let (_, r, u) = self.schur_solve(&self.load(s, c))?;
        let mut n = [0.0; MAX_GEAR];
        for (n, g) in n.iter_mut().zip(self.gears.as_slice()) {
            *n = g.preload_n - g.stiffness_npm.z * (u.z + r.x * g.point_m.y - r.y * g.point_m.x);
        }
        if n.iter().fold(false, |bad, v| bad | !v.is_finite()) { None } else { Some(n) }
    }

    /// [`RollSystem::normal_loads`] and each load's derivative with respect to the roll, from the same
    /// inverse: with `F' = cos(phi) B - sin(phi) C`, differentiating `S r = d` gives
    /// `r' = -S^-1 (F' x u + A21 K11^-1 F')`, `A21 K11^-1 F' = H^T F' + F x (K11^-1 F')`, and
    /// `u' = K11^-1 F' - H r'` (the loads equal `normal_loads`' bit for bit). Used by the limit search's
    /// Newton steps (src/models/helideck/limits/search.rs).
    pub fn normal_loads_and_slopes(&self, s: f64, c: f64) -> Option<([f64; MAX_GEAR], [f64; MAX_GEAR])> {
        let force = self.load(s, c);
        let (cols, r, u) = self.schur_solve(&force)?;
        let df = c * self.force[1] - s * self.force[2];
        let d_df = df.component_mul(&self.k11_inv);
        let v = df.cross(&u) + self.h.tr_mul(&df) + force.cross(&d_df);
        let dr = -(cols[0] * v.x + cols[1] * v.y + cols[2] * v.z);
        let du = d_df - self.h * dr;
        let mut n = [0.0; MAX_GEAR];
        let mut dn = [0.0; MAX_GEAR];
        for ((n, dn), g) in n.iter_mut().zip(dn.iter_mut()).zip(self.gears.as_slice()) {
            *n = g.preload_n - g.stiffness_npm.z * (u.z + r.x * g.point_m.y - r.y * g.point_m.x);
            *dn = -g.stiffness_npm.z * (du.z + dr.x * g.point_m.y - dr.y * g.point_m.x);
        }
        // (no early exit: a fold the compiler keeps in registers)
        if n.iter().chain(&dn).fold(false, |bad, v| bad | !v.is_finite()) { None } else { Some((n, dn)) }
    }
}
