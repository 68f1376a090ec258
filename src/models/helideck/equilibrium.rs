//! Quasi-steady equilibrium of the rigid helicopter on linear gear springs and lashings (MODEL.md sections 4
//! and 10): the 6x6 system over the contact points and the taut lashings, the fixed point on the
//! aerodynamics, lashings going slack and, with four or more contact points, one-sided contact.

use nalgebra::{Matrix3, Vector2, Vector3, Vector6};

use super::aero::{AeroInputs, RotorSet, aero_load};
use super::aircraft::Aircraft;
use super::conditions::{Config, DeckState};
use super::frames::{DeckFrame, STANDARD_GRAVITY, skew};
use super::gear::{self, GearSet, LashSet, MAX_GEAR, MAX_LASHING, Mask};

/// Convergence of the fixed-point iteration on the aerodynamics: `|delta r| < 1e-12 rad`.
pub const ROTATION_TOLERANCE_RAD: f64 = 1e-12;
/// Passes before the iteration is declared not converged (5-6 suffice at 40 kt).
pub const MAX_PASSES: u32 = 60;

/// The solution for one instant (all H axes): with every contact point bilateral (the "3-wheel solution" of
/// MODEL.md section 5 for three points), or after one-sided contact ([`Prepared::solve_one_sided`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// `u`: c.g. displacement from its level-deck position, m.
    pub displacement_m: Vector3<f64>,
    /// `r`: small rotation of the helicopter on its gear, rad.
    pub rotation_rad: Vector3<f64>,
    /// Force of the deck on the helicopter at each contact point (x drag, y side, z normal), file order; the
    /// first [`Equilibrium::gear_count`] are meaningful. Normal components may be negative in the bilateral
    /// solution; a point taken out by one-sided contact carries zero.
    pub gear_force_n: [Vector3<f64>; MAX_GEAR],
    pub gear_count: usize,
    /// The contact points in the system (all, unless one-sided contact took some out).
    pub active_gear: Mask,
    /// Tension of each lashing, N, file order (zero when slack or not lashed).
    pub lashing_tension_n: [f64; MAX_LASHING],
    pub lashing_count: usize,
    /// The taut lashings.
    pub active_lashing: Mask,
    /// Total applied load on the helicopter (gravity, ship-motion inertia, aerodynamics), N.
    pub load_n: Vector3<f64>,
    /// Total applied moment about the c.g. (inertia, aerodynamics), N m.
    pub moment_nm: Vector3<f64>,
    /// Fixed-point passes used.
    pub passes: u32,
    /// False when the linear system was singular or the iteration did not settle: no equilibrium.
    pub converged: bool,
}

/// Gravity and ship-motion inertia at the c.g., H axes (MODEL.md section 3):
/// `F = W Rz^T [ g_D - a_cg / g ]`, `a_cg = a_deck + alpha x r_s + omega x (omega x r_s)`,
/// `M = -I Rz^T alpha`.
pub fn inertial_load(ac: &Aircraft, cfg: &Config, deck: &DeckState, frame: &DeckFrame) -> (Vector3<f64>, Vector3<f64>) {
    let omega = Vector3::new(deck.roll_rate_radps, deck.pitch_rate_radps, 0.0);
    let alpha = Vector3::new(deck.roll_accel_radps2, deck.pitch_accel_radps2, 0.0);
    let r_s = cfg.spot_m + Vector3::new(0.0, 0.0, ac.cg_height_m());
    let a_cg = deck.accel_deck_mps2 + alpha.cross(&r_s) + omega.cross(&omega.cross(&r_s));
    let gravity_h = -frame.up_h();
    let force = ac.weight_n * (gravity_h - frame.d_to_h * a_cg / STANDARD_GRAVITY);
    let moment = -(ac.inertia_matrix() * (frame.d_to_h * alpha));
    (force, moment)
}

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
    fn linear(&self, force: &Vector3<f64>, moment: &Vector3<f64>) -> Option<Vector6<f64>> {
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

/// The contact points, lashings and stiffness blocks of one configuration (MODEL.md sections 4 and 10):
/// everything of a [`Prepared`] that depends on the aircraft and the configuration (`tailWheel.locked`,
/// lashed, heading) but not on the instant. Built once and borrowed by every solve of that configuration
/// ([`Support::prepare`]): the FMU's stepping core keeps one per configuration, the limit search one per
/// call. A solve from it equals one from [`Prepared::new`] bit for bit (the same functions of the same
/// values).
#[derive(Debug, Clone, Copy)]
pub struct Support {
    pub gears: GearSet,
    /// The lashings in force (empty unless the configuration is lashed).
    pub lashings: LashSet,
    /// Every contact point and every lashing: where each solve starts.
    pub blocks: Blocks,
}

impl Support {
    pub fn new(ac: &Aircraft, cfg: &Config) -> Support {
        let gears = ac.gear_set(cfg);
        let lashings = ac.lashing_set(cfg.lashed, cfg.heading_rad);
        let blocks = Blocks::new(&gears, gear::all(gears.len()), &lashings, gear::all(lashings.len()));
        Support { gears, lashings, blocks }
    }

    /// The parts of the configuration a support depends on, for a cache: equal keys give equal supports
    /// for the same aircraft.
    pub fn key(cfg: &Config) -> (bool, bool, u64) {
        (cfg.tail_wheel_locked, cfg.lashed, cfg.heading_rad.to_bits())
    }

    /// The instant `deck` on this support (`cfg` the configuration the support was built for): equal field
    /// for field to [`Prepared::new`]`(ac, cfg, deck)`, borrowing the gear instead of building it.
    pub fn prepare<'a>(&'a self, ac: &'a Aircraft, cfg: &Config, deck: &DeckState) -> PreparedRef<'a> {
        let (inertial_force_n, inertial_moment_nm, aero, has_air) = instant_parts(ac, cfg, deck);
        PreparedRef {
            gears: &self.gears,
            lashings: &self.lashings,
            blocks: &self.blocks,
            inertial_force_n,
            inertial_moment_nm,
            aero,
            has_air,
            air_e_mps: Some(air_e(deck)),
        }
    }
}

/// The parts of an instant that depend on the deck state: gravity and inertia, the aerodynamic inputs, and
/// whether there is air to iterate on.
pub(crate) fn instant_parts<'a>(
    ac: &'a Aircraft,
    cfg: &Config,
    deck: &DeckState,
) -> (Vector3<f64>, Vector3<f64>, AeroInputs<'a>, bool) {
    let frame = DeckFrame::new(deck.roll_rad, deck.pitch_rad, cfg.heading_rad);
    let (inertial_force_n, inertial_moment_nm) = inertial_load(ac, cfg, deck, &frame);
    let air_e = air_e(deck);
    let rotor = match cfg.rotor {
        super::RotorState::Turning => RotorSet::Turning { rotor: &ac.turning, thrust_n: deck.rotor_thrust_n },
        super::RotorState::Stopped => {
            RotorSet::Stopped { table: &ac.stopped, blade_azimuth_rad: cfg.blade_azimuth_rad }
        }
        super::RotorState::Folded => RotorSet::Folded { table: &ac.folded },
    };
    let aero = AeroInputs {
        fuselage_side_area_m2: ac.fuselage_side_area_m2,
        fuselage_drag_area_m2: ac.fuselage_drag_area_m2,
        fuselage_height_m: ac.fuselage_height_m,
        fuselage_table: ac.fuselage_table.as_ref(),
        density_kgpm3: ac.air_density_kgpm3,
        rotor,
        air_h_mps: frame.e_to_h * air_e,
        up_h: frame.up_h(),
        pitch_rate_radps: deck.pitch_rate_radps,
    };
    (inertial_force_n, inertial_moment_nm, aero, has_air(cfg, deck))
}

/// Air velocity over the deck in E: `v_E = -V (cos psi_WS, sin psi_WS, 0)` (roll-independent).
fn air_e(deck: &DeckState) -> Vector3<f64> {
    let (sw, cw) = deck.wind_direction_rad.sin_cos();
    -deck.wind_speed_mps * Vector3::new(cw, sw, 0.0)
}

/// Whether an instant has aerodynamic loads to iterate on: wind over the deck, or thrust of a turning rotor.
pub fn has_air(cfg: &Config, deck: &DeckState) -> bool {
    let thrust = matches!(cfg.rotor, super::RotorState::Turning) && deck.rotor_thrust_n != 0.0;
    deck.wind_speed_mps != 0.0 || thrust
}

/// The roll-dependent parts of an instant at another ship roll (frame, gravity and inertia, the air velocity
/// and the vertical in H), by the same functions in the same order as [`instant_parts`]; `air_e` is
/// [`air_e`] of the deck state.
fn rolled_parts(
    ac: &Aircraft,
    cfg: &Config,
    deck: &DeckState,
    roll_rad: f64,
    air_e: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let deck = DeckState { roll_rad, ..*deck };
    let frame = DeckFrame::new(deck.roll_rad, deck.pitch_rad, cfg.heading_rad);
    let (inertial_force_n, inertial_moment_nm) = inertial_load(ac, cfg, &deck, &frame);
    (inertial_force_n, inertial_moment_nm, frame.e_to_h * air_e, frame.up_h())
}

/// Everything about an instant that does not depend on the helicopter's rotation `r`, owning its gear
/// (see [`Support`] and [`PreparedRef`] for the borrowing form the FMU's step and the limit search use).
#[derive(Debug, Clone, Copy)]
pub struct Prepared<'a> {
    pub gears: GearSet,
    /// The lashings in force (empty unless the configuration is lashed).
    pub lashings: LashSet,
    /// Every contact point and every lashing: where each solve starts.
    pub blocks: Blocks,
    pub inertial_force_n: Vector3<f64>,
    pub inertial_moment_nm: Vector3<f64>,
    pub aero: AeroInputs<'a>,
    pub has_air: bool,
}

impl<'a> Prepared<'a> {
    pub fn new(ac: &'a Aircraft, cfg: &Config, deck: &DeckState) -> Prepared<'a> {
        let Support { gears, lashings, blocks } = Support::new(ac, cfg);
        let (inertial_force_n, inertial_moment_nm, aero, has_air) = instant_parts(ac, cfg, deck);
        Prepared { gears, lashings, blocks, inertial_force_n, inertial_moment_nm, aero, has_air }
    }

    /// This instant, borrowed: what every solve runs on.
    pub fn view(&self) -> PreparedRef<'_> {
        PreparedRef {
            gears: &self.gears,
            lashings: &self.lashings,
            blocks: &self.blocks,
            inertial_force_n: self.inertial_force_n,
            inertial_moment_nm: self.inertial_moment_nm,
            aero: self.aero,
            has_air: self.has_air,
            air_e_mps: None,
        }
    }

    /// The same instant at another ship roll, equal field for field to
    /// `Prepared::new(ac, cfg, &DeckState { roll_rad, ..*deck })`: only the roll-dependent parts (frame,
    /// gravity and inertia, the air velocity and the vertical in H) are recomputed, by the same functions in
    /// the same order, so a solve from either is bit-identical. Used by the limit search (MODEL.md section 5).
    pub fn rolled(&self, ac: &'a Aircraft, cfg: &Config, deck: &DeckState, roll_rad: f64) -> Prepared<'a> {
        let (inertial_force_n, inertial_moment_nm, air_h_mps, up_h) =
            rolled_parts(ac, cfg, deck, roll_rad, &air_e(deck));
        let mut out = *self;
        out.inertial_force_n = inertial_force_n;
        out.inertial_moment_nm = inertial_moment_nm;
        out.aero.air_h_mps = air_h_mps;
        out.aero.up_h = up_h;
        out
    }

    /// [`PreparedRef::solve`].
    pub fn solve(&self) -> Equilibrium {
        self.view().solve()
    }

    /// [`PreparedRef::solve_from`].
    pub fn solve_from(&self, r0: Vector3<f64>, tolerance_rad: f64) -> Equilibrium {
        self.view().solve_from(r0, tolerance_rad)
    }

    /// [`PreparedRef::solve_one_sided`].
    pub fn solve_one_sided(&self, eq: &Equilibrium) -> (Equilibrium, bool) {
        self.view().solve_one_sided(eq)
    }
}

/// A [`Prepared`] instant that borrows its gear, lashings and stiffness blocks (from a [`Support`] or a
/// [`Prepared`]): a few pointers and the instant's loads, cheap to build and to copy.
#[derive(Debug, Clone, Copy)]
pub struct PreparedRef<'a> {
    pub gears: &'a GearSet,
    pub lashings: &'a LashSet,
    pub blocks: &'a Blocks,
    pub inertial_force_n: Vector3<f64>,
    pub inertial_moment_nm: Vector3<f64>,
    pub aero: AeroInputs<'a>,
    pub has_air: bool,
    /// The air velocity over the deck in E ([`air_e`]), which does not change with the roll (known when
    /// prepared from a [`Support`]).
    air_e_mps: Option<Vector3<f64>>,
}

impl<'a> PreparedRef<'a> {
    /// The same instant at another ship roll, as [`Prepared::rolled`] (bit-identical solves).
    pub fn rolled(&self, ac: &'a Aircraft, cfg: &Config, deck: &DeckState, roll_rad: f64) -> PreparedRef<'a> {
        let (inertial_force_n, inertial_moment_nm, air_h_mps, up_h) =
            rolled_parts(ac, cfg, deck, roll_rad, &self.air_e_mps.unwrap_or_else(|| air_e(deck)));
        let mut out = *self;
        out.inertial_force_n = inertial_force_n;
        out.inertial_moment_nm = inertial_moment_nm;
        out.aero.air_h_mps = air_h_mps;
        out.aero.up_h = up_h;
        out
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
    /// `|delta r| < 1e-12 rad`, every contact point bilateral, lashings going slack taken out (MODEL.md
    /// section 10).
    pub fn solve(&self) -> Equilibrium {
        self.solve_from(Vector3::zeros(), ROTATION_TOLERANCE_RAD)
    }

    /// [`PreparedRef::solve`] with the fixed point started from `r0` instead of `r = 0` and stopped at
    /// `|delta r| < tolerance` (the limit search starts it near the answer and needs less than 1e-12 rad).
    pub fn solve_from(&self, r0: Vector3<f64>, tolerance_rad: f64) -> Equilibrium {
        if self.blocks.lashings == 0 {
            // (in tail position: the solution is built where the caller wants it, not copied)
            self.fixed_point(self.blocks, r0, tolerance_rad)
        } else {
            self.slacken(self.fixed_point(self.blocks, r0, tolerance_rad), *self.blocks, tolerance_rad)
        }
    }

    /// Takes out, one at a time, the lashing whose tension is most negative and solves again, until every
    /// lashing left is taut (each pass takes one out: at most [`MAX_LASHING`] passes).
    fn slacken(&self, mut eq: Equilibrium, mut blocks: Blocks, tolerance_rad: f64) -> Equilibrium {
        while blocks.lashings != 0 && eq.converged {
            let slack = (0..self.lashings.len())
                .filter(|j| blocks.lashings & (1 << j) != 0)
                .map(|j| (j, self.lashings.as_slice()[j].tension(&eq.displacement_m, &eq.rotation_rad)))
                .filter(|(_, t)| *t < 0.0)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let Some((j, _)) = slack else { break };
            blocks = Blocks::new(self.gears, blocks.gears, self.lashings, blocks.lashings & !(1 << j));
            eq = self.fixed_point(&blocks, eq.rotation_rad, tolerance_rad);
        }
        eq
    }

    /// Whether the stance of `eq` (its contact points and taut lashings) holds it (MODEL.md section 10,
    /// "Every stance checked"): a converged solve, the stance statically stable under the solution's applied
    /// force ([`Blocks::holds`]), and the helicopter's rotation on its gear within
    /// [`MAX_STANCE_ROTATION_RAD`].
    pub fn stance_holds(&self, eq: &Equilibrium) -> bool {
        let blocks = Blocks::new(self.gears, eq.active_gear, self.lashings, eq.active_lashing);
        stance_holds_in(self.gears, self.lashings, &blocks, eq)
    }

    /// One-sided contact with four or more points (MODEL.md section 10): from the bilateral solution `eq`,
    /// takes out the point whose normal load is most negative and solves again, as long as the points left
    /// give a stable support (at least three not on one line, the centre of the normal load inside their
    /// polygon) and every stance on the way holds ([`PreparedRef::stance_holds`]: the bilateral one too).
    /// Returns the last solution and whether the support held (false: the helicopter is tipping; the
    /// solution is then the last one before the support was lost, not a supported one: criteria.rs reports
    /// the solution at the last supported roll instead). With three points nothing is taken out and nothing
    /// checked (MODEL.md section 5).
    pub fn solve_one_sided(&self, eq: &Equilibrium) -> (Equilibrium, bool) {
        let mut eq = *eq;
        if self.gears.len() < 4 || !eq.converged {
            return (eq, true);
        }
        let mut blocks = Blocks::new(self.gears, eq.active_gear, self.lashings, eq.active_lashing);
        if !stance_holds_in(self.gears, self.lashings, &blocks, &eq) {
            return (eq, false);
        }
        loop {
            let lifted = (0..self.gears.len())
                .filter(|i| blocks.gears & (1 << i) != 0)
                .map(|i| (i, eq.gear_force_n[i].z))
                .filter(|(_, n)| *n < 0.0)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let Some((i, _)) = lifted else { return (eq, true) };
            let keep = blocks.gears & !(1 << i);
            let Some(centre) = normal_centre(self.gears, &eq) else { return (eq, false) };
            if !gear::stable_support(self.gears.as_slice(), keep, &centre) {
                return (eq, false);
            }
            blocks = Blocks::new(self.gears, keep, self.lashings, blocks.lashings);
            let next = self.fixed_point(&blocks, eq.rotation_rad, ROTATION_TOLERANCE_RAD);
            let next = self.slacken(next, blocks, ROTATION_TOLERANCE_RAD);
            blocks = Blocks::new(self.gears, next.active_gear, self.lashings, next.active_lashing);
            if !stance_holds_in(self.gears, self.lashings, &blocks, &next) {
                return (eq, false);
            }
            eq = next;
        }
    }

    /// The fixed point of one contact and lashing set, accelerated by Anderson mixing of depth 1 (a secant
    /// step on the last two passes: same fixed point, about half the passes at 40 kt). The reported loads are
    /// those of the last linear solve, so force and moment balance hold to round-off.
    fn fixed_point(&self, blocks: &Blocks, r0: Vector3<f64>, tolerance_rad: f64) -> Equilibrium {
        let mut r = r0;
        let (mut force, mut moment) = self.loads(&r);
        let mut previous: Option<(Vector3<f64>, Vector3<f64>)> = None;
        let mut x = Vector6::zeros();
        let mut converged = false;
        let mut passes = 0;
        while passes < MAX_PASSES {
            passes += 1;
            let Some(next) = blocks.linear(&force, &moment) else { break };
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
        let mut gear_force_n = [Vector3::zeros(); MAX_GEAR];
        for (i, (out, g)) in gear_force_n.iter_mut().zip(self.gears.as_slice()).enumerate() {
            if blocks.gears & (1 << i) != 0 {
                // F_i = F0_i - K_i T_i x, T_i x = u + r x p_i
                let d = u + r.cross(&g.point_m);
                *out = Vector3::new(0.0, 0.0, g.preload_n) - g.stiffness_npm.component_mul(&d);
            }
        }
        let mut lashing_tension_n = [0.0; MAX_LASHING];
        for (j, (t, l)) in lashing_tension_n.iter_mut().zip(self.lashings.as_slice()).enumerate() {
            if blocks.lashings & (1 << j) != 0 {
                *t = l.tension(&u, &r);
            }
        }
        if !converged {
            x = Vector6::zeros();
            gear_force_n = [Vector3::zeros(); MAX_GEAR];
            lashing_tension_n = [0.0; MAX_LASHING];
        }
        Equilibrium {
            displacement_m: x.fixed_rows::<3>(0).into_owned(),
            rotation_rad: x.fixed_rows::<3>(3).into_owned(),
            gear_force_n,
            gear_count: self.gears.len(),
            active_gear: blocks.gears,
            lashing_tension_n,
            lashing_count: self.lashings.len(),
            active_lashing: blocks.lashings,
            load_n: finite_or_zero(force),
            moment_nm: finite_or_zero(moment),
            passes,
            converged,
        }
    }
}

/// Largest rotation of the helicopter on its gear (any component of `r`) that a reported four-or-more-point
/// solution may have (MODEL.md section 10): past it the small-rotation model of section 4 (`sin r = r`,
/// loads in the undeflected geometry) no longer represents the helicopter and the stance counts as lost.
/// Origin: helideck's judgement; at 15 deg `sin r = r` is 1.2 % off and `cos r = 1` 3.4 %, and a stance that
/// holds turns far less (the SH-2F 5.8 deg at its lift-off threshold; the layouts of tests/stances.rs at
/// most 6.2 deg calm and 8.4 deg in a 30 kt beam wind, swept to 45 deg of ship roll).
pub const MAX_STANCE_ROTATION_RAD: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// [`PreparedRef::stance_holds`] on the stance's blocks.
fn stance_holds_in(gears: &GearSet, lashings: &LashSet, blocks: &Blocks, eq: &Equilibrium) -> bool {
    eq.converged && eq.rotation_rad.amax() <= MAX_STANCE_ROTATION_RAD && blocks.holds(gears, lashings, &eq.load_n)
}

/// Where the contact points' normal loads act together in the deck plane (H axes): the load line of
/// MODEL.md section 10. `None` when nothing presses on the deck.
pub fn normal_centre(gears: &GearSet, eq: &Equilibrium) -> Option<Vector2<f64>> {
    let mut total = 0.0;
    let mut moment = Vector2::zeros();
    for (g, f) in gears.as_slice().iter().zip(&eq.gear_force_n) {
        total += f.z;
        moment += g.point_m.xy() * f.z;
    }
    (total > 0.0).then(|| moment / total)
}

impl Equilibrium {
    /// The contact forces of the aircraft's points (the first `gear_count`).
    pub fn gear_forces(&self) -> &[Vector3<f64>] {
        &self.gear_force_n[..self.gear_count]
    }

    /// The force of each lashing on the helicopter, N, H axes.
    pub fn lashing_force_n(&self, lashings: &LashSet, j: usize) -> Vector3<f64> {
        self.lashing_tension_n[j] * lashings.as_slice()[j].direction
    }
}

pub(crate) fn finite_or_zero(v: Vector3<f64>) -> Vector3<f64> {
    if v.iter().all(|c| c.is_finite()) { v } else { Vector3::zeros() }
}

/// The 3-wheel equilibrium for one instant; allocates nothing.
pub fn solve(ac: &Aircraft, cfg: &Config, deck: &DeckState) -> Equilibrium {
    Prepared::new(ac, cfg, deck).solve()
}

/// `S^-1` as the adjugate's columns over the determinant, `r`, `u` ([`RollSystem`]'s Schur solve).
type SchurSolution = ([Vector3<f64>; 3], Vector3<f64>, Vector3<f64>);

/// Without aerodynamics, the system of one instant as a function of the ship roll `phi` alone (MODEL.md
/// sections 3-4): the applied force is `F = A + sin(phi) B + cos(phi) C` in H axes (gravity and inertia, the
/// moment does not depend on the roll), so the Schur system `S r = d` of [`Prepared`] has `S` and `d` affine
/// in `F`. Evaluating it needs neither the frame nor the gear stiffness again; it equals a solve of
/// [`Prepared::new`] at that roll to round-off (not bit for bit: `F` is summed in another order).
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
    /// `None` when the instant has aerodynamics (wind or thrust: they depend on the roll otherwise) or
    /// lashings (which go slack as the roll changes).
    pub fn new(ac: &Aircraft, cfg: &Config, deck: &DeckState, support: &'a Support) -> Option<RollSystem<'a>> {
        if has_air(cfg, deck) || !support.lashings.is_empty() {
            return None;
        }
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
    /// Newton steps (src/models/helideck/limits.rs).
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
