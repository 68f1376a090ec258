//! The stiffness blocks of one stance (MODEL.md sections 4 and 10): the 6x6 system of a set of contact
//! points and taut lashings, its 3x3 Schur solve for a given applied load, and its static stability.

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::models::helideck::frames::skew;
use crate::models::helideck::gear::{self, GearSet, LashSet, Mask};

/// The stiffness and preload of one set of contact points and lashings: blocks of
/// `[[K11, K12], [K12^T, K22]]` and `[sum F0_i ; sum p_i x F0_i]`. Without lashings `K11 = sum K_i` is
/// diagonal and kept as its inverse diagonal; a lashing couples it and the full inverse is kept.
#[derive(Debug, Clone, Copy)]
pub struct Blocks {
    pub k11_inv: Vector3<f64>,
    pub k11_full_inv: Option<Matrix3<f64>>,
    pub k12: Matrix3<f64>,
    pub k22: Matrix3<f64>,
    pub preload: Vector6<f64>,
    pub gears: Mask,
    pub lashings: Mask,
}

impl Blocks {
    pub fn new(gears: &GearSet, active: Mask, lashings: &LashSet, taut: Mask) -> Blocks {
        let mut k = gear::gear_stiffness(gears.as_slice(), active);
        let taut = taut & gear::all(lashings.len());
        gear::add_lashing_stiffness(&mut k, lashings.as_slice(), taut);
        let k11 = k.fixed_view::<3, 3>(0, 0).into_owned();
        Blocks {
            k11_inv: k11.diagonal().map(|d| 1.0 / d),
            k11_full_inv: if taut != 0 {
                Some(k11.try_inverse().unwrap_or(Matrix3::from_element(f64::NAN)))
            } else {
                None
            },
            k12: k.fixed_view::<3, 3>(0, 3).into_owned(),
            k22: k.fixed_view::<3, 3>(3, 3).into_owned(),
            preload: gear::preload(gears.as_slice(), active, lashings.as_slice(), taut),
            gears: active,
            lashings: taut,
        }
    }

    /// Static stability of this stance under the applied force `F` (MODEL.md section 10, "Every stance
    /// checked"): the stiffness `K` of its contact points and taut lashings positive definite (after Jacobi
    /// scaling: a rigid motion, yaw about a single holding tyre included, that meets no spring means no
    /// equilibrium), and `K + G(F)` still definite, in the sense of the data-file loader's stability limit
    /// (section 5 "Gear stability"): the Schur complement `S(lambda F) = S0 - lambda T`, `S0 = K22 - K12^T
    /// K11^-1 K12`, `T = skew(F) K11^-1 K12`, non-singular for every `lambda` in [0, 1] as the load grows from
    /// nothing. With `S0 = L L^T`, `det S(lambda F) = det S0 prod_k (1 - lambda mu_k)`, `mu_k` the
    /// eigenvalues of `N = L^-1 T L^-T`: a complex pair never changes the sign, so the stance holds exactly
    /// when no real `mu_k` is `>= 1`. Allocates nothing.
    pub fn holds(&self, gears: &GearSet, lashings: &LashSet, force: &Vector3<f64>) -> bool {
        let mut k = gear::gear_stiffness(gears.as_slice(), self.gears);
        gear::add_lashing_stiffness(&mut k, lashings.as_slice(), self.lashings & gear::all(lashings.len()));
        if !gear::definite(&k) {
            return false;
        }
        let s0 = self.k22 - self.times_k11_inv(&self.k12.transpose()) * self.k12;
        let t = self.times_k11_inv(&skew(force)) * self.k12;
        // S0 is symmetric up to round-off; its Cholesky factor exists since K is definite
        let Some(chol) = ((s0 + s0.transpose()) * 0.5).cholesky() else { return false };
        let l_inv = chol.l().try_inverse().unwrap_or(Matrix3::from_element(f64::NAN));
        let n = l_inv * t * l_inv.transpose();
        if !n.iter().all(|v| v.is_finite()) {
            return false;
        }
        n.complex_eigenvalues().iter().all(|mu| {
            // a real eigenvalue (its imaginary part round-off) at or past 1 is a root of det S in (0, 1]
            let real = mu.im.abs() <= 1e-9 * mu.re.abs().max(1.0);
            !(real && mu.re >= 1.0 - 1e-9)
        })
    }

    /// `A K11^-1` for a 3x3 `A`.
    fn times_k11_inv(&self, a: &Matrix3<f64>) -> Matrix3<f64> {
        match &self.k11_full_inv {
            None => Matrix3::from_fn(|i, j| a[(i, j)] * self.k11_inv[j]),
            Some(inv) => a * inv,
        }
    }

    /// `K11^-1 v`.
    fn k11_solve(&self, v: &Vector3<f64>) -> Vector3<f64> {
        match &self.k11_full_inv {
            None => v.component_mul(&self.k11_inv),
            Some(inv) => inv * v,
        }
    }

    /// One linear solve for a given applied load: `(K + G(F)) x = [F + sum F0; M + sum p x F0]`, with
    /// `G = [[0, 0], [skew(F), 0]]` the destabilising moment of the load as the c.g. shifts; `u` is
    /// eliminated and a 3x3 Schur complement gives `r`:
    /// `(K22 - A21 K11^-1 K12) r = b2 - A21 K11^-1 b1`, `A21 = K12^T + skew(F)`, `u = K11^-1 (b1 - K12 r)`.
    #[inline]
    pub(super) fn linear(&self, force: &Vector3<f64>, moment: &Vector3<f64>) -> Option<Vector6<f64>> {
        let b1 = self.preload.fixed_rows::<3>(0) + force;
        let b2 = self.preload.fixed_rows::<3>(3) + moment;
        let a21 = self.k12.transpose() + skew(force);
        let a21_k11_inv = self.times_k11_inv(&a21);
        let schur = self.k22 - a21_k11_inv * self.k12;
        let r = schur.try_inverse()? * (b2 - a21_k11_inv * b1);
        let u = self.k11_solve(&(b1 - self.k12 * r));
        let x = Vector6::new(u.x, u.y, u.z, r.x, r.y, r.z);
        if x.iter().all(|v| v.is_finite()) { Some(x) } else { None }
    }
}
