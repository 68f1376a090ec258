//! A configuration's support and an instant prepared on it (MODEL.md sections 3-4): everything about an
//! instant that does not depend on the helicopter's rotation `r`.

use nalgebra::Vector3;

use crate::models::helideck::aero::{AeroInputs, RotorSet, aero_load};
use crate::models::helideck::aircraft::Aircraft;
use crate::models::helideck::conditions::{Config, DeckState};
use crate::models::helideck::frames::{DeckFrame, STANDARD_GRAVITY};
use crate::models::helideck::gear::{self, GearSet, LashSet};

use super::{Blocks, Equilibrium};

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
        crate::models::helideck::RotorState::Turning => {
            RotorSet::Turning { rotor: &ac.turning, thrust_n: deck.rotor_thrust_n }
        }
        crate::models::helideck::RotorState::Stopped => {
            RotorSet::Stopped { table: &ac.stopped, blade_azimuth_rad: cfg.blade_azimuth_rad }
        }
        crate::models::helideck::RotorState::Folded => RotorSet::Folded { table: &ac.folded },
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
    let thrust = matches!(cfg.rotor, crate::models::helideck::RotorState::Turning) && deck.rotor_thrust_n != 0.0;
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

    pub(super) fn loads(&self, r: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        if self.has_air {
            let (fa, ma) = aero_load(&self.aero, r);
            (self.inertial_force_n + fa, self.inertial_moment_nm + ma)
        } else {
            (self.inertial_force_n, self.inertial_moment_nm)
        }
    }
}
