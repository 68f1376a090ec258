//! Quasi-steady equilibrium of the rigid helicopter on three linear gear springs (MODEL.md section 4).

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use super::aero::{AeroInputs, RotorSet, aero_load};
use super::aircraft::{Aircraft, Gear};
use super::conditions::{Config, DeckState};
use super::frames::{DeckFrame, STANDARD_GRAVITY, skew};

/// Convergence of the fixed-point iteration on the aerodynamics: `|delta r| < 1e-12 rad`.
pub const ROTATION_TOLERANCE_RAD: f64 = 1e-12;
/// Passes before the iteration is declared not converged (5-6 suffice at 40 kt).
pub const MAX_PASSES: u32 = 60;

/// The 3-wheel solution for one instant (all H axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// `u`: c.g. displacement from its level-deck position, m.
    pub displacement_m: Vector3<f64>,
    /// `r`: small rotation of the helicopter on its gear, rad.
    pub rotation_rad: Vector3<f64>,
    /// Force of the deck on the helicopter at each wheel (x drag, y side, z normal), [`super::Wheel`] order.
    /// Normal components may be negative: this is the 3-wheel solution before one-sided contact.
    pub gear_force_n: [Vector3<f64>; 3],
    /// Total applied load on the helicopter (gravity, ship-motion inertia, aerodynamics), N.
    pub load_n: Vector3<f64>,
    /// Total applied moment about the c.g. (inertia, aerodynamics), N m.
    pub moment_nm: Vector3<f64>,
    /// Fixed-point passes used.
    pub passes: u32,
    /// False when the linear system was singular or the iteration did not settle: no equilibrium.
    pub converged: bool,
}

/// `sum_i T_i^T K_i T_i` with `T_i = [I, -skew(p_i)]`: the gear stiffness about the c.g.
pub fn gear_stiffness(gears: &[Gear; 3]) -> Matrix6<f64> {
    let mut k = Matrix6::zeros();
    for g in gears {
        let ki = Matrix3::from_diagonal(&g.stiffness_npm);
        let s = skew(&g.point_m);
        // T^T K T = [[K, -K S], [S K, -S K S]]
        let ks = ki * s;
        let sk = s * ki;
        k.fixed_view_mut::<3, 3>(0, 0).add_assign(&ki);
        k.fixed_view_mut::<3, 3>(0, 3).add_assign(&(-ks));
        k.fixed_view_mut::<3, 3>(3, 0).add_assign(&sk);
        k.fixed_view_mut::<3, 3>(3, 3).add_assign(&(-(s * ks)));
    }
    k
}

use std::ops::AddAssign;

/// Gravity and ship-motion inertia at the c.g., H axes (MODEL.md section 3):
/// `F = W Rz^T [ g_D - a_cg / g ]`, `a_cg = a_deck + alpha x r_s + omega x (omega x r_s)`,
/// `M = -I Rz^T alpha`.
pub fn inertial_load(ac: &Aircraft, cfg: &Config, deck: &DeckState, frame: &DeckFrame) -> (Vector3<f64>, Vector3<f64>) {
    let omega = Vector3::new(deck.roll_rate_radps, deck.pitch_rate_radps, 0.0);
    let alpha = Vector3::new(deck.roll_accel_radps2, deck.pitch_accel_radps2, 0.0);
    let r_s = cfg.spot_m + Vector3::new(0.0, 0.0, ac.cg_height_m);
    let a_cg = deck.accel_deck_mps2 + alpha.cross(&r_s) + omega.cross(&omega.cross(&r_s));
    let gravity_h = -frame.up_h();
    let force = ac.weight_n * (gravity_h - frame.d_to_h * a_cg / STANDARD_GRAVITY);
    let moment = -(ac.inertia_matrix() * (frame.d_to_h * alpha));
    (force, moment)
}

/// Everything about an instant that does not depend on the helicopter's rotation `r`.
#[derive(Debug, Clone, Copy)]
pub struct Prepared<'a> {
    pub gears: [Gear; 3],
    /// Blocks of the gear stiffness `[[K11, K12], [K12^T, K22]]`; `K11 = sum K_i` is diagonal.
    pub k11_inv: Vector3<f64>,
    pub k12: Matrix3<f64>,
    pub k22: Matrix3<f64>,
    pub inertial_force_n: Vector3<f64>,
    pub inertial_moment_nm: Vector3<f64>,
    /// `[sum F0_i ; sum p_i x F0_i]`.
    pub preload: Vector6<f64>,
    pub aero: AeroInputs<'a>,
    pub has_air: bool,
}

impl<'a> Prepared<'a> {
    pub fn new(ac: &'a Aircraft, cfg: &Config, deck: &DeckState) -> Prepared<'a> {
        let frame = DeckFrame::new(deck.roll_rad, deck.pitch_rad, cfg.heading_rad);
        let gears = ac.gears(cfg.tail_wheel_locked);
        let (inertial_force_n, inertial_moment_nm) = inertial_load(ac, cfg, deck, &frame);
        let mut preload = Vector6::zeros();
        for g in &gears {
            let f0 = Vector3::new(0.0, 0.0, g.preload_n);
            preload.fixed_rows_mut::<3>(0).add_assign(&f0);
            preload.fixed_rows_mut::<3>(3).add_assign(&g.point_m.cross(&f0));
        }
        // Air velocity over the deck in E: v_E = -V (cos psi_WS, sin psi_WS, 0).
        let (sw, cw) = deck.wind_direction_rad.sin_cos();
        let air_e = -deck.wind_speed_mps * Vector3::new(cw, sw, 0.0);
        let rotor = match cfg.rotor {
            super::RotorState::Turning => RotorSet::Turning { rotor: &ac.turning, thrust_n: deck.rotor_thrust_n },
            super::RotorState::Stopped => {
                RotorSet::Stopped { table: &ac.stopped, blade_azimuth_rad: cfg.blade_azimuth_rad }
            }
            super::RotorState::Folded => RotorSet::Folded { table: &ac.folded },
        };
        let k = gear_stiffness(&gears);
        let thrust = matches!(cfg.rotor, super::RotorState::Turning) && deck.rotor_thrust_n != 0.0;
        Prepared {
            gears,
            k11_inv: k.fixed_view::<3, 3>(0, 0).diagonal().map(|d| 1.0 / d),
            k12: k.fixed_view::<3, 3>(0, 3).into_owned(),
            k22: k.fixed_view::<3, 3>(3, 3).into_owned(),
            inertial_force_n,
            inertial_moment_nm,
            preload,
            aero: AeroInputs {
                fuselage_side_area_m2: ac.fuselage_side_area_m2,
                fuselage_drag_area_m2: ac.fuselage_drag_area_m2,
                fuselage_height_m: ac.fuselage_height_m,
                fuselage_table: ac.fuselage_table.as_ref(),
                density_kgpm3: ac.air_density_kgpm3,
                rotor,
                air_h_mps: frame.e_to_h * air_e,
                up_h: frame.up_h(),
                pitch_rate_radps: deck.pitch_rate_radps,
            },
            has_air: deck.wind_speed_mps != 0.0 || thrust,
        }
    }

    /// The same instant at another ship roll, equal field for field to
    /// `Prepared::new(ac, cfg, &DeckState { roll_rad, ..*deck })`: only the roll-dependent parts (frame,
    /// gravity and inertia, the air velocity and the vertical in H) are recomputed, by the same functions in
    /// the same order, so a solve from either is bit-identical. Used by the limit search (MODEL.md section 5).
    pub fn rolled(&self, ac: &'a Aircraft, cfg: &Config, deck: &DeckState, roll_rad: f64) -> Prepared<'a> {
        let deck = DeckState { roll_rad, ..*deck };
        let frame = DeckFrame::new(deck.roll_rad, deck.pitch_rad, cfg.heading_rad);
        let (inertial_force_n, inertial_moment_nm) = inertial_load(ac, cfg, &deck, &frame);
        let (sw, cw) = deck.wind_direction_rad.sin_cos();
        let air_e = -deck.wind_speed_mps * Vector3::new(cw, sw, 0.0);
        let mut out = *self;
        out.inertial_force_n = inertial_force_n;
        out.inertial_moment_nm = inertial_moment_nm;
        out.aero.air_h_mps = frame.e_to_h * air_e;
        out.aero.up_h = frame.up_h();
        out
    }

    /// One linear solve for a given applied load: `(K + G(F)) x = [F + sum F0; M + sum p x F0]`, with
    /// `G = [[0, 0], [skew(F), 0]]` the destabilising moment of the load as the c.g. shifts. `K11` is diagonal,
    /// so `u` is eliminated and a 3x3 Schur complement gives `r`:
    /// `(K22 - A21 K11^-1 K12) r = b2 - A21 K11^-1 b1`, `A21 = K12^T + skew(F)`, `u = K11^-1 (b1 - K12 r)`.
    fn linear(&self, force: &Vector3<f64>, moment: &Vector3<f64>) -> Option<Vector6<f64>> {
        let b1 = self.preload.fixed_rows::<3>(0) + force;
        let b2 = self.preload.fixed_rows::<3>(3) + moment;
        let a21 = self.k12.transpose() + skew(force);
        let a21_k11_inv = Matrix3::from_fn(|i, j| a21[(i, j)] * self.k11_inv[j]);
        let schur = self.k22 - a21_k11_inv * self.k12;
        let r = schur.try_inverse()? * (b2 - a21_k11_inv * b1);
        let u = (b1 - self.k12 * r).component_mul(&self.k11_inv);
        let x = Vector6::new(u.x, u.y, u.z, r.x, r.y, r.z);
        if x.iter().all(|v| v.is_finite()) { Some(x) } else { None }
    }

    fn loads(&self, r: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        if self.has_air {
            let (fa, ma) = aero_load(&self.aero, r);
            (self.inertial_force_n + fa, self.inertial_moment_nm + ma)
        } else {
            (self.inertial_force_n, self.inertial_moment_nm)
        }
    }

    /// Fixed-point iteration on the aerodynamics from `r = 0` (MODEL.md section 4) until
    /// `|delta r| < 1e-12 rad`, accelerated by Anderson mixing of depth 1 (a secant step on the last two
    /// passes: same fixed point, about half the passes at 40 kt). The reported loads are those of the last
    /// linear solve, so force and moment balance hold to round-off.
    pub fn solve(&self) -> Equilibrium {
        self.solve_from(Vector3::zeros(), ROTATION_TOLERANCE_RAD)
    }

    /// [`Prepared::solve`] with the fixed point started from `r0` instead of `r = 0` and stopped at
    /// `|delta r| < tolerance` (the limit search starts it near the answer and needs less than 1e-12 rad).
    pub fn solve_from(&self, r0: Vector3<f64>, tolerance_rad: f64) -> Equilibrium {
        let mut r = r0;
        let (mut force, mut moment) = self.loads(&r);
        let mut previous: Option<(Vector3<f64>, Vector3<f64>)> = None;
        let mut x = Vector6::zeros();
        let mut converged = false;
        let mut passes = 0;
        while passes < MAX_PASSES {
            passes += 1;
            let Some(next) = self.linear(&force, &moment) else { break };
            x = next;
            let g = x.fixed_rows::<3>(3).into_owned();
            let f = g - r;
            if !self.has_air || f.amax() < tolerance_rad {
                converged = true;
                break;
            }
            let mut r_next = g;
            if let Some((f0, g0)) = previous {
                let df = f - f0;
                let d2 = df.norm_squared();
                let gamma = f.dot(&df) / d2;
                if d2 > 0.0 && gamma.is_finite() {
                    r_next = g - gamma * (g - g0);
                }
            }
            previous = Some((f, g));
            r = r_next;
            (force, moment) = self.loads(&r);
        }
        let r = x.fixed_rows::<3>(3).into_owned();
        let u = x.fixed_rows::<3>(0).into_owned();
        let mut gear_force_n = [Vector3::zeros(); 3];
        for (out, g) in gear_force_n.iter_mut().zip(&self.gears) {
            // F_i = F0_i - K_i T_i x, T_i x = u + r x p_i
            let d = u + r.cross(&g.point_m);
            *out = Vector3::new(0.0, 0.0, g.preload_n) - g.stiffness_npm.component_mul(&d);
        }
        if !converged {
            x = Vector6::zeros();
            gear_force_n = [Vector3::zeros(); 3];
        }
        Equilibrium {
            displacement_m: x.fixed_rows::<3>(0).into_owned(),
            rotation_rad: x.fixed_rows::<3>(3).into_owned(),
            gear_force_n,
            load_n: finite_or_zero(force),
            moment_nm: finite_or_zero(moment),
            passes,
            converged,
        }
    }
}

pub(crate) fn finite_or_zero(v: Vector3<f64>) -> Vector3<f64> {
    if v.iter().all(|c| c.is_finite()) { v } else { Vector3::zeros() }
}

/// The 3-wheel equilibrium for one instant; allocates nothing.
pub fn solve(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Equilibrium {
    Prepared::new(ac, cfg, deck).solve()
}

/// Without aerodynamics, the system of one instant as a function of the ship roll `phi` alone (MODEL.md
/// sections 3-4): the applied force is `F = A + sin(phi) B + cos(phi) C` in H axes (gravity and inertia, the
/// moment does not depend on the roll), so the Schur system `S r = d` of [`Prepared`] has `S` and `d` affine
/// in `F`. Evaluating it needs neither the frame nor the gear stiffness again; it equals a solve of
/// [`Prepared::new`] at that roll to round-off (not bit for bit: `F` is summed in another order).
#[derive(Debug, Clone, Copy)]
pub struct RollSystem {
    /// `A`, `B`, `C`, N.
    pub force: [Vector3<f64>; 3],
    moment: Vector3<f64>,
    k11_inv: Vector3<f64>,
    k12: Matrix3<f64>,
    k22: Matrix3<f64>,
    preload: Vector6<f64>,
    gears: [Gear; 3],
}

impl RollSystem {
    /// `None` when the instant has aerodynamics (wind or thrust): they depend on the roll otherwise.
    pub fn new(ac: &Aircraft, cfg: &Config, deck: &DeckState, prepared: &Prepared) -> Option<RollSystem> {
        if prepared.has_air {
            return None;
        }
        let frame = DeckFrame::new(0.0, deck.pitch_rad, cfg.heading_rad);
        let omega = Vector3::new(deck.roll_rate_radps, deck.pitch_rate_radps, 0.0);
        let alpha = Vector3::new(deck.roll_accel_radps2, deck.pitch_accel_radps2, 0.0);
        let r_s = cfg.spot_m + Vector3::new(0.0, 0.0, ac.cg_height_m);
        let a_cg = deck.accel_deck_mps2 + alpha.cross(&r_s) + omega.cross(&omega.cross(&r_s));
        let (st, ct) = deck.pitch_rad.sin_cos();
        let w = ac.weight_n;
        // gravity in H: Rz^T (sin theta, -sin phi cos theta, -cos phi cos theta)
        let a = w * (frame.d_to_h * Vector3::new(st, 0.0, 0.0) - frame.d_to_h * a_cg / STANDARD_GRAVITY);
        let b = w * (frame.d_to_h * Vector3::new(0.0, -ct, 0.0));
        let c = w * (frame.d_to_h * Vector3::new(0.0, 0.0, -ct));
        Some(RollSystem {
            force: [a, b, c],
            moment: -(ac.inertia_matrix() * (frame.d_to_h * alpha)),
            k11_inv: prepared.k11_inv,
            k12: prepared.k12,
            k22: prepared.k22,
            preload: prepared.preload,
            gears: prepared.gears,
        })
    }

    /// The applied force at `(sin phi, cos phi)`.
    pub fn load(&self, s: f64, c: f64) -> Vector3<f64> {
        self.force[0] + s * self.force[1] + c * self.force[2]
    }

    /// Each wheel's 3-wheel normal load at `(sin phi, cos phi)`, N; `None` when the system is singular.
    pub fn normal_loads(&self, s: f64, c: f64) -> Option<[f64; 3]> {
        let force = self.load(s, c);
        let b1 = self.preload.fixed_rows::<3>(0) + force;
        let b2 = self.preload.fixed_rows::<3>(3) + self.moment;
        let a21 = self.k12.transpose() + skew(&force);
        let a21_k11_inv = Matrix3::from_fn(|i, j| a21[(i, j)] * self.k11_inv[j]);
        let schur = self.k22 - a21_k11_inv * self.k12;
        let r = schur.try_inverse()? * (b2 - a21_k11_inv * b1);
        let u = (b1 - self.k12 * r).component_mul(&self.k11_inv);
        let n = self.gears.map(|g| g.preload_n - g.stiffness_npm.z * (u + r.cross(&g.point_m)).z);
        if n.iter().all(|v| v.is_finite()) { Some(n) } else { None }
    }
}
