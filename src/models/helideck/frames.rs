//! Frames E (level, ship heading), D (deck), H (helicopter on deck) and the first-order body map
//! (MODEL.md section 2). Right-handed everywhere: x forward, y to port, z up.

use nalgebra::{Matrix3, Vector3};

/// Standard gravity, m/s^2 (MODEL.md section 3).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Rotation from E to H for ship roll `phi`, pitch `theta` and helicopter heading on deck `psi_as`:
/// `v_H = Rz(psi)^T Rx(phi)^T Ry(theta)^T v_E` (pitch first, then roll, then heading).
#[derive(Debug, Clone, Copy)]
pub struct DeckFrame {
    /// Matrix taking E components to H components.
    pub e_to_h: Matrix3<f64>,
    /// Matrix taking D components to H components (`Rz(psi)^T`).
    pub d_to_h: Matrix3<f64>,
}

impl DeckFrame {
    pub fn new(roll_rad: f64, pitch_rad: f64, heading_rad: f64) -> DeckFrame {
        let (sp, cp) = roll_rad.sin_cos();
        let (st, ct) = pitch_rad.sin_cos();
        let (ss, cs) = heading_rad.sin_cos();
        // Rx(phi)^T Ry(theta)^T, written out.
        let e_to_d = Matrix3::new(
            ct,
            0.0,
            -st, //
            sp * st,
            cp,
            sp * ct, //
            cp * st,
            -sp,
            cp * ct,
        );
        let d_to_h = Matrix3::new(
            cs, ss, 0.0, //
            -ss, cs, 0.0, //
            0.0, 0.0, 1.0,
        );
        DeckFrame { e_to_h: d_to_h * e_to_d, d_to_h }
    }

    /// Unit vector along the earth vertical (up), in H axes.
    pub fn up_h(&self) -> Vector3<f64> {
        self.e_to_h.column(2).into_owned()
    }
}

/// Body-to-H map for the small rotation `r` of the helicopter on its gear: `v_H = v_B + r x v_B`.
#[inline]
pub fn body_to_h(r: &Vector3<f64>, v_b: &Vector3<f64>) -> Vector3<f64> {
    v_b + r.cross(v_b)
}

/// H-to-body map, first order: `v_B = v_H - r x v_H`.
#[inline]
pub fn h_to_body(r: &Vector3<f64>, v_h: &Vector3<f64>) -> Vector3<f64> {
    v_h - r.cross(v_h)
}

/// Skew-symmetric matrix: `skew(a) b = a x b`.
#[inline]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}
